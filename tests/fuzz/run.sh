#!/bin/sh
# tests/fuzz/run.sh TARGET SECONDS - build and run one io libFuzzer target for SECONDS.
#   TARGET: ply | obj | lnd | bvh | x3d.  Needs clang with libFuzzer (libclang-rt-14-dev).
#   BUILD_DIR (default <repo>/build-fuzz) is configured with CC=clang -DHANIMKIT_FUZZ=ON.
# New inputs go to a scratch corpus; the seed corpus in tests/fuzz/corpus/TARGET is not
# modified. Crash reproducers are written to $BUILD_DIR/fuzz-artifacts/. Exit 1 on a crash.
set -eu
if [ $# -ne 2 ]; then
    echo "usage: $0 ply|obj|lnd|bvh|x3d SECONDS" >&2
    exit 2
fi
target=$1
seconds=$2
case "$target" in ply|obj|lnd|bvh|x3d) ;; *) echo "unknown target '$target' (ply, obj, lnd, bvh or x3d)" >&2; exit 2;; esac
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=${BUILD_DIR:-$root/build-fuzz}
if [ ! -f "$build/CMakeCache.txt" ]; then
    CC=${CC:-clang} cmake -S "$root" -B "$build" -DHANIMKIT_FUZZ=ON -DCMAKE_BUILD_TYPE=Debug \
        -DHANIMKIT_BUILD_BENCH=OFF >/dev/null
fi
cmake --build "$build" --target "hk_fuzz_$target" -j2 >/dev/null
bin=$(find "$build" -name "hk_fuzz_$target" -type f -perm -u+x | head -n 1)
work="$build/fuzz-corpus/$target"
art="$build/fuzz-artifacts/$target/"
mkdir -p "$work" "$art"
exec "$bin" "$work" "$here/corpus/$target" -max_total_time="$seconds" -max_len=65536 \
    -rss_limit_mb=2048 -timeout=10 -artifact_prefix="$art" -print_final_stats=1
