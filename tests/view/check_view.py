#!/usr/bin/env python3
"""ctest driver: `hanimkit view` and its page in a real browser.

  check_view.py HANIMKIT PIPELINES_DIR WORK_DIR

Runs pipelines/paper-motion.yaml (CMU 01_01) on the synthetic body, writes OUT/view.html with
`hanimkit view OUT` and opens it from disk in Debian's chromium, headless with SwiftShader
WebGL2, through playwright-core (view_check.mjs). Asserts:
  - the verb's errors: exit codes and messages (no folder, no body.glb, rules of another body,
    no three.js, usage);
  - `hanimkit info body.glb` against this script's own reading of the .glb;
  - the page is self-contained (no src/href to any file) and carries three.js's licence;
  - no console error, WebGL2; one SkinnedMesh with the .glb's vertex count, its 18 joints in
    order, every landmark of the .glb;
  - the canvas shows the body front, side and back: non-background pixels in a centred box
    about 80 % of the height;
  - hovering a landmark shows its name; a landmark behind the body does not; a joint's name;
  - motion: the clip has the .glb's length, the root moves and the body stays in view;
  - the plane editor: moving l_elbow 4 cm along its normal moves vertices from the forearm to
    the upper arm only (live); the page's live segmentation equals segment.planes' result but
    for the vertices segment.planes' connectivity pass moved; "Save" downloads planes.yaml,
    segment.planes accepts it (-i planes=...) and its segmentation is the page's again, with
    the same bound;
  - a body without motion and without segmentation.json: the page loads without playback and
    editor, with no error;
  - the fallback colour: that body weighted by weights.heat with a narrow cone (many vertices
    see no bone): the weights stage's own count of fallback vertices is the .glb's _HK_FALLBACK
    attribute's (read here) and the page's; in the fallback colour the canvas shows orange,
    in the scan colour none; the paper-motion body (linear weights: no fallback) records 0
    and shows no orange in either.
Screenshots: WORK_DIR/shots/*.png. Exit 0 pass, 1 fail, 77 skip (no node, no chromium, no
node_modules: scripts/setup-node.sh; no CMU BVH)."""
import json
import re
import os
import shutil
import struct
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
SKIP = 77
BVH = "/usr/share/assimp/models/BVH/01_01.bvh"
CHROMIUM = os.environ.get("HANIMKIT_CHROMIUM", "/usr/bin/chromium")


def skip(msg):
    print(f"SKIP: {msg}")
    sys.exit(SKIP)


def run(cmd, **kw):
    print("+ " + " ".join(cmd), flush=True)
    return subprocess.run(cmd, capture_output=True, text=True, **kw)


class Checks:
    def __init__(self):
        self.failed = 0

    def check(self, cond, what):
        print(("ok   " if cond else "FAIL ") + what, flush=True)
        self.failed += 0 if cond else 1
        return cond


def read_glb(path):
    with open(path, "rb") as f:
        data = f.read()
    magic, version, length = struct.unpack_from("<III", data, 0)
    assert magic == 0x46546C67 and version == 2 and length == len(data)
    jlen, jtype = struct.unpack_from("<II", data, 12)
    assert jtype == 0x4E4F534A
    doc = json.loads(data[20:20 + jlen])
    pos = 20 + jlen
    blen, _ = struct.unpack_from("<II", data, pos)
    return doc, data[pos + 8:pos + 8 + blen]


def accessor_floats(doc, binary, index):
    a = doc["accessors"][index]
    assert a["componentType"] == 5126 and a["type"] == "SCALAR"
    v = doc["bufferViews"][a["bufferView"]]
    base = v.get("byteOffset", 0) + a.get("byteOffset", 0)
    return struct.unpack_from(f"<{a['count']}f", binary, base)


def stage_metrics(report, label):
    with open(report) as f:
        r = json.load(f)
    for st in r["stages"]:
        if st["label"] == label and st["status"] == "ok":
            return {k.split(".")[-1]: v["value"] for k, v in st["metrics"].items()}
    raise SystemExit(f"FAIL: {report} has no successful stage {label}")


def counts(names, seg):
    out = {n: 0 for n in names}
    for s in seg:
        out[names[s]] += 1
    return out


