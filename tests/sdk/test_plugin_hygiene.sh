#!/bin/sh
# Every built plugin exports exactly one symbol, hanimkit_plugin_entry, and keeps no mutable
# global or static state: nothing of its own in .data or .bss (constant tables live in .rodata
# or .data.rel.ro). Usage: test_plugin_hygiene.sh PLUGIN_DIR [sanitize]
set -eu
DIR=$1
SANITIZE=${2:-}
n=0
bad=0
for so in "$DIR"/*.so; do
    [ -e "$so" ] || { echo "no plugins in $DIR" >&2; exit 1; }
    n=$((n + 1))
    exports=$(nm -D --defined-only "$so" | awk '$2 ~ /^[A-Z]$/ {print $3}' | sort | tr '\n' ' ')
    if [ "$exports" != "hanimkit_plugin_entry " ]; then
        echo "$so exports: $exports(expected only hanimkit_plugin_entry)" >&2
        bad=1
    fi
    # Sanitizer builds add their own instrumentation globals; the release build checks state.
    [ "$SANITIZE" = sanitize ] && continue
    state=$(objdump -t "$so" | awk '$0 ~ / \.(data|bss)[ \t]/ {print $NF}' |
            grep -v -E '^(completed\.0|__dso_handle|__TMC_END__)$' || true)
    if [ -n "$state" ]; then
        echo "$so has mutable global/static data: $(echo "$state" | tr '\n' ' ')" >&2
        bad=1
    fi
done
echo "$n plugins checked"
exit $bad
