<?xml version="1.0" encoding="UTF-8"?>
<!-- Dive-log types DiveNav opens that freedesktop's shared-mime-info does not define (issue 11's
     importers). Installed to /usr/share/mime/packages/; the native log is a CSV recognised by its
     "# divenav-log:" first line (docs/formats.md). -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-divenav-log">
    <comment>DiveNav sensor log</comment>
    <sub-class-of type="text/csv"/>
    <magic priority="60">
      <match type="string" value="# divenav-log:" offset="0"/>
    </magic>
  </mime-type>
  <mime-type type="application/x-subsurface-xml">
    <comment>Subsurface dive log</comment>
    <sub-class-of type="application/xml"/>
    <glob pattern="*.ssrf"/>
    <root-XML namespaceURI="" localName="divelog"/>
    <magic priority="60">
      <match type="string" value="&lt;divelog" offset="0:256"/>
    </magic>
  </mime-type>
  <mime-type type="application/x-uddf+xml">
    <comment>Universal Dive Data Format dive log</comment>
    <sub-class-of type="application/xml"/>
    <glob pattern="*.uddf"/>
    <root-XML namespaceURI="http://www.streit.cc/uddf/3.2/" localName="uddf"/>
    <root-XML namespaceURI="" localName="uddf"/>
  </mime-type>
  <mime-type type="application/vnd.ant.fit">
    <comment>Garmin FIT activity</comment>
    <magic priority="60">
      <match type="string" value=".FIT" offset="8"/>
    </magic>
    <glob pattern="*.fit" weight="40"/>
  </mime-type>
  <mime-type type="application/x-suunto-json">
    <comment>Suunto app dive log</comment>
    <sub-class-of type="application/json"/>
    <magic priority="40">
      <match type="string" value="&quot;DeviceLog&quot;" offset="0:4096"/>
    </magic>
  </mime-type>
</mime-info>
