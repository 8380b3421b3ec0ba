#!/bin/sh
# Installs the Node packages of the third-party cross-checks from the npm registry:
#  - tests/x_ite: the X_ITE X3D browser harness (x_ite, x_ite-node with jsdom, a Float16Array
#    polyfill), exactly as pinned in tests/x_ite/package-lock.json; skia-canvas is replaced by the
#    local stub tests/x_ite/stubs/skia-canvas (the real package downloads a native binary at
#    install time), so install scripts are not run (--ignore-scripts);
#  - tests/motion/threejs: three.js, whose BVHLoader cross-checks our BVH parser;
#  - tests/gltf: the Khronos glTF validator and three.js (GLTFLoader) on export.gltf's output;
#  - tests/library: playwright-core, which drives Debian's /usr/bin/chromium on `hanimkit library`.
# Safe to run again: each part does nothing when its node_modules matches its package files.
# Without node >= 20 and npm it says so and exits 0; those tests then skip.
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
if ! command -v node >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; then
    echo "setup-node: node/npm not found; the X_ITE and three.js checks will be skipped" >&2
    exit 0
fi
major=$(node -p 'process.versions.node.split(".")[0]')
if [ "$major" -lt 20 ]; then
    echo "setup-node: node $(node --version) is too old (jsdom 27 needs >= 20); skipping" >&2
    exit 0
fi

# install DIR CHECK_FILE...: npm ci (or install, without a lock) when the stamp is stale.
install() {
    dir=$1
    shift
    stamp="$dir/node_modules/.hanimkit-stamp"
    want=$(cat "$dir"/package*.json | cksum)
    fresh=1
    [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$want" ] || fresh=0
    for f in "$@"; do
        [ -f "$dir/node_modules/$f" ] || fresh=0
    done
    [ $fresh -eq 1 ] && return 0
    if [ -f "$dir/package-lock.json" ]; then
        (cd "$dir" && npm ci --ignore-scripts --no-audit --no-fund --loglevel=error >/dev/null)
    else
        (cd "$dir" && npm install --ignore-scripts --no-audit --no-fund --loglevel=error >/dev/null)
    fi
    printf '%s\n' "$want" > "$stamp"
    echo "setup-node: installed $dir/node_modules"
}

install "$here/tests/x_ite" x_ite/dist/x_ite.js x_ite-node/src/index.js
install "$here/tests/motion/threejs" three/examples/jsm/loaders/BVHLoader.js
install "$here/tests/gltf" gltf-validator/index.js three/examples/jsm/loaders/GLTFLoader.js
install "$here/tests/library" playwright-core/index.mjs
