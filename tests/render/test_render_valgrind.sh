#!/bin/sh
# render.preview under valgrind memcheck: no invalid access, no uninitialised use, no definite
# or indirect leak, on a small skinned synthetic body with landmarks, skeleton and a weight
# heat map. The host unloads plugins at exit, which unmaps libOSMesa, so valgrind could not
# name the frames of OSMesa's one allocation it keeps for the process (valgrind-osmesa.supp);
# preloading the library keeps it mapped. Usage: test_render_valgrind.sh HOST SOURCE_DIR
# LIBOSMESA WORK
set -eu
HOST=$1
SRC=$2
LIB=$3
WORK=$4
command -v valgrind >/dev/null 2>&1 || { echo "valgrind is not installed: skipped"; exit 77; }
rm -rf "$WORK"
mkdir -p "$WORK"
cat > "$WORK/p.yaml" <<'YAML'
hanimkit: 1
stages:
  - id: synth.body
    options: {target_triangles: 5000}
  - id: orient.landmarks
  - id: skeleton.landmarks
  - id: segment.planes
  - id: weights.linear
  - id: render.preview
    options: {path: a.png, width: 300, height: 200, colour: "weights:l_knee"}
YAML
set +e
LD_PRELOAD=$LIB valgrind -q --error-exitcode=99 --leak-check=full \
    --errors-for-leak-kinds=definite,indirect \
    --suppressions="$SRC/tests/core/valgrind.supp" \
    --suppressions="$SRC/tests/render/valgrind-osmesa.supp" \
    "$HOST" run "$WORK/p.yaml" -o "$WORK/out" -q > "$WORK/out.txt" 2> "$WORK/err.txt"
rc=$?
set -e
if [ $rc -ne 0 ]; then
    echo "exit $rc under valgrind (expected 0)" >&2
    cat "$WORK/err.txt" >&2
    exit 1
fi
[ -s "$WORK/out/a.png" ] || { echo "no a.png written" >&2; exit 1; }
echo "valgrind: render.preview clean"
