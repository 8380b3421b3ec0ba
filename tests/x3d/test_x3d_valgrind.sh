#!/bin/sh
# read.x3d under valgrind memcheck (no invalid access, no uninitialised use, no definite or
# indirect leak): `hanimkit info` on a skinned export.x3d file and on a broken one.
# Usage: test_x3d_valgrind.sh HOST SOURCE_DIR WORK
set -eu
HOST=$1
SRC=$2
WORK=$3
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
  - id: export.x3d
    options: {path: body.x3d}
YAML
"$HOST" run "$WORK/p.yaml" -o "$WORK" -q 2> "$WORK/run.txt"
printf '<X3D><Scene><HAnimHumanoid>\n<HAnimJoint name="a" skinCoordIndex="0 5" skinCoordWeight="1 1"/>\n<Coordinate containerField="skinCoord" point="0 0 0 1 0 0 0 1 0"/>\n<Shape containerField="skin"><IndexedFaceSet coordIndex="0 1 2 -1"/></Shape>\n</HAnimHumanoid></Scene></X3D>\n' > "$WORK/bad.x3d"
VG="valgrind -q --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite,indirect --suppressions=$SRC/tests/core/valgrind.supp"
fail=0
set +e
$VG "$HOST" info "$WORK/body.x3d" > "$WORK/out.txt" 2> "$WORK/err.txt"
rc=$?
[ $rc -eq 0 ] || { echo "info body.x3d: exit $rc under valgrind (expected 0)" >&2; cat "$WORK/err.txt" >&2; fail=1; }
grep -q "^weights: 18 joints" "$WORK/out.txt" || { echo "info printed no weights" >&2; fail=1; }
$VG "$HOST" info "$WORK/bad.x3d" > "$WORK/out2.txt" 2> "$WORK/err2.txt"
rc=$?
[ $rc -eq 1 ] || { echo "info bad.x3d: exit $rc under valgrind (expected 1)" >&2; cat "$WORK/err2.txt" >&2; fail=1; }
grep -q "bad.x3d:2: <HAnimJoint>: skinCoordIndex/Weight: a vertex out of range" "$WORK/err2.txt" || { echo "bad.x3d: unexpected message" >&2; cat "$WORK/err2.txt" >&2; fail=1; }
set -e
[ $fail -eq 0 ] && echo "valgrind: read.x3d clean"
exit $fail
