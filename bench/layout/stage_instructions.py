#!/usr/bin/env python3
"""Instruction counts per stage, two builds side by side (callgrind: deterministic, so a shared
machine's load does not enter).

    python3 bench/layout/stage_instructions.py OLD_BUILD NEW_BUILD [--work DIR]

Runs, under valgrind --tool=callgrind, each build's host and plugins on
  - pipelines/fill.yaml on the shared armsdown_female_ascii scan (read.ply, clean.mesh,
    holefill.liepa, colour.transfer, metrics.closed, write.ply),
  - pipelines/paper-motion.yaml on the same scan and landmarks with the CMU 01_01.bvh: every
    stage from read.ply to write.bvh,
  - fill-volumetric: that fill.yaml with holefill.volumetric in place of holefill.liepa on the
    synthetic body (synth.body, clean.mesh, holefill.volumetric, colour.transfer,
    metrics.closed, write.ply),
all without render.preview (OSMesa under valgrind takes too long),
and prints, per stage, the inclusive instruction count of the stage's run function (found from
the HK_STAGE declarations in plugins/) in both builds and the change, as a Markdown table. The
outputs of the two runs are compared byte for byte too (a difference is printed).
"""
import argparse
import filecmp
import os
import re
import subprocess
import sys
import tempfile

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "../.."))
SHARED = os.path.normpath(os.path.join(ROOT, "..", "shared", "data", "bodies"))
BODY = "armsdown_female_ascii"
BVH = "/usr/share/assimp/models/BVH/01_01.bvh"


def stage_functions():
    """stage id -> run function name, from the HK_STAGE*(...) declarations."""
    out = {}
    for d, _, files in os.walk(os.path.join(ROOT, "plugins")):
        for f in files:
            if not f.endswith(".c"):
                continue
            text = open(os.path.join(d, f), encoding="utf-8").read()
            for m in re.finditer(r"\bHK_STAGE\w*\(", text):
                i, depth, args, cur, instr = m.end(), 1, [], "", False
                while i < len(text) and depth:
                    c = text[i]
                    if c == '"' and text[i - 1] != "\\":
                        instr = not instr
                    if not instr:
                        if c == "(":
                            depth += 1
                        elif c == ")":
                            depth -= 1
                    if depth and not (c == "," and depth == 1 and not instr):
                        cur += c
                    elif c == ",":
                        args.append(cur.strip())
                        cur = ""
                    i += 1
                args.append(cur.strip())
                if len(args) >= 2 and args[0].startswith('"'):
                    # the _M forms declare their metrics after the run function
                    run_fn = args[-2] if m.group(0)[:-1].endswith("_M") else args[-1]
                    out[args[0].strip('"')] = run_fn
    return out


def run(build, pipe, args, outdir, cg_file):
    hk = os.path.join(build, "host", "hanimkit")
    cmd = ["valgrind", "--tool=callgrind", "--callgrind-out-file=" + cg_file, hk, "-q",
           "--plugin-path", os.path.join(build, "plugins"), "run", pipe, "-o", outdir] + args
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)


def inclusive(cg_file, funcs):
    text = subprocess.run(["callgrind_annotate", "--inclusive=yes", "--threshold=100", cg_file],
                          check=True, capture_output=True, text=True).stdout
    found = {}
    for line in text.splitlines():
        m = re.match(r"\s*([\d,]+)\s+(?:\([^)]*\)\s+)?(\S+?):(\w+)\b", line)
        if m and m.group(3) in funcs and m.group(3) not in found:
            found[m.group(3)] = int(m.group(1).replace(",", ""))
    return found


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("old")
    ap.add_argument("new")
    ap.add_argument("--work")
    ap.add_argument("--pipelines", default="fill,paper-motion,fill-volumetric",
                    help="comma-separated subset to run")
    ap.add_argument("--reuse", action="store_true",
                    help="keep the callgrind files an earlier run left in --work")
    a = ap.parse_args()
    work = a.work or tempfile.mkdtemp(prefix="hk_stage_instr.")
    os.makedirs(work, exist_ok=True)
    scan = os.path.join(SHARED, BODY, "scan.ply")
    lnd = os.path.join(SHARED, BODY, "scan.lnd")
    for p in (scan, lnd, BVH):
        if not os.path.exists(p):
            sys.exit(f"stage_instructions: missing {p}")
    def nopreview(name):
        path = os.path.join(work, name + "-nopreview.yaml")
        text = open(os.path.join(ROOT, "pipelines", name + ".yaml")).read()
        text = re.sub(r"  - id: render.preview\n    options: [^\n]*\n", "", text)
        text = re.sub(r"  preview: preview.png\n", "", text)
        with open(path, "w") as f:
            f.write(text)
        return path
    fill = nopreview("fill")
    pm = nopreview("paper-motion")
    fv = os.path.join(work, "fill-volumetric.yaml")
    with open(fv, "w") as f:
        f.write(open(fill).read().replace("- id: holefill.liepa", "- id: holefill.volumetric"))
    pipes = [("fill", fill, ["-i", "mesh=" + scan]),
             ("paper-motion", pm, ["-i", "mesh=" + scan, "-i", "landmarks=" + lnd,
                                   "-i", "motion=" + BVH]),
             ("fill-volumetric", fv, [])]
    want = a.pipelines.split(",")
    pipes = [p for p in pipes if p[0] in want]
    fn = stage_functions()
    print("| pipeline | stage | old (M instr.) | new (M instr.) | change |")
    print("|---|---|---|---|---|")
    for name, pipe, args in pipes:
        stages = [s for s in re.findall(r"- id: ([\w.]+)", open(pipe).read())]
        seen = []
        for s in stages:
            if s in fn and s not in seen:
                seen.append(s)
        counts = {}
        for tag, build in (("old", a.old), ("new", a.new)):
            out = os.path.join(work, name + "." + tag)
            cg = out + ".callgrind"
            if not (a.reuse and os.path.exists(cg)):
                run(os.path.abspath(build), pipe, args, out, cg)
            counts[tag] = inclusive(cg, {fn[s] for s in seen})
        cmp = filecmp.dircmp(os.path.join(work, name + ".old"), os.path.join(work, name + ".new"))
        if cmp.diff_files or cmp.left_only or cmp.right_only:
            print(f"OUTPUTS DIFFER in {name}: {cmp.diff_files + cmp.left_only + cmp.right_only}",
                  file=sys.stderr)
        for s in seen:
            o, n = counts["old"].get(fn[s]), counts["new"].get(fn[s])
            if o is None or n is None:
                continue
            print(f"| {name} | {s} | {o / 1e6:.2f} | {n / 1e6:.2f} | {100.0 * (n - o) / o:+.2f} % |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
