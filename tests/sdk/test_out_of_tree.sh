#!/bin/sh
# Installs hanimkit into a scratch prefix, builds the SDK's template plugin out of tree with
# find_package(hanimkit) and with pkg-config, and runs it in a pipeline with the installed host.
set -eu
SRC=$1
BUILD=$2
WORK=$3
rm -rf "$WORK"
mkdir -p "$WORK"
PREFIX="$WORK/prefix"

cmake --install "$BUILD" --prefix "$PREFIX" > "$WORK/install.log"
test -x "$PREFIX/bin/hanimkit"
test -f "$PREFIX/include/hanimkit/hanimkit.h"

# 1. CMake: find_package(hanimkit).
cmake -S "$SRC/sdk/template" -B "$WORK/tpl" -DCMAKE_PREFIX_PATH="$PREFIX" \
      -DCMAKE_BUILD_TYPE=Release > "$WORK/configure.log"
cmake --build "$WORK/tpl" > "$WORK/build.log"
SO="$WORK/tpl/plugins/template_stats.so"
test -f "$SO"
# Only the entry symbol is exported.
EXPORTS=$(nm -D --defined-only "$SO" | awk '$2 ~ /[TDRB]/ {print $3}' | sort | tr '\n' ' ')
if [ "$EXPORTS" != "hanimkit_plugin_entry " ]; then
    echo "template plugin exports more than its entry: $EXPORTS" >&2
    exit 1
fi

# 2. The installed host (not the build tree's) finds its own plugins and the template.
"$PREFIX/bin/hanimkit" --plugin-path "$WORK/tpl/plugins" plugins > "$WORK/plugins.txt"
grep -q '^template.mesh_stats ' "$WORK/plugins.txt"
grep -q '^synth.body ' "$WORK/plugins.txt"

cat > "$WORK/p.yaml" <<'YAML'
hanimkit: 1
name: out-of-tree
stages:
  - id: synth.body
    options: {holes: false, target_triangles: 20000}
  - id: template.mesh_stats
    label: stats
YAML
"$PREFIX/bin/hanimkit" --plugin-path "$WORK/tpl/plugins" run "$WORK/p.yaml" -o "$WORK/out" \
    --report "$WORK/report.json" -q
python3 - "$WORK/report.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
assert r["status"] == "ok", r
m = r["stages"][1]["metrics"]
area, vol = m["stats.area"]["value"], m["stats.volume"]["value"]
# A closed adult body: 1.3-2.6 m^2 of skin and 35-130 litres.
assert 1.3 < area < 2.6, area
assert 0.035 < vol < 0.13, vol
print("template plugin: area %.3f m2, volume %.1f L" % (area, vol * 1000))
PY

# 3. pkg-config, without CMake.
CFLAGS=$(PKG_CONFIG_PATH="$PREFIX/lib/pkgconfig" pkg-config --cflags hanimkit)
cc -std=c11 -shared -fPIC $CFLAGS "$SRC/sdk/template/template_stats.c" -o "$WORK/pc_stats.so" -lm
mkdir -p "$WORK/pc"
mv "$WORK/pc_stats.so" "$WORK/pc/"
"$PREFIX/bin/hanimkit" --plugin-path "$WORK/pc" plugins --json > "$WORK/pc.json"
python3 -c "import json,sys; d=json.load(open(sys.argv[1])); assert any(s['id']=='template.mesh_stats' for s in d['stages'])" "$WORK/pc.json"
echo "out-of-tree plugin: ok"
