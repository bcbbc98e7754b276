<?xml version="1.0" encoding="UTF-8"?>
<!-- AppStream metainfo (https://www.freedesktop.org/software/appstream/docs/); validated by the
     CTest `appstream-validate`.
     project_license: the repository has no LICENSE file, so the code is all rights reserved
     (SPDX LicenseRef-proprietary) until the founders choose a licence; change both together.
     No <url> and no <screenshots>: the project has no public site yet, and AppStream wants a
     screenshot as a URL (the window's screenshot option makes docs/screenshots/*.png); a
     made-up address would be a broken link in every software centre. -->
<component type="desktop-application">
  <id>org.divenav.DiveNav</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>LicenseRef-proprietary</project_license>
  <name>DiveNav</name>
  <summary>Reconstruct a diver's 3-D track from an inertial log</summary>
  <description>
    <p>
      DiveNav reconstructs where a SCUBA diver went from the log of a small inertial device:
      accelerometer, gyroscope, magnetometer and pressure sensor, as in a phone or a dive
      computer. GPS does not work under water; DiveNav turns the log into a 3-D track with
      honest error ellipses, from depth, attitude, the diver's fin kicks, surface GPS fixes and
      the water current, combined by a Kalman filter and smoother.
    </p>
    <p>Features:</p>
    <ul>
      <li>A 3-D view of the track with its 95% error ellipses, and charts of depth, heading and speed</li>
      <li>Headless commands to simulate dives with ground truth and to process logs in scripts</li>
      <li>Device calibration: gyroscope and accelerometer bias, magnetometer hard and soft iron</li>
    </ul>
  </description>
  <launchable type="desktop-id">org.divenav.DiveNav.desktop</launchable>
  <provides>
    <binary>divenav</binary>
    <mediatype>application/x-divenav-log</mediatype>
    <mediatype>application/x-subsurface-xml</mediatype>
    <mediatype>application/x-uddf+xml</mediatype>
    <mediatype>application/vnd.ant.fit</mediatype>
    <mediatype>application/x-suunto-json</mediatype>
  </provides>
  <categories>
    <category>Science</category>
    <category>Geoscience</category>
  </categories>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-18"/>
  </releases>
</component>
