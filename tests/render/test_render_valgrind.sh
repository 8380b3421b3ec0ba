#!/bin/sh
# render.preview and read.x3d under valgrind memcheck: no invalid access, no uninitialised use,
# no definite or indirect leak. A small skinned synthetic body is rendered (in its scanner frame,
# then oriented with landmarks, skeleton, a weight heat map) and exported, and `hanimkit info`
# reads the X3D back, then a broken X3D.
# The host unloads plugins at exit, which unmaps libOSMesa, so valgrind could not name the
# frames of the allocations OSMesa keeps for the process (valgrind-osmesa.supp); preloading the
# library keeps it mapped. Usage: test_render_valgrind.sh HOST SOURCE_DIR LIBOSMESA WORK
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
  - id: render.preview              # in the scanner frame: turned by the landmarks' axes
    label: scanner
    options: {path: s.png, width: 300, height: 200}
  - id: orient.landmarks            # a body this coarse sits ~11 mm off its landmarks
    options: {max_landmark_distance_mm: 0}
  - id: skeleton.landmarks
  - id: segment.planes
  - id: weights.linear
  - id: render.preview
    options: {path: a.png, width: 300, height: 200, colour: "weights:l_knee"}
  - id: export.x3d
    options: {path: body.x3d}
YAML
printf '<X3D><Scene><HAnimHumanoid>\n<HAnimJoint name="a" skinCoordIndex="0 5" skinCoordWeight="1 1"/>\n<Coordinate containerField="skinCoord" point="0 0 0 1 0 0 0 1 0"/>\n<Shape containerField="skin"><IndexedFaceSet coordIndex="0 1 2 -1"/></Shape>\n</HAnimHumanoid></Scene></X3D>\n' > "$WORK/bad.x3d"
fail=0
# vg NAME EXPECTED_EXIT ARGS...: one host command under valgrind
vg() {
    name=$1
    want=$2
    shift 2
    set +e
    LD_PRELOAD=$LIB valgrind -q --error-exitcode=99 --leak-check=full \
        --errors-for-leak-kinds=definite,indirect \
        --suppressions="$SRC/tests/core/valgrind.supp" \
        --suppressions="$SRC/tests/render/valgrind-osmesa.supp" \
        "$HOST" "$@" > "$WORK/$name.out" 2> "$WORK/$name.err"
    got=$?
    set -e
    if [ "$got" -ne "$want" ]; then
        echo "$name: exit $got under valgrind (expected $want)" >&2
        cat "$WORK/$name.err" >&2
        fail=1
    fi
}
vg run 0 run "$WORK/p.yaml" -o "$WORK/out" -q
[ -s "$WORK/out/a.png" ] || { echo "no a.png written" >&2; fail=1; }
vg info 0 info "$WORK/out/body.x3d"
grep -q "^weights: 18 joints" "$WORK/info.out" || { echo "info printed no weights" >&2; fail=1; }
vg bad 1 info "$WORK/bad.x3d"
grep -q "bad.x3d:2: <HAnimJoint>: skinCoordIndex/Weight: a vertex out of range" "$WORK/bad.err" ||
    { echo "bad.x3d: unexpected message" >&2; cat "$WORK/bad.err" >&2; fail=1; }
[ $fail -eq 0 ] && echo "valgrind: render.preview and read.x3d clean"
exit $fail
