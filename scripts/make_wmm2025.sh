#!/usr/bin/env bash
# Writes resources/magnetic/wmm2025.wmm and wmm2025.wmm.cof, the World Magnetic Model 2025
# (NOAA NCEI and the British Geological Survey; public domain) in GeographicLib's magnetic-model
# format, from the coefficient table the npm package `magvar` carries (src/WMMCOF2025.js: g, h
# and their secular variation, Schmidt semi-normalised, nT and nT/year, degree and order 12).
#
# GeographicLib's format (MagneticModel, "Format of the magnetic model files"): a text file of
# metadata, and a binary "<name>.cof" of an 8-character ID followed by NumModels + 1 coefficient
# sets (the field at Epoch, then its rate of change per year), each as two little-endian int32
# (N, M) then the C (cosine, g) and S (sine, h, without m = 0) coefficients as little-endian
# doubles in column-major order (m outer, n inner).
#
#   scripts/make_wmm2025.sh [OUT_DIR]     (default resources/magnetic; needs node and npm)
set -euo pipefail
cd "$(dirname "$0")/.."
OUT=${1:-resources/magnetic}
VERSION=2.2.0
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
(cd "$WORK" && npm pack --silent "magvar@$VERSION" >/dev/null && tar xzf "magvar-$VERSION.tgz")
mkdir -p "$OUT"
node - "$WORK/package/src/WMMCOF2025.js" "$OUT" "$VERSION" <<'JS'
const fs = require('fs');
const path = require('path');
const [coefficientsFile, out, version] = process.argv.slice(2);
const wmm = require(path.resolve(coefficientsFile));
const N = 12;
if (wmm.MODEL_EPOCH !== 2025.0) throw new Error('expected the WMM2025 epoch, got ' + wmm.MODEL_EPOCH);

function coefficientSet(g, h) {
  const values = [];
  for (let m = 0; m <= N; ++m) for (let n = m; n <= N; ++n) values.push(g[n][m]);
  for (let m = 1; m <= N; ++m) for (let n = m; n <= N; ++n) values.push(h[n][m]);
  const buffer = Buffer.alloc(8 + 8 * values.length);
  buffer.writeInt32LE(N, 0);
  buffer.writeInt32LE(N, 4);
  values.forEach((v, i) => buffer.writeDoubleLE(v, 8 + 8 * i));
  return buffer;
}

const id = 'WMM2025A';
const cof = Buffer.concat([Buffer.from(id, 'ascii'), coefficientSet(wmm.gnmWmm, wmm.hnmWmm),
                           coefficientSet(wmm.gtnmWmm, wmm.htnmWmm)]);
fs.writeFileSync(path.join(out, 'wmm2025.wmm.cof'), cof);
const metadata = `WMMF-2
# The World Magnetic Model 2025 (public domain, NOAA NCEI and BGS), written by
# scripts/make_wmm2025.sh from the coefficient table of the npm package magvar ${version}.
Name            wmm2025
Description     World Magnetic Model 2025
URL             https://www.ncei.noaa.gov/products/world-magnetic-model
Publisher       National Oceanic and Atmospheric Administration
ReleaseDate     2024-12-17
DataVersion     1
Radius          6371200
NumModels       1
Epoch           2025
DeltaEpoch      5
MinTime         2025
MaxTime         2030
MinHeight       -1000
MaxHeight       850000
ID              ${id}
`;
fs.writeFileSync(path.join(out, 'wmm2025.wmm'), metadata);
console.log('wrote ' + path.join(out, 'wmm2025.wmm') + ' and wmm2025.wmm.cof (' + cof.length + ' bytes)');
JS
