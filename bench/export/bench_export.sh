#!/bin/sh
# bench/export/bench_export.sh BUILD [RUNS]: export.x3d, export.vrml and export.gltf of
# pipelines/paper-motion.yaml on the synthetic body (about 50k triangles after simplify.qem, 18
# joints, CMU 01_01 retargeted at 30 fps: 688 frames). Runs the pipeline RUNS times (default 5)
# and prints each export stage's best and mean wall time from the run reports, the file sizes,
# and, when Blender is installed, Blender's glTF export of the same body in the same
# invocation (imported from our .glb) with the Khronos validator's verdict on both files
# (tests/gltf/node_modules, from scripts/setup-node.sh).
set -eu
BUILD=$1
RUNS=${2:-5}
here=$(cd "$(dirname "$0")" && pwd)
src=$(cd "$here/../.." && pwd)
BVH=/usr/share/assimp/models/BVH/01_01.bvh
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
i=1
while [ "$i" -le "$RUNS" ]; do
    HANIMKIT_PLUGIN_PATH= "$BUILD/host/hanimkit" -q run "$src/pipelines/paper-motion.yaml" \
        -i motion="$BVH" -o "$work/out" --report "$work/r$i.json"
    i=$((i + 1))
done
python3 - "$work" "$RUNS" <<'PY'
import json, os, sys
work, runs = sys.argv[1], int(sys.argv[2])
times = {}
for i in range(1, runs + 1):
    r = json.load(open(f"{work}/r{i}.json"))
    for s in r["stages"]:
        if s["id"].startswith("export.") and s.get("wall_s") is not None:
            times.setdefault(s["id"], []).append(s["wall_s"])
        if s["id"] == "export.gltf":
            m = {k["name"] if isinstance(k, dict) else k: k for k in s.get("metrics", [])}
print(f"{'stage':<12} {'best':>9} {'mean':>9}  file")
files = {"export.x3d": "body.x3d", "export.vrml": "body.wrl", "export.gltf": "body.glb"}
for k in ("export.x3d", "export.vrml", "export.gltf"):
    t = times[k]
    size = os.path.getsize(os.path.join(work, "out", files[k]))
    print(f"{k:<12} {min(t)*1e3:7.1f} ms {sum(t)/len(t)*1e3:7.1f} ms  {files[k]} {size:,} bytes")
x3d = os.path.getsize(os.path.join(work, "out", "body.x3d"))
glb = os.path.getsize(os.path.join(work, "out", "body.glb"))
print(f"body.x3d / body.glb = {x3d / glb:.2f}")
PY
if command -v blender >/dev/null 2>&1; then
    # Blender embeds the system Python: keep a pyenv interpreter's settings out of it
    bpath=$(printf '%s' "$PATH" | tr ':' '\n' | grep -v '\.pyenv' | paste -sd: -)
    out=$(env -u PYENV_VERSION -u PYENV_DIR -u PYENV_ROOT PATH="$bpath" blender -b \
        --factory-startup --python "$here/blender_export.py" -- "$work/out/body.glb" \
        "$work/blender.glb" 2>&1 || true)
    secs=$(printf '%s\n' "$out" | sed -n 's/^EXPORT_SECONDS //p')
    stat=$(printf '%s\n' "$out" | sed -n 's/^EXPORT_STATIC_SECONDS //p')
    if [ -n "$secs" ]; then
        echo "blender glTF export, mesh + skin only: $stat s, $(wc -c < "$work/blender_static.glb") bytes"
        echo "blender glTF export with the animation: $secs s, $(wc -c < "$work/blender.glb") bytes"
    else
        echo "blender: export failed"; printf '%s\n' "$out" | tail -5
    fi
fi
if [ -d "$src/tests/gltf/node_modules/gltf-validator" ]; then
    for f in "$work/out/body.glb" "$work/blender_static.glb" "$work/blender.glb"; do
        [ -f "$f" ] || continue
        (cd "$src/tests/gltf" && node -e '
const fs = require("fs"), v = require("gltf-validator");
v.validateBytes(new Uint8Array(fs.readFileSync(process.argv[1]))).then((r) => {
  const i = r.issues, codes = [...new Set(i.messages.filter((m) => m.severity <= 1).map((m) => m.code))];
  console.log(`validator ${process.argv[1].split("/").pop()}: ${i.numErrors} errors, ${i.numWarnings} warnings ${codes.join(" ")}`);
});' "$f")
    done
fi
