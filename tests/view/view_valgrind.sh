#!/bin/sh
# valgrind (memcheck, leaks) over the host's .glb reader and page writer:
#   view_valgrind.sh HANIMKIT GLB WORKDIR
# `hanimkit info GLB`, `hanimkit view` on a folder holding it as body.glb (page written), and
# the error paths (not a .glb, no three.js). Exit 77 without valgrind or three.js.
set -u
hk=$1 glb=$2 work=$3
command -v valgrind >/dev/null 2>&1 || { echo "SKIP: valgrind not found"; exit 77; }
here=$(cd "$(dirname "$0")/../.." && pwd)
[ -f "$here/host/viewer/node_modules/three/package.json" ] ||
    { echo "SKIP: host/viewer/node_modules/three missing: run scripts/setup-node.sh"; exit 77; }
rm -rf "$work" && mkdir -p "$work/out" || exit 1
cp "$glb" "$work/out/body.glb" && printf 'not a glb' > "$work/bad.glb" || exit 1
fail=0
vg() { # EXPECTED_EXIT ARGS...
    want=$1
    shift
    valgrind -q --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite,indirect \
        "$hk" "$@" > "$work/out.txt" 2>&1
    got=$?
    if [ "$got" -ne "$want" ]; then
        echo "FAIL (exit $got, expected $want): hanimkit $*"
        cat "$work/out.txt"
        fail=1
    else
        echo "ok   hanimkit $* (exit $got)"
    fi
}
vg 0 info "$glb"
vg 1 info "$work/bad.glb"
vg 0 view -q "$work/out"
[ -s "$work/out/view.html" ] || { echo "FAIL: no view.html"; fail=1; }
vg 1 view -q "$work/out" --three "$work" -o "$work/x.html"
vg 1 view -q "$work/nowhere"
exit $fail
