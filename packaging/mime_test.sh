#!/usr/bin/env bash
# resources/divenav-mime.xml compiles (update-mime-database) and GIO, as a file manager does,
# types small sample files by it:  mime_test.sh MIME_XML WORK_DIR
set -euo pipefail
mime_xml=$1
work=$2
rm -rf "$work"
mkdir -p "$work/mime/packages" "$work/files"
cp "$mime_xml" "$work/mime/packages/"
errors=$(update-mime-database "$work/mime" 2>&1 >/dev/null | grep -v "not in the search path" \
  | grep -v "XDG_DATA\|environment variables\|be able to find it\|directories currently\|^- \|^$" \
  || true)
if [ -n "$errors" ]; then
  echo "update-mime-database: $errors" >&2
  exit 1
fi
# The first 12 bytes of a FIT file header: size 14, protocol, profile, data size, ".FIT".
printf '\x0e\x10\x6c\x08\x00\x00\x00\x00.FIT' > "$work/files/dive.fit"
printf '<?xml version="1.0"?>\n<uddf version="3.2.0"></uddf>\n' > "$work/files/dive.uddf"
printf "<divelog program='subsurface' version='3'></divelog>\n" > "$work/files/dives.ssrf"
status=0
expect() {
  local file=$1 type=$2 found
  found=$(XDG_DATA_HOME="$work" gio info -a standard::content-type "$work/files/$file" \
    | sed -n 's/.*standard::content-type: //p')
  if [ "$found" != "$type" ]; then
    echo "FAIL: $file is typed '$found', expected '$type'" >&2
    status=1
  else
    echo "ok: $file -> $type"
  fi
}
expect dive.fit application/vnd.ant.fit
expect dive.uddf application/x-uddf+xml
expect dives.ssrf application/x-subsurface-xml
exit $status
