#!/bin/sh
# Fresh machine to a verdict: install dependencies, then build and run the whole test suite in
# two configurations: a normal build, and AddressSanitizer + UndefinedBehaviorSanitizer.
# HANIMKIT_TEST_CONFIGS="release" (or "sanitize") runs only one of them.
set -eu
cd "$(dirname "$0")/.."
sh scripts/setup.sh
CONFIGS=${HANIMKIT_TEST_CONFIGS:-"release sanitize"}
JOBS=$(nproc)
status=0
for c in $CONFIGS; do
    case "$c" in
    release) dir=build-test; flags="-DCMAKE_BUILD_TYPE=RelWithDebInfo" ;;
    sanitize) dir=build-asan; flags="-DCMAKE_BUILD_TYPE=Debug -DHANIMKIT_SANITIZE=ON" ;;
    *) echo "test: unknown configuration '$c'" >&2; exit 2 ;;
    esac
    echo "=== $c build ($dir)"
    # shellcheck disable=SC2086
    cmake -S . -B "$dir" $flags -DHANIMKIT_WERROR=ON
    cmake --build "$dir" -j"$JOBS"
    echo "=== $c tests"
    if ! (cd "$dir" && ASAN_OPTIONS=detect_leaks=1:abort_on_error=0 \
          UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
          ctest --output-on-failure -j"$JOBS"); then
        status=1
    fi
done
exit $status
