#!/bin/sh
# Spreads a batch over a real single-node Slurm as a 3-task job array (hanimkit batch --slurm 3
# --submit), merges the shards with hanimkit report, and checks the merge equals a local batch.
# Exit 77 (skipped) when Slurm cannot start here.
set -u
HOST=$1
FX=$2
WORK=$3
HERE=$(cd "$(dirname "$0")" && pwd)
rm -rf "$WORK"
mkdir -p "$WORK/data"
sh "$HERE/slurm_cluster.sh" start "$WORK/cluster"
rc=$?
[ $rc -eq 0 ] || exit $rc
trap 'sh "$HERE/slurm_cluster.sh" stop "$WORK/cluster"' EXIT
. "$WORK/cluster/env"
set -e

printf 'id\tmesh\n' > "$WORK/bodies.tsv"
for i in 0 1 2 3 4 5 6; do
    name="b$i"
    [ $i -eq 2 ] && name="b$i-crash"
    [ $i -eq 4 ] && name="b$i-hang"
    echo tet > "$WORK/data/$name.tet"
    printf 'b%s\tdata/%s.tet\n' "$i" "$name" >> "$WORK/bodies.tsv"
done
cat > "$WORK/p.yaml" <<'YAML'
hanimkit: 1
inputs:
  mesh: {required: true}
outputs:
  note: note.txt
stages:
  - id: test.read_tet
    options: {path: "${input.mesh}"}
  - id: test.crash
    options: {path: "${input.mesh}", match: crash}
  - id: test.hang
    options: {path: "${input.mesh}", match: hang}
  - id: test.write
    options: {path: "${output.note}", text: body}
YAML

"$HOST" --plugin-path "$FX" batch "$WORK/p.yaml" --manifest "$WORK/bodies.tsv" \
    -o "$WORK/local" -j 2 --timeout 2 -q || true
JOB=$("$HOST" --plugin-path "$FX" batch "$WORK/p.yaml" --manifest "$WORK/bodies.tsv" \
    -o "$WORK/slurm" -j 1 --timeout 2 --slurm 3 --submit | tail -n 1)
echo "submitted array job $JOB"
# sbatch --wait polls slowly; squeue answers at once.
i=0
while [ -n "$(squeue -h -j "$JOB" 2>/dev/null)" ]; do
    i=$((i + 1))
    if [ $i -gt 600 ]; then
        echo "the array job did not finish in 120 s" >&2
        squeue
        exit 1
    fi
    sleep 0.2
done
for s in 0 1 2; do
    test -f "$WORK/slurm/summary.shard-$s-of-3.json" || {
        echo "shard $s wrote no completion record" >&2
        cat "$WORK/slurm/slurm/shard-$s.log" >&2 || true
        exit 1
    }
done
"$HOST" report "$WORK/slurm" -o "$WORK/merged"
python3 - "$WORK/local/summary.json" "$WORK/merged/summary.json" <<'PY'
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
def key(d):
    return [(x["id"], x["status"], x["values"].get("test.read_tet.vertices")) for x in d["bodies"]]
assert key(a) == key(b), (key(a), key(b))
st = {x["id"]: x["status"] for x in b["bodies"]}
assert st["b2"] == "crashed" and st["b4"] == "timeout", st
assert sum(s == "ok" for s in st.values()) == 5, st
print("slurm: merged report of 3 shards equals the local batch:", st)
PY
