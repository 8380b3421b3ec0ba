#!/bin/sh
# Fresh machine to a result: install dependencies, build, and run the default pipeline on the
# built-in synthetic body: pipelines/paper.yaml, the original CAESAR-to-H-Anim chain. Outputs
# (body.x3d, body.wrl, landmarks.tsv, joints.tsv, preview.png, report.json) land in ./out (or $1).
set -eu
cd "$(dirname "$0")/.."
OUT=${1:-out}
sh scripts/setup.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo
cmake --build build -j"$(nproc)"
./build/host/hanimkit run pipelines/paper.yaml -o "$OUT" --report "$OUT/report.json"
echo "demo: outputs in $OUT/"
ls -l "$OUT"
