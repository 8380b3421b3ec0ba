#!/bin/sh
# Batch scaling: the same batch of synthetic bodies through pipelines/prepare.yaml with -j 1 and
# -j 2 (the anchor is the -j 1 run, in the same invocation). Usage: bench_batch.sh BUILD [N]
set -eu
BUILD=${1:-build}
N=${2:-12}
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
HK="$BUILD/host/hanimkit"
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
printf 'id\tsynth.body.seed\n' > "$WORK/bodies.tsv"
i=1
while [ $i -le "$N" ]; do
    printf 'synth%02d\t%d\n' $i $i >> "$WORK/bodies.tsv"
    i=$((i + 1))
done
run() {
    start=$(date +%s.%N)
    "$HK" batch "$ROOT/pipelines/prepare.yaml" --manifest "$WORK/bodies.tsv" -o "$WORK/j$1" -j "$1" -q
    end=$(date +%s.%N)
    echo "$end - $start" | bc -l
}
t1=$(run 1)
t2=$(run 2)
# Outputs must not depend on -j.
for d in "$WORK"/j1/synth*; do
    cmp -s "$d/prepared.ply" "$WORK/j2/$(basename "$d")/prepared.ply" || { echo "outputs differ for $d"; exit 1; }
done
printf '| bodies | -j 1 | -j 2 | speed-up |\n|---|---|---|---|\n'
printf '| %d | %.2f s | %.2f s | %.2fx |\n' "$N" "$t1" "$t2" "$(echo "$t1 / $t2" | bc -l)"
