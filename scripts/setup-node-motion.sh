#!/bin/sh
# Installs three.js into tests/motion/threejs/node_modules for the BVH parser cross-check
# (tests/motion/threejs/bvh_positions.mjs). Needs node >= 18 and npm; safe to run again.
# The version is pinned in tests/motion/threejs/package.json; node_modules is not committed.
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
dir="$here/tests/motion/threejs"
if ! command -v npm >/dev/null 2>&1; then
    echo "setup-node-motion: npm not found; the three.js cross-check will be skipped" >&2
    exit 0
fi
if [ -f "$dir/node_modules/three/examples/jsm/loaders/BVHLoader.js" ]; then
    exit 0
fi
cd "$dir"
npm install --no-audit --no-fund --ignore-scripts --omit=dev >/dev/null
echo "setup-node-motion: three.js installed in $dir/node_modules"
