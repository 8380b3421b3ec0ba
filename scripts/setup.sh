#!/bin/sh
# Installs what hanimkit needs to build and test, from Debian packages. Safe to run again: it
# only calls apt-get when something is missing.
set -eu
# build: cmake gcc libyaml zlib; tests: cmocka python3 binutils (nm) xmllint; fuzzing: clang;
# batch scale-out tests: a real single-node Slurm (slurmctld slurmd munge); benchmark anchors:
# meshoptimizer, CGAL (+Eigen). Sparse solves: SuiteSparse CHOLMOD. Motion test data: CMU BVH
# files in assimp-testmodels; node for the three.js and X_ITE cross-checks; view3dscene under
# Xvfb renders our X3D. render.preview: OSMesa (off-screen software OpenGL) and libpng;
# read.x3d: libxml2. Blender: the glTF import check and the bone-heat anchor of bench/weights.
# Chromium: the headless browser of the `hanimkit library` test (driven by playwright-core).
# Experiment plots as PNG: librsvg (with cairo); scipy checks the experiment statistics.
PACKAGES="cmake make gcc g++ pkg-config libyaml-dev zlib1g-dev libcmocka-dev python3 binutils
libxml2-utils clang libclang-rt-14-dev slurmctld slurmd slurm-client munge
libmeshoptimizer-dev valgrind libsuitesparse-dev libcgal-dev libeigen3-dev
assimp-testmodels nodejs view3dscene xvfb xauth libosmesa6-dev libpng-dev
libxml2-dev blender chromium librsvg2-dev python3-scipy"
missing=""
for p in $PACKAGES; do
    dpkg -s "$p" >/dev/null 2>&1 || missing="$missing $p"
done
if [ -n "$missing" ]; then
    echo "setup: installing$missing"
    SUDO=""
    [ "$(id -u)" -eq 0 ] || SUDO="sudo"
    export DEBIAN_FRONTEND=noninteractive
    $SUDO apt-get update -qq
    # shellcheck disable=SC2086
    $SUDO apt-get install -y -qq --no-install-recommends $missing
fi
# Node packages for the third-party cross-checks (X_ITE, three.js), from the npm registry.
sh "$(dirname "$0")/setup-node.sh"