def paper_motion(hk, pipelines, out, extra=()):
    env = dict(os.environ, HANIMKIT_PLUGIN_PATH="")
    r = run([hk, "run", os.path.join(pipelines, "paper-motion.yaml"), "-i", "motion=" + BVH,
             "-o", out, "--report", os.path.join(out, "report.json"), *extra], env=env,
            timeout=900)
    if r.returncode != 0:
        print(r.stdout[-3000:], r.stderr[-3000:])
        raise SystemExit(f"FAIL: hanimkit run paper-motion.yaml exited {r.returncode}")


def main():
    if len(sys.argv) != 4:
        raise SystemExit(__doc__)
    hk, pipelines, work = sys.argv[1:]
    if not shutil.which("node"):
        skip("node not found")
    if not os.path.isfile(CHROMIUM):
        skip(f"{CHROMIUM} not found (Debian package chromium; scripts/setup.sh installs it)")
    if not os.path.isfile(os.path.join(HERE, "node_modules", "playwright-core", "index.mjs")):
        skip("tests/view/node_modules missing: run scripts/setup-node.sh")
    if not os.path.isdir(os.path.join(ROOT, "host", "viewer", "node_modules", "three")):
        skip("host/viewer/node_modules/three missing: run scripts/setup-node.sh")
    if not os.path.isfile(BVH):
        skip(f"{BVH} missing (Debian package assimp-testmodels)")
    if os.path.isdir(work):
        shutil.rmtree(work)
    os.makedirs(work)
    c = Checks()
    out = os.path.join(work, "out")
    paper_motion(hk, pipelines, out)
    page = os.path.join(out, "view.html")

    # ---- the verb's errors ----
    r = run([hk, "view"])
    c.check(r.returncode == 2 and "expected one OUTDIR" in r.stderr,
            f"no OUTDIR: exit 2, 'expected one OUTDIR' ({r.returncode}: {r.stderr[:120]!r})")
    r = run([hk, "view", os.path.join(work, "nowhere")])
    c.check(r.returncode == 1 and "nowhere: not a folder" in r.stderr,
            f"missing folder: exit 1, 'not a folder' ({r.returncode}: {r.stderr[:160]!r})")
    empty = os.path.join(work, "empty")
    os.makedirs(empty)
    r = run([hk, "view", empty])
    c.check(r.returncode == 1 and "empty/body.glb: cannot open: No such file" in r.stderr,
            f"no body.glb: exit 1, names the file ({r.returncode}: {r.stderr[:200]!r})")
    other = os.path.join(work, "other.json")
    with open(os.path.join(out, "segmentation.json")) as f:
        j = json.load(f)
    nv = len(j["vertex_segment"])
    j["vertex_segment"] = j["vertex_segment"][:-5]
    with open(other, "w") as f:
        json.dump(j, f)
    r = run([hk, "view", out, "--rules", other, "-o", os.path.join(work, "x.html")])
    c.check(r.returncode == 1 and f"vertex_segment has {nv - 5} vertices, the body {nv}" in r.stderr,
            f"rules of another body: exit 1, names both counts ({r.returncode}: {r.stderr[:200]!r})")
    r = run([hk, "view", out, "--three", work, "-o", os.path.join(work, "x.html")])
    c.check(r.returncode == 1 and "three.js not found (looked in: " + work in r.stderr,
            f"no three.js: exit 1, says where it looked ({r.returncode}: {r.stderr[:200]!r})")
    c.check(not os.path.exists(os.path.join(work, "x.html")), "a failed view writes no page")

    # ---- info on the .glb, against this script's reading of it ----
    glb = os.path.join(out, "body.glb")
    doc, binary = read_glb(glb)
    prim = doc["meshes"][0]["primitives"][0]
    glb_vertices = doc["accessors"][prim["attributes"]["POSITION"]]["count"]
    glb_tris = doc["accessors"][prim["indices"]]["count"] // 3
    joint_names = [doc["nodes"][k]["name"] for k in doc["skins"][0]["joints"]]
    glb_landmarks = sorted(n["extras"]["landmark"] for n in doc["nodes"]
                           if "landmark" in n.get("extras", {}))
    anim_len = max(max(accessor_floats(doc, binary, s["input"]))
                   for s in doc["animations"][0]["samplers"])
    r = run([hk, "info", glb])
    c.check(r.returncode == 0, f"hanimkit info body.glb exits 0 ({r.returncode}: {r.stderr[:200]!r})")
    c.check(f"mesh: {glb_vertices} vertices, {glb_tris} triangles, colours, normals" in r.stdout,
            f"info: {glb_vertices} vertices, {glb_tris} triangles")
    c.check(f"skeleton: {len(joint_names)} joints, loa 1" in r.stdout
            and "  joints: " + " ".join(joint_names) in r.stdout, "info: the 18 joints in order")
    c.check(f"sites: {len(glb_landmarks)} (landmarks)" in r.stdout,
            f"info: {len(glb_landmarks)} sites")
    c.check(f"motion: 'motion', {anim_len:.3f} s" in r.stdout, f"info: motion {anim_len:.3f} s")
    c.check("  fallback: 0 vertices got fallback weights (_HK_FALLBACK)" in r.stdout,
            "info: 0 fallback vertices (linear weights)")
    c.check("at most 4)" in r.stdout or "at most 3)" in r.stdout or "at most 2)" in r.stdout,
            "info: weights with at most 4 per vertex")
    print(r.stdout)

    # ---- the page ----
    r = run([hk, "view", out])
    c.check(r.returncode == 0 and os.path.isfile(page),
            f"hanimkit view OUT writes OUT/view.html ({r.returncode}: {r.stderr[:200]!r})")
    with open(page, encoding="utf-8") as f:
        html = f.read()
    c.check(" src=" not in html and "<link" not in html and "href=" not in html,
            "the page loads nothing from outside itself")
    with open(os.path.join(ROOT, "host", "viewer", "node_modules", "three", "LICENSE")) as f:
        lic = f.read().strip().splitlines()
    c.check(all(line.strip() in html for line in lic if line.strip()),
            "the page carries three.js's LICENSE text")
    shots = os.path.join(work, "shots")
    r = run(["node", os.path.join(HERE, "view_check.mjs"), page, shots, "--edit", "l_elbow,0.04"],
            timeout=900, cwd=HERE)
    try:
        d = json.loads(r.stdout)
    except json.JSONDecodeError:
        print(r.stdout[-3000:], r.stderr[-3000:])
        raise SystemExit(f"FAIL: view_check.mjs printed no JSON (exit {r.returncode})")
    if d.get("exception"):
        print(d["exception"])
    c.check(not d.get("exception"), "the browser session ran to its end")
    c.check(d["console_errors"] == [] and d["page_errors"] == [],
            f"no console or page error ({d['console_errors'][:3]} {d['page_errors'][:3]})")
    info = d.get("info", {})
    c.check(info.get("webgl2") is True, "WebGL2 is active")
    c.check(info.get("skinnedMeshes") == 1, f"one SkinnedMesh ({info.get('skinnedMeshes')})")
    c.check(info.get("vertices") == glb_vertices,
            f"its vertex count is the glb's ({info.get('vertices')} vs {glb_vertices})")
    c.check(info.get("bones") == 18 and info.get("boneNames") == joint_names,
            f"18 bones, the glb's joints in order ({info.get('bones')})")
    c.check(sorted(info.get("landmarks", [])) == glb_landmarks,
            f"every landmark of the glb is a marker ({len(info.get('landmarks', []))})")
    px = d.get("pixels", {})
    for v in ("front", "side", "back"):
        p = px.get(v, {})
        w, h = p.get("width", 1), p.get("height", 1)
        x0, x1, y0, y1 = p.get("box", [0, -1, 0, -1])
        c.check(0.65 * h <= y1 - y0 <= 0.9 * h and abs((x0 + x1) / 2 - w / 2) < 0.06 * w
                and p.get("count", 0) > 0.02 * w * h,
                f"{v}: the body fills a centred box of {(y1 - y0) / h:.0%} of the height "
                f"({p.get('count')} pixels, box {p.get('box')})")
    fw = px["front"]["box"][1] - px["front"]["box"][0]
    sw = px["side"]["box"][1] - px["side"]["box"][0]
    c.check(sw < 0.6 * fw, f"the side view is narrower than the front ({sw} vs {fw} px)")
    hv = d.get("hover", {})
    for n in ("Sellion", "Substernale", "l_elbow"):
        c.check(hv.get(n, {}).get("tip", "").startswith(n + " ("),
                f"hovering {n} shows its name ({hv.get(n, {}).get('tip', '')!r})")
    c.check(not hv.get("Cervicale", {}).get("tip", "").startswith("Cervicale"),
            f"Cervicale (back of the neck) shows no name from the front "
            f"({hv.get('Cervicale', {}).get('tip', '')!r})")
    c.check(hv.get("Cervicale from the back", {}).get("tip", "").startswith("Cervicale ("),
            "from the back it does")
    c.check(hv.get("nothing") == "", "no name away from every marker")
    c.check(prim.get("extras", {}).get("fallback_vertices") == 0
            and "_HK_FALLBACK" not in prim["attributes"] and info.get("fallbackVertices") == 0,
            f"linear weights: the glb records 0 fallback vertices, the page too "
            f"({prim.get('extras')}, {info.get('fallbackVertices')})")
    og = d.get("orange", {})
    c.check(og.get("scan", 1) < 50 and og.get("fallback", 1) < 50,
            f"linear weights: no orange in the scan or fallback colours ({og})")
    c.check(info.get("animations") == 1 and abs(info.get("duration", 0) - anim_len) < 1e-3,
            f"one clip of the glb's length ({info.get('duration')} vs {anim_len})")
    mo = d.get("motion", [])
    if c.check(len(mo) == 4, "four motion samples"):
        r0 = mo[0]["root"]
        far = max(sum((a - b) ** 2 for a, b in zip(m["root"], r0)) ** 0.5 for m in mo)
        c.check(far > 0.3, f"the root moves during the motion ({far:.2f} m)")
        for m in mo:
            p = m["pixels"]
            x0, x1, y0, y1 = p["box"]
            c.check(p["count"] > 0.01 * p["width"] * p["height"] and 0 < x0 and x1 < p["width"] - 1
                    and 0 < y0 and y1 < p["height"] - 1,
                    f"t = {m['t']:.1f} s: the camera keeps the body in view (box {p['box']})")

    # ---- the plane editor ----
    with open(os.path.join(out, "segmentation.json")) as f:
        rules = json.load(f)
    names = rules["segments"]
    strays = stage_metrics(os.path.join(out, "report.json"), "segment.planes")["stray_vertices_moved"]
    lb, la = d.get("live_before", []), d.get("live_after", [])
    diff = sum(1 for a, b in zip(lb, rules["vertex_segment"]) if a != b)
    c.check(len(lb) == glb_vertices and diff <= strays,
            f"the page's live segmentation is segment.planes' but for the {strays:.0f} vertices "
            f"its connectivity pass moved ({diff} differ)")
    cb, ca = d.get("counts_before", {}), d.get("counts_after", {})
    moved = cb.get("l_forearm", 0) - ca.get("l_forearm", 0)
    c.check(moved > 20 and ca.get("l_upperarm", 0) - cb.get("l_upperarm", 0) == moved
            and all(ca[n] == cb[n] for n in cb if n not in ("l_forearm", "l_upperarm")),
            f"l_elbow 4 cm towards the wrist: {moved} vertices from l_forearm to l_upperarm, "
            "no other segment changes")
    yaml_path = os.path.join(shots, "planes.yaml")
    c.check(d.get("download_name") == "planes.yaml" and os.path.isfile(yaml_path),
            "Save downloads planes.yaml")
    out2 = os.path.join(work, "out2")
    paper_motion(hk, pipelines, out2, ["-i", "planes=" + yaml_path])
    m2 = stage_metrics(os.path.join(out2, "report.json"), "segment.planes.override")
    c.check(m2.get("override_planes") == 1, f"segment.planes read 1 override plane ({m2.get('override_planes')})")
    with open(os.path.join(out2, "segmentation.json")) as f:
        rules2 = json.load(f)
    diff2 = sum(1 for a, b in zip(la, rules2["vertex_segment"]) if a != b)
    c.check(diff2 <= m2["stray_vertices_moved"],
            f"its segmentation is the page's edited one but for the {m2['stray_vertices_moved']:.0f} "
            f"vertices the connectivity pass moved ({diff2} differ)")
    n1, n2 = counts(names, rules["vertex_segment"]), counts(names, rules2["vertex_segment"])
    c.check(n2["l_forearm"] < n1["l_forearm"] and n2["l_upperarm"] > n1["l_upperarm"],
            f"segment.planes: l_forearm {n1['l_forearm']} -> {n2['l_forearm']}, "
            f"l_upperarm {n1['l_upperarm']} -> {n2['l_upperarm']}")
    legs = [n for n in names if n.startswith(("l_thigh", "r_thigh", "l_calf", "r_calf", "skull", "r_"))]
    c.check(all(n1[n] == n2[n] for n in legs),
            "the legs, the skull and the right side keep their vertices")
    el = [p for p in rules2["planes"] if p["name"] == "l_elbow"][0]
    c.check(el["from_file"] and all(abs(a - b) < 1e-6 for a, b in zip(el["point"], d["moved"]["point"])),
            "the rerun's l_elbow plane is the page's, marked as from the file")
    # ---- a body without motion or rules: the page without playback and editor ----
    bare = os.path.join(work, "bare")
    os.makedirs(bare)
    env = dict(os.environ, HANIMKIT_PLUGIN_PATH="")
    r = run([hk, "run", os.path.join(pipelines, "paper.yaml"), "-o", bare, "--stage",
             "weights=weights.heat", "--set", "weights.cone_deg=40"], env=env, timeout=900)
    c.check(r.returncode == 0, f"paper.yaml with weights.heat on the synthetic body ({r.returncode})")
    m = re.search(r"weights: (\d+) of (\d+) vertices see no bone", r.stderr)
    heat_fb = int(m.group(1)) if m else -1
    c.check(heat_fb > 100, f"weights.heat, cone 40 degrees: {heat_fb} vertices see no bone")
    bdoc, bbin = read_glb(os.path.join(bare, "body.glb"))
    bprim = bdoc["meshes"][0]["primitives"][0]
    flags = (accessor_floats(bdoc, bbin, bprim["attributes"]["_HK_FALLBACK"])
             if "_HK_FALLBACK" in bprim["attributes"] else [])
    c.check(sum(1 for f in flags if f == 1.0) == heat_fb
            and all(f in (0.0, 1.0) for f in flags)
            and bprim.get("extras", {}).get("fallback_vertices") == heat_fb,
            f"the glb's _HK_FALLBACK marks those {heat_fb} vertices "
            f"({sum(1 for f in flags if f == 1.0)}, extras {bprim.get('extras')})")
    r = run([hk, "info", os.path.join(bare, "body.glb")])
    c.check(f"  fallback: {heat_fb} vertices got fallback weights (_HK_FALLBACK)" in r.stdout,
            f"hanimkit info body.glb counts them ({r.stdout[-300:]!r})")
    os.remove(os.path.join(bare, "segmentation.json"))
    r = run([hk, "view", bare])
    c.check(r.returncode == 0 and "no plane editor" in r.stderr,
            f"view without segmentation.json says the page has no plane editor ({r.stderr[:160]!r})")
    r = run(["node", os.path.join(HERE, "view_check.mjs"), os.path.join(bare, "view.html"),
             os.path.join(work, "shots-bare")], timeout=900, cwd=HERE)
    try:
        d2 = json.loads(r.stdout)
    except json.JSONDecodeError:
        print(r.stdout[-3000:], r.stderr[-3000:])
        raise SystemExit(f"FAIL: view_check.mjs printed no JSON (exit {r.returncode})")
    i2 = d2.get("info", {})
    c.check(not d2.get("exception") and d2["console_errors"] == [] and d2["page_errors"] == []
            and i2.get("animations") == 0 and i2.get("rules") is False
            and i2.get("skinnedMeshes") == 1 and i2.get("bones") == 18,
            f"the page of a body without motion or rules loads cleanly ({d2.get('exception')}, "
            f"{d2['console_errors'][:2]}, {i2.get('animations')}, {i2.get('rules')})")
    c.check(d2.get("hover", {}).get("Sellion", {}).get("tip", "").startswith("Sellion ("),
            "and shows landmark names on hover")
    c.check(i2.get("fallbackVertices") == heat_fb,
            f"the page knows the {heat_fb} fallback vertices ({i2.get('fallbackVertices')})")
    o2, p2 = d2.get("orange", {}), d2.get("pixels", {})
    body_px = p2.get("fallback", {}).get("count", 0)
    c.check(o2.get("scan", 1) < 50 and o2.get("fallback", 0) > 0.01 * body_px
            and o2.get("fallback_back", 0) > 0.01 * body_px,
            f"the fallback colour paints them orange: {o2.get('fallback')} (back "
            f"{o2.get('fallback_back')}) of {body_px} body pixels, {o2.get('scan')} in the "
            "scan colour")
    print(f"screenshots: {shots}")
    if c.failed:
        raise SystemExit(f"FAIL: {c.failed} checks failed")
    print("PASS")


if __name__ == "__main__":
    main()
