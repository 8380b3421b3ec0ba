#!/bin/sh
# metrics.deform speed: a ~50k-vertex skinned body through pipelines/deform.yaml (simplified to
# 100k faces: the synthetic body keeps all its 98k) over the full test-pose set (61 poses),
# then the stage's wall and CPU time from the run report, best of RUNS; with and without the
# self-intersection search. With ../shared present, also avg_male's scan at 100k faces, and
# metrics.deform_reference on it.
# Usage: bench_deform.sh BUILD [RUNS]
set -eu
BUILD=${1:-build}
RUNS=${2:-3}
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
HK="$BUILD/host/hanimkit"
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
SHARED="$ROOT/../shared/data/bodies/avg_male"

stage() { # report label field
    python3 -c "
import json, sys
r = json.load(open(sys.argv[1]))
for s in r['stages']:
    if s['label'] == sys.argv[2]:
        v = s['metrics'].get(sys.argv[3]) if '.' in sys.argv[3] else s[sys.argv[3]]
        print(v['value'] if isinstance(v, dict) else v)
" "$@"
}

best_of() { # stage-label run-args...: best wall and CPU time of that stage over RUNS runs
    label=$1
    shift
    best_w=1e9
    best_c=1e9
    i=0
    while [ $i -lt "$RUNS" ]; do
        "$HK" run "$ROOT/pipelines/deform.yaml" -o "$WORK/o" -q --report "$WORK/r.json" \
            --set simplify.qem.target_faces=100000 "$@"
        w=$(stage "$WORK/r.json" "$label" wall_s)
        c=$(stage "$WORK/r.json" "$label" cpu_s)
        best_w=$(python3 -c "print(min($best_w, $w))")
        best_c=$(python3 -c "print(min($best_c, $c))")
        i=$((i + 1))
    done
}

bench() { # name si extra-args...
    name=$1
    si=$2
    shift 2
    best_of metrics.deform --set metrics.deform.self_intersections="$si" \
        --set metrics.deform.per_pose=false "$@"
    nv=$(python3 -c "
import struct, sys
f = open('$WORK/o/rest.ply', 'rb')
for line in f:
    if line.startswith(b'element vertex'):
        print(int(line.split()[2])); break
")
    np=$(stage "$WORK/r.json" metrics.deform metrics.deform.poses)
    printf '| %s | %s | %s | %s | %.2f s | %.2f s |\n' "$name" "$nv" "$np" "$si" "$best_w" "$best_c"
}

printf '| body | vertices | poses | self_intersections | wall (best of %s) | CPU (best) |\n' "$RUNS"
printf '|---|---|---|---|---|---|\n'
bench synthetic true
bench synthetic false
if [ -f "$SHARED/scan.ply" ]; then
    bench avg_male true -i mesh="$SHARED/scan.ply" -i landmarks="$SHARED/scan.lnd"
fi

# metrics.deform_reference (the same poses with MakeHuman's artist weights) on avg_male's scan
# at 100k faces: JSON parse, stencils, transfer, and one skinning and distance pass per pose.
if [ -f "$SHARED/clean.ply" ]; then
    best_of metrics.deform_reference --set metrics.deform.self_intersections=false \
        --set metrics.deform_reference.per_pose=false -i mesh="$SHARED/scan.ply" \
        -i landmarks="$SHARED/scan.lnd" -i clean="$SHARED/clean.ply"
    printf '\n| stage | body | wall (best of %s) | CPU (best) |\n|---|---|---|---|\n' "$RUNS"
    printf '| metrics.deform_reference | avg_male scan | %.2f s | %.2f s |\n' "$best_w" "$best_c"
fi
