#!/bin/sh
# Fresh machine to a verdict: install dependencies, then build and run the whole test suite in
# two configurations: a normal build, and AddressSanitizer + UndefinedBehaviorSanitizer.
# Then each parser fuzz target (libFuzzer, clang) runs briefly on the seed corpus.
# HANIMKIT_TEST_CONFIGS="release" (or "sanitize", "fuzz") runs only those.
set -eu
cd "$(dirname "$0")/.."
sh scripts/setup.sh
CONFIGS=${HANIMKIT_TEST_CONFIGS:-"release sanitize fuzz"}
FUZZ_SECONDS=${HANIMKIT_FUZZ_SECONDS:-20}
JOBS=$(nproc)
status=0
for c in $CONFIGS; do
    if [ "$c" = fuzz ]; then
        passed=0
        failed=0
        for t in ply plygz obj lnd bvh x3d pipeline experiment json glb; do
            echo "=== fuzz $t (${FUZZ_SECONDS} s)"
            if BUILD_DIR="$PWD/build-fuzz" sh tests/fuzz/run.sh "$t" "$FUZZ_SECONDS" \
                   > "build-fuzz-$t.log" 2>&1; then
                passed=$((passed + 1))
                grep -E "stat::number_of_executed_units|Done [0-9]+ runs" "build-fuzz-$t.log" | tail -n 1
            else
                failed=$((failed + 1))
                tail -n 40 "build-fuzz-$t.log"
                status=1
            fi
        done
        echo "fuzz: $passed passed, $failed failed"
        continue
    fi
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
    junit="$PWD/$dir/ctest-junit.xml"
    rm -f "$junit"
    if ! (cd "$dir" && ASAN_OPTIONS=detect_leaks=1:abort_on_error=0 \
          UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
          ctest --output-on-failure -j"$JOBS" --output-junit "$junit"); then
        status=1
    fi
    # A test labelled "shared" needs ../shared/data; where that folder exists (CI), such a test
    # that skipped (exit 77) did not check what it should have: a failure, not a skip.
    if [ -d ../shared/data ]; then
        need=$(cd "$dir" && ctest -N -L '^shared$' | sed -n 's/^ *Test *#[0-9]*: *//p')
        skipped=$(sed -n 's/.*<testcase name="\([^"]*\)".*status="notrun".*/\1/p' "$junit" 2>/dev/null)
        [ -f "$junit" ] || { echo "test: no $junit from ctest" >&2; status=1; }
        for t in $skipped; do
            if printf '%s\n' "$need" | grep -qx "$t"; then
                echo "test: $t needs ../shared/data, which is present, but it skipped" >&2
                status=1
            fi
        done
    fi
done
exit $status
