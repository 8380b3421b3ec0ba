#!/bin/sh
# The host and plugins under valgrind memcheck: no invalid access, no uninitialised use, no
# definite or indirect leak, for a real pipeline, a failing one, and the listing commands.
# Usage: test_valgrind.sh HOST FIXTURE_PLUGIN_DIR SOURCE_DIR WORK
set -eu
HOST=$1
FX=$2
SRC=$3
WORK=$4
command -v valgrind >/dev/null 2>&1 || { echo "valgrind is not installed: skipped"; exit 77; }
rm -rf "$WORK"
mkdir -p "$WORK"
VG="valgrind -q --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite,indirect --suppressions=$(dirname "$0")/valgrind.supp"
fail=0
check() {
    want=$1
    shift
    set +e
    $VG "$@" > "$WORK/out.txt" 2> "$WORK/err.txt"
    got=$?
    set -e
    if [ "$got" -ne "$want" ]; then
        echo "exit $got (expected $want): $*" >&2
        cat "$WORK/err.txt" >&2
        fail=1
    fi
}
check 0 "$HOST" run "$SRC/pipelines/prepare.yaml" -o "$WORK/out" -q \
    --set synth.body.target_triangles=20000 --report "$WORK/report.json"
check 0 "$HOST" info "$WORK/out/prepared.ply"
check 0 "$HOST" info "$WORK/out/landmarks.tsv"
check 0 "$HOST" plugins --json
check 0 "$HOST" validate "$SRC/pipelines/prepare.yaml"
printf 'hanimkit: 1\nstages:\n  - id: test.tet\n    options: {break: index}\n' > "$WORK/bad.yaml"
check 1 "$HOST" --plugin-path "$FX" run "$WORK/bad.yaml" -o "$WORK/bad"
printf 'hanimkit: 1\nstages:\n  - id: test.tet\n    options: {count: 99}\n' > "$WORK/range.yaml"
check 1 "$HOST" --plugin-path "$FX" run "$WORK/range.yaml"
# ABI 1.1 paths: a 1.0 plugin beside poses, and a mesh read through hanimkit.mesh_reader/1.
printf 'hanimkit: 1\nstages:\n  - id: abi10.tet\n  - id: test.weights\n  - id: test.poses\n    options: {posed: true}\n  - id: abi10.shift\n  - id: test.read_mesh\n    options: {path: "%s", keep: true}\n' \
    "$WORK/out/prepared.ply" > "$WORK/abi.yaml"
check 0 "$HOST" --plugin-path "$FX:$FX/../abi10" run "$WORK/abi.yaml" -o "$WORK/abi"
printf 'garbage\n' > "$WORK/bad.ply"
printf 'hanimkit: 1\nstages:\n  - id: test.read_mesh\n    options: {path: "%s"}\n' "$WORK/bad.ply" \
    > "$WORK/badread.yaml"
check 1 "$HOST" --plugin-path "$FX" run "$WORK/badread.yaml"
check 2 "$HOST" rnu
[ $fail -eq 0 ] && echo "valgrind: 10 commands clean"
exit $fail
