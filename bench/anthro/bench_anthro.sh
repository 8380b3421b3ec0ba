#!/bin/sh
# metrics.anthropometry on the six shared bodies: the paper pipeline's processed body
# (bench/anthro/paper.yaml) against the same measures on clean.ply with the scan's landmarks
# (bench/anthro/clean.yaml). Prints a Markdown table in mm (volume in L, area in m2).
# Usage: bench/anthro/bench_anthro.sh [BUILD_DIR]   (default: build)
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=${1:-$root/build}
host=$build/host/hanimkit
data=$root/../shared/data/bodies
[ -x "$host" ] || { echo "bench_anthro: no $host (build first)" >&2; exit 1; }
[ -d "$data" ] || { echo "bench_anthro: no $data" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for b in avg_female avg_male heavy_male tall_thin_female short_muscular_male \
         armsdown_female_ascii; do
    for kind in paper clean; do
        mesh=$data/$b/scan.ply
        [ "$kind" = clean ] && mesh=$data/$b/clean.ply
        "$host" run "$here/$kind.yaml" -i "mesh=$mesh" -i "landmarks=$data/$b/scan.lnd" \
            -o "$tmp/$b.$kind" --report "$tmp/$b.$kind.json" -q >/dev/null 2>"$tmp/$b.$kind.err" ||
            { echo "bench_anthro: $b $kind failed:" >&2; cat "$tmp/$b.$kind.err" >&2; exit 1; }
    done
done
python3 - "$tmp" <<'PY'
import json, sys
tmp = sys.argv[1]
bodies = ["avg_female", "avg_male", "heavy_male", "tall_thin_female", "short_muscular_male",
          "armsdown_female_ascii"]
cols = [("stature_mm", "stature", 3), ("chest_girth_mm", "chest", 5),
        ("chest_girth_loop_mm", "chest loop", 5), ("waist_girth_mm", "waist", 5),
        ("waist_girth_loop_mm", "waist loop", 5), ("hip_girth_mm", "hip", 5),
        ("hip_girth_loop_mm", "hip loop", 5), ("chest_girth_exact_mm", "chest exact", None),
        ("waist_girth_exact_mm", "waist exact", None), ("hip_girth_exact_mm", "hip exact", None),
        ("crotch_height_mm", "crotch h.", None),
        ("arm_length_right_mm", "arm R", None), ("volume_l", "volume L", None),
        ("surface_area_m2", "area m2", None)]
def metrics(path):
    d = json.load(open(path))
    for s in d["stages"]:
        if s["id"] == "metrics.anthropometry":
            return {k.split(".", 2)[2]: v["value"] for k, v in s["metrics"].items()}
    raise SystemExit("no metrics.anthropometry in " + path)
print("| body | " + " | ".join(c[1] for c in cols) + " |")
print("|---|" + "---|" * len(cols))
misses = []
for b in bodies:
    p, c = metrics(f"{tmp}/{b}.paper.json"), metrics(f"{tmp}/{b}.clean.json")
    cells = []
    for key, name, tol in cols:
        if key not in p or key not in c:
            cells.append("n/a")
            misses.append(f"{b} {name}: missing")
            continue
        d = p[key] - c[key]
        fmt = "%.3f" if key.endswith(("_l", "_m2")) else "%.1f"
        cells.append((fmt % c[key]) + " (" + ("%+.3f" if fmt == "%.3f" else "%+.1f") % d + ")")
        if tol is not None and abs(d) > tol:
            misses.append(f"{b} {name}: {d:+.1f} mm (target {tol} mm)")
    print(f"| {b} | " + " | ".join(cells) + " |")
print()
print("Cells: clean.ply value (paper body minus clean.ply).")
print("Misses: " + ("; ".join(misses) if misses else "none"))
PY
