#!/usr/bin/env bash
# The package installs and runs: builds the .deb from the build folder with cpack, unpacks it into
# a temporary root (dpkg-deb -x, no root rights needed) and runs the unpacked divenav from there.
#   install_test.sh BUILD_DIR WORK_DIR VERSION
set -euo pipefail
build_dir=$1
work=$2
expected_version=$3
rm -rf "$work"
mkdir -p "$work/deb" "$work/root" "$work/dive"
cpack -G DEB --config "$build_dir/CPackConfig.cmake" -B "$work/deb" >"$work/cpack.log" 2>&1 \
  || { cat "$work/cpack.log" >&2; exit 1; }
deb=$(ls "$work"/deb/divenav_*.deb)
echo "package: $deb"
fail() { echo "FAIL: $*" >&2; exit 1; }

depends=$(dpkg-deb -f "$deb" Depends)
echo "Depends: $depends"
[[ "$depends" == *libc6* ]] || fail "Depends lacks libc6 (dpkg-shlibdeps did not run?)"

dpkg-deb -x "$deb" "$work/root"
for path in usr/bin/divenav usr/share/applications/org.divenav.DiveNav.desktop \
  usr/share/metainfo/org.divenav.DiveNav.metainfo.xml usr/share/mime/packages/org.divenav.DiveNav.xml \
  usr/share/icons/hicolor/scalable/apps/divenav.svg usr/share/icons/hicolor/48x48/apps/divenav.png \
  usr/share/man/man1/divenav.1.gz; do
  [ -e "$work/root/$path" ] || fail "the package lacks /$path"
done
if [ -d "$(dirname "$0")/../resources/magnetic" ]; then
  [ -d "$work/root/usr/share/divenav/magnetic" ] || fail "the package lacks /usr/share/divenav/magnetic"
fi
[ -f "$work/root/usr/share/divenav/modes/mode_forest.yml.gz" ] \
  || fail "the package lacks /usr/share/divenav/modes/mode_forest.yml.gz (process --modes learned)"
# The manual page documents the commands (it is generated from their help).
for command in simulate process; do
  gzip -dc "$work/root/usr/share/man/man1/divenav.1.gz" | grep -q "^\.SS $command$" \
    || fail "divenav.1 has no section for '$command'"
done

divenav="$work/root/usr/bin/divenav"
version=$("$divenav" --version)
echo "divenav --version: $version"
[[ "$version" == *"$expected_version"* ]] || fail "--version does not say $expected_version"
[[ "$deb" == *"_${expected_version}"* ]] || fail "the package is not version $expected_version"
"$divenav" simulate --scenario straight --seed 3 --duration 60 --out "$work/dive" >/dev/null
"$divenav" process "$work/dive/log.csv" --out "$work/dive" >/dev/null
"$divenav" compare "$work/dive/track.csv" "$work/dive/truth.csv"
[ -s "$work/dive/track.csv" ] && [ -s "$work/dive/summary.json" ] \
  || fail "process wrote no track.csv / summary.json"
echo "ok: the unpacked package simulated and processed a dive"
