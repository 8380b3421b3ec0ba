#!/bin/sh
# Speed of weights.heat and weights.geodesic (resolution 256) through the host, on three kinds
# of input, each the fastest of REPEAT runs of the stage's own time (its solve_s metric: the
# whole weighting, bones to stored weights; reading and the other stages are not counted), with
# the CPU time of that run (cpu_s: on a shared, loaded machine the better measure of the work):
#   paper  - pipelines/heat.yaml on a shared scan (simplified to 50k triangles, holes filled)
#   clean  - the shared body's clean.ply (53,514 vertices, closed)
#   scan   - the shared scan after clean.mesh only (about 210k vertices, open, with holes)
# Usage: bench_wbind.sh BUILD [BODY] [REPEAT]     (BODY: a folder name in ../shared/data/bodies)
set -eu
BUILD=${1:-build}
BODY=${2:-avg_male}
REPEAT=${3:-3}
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
HK="$BUILD/host/hanimkit"
DATA="$ROOT/../shared/data/bodies/$BODY"
[ -f "$DATA/scan.ply" ] || { echo "no $DATA/scan.ply (../shared/data missing)"; exit 77; }
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT

metric() { # REPORT NAME -> value
    awk -v k="\"$2\":" '$1 == k { getline; gsub(/[",]/, "", $2); print $2; exit }' "$1"
}

cat > "$WORK/clean.yaml" <<YAML
hanimkit: 1
name: bench_clean
inputs:
  mesh: {required: true, help: mesh}
  landmarks: {required: true, help: landmarks}
stages:
  - id: read.ply
    options: {path: "\${input.mesh}"}
  - id: read.lnd
    options: {path: "\${input.landmarks}"}
  - id: orient.landmarks
  - id: skeleton.landmarks
  - id: STAGE
YAML
sed 's/  - id: skeleton.landmarks/  - id: clean.mesh\n  - id: skeleton.landmarks/' "$WORK/clean.yaml" > "$WORK/scan.yaml"

best() { # STAGE KIND -> "seconds vertices fallback influences_mean cpu_seconds"
    stage=$1 kind=$2
    case $kind in
    paper) sed "s/weights.heat/$stage/" "$ROOT/pipelines/heat.yaml" > "$WORK/p.yaml"
           mesh="$DATA/scan.ply" ;;
    clean) sed "s/STAGE/$stage/" "$WORK/clean.yaml" > "$WORK/p.yaml"; mesh="$DATA/clean.ply" ;;
    scan)  sed "s/STAGE/$stage/" "$WORK/scan.yaml" > "$WORK/p.yaml"; mesh="$DATA/scan.ply" ;;
    esac
    b=""
    i=0
    while [ $i -lt "$REPEAT" ]; do
        "$HK" run "$WORK/p.yaml" -i mesh="$mesh" -i landmarks="$DATA/scan.lnd" -o "$WORK/o" \
            --report "$WORK/r.json" -q > /dev/null 2>&1
        t=$(metric "$WORK/r.json" "$stage.solve_s")
        if [ -z "$b" ] || [ "$(echo "$t < $b" | bc -l)" = 1 ]; then
            b=$t
            cpu=$(metric "$WORK/r.json" "$stage.cpu_s")
        fi
        i=$((i + 1))
    done
    echo "$b $(metric "$WORK/r.json" "$stage.vertices") $(metric "$WORK/r.json" "$stage.fallback_vertices") $(metric "$WORK/r.json" "$stage.influences_mean") $cpu"
}

echo "body $BODY, best of $REPEAT; load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
printf '| stage | input | vertices | time | CPU time | fallback vertices | influences mean |\n|---|---|---|---|---|---|---|\n'
for stage in weights.heat weights.geodesic; do
    for kind in paper clean scan; do
        set -- $(best $stage $kind)
        printf '| %s | %s | %.0f | %.3f s | %.3f s | %.0f | %.2f |\n' "$stage" "$kind" "$2" "$1" "$5" "$3" "$4"
    done
done
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
