#!/bin/sh
# tests/fuzz/run.sh TARGET SECONDS [FLAGS...] - build and run one libFuzzer target for SECONDS.
#   TARGET: ply | plygz | obj | lnd | bvh | x3d (file readers), pipeline | experiment (host
#   YAML), json (the JSON reader of plugin data files), glb (the host's .glb reader).
#   Needs clang with libFuzzer (libclang-rt-14-dev).
#   BUILD_DIR (default <repo>/build-fuzz) is configured with CC=clang -DHANIMKIT_FUZZ=ON.
# New inputs go to a scratch corpus; the seed corpus in tests/fuzz/corpus/TARGET is not
# modified. Crash reproducers are written to $BUILD_DIR/fuzz-artifacts/. Exit 1 on a crash.
# FLAGS go to libFuzzer after the defaults, so they override them: long runs niced on a shared
# machine pass -timeout=60, since libFuzzer's timeout is wall-clock time, not the unit's CPU time.
set -eu
if [ $# -lt 2 ]; then
    echo "usage: $0 ply|plygz|obj|lnd|bvh|x3d|pipeline|experiment|json|glb SECONDS [FLAGS...]" >&2
    exit 2
fi
target=$1
seconds=$2
shift 2
case "$target" in
ply|plygz|obj|lnd|bvh|x3d|pipeline|experiment|json|glb) ;;
*) echo "unknown target '$target' (ply, plygz, obj, lnd, bvh, x3d, pipeline, experiment, json or glb)" >&2
   exit 2;;
esac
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
# max_len above the largest seeds (some are > 64 kB, to reach the large-count paths)
exec "$bin" "$work" "$here/corpus/$target" -max_total_time="$seconds" -max_len=262144 \
    -rss_limit_mb=2048 -timeout=10 -artifact_prefix="$art" -print_final_stats=1 "$@"
