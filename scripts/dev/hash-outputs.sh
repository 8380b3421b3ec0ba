#!/bin/sh
# Hash every output of the shipped pipelines, to show that a change moves no result.
#
#   sh scripts/dev/hash-outputs.sh BUILD_DIR MANIFEST [WORK_DIR]
#   diff OLD_MANIFEST NEW_MANIFEST          # empty: byte-identical
#
# Runs BUILD_DIR/host/hanimkit with BUILD_DIR's plugins on the synthetic body and the six
# shared bodies (../shared/data/bodies, beside the checkout of this script): every
# pipelines/*.yaml (simplify.yaml needs a scan, so not on the synthetic body; paper-motion with
# the CMU 01_01.bvh), holefill.volumetric in a fill pipeline (in no shipped pipeline, but its
# core is shared with holefill.liepa), read.ply on a gzip'd scan, `hanimkit info` on a scan and
# `hanimkit measure` of a scan against its clean surface. MANIFEST gets one line per output
# file, "sha256  pipeline/body/file", sorted; run reports (timings) are not outputs and are
# left out; in the stdout of info and measure the work folder's path reads WORK.
# A run that fails is recorded as "FAILED rc pipeline/body" so the diff shows it too.
# WORK_DIR (default: a temporary folder, removed afterwards) keeps the outputs.
set -eu
[ $# -ge 2 ] || { sed -n '2,17p' "$0" >&2; exit 2; }
BUILD=$(cd "$1" && pwd)
MANIFEST=$2
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
SHARED=$(cd "$ROOT/.." && pwd)/shared/data/bodies
BVH=/usr/share/assimp/models/BVH/01_01.bvh
HK="$BUILD/host/hanimkit"
PLUG="$BUILD/plugins"
[ -x "$HK" ] || { echo "no $HK" >&2; exit 2; }
[ -d "$SHARED" ] || { echo "no shared bodies at $SHARED" >&2; exit 2; }
[ -r "$BVH" ] || { echo "no $BVH" >&2; exit 2; }
if [ $# -ge 3 ]; then
    WORK=$3
    mkdir -p "$WORK"
else
    WORK=$(mktemp -d)
    trap 'rm -rf "$WORK"' EXIT
fi
LIST="$WORK/list.txt"
: > "$LIST"

# The volumetric variant of fill.yaml.
sed 's/- id: holefill.liepa/- id: holefill.volumetric/' "$ROOT/pipelines/fill.yaml" \
    > "$WORK/fill-volumetric.yaml"

run() { # NAME BODY PIPELINE [ARGS...]
    name=$1 body=$2 pipe=$3
    shift 3
    out="$WORK/out/$name/$body"
    mkdir -p "$out"
    rc=0
    "$HK" -q --plugin-path "$PLUG" run "$pipe" -o "$out" "$@" > "$out.log" 2>&1 || rc=$?
    if [ $rc -ne 0 ]; then
        echo "FAILED $rc  $name/$body" >> "$LIST"
        echo "FAILED $rc: $name/$body (see $out.log)" >&2
        return 0
    fi
    (cd "$WORK/out" && find "$name/$body" -type f ! -name '*.json' -exec sha256sum {} +) >> "$LIST"
}

verb() { # NAME BODY VERB ARGS...: the verb's stdout is the output
    name=$1 body=$2
    shift 2
    mkdir -p "$WORK/out/$name"
    rc=0
    "$HK" -q --plugin-path "$PLUG" "$@" > "$WORK/out/$name/$body.txt" 2> "$WORK/out/$name/$body.err" || rc=$?
    if [ $rc -ne 0 ]; then
        echo "FAILED $rc  $name/$body" >> "$LIST"
        return 0
    fi
    # the work folder's own path (a file made there, e.g. the gzip'd scan) is not a result
    sed "s|$WORK|WORK|g" "$WORK/out/$name/$body.txt" > "$WORK/out/$name/$body.txt.tmp"
    mv "$WORK/out/$name/$body.txt.tmp" "$WORK/out/$name/$body.txt"
    (cd "$WORK/out" && sha256sum "$name/$body.txt") >> "$LIST"
}

bodies="synthetic $(ls "$SHARED")"
for b in $bodies; do
    echo "== $b" >&2
    if [ "$b" = synthetic ]; then
        in=""
    else
        in="-i mesh=$SHARED/$b/scan.ply -i landmarks=$SHARED/$b/scan.lnd"
    fi
    for p in "$ROOT"/pipelines/*.yaml "$WORK/fill-volumetric.yaml"; do
        n=$(basename "$p" .yaml)
        extra=""
        case $n in
        simplify) [ "$b" = synthetic ] && continue; extra="" ;;
        paper-motion) extra="-i motion=$BVH" ;;
        esac
        case $n in
        fill | fill-volumetric | simplify) myin=${in%% -i landmarks=*} ;;
        *) myin=$in ;;
        esac
        # shellcheck disable=SC2086
        run "$n" "$b" "$p" $myin $extra
    done
    if [ "$b" != synthetic ]; then
        verb info "$b" info "$SHARED/$b/scan.ply"
        verb measure "$b" measure "$SHARED/$b/scan.ply" "$SHARED/$b/clean.ply"
    fi
done
# The gzip path of read.ply (and info's reader choice by the longest extension).
gzip -c "$SHARED/avg_male/scan.ply" > "$WORK/scan.ply.gz"
verb info-gz avg_male info "$WORK/scan.ply.gz"

sort -k2 "$LIST" > "$MANIFEST"
echo "$(wc -l < "$MANIFEST") outputs hashed into $MANIFEST" >&2
