#!/usr/bin/env python3
"""ctest driver: real glTF clients on export.gltf.

  check_gltf.py HANIMKIT PIPELINES_DIR SHARED_DIR WORK_DIR

Runs pipelines/paper.yaml and paper-motion.yaml (CMU 01_01) on the synthetic body and on the
shared avg_female scan, and for every body.glb:
  - check_gltf.mjs: the Khronos glTF validator (0 errors, 0 warnings), three.js GLTFLoader (one
    SkinnedMesh, bones = joints.tsv in order and at the same rest positions within 1 mm, and for
    the motion one clip of the motion's duration whose bone positions match three.js's
    BVHLoader on motion.bvh within 1 mm);
  - the skin weights against the X3D written by the same run (an independent writer of the
    same weights): per vertex at most 4 joints, the integers sum exactly to 255 (65535 with
    weights: u16), and each is the X3D weight renormalised over the kept joints within 1 unit;
  - extras carry the H-Anim version, LOA, source and pipeline; the cameras Front, Side, Back
    (and Follow with the motion) exist.
Also the .gltf + .bin form (format: gltf), and UNSIGNED_SHORT weights with float normals (core
glTF without KHR_mesh_quantization) pass the same checks, and so does a body weighted by
weights.heat with fallback vertices, whose application-specific attribute _HK_FALLBACK marks
as many vertices as the weights stage reported (linear weights: extras.fallback_vertices 0, no
attribute).
Exit 0 pass, 1 fail, 77 skip (node or tests/gltf/node_modules missing: scripts/setup-node.sh;
no CMU BVH; no shared data)."""
import json
import math
import re
import os
import shutil
import struct
import sys
import xml.etree.ElementTree as ET

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "x_ite"))
from check_humanoid import Checks, run, skip  # noqa: E402  (the test drivers' helpers)

BVH = "/usr/share/assimp/models/BVH/01_01.bvh"


def read_glb(path):
    with open(path, "rb") as f:
        data = f.read()
    magic, version, length = struct.unpack_from("<III", data, 0)
    assert magic == 0x46546C67 and version == 2 and length == len(data), (path, magic, version)
    jlen, jtype = struct.unpack_from("<II", data, 12)
    assert jtype == 0x4E4F534A
    doc = json.loads(data[20:20 + jlen])
    pos = 20 + jlen
    blen, btype = struct.unpack_from("<II", data, pos)
    assert btype == 0x004E4942
    return doc, data[pos + 8:pos + 8 + blen]


def accessor(doc, binary, index):
    a = doc["accessors"][index]
    v = doc["bufferViews"][a["bufferView"]]
    fmt = {5121: "B", 5123: "H", 5125: "I", 5126: "f"}[a["componentType"]]
    n = {"SCALAR": 1, "VEC3": 3, "VEC4": 4, "MAT4": 16}[a["type"]]
    size = struct.calcsize(fmt)
    stride = v.get("byteStride", n * size)
    base = v.get("byteOffset", 0) + a.get("byteOffset", 0)
    return [struct.unpack_from(f"<{n}{fmt}", binary, base + i * stride) for i in range(a["count"])]


def x3d_weights(path):
    """Per vertex {joint name: weight} from the HAnimJoints' skinCoordIndex/skinCoordWeight."""
    per = {}
    for e in ET.parse(path).getroot().iter("HAnimJoint"):
        if not e.get("skinCoordIndex"):
            continue
        idx = [int(t) for t in e.get("skinCoordIndex").split()]
        wts = [float(t) for t in e.get("skinCoordWeight").split()]
        for i, w in zip(idx, wts):
            if w > 0:
                per.setdefault(i, {})[e.get("name")] = w
    return per


def check_weights(c, glb, x3d, full, label):
    doc, binary = read_glb(glb)
    prim = doc["meshes"][0]["primitives"][0]["attributes"]
    names = [doc["nodes"][j]["name"] for j in doc["skins"][0]["joints"]]
    joints = accessor(doc, binary, prim["JOINTS_0"])
    weights = accessor(doc, binary, prim["WEIGHTS_0"])
    ref = x3d_weights(x3d)
    bad_sum = bad_w = bad_n = 0
    worst = 0.0
    for v, (js, ws) in enumerate(zip(joints, weights)):
        if sum(ws) != full:
            bad_sum += 1
        got = {}
        for j, w in zip(js, ws):
            if w:
                got[names[j]] = got.get(names[j], 0) + w
        r = ref.get(v, {})
        if len(got) > 4:
            bad_n += 1
        kept = dict(sorted(r.items(), key=lambda kv: -kv[1])[:4])
        s = sum(kept.values())
        # the X3D prints 5 significant digits (%.5g): each weight is off by up to half a unit of
        # its 5th digit, which the rounding to 1/full may add to (largest remainder: < 1 unit)
        ulp = sum(0.5 * 10.0 ** (math.floor(math.log10(w)) - 4) for w in kept.values() if w > 0)
        tol = 1.0 + (2 * ulp / s * full if s else 0.0)
        for name in set(kept) | set(got):
            want = kept.get(name, 0.0) / s * full if s else 0.0
            d = abs(got.get(name, 0) - want)
            worst = max(worst, d / tol)
            if d >= tol:
                bad_w += 1
    c.check(bad_sum == 0, f"{label}: every vertex's weights sum exactly to {full} ({bad_sum} do not)")
    c.check(bad_n == 0, f"{label}: at most 4 joints per vertex")
    c.check(bad_w == 0,
            f"{label}: weights equal the X3D's within 1/{full} and its printed digits (worst "
            f"{worst:.3f} of that)")
    return doc


def main():
    if len(sys.argv) < 5:
        print(__doc__)
        return 2
    hanimkit, pipelines, shared, work = sys.argv[1:5]
    if shutil.which("node") is None:
        skip("node is not installed")
    for mod in ("gltf-validator", "three"):
        if not os.path.isdir(os.path.join(HERE, "node_modules", mod)):
            skip(f"tests/gltf/node_modules/{mod} is missing (run scripts/setup-node.sh)")
    if not os.path.isfile(BVH):
        skip(f"no {BVH} (apt-get install assimp-testmodels)")
    scan = os.path.join(shared, "bodies", "avg_female")
    if not os.path.isfile(os.path.join(scan, "scan.ply")):
        skip(f"no shared data at {scan}")
    if os.path.isdir(work):
        shutil.rmtree(work)
    os.makedirs(work)
    env = dict(os.environ, HANIMKIT_PLUGIN_PATH="")
    scan_in = ["-i", f"mesh={scan}/scan.ply", "-i", f"landmarks={scan}/scan.lnd"]
    cases = [("synthetic", "paper", []), ("synthetic", "paper-motion", ["-i", f"motion={BVH}"]),
             ("avg_female", "paper", scan_in),
             ("avg_female", "paper-motion", scan_in + ["-i", f"motion={BVH}"])]
    c = Checks()
    for body, pipe, args in cases:
        out = os.path.join(work, f"{body}-{pipe}")
        r = run([hanimkit, "-q", "run", os.path.join(pipelines, pipe + ".yaml"), "-o", out] + args,
                env=env, timeout=900)
        if not c.check(r.returncode == 0, f"{body} {pipe}: hanimkit run exits 0"):
            print(r.stderr[-3000:])
            continue
        glb = os.path.join(out, "body.glb")
        cmd = ["node", os.path.join(HERE, "check_gltf.mjs"), glb, os.path.join(out, "joints.tsv")]
        if pipe == "paper-motion":
            cmd.append(os.path.join(out, "motion.bvh"))
        r = run(cmd, timeout=600)
        print(r.stdout, end="")
        c.check(r.returncode == 0, f"{body} {pipe}: validator and three.js checks pass" +
                ("" if r.returncode == 0 else ": " + r.stderr.strip()[-2000:]))
        doc = check_weights(c, glb, os.path.join(out, "body.x3d"), 255, f"{body} {pipe}")
        c.check(doc.get("extensionsRequired") == ["KHR_mesh_quantization"],
                f"{body} {pipe}: byte normals declare KHR_mesh_quantization as required")
        ex = doc["asset"].get("extras", {})
        c.check(ex.get("hanim_version") == "2.0" and ex.get("loa") == 1 and
                ex.get("pipeline") == pipe and
                (ex.get("source", "").endswith("scan.ply") if body != "synthetic"
                 else ex.get("source", "").startswith("synth.body")),
                f"{body} {pipe}: asset extras {ex}")
        cams = sorted(n["name"] for n in doc["nodes"] if "camera" in n)
        want = ["Back", "Front", "Side"] + (["Follow"] if pipe == "paper-motion" else [])
        c.check(cams == sorted(want), f"{body} {pipe}: camera nodes {cams}")
    # the other forms on the synthetic body
    out = os.path.join(work, "forms")
    for label, sets in (("gltf+bin", ["export.gltf.path=" + os.path.join(out, "body.gltf")]),
                        ("u16 weights, float normals",
                         ["export.gltf.path=" + os.path.join(out, "u16.glb"),
                          "export.gltf.weights=u16", "export.gltf.normals=float"])):
        cmd = [hanimkit, "-q", "run", os.path.join(pipelines, "paper.yaml"), "-o", out]
        for s in sets:
            cmd += ["--set", s]
        r = run(cmd, env=env, timeout=900)
        if not c.check(r.returncode == 0, f"{label}: hanimkit run exits 0"):
            print(r.stderr[-3000:])
            continue
    if os.path.isfile(os.path.join(out, "body.gltf")):
        with open(os.path.join(out, "body.gltf")) as f:
            doc = json.load(f)
        c.check(doc["buffers"][0].get("uri") == "body.bin" and
                os.path.getsize(os.path.join(out, "body.bin")) == doc["buffers"][0]["byteLength"],
                "gltf+bin: the buffer is body.bin beside body.gltf, of the declared length")
        r = run(["node", os.path.join(HERE, "check_gltf.mjs"), os.path.join(out, "body.gltf"),
                 "--validate-only"], timeout=600)
        print(r.stdout, end="")
        c.check(r.returncode == 0, "gltf+bin: the validator reads it with 0 errors and warnings" +
                ("" if r.returncode == 0 else ": " + r.stderr.strip()[-2000:]))
    if os.path.isfile(os.path.join(out, "u16.glb")):
        r = run(["node", os.path.join(HERE, "check_gltf.mjs"), os.path.join(out, "u16.glb"),
                 os.path.join(out, "joints.tsv")], timeout=600)
        print(r.stdout, end="")
        c.check(r.returncode == 0, "u16 weights, float normals: validator and three.js checks pass" +
                ("" if r.returncode == 0 else ": " + r.stderr.strip()[-2000:]))
        doc = check_weights(c, os.path.join(out, "u16.glb"), os.path.join(out, "body.x3d"),
                            65535, "u16 weights")
        c.check("extensionsRequired" not in doc, "float normals: core glTF, no extension required")
    # fallback vertices (weights.heat, narrow cone): _HK_FALLBACK, still 0 errors and warnings
    lin = read_glb(os.path.join(work, "synthetic-paper", "body.glb"))[0]["meshes"][0]["primitives"][0]
    c.check(lin.get("extras", {}).get("fallback_vertices") == 0 and
            "_HK_FALLBACK" not in lin["attributes"],
            f"linear weights: extras.fallback_vertices 0, no _HK_FALLBACK ({lin.get('extras')})")
    out = os.path.join(work, "heat")
    r = run([hanimkit, "run", os.path.join(pipelines, "paper.yaml"), "-o", out, "--stage",
             "weights=weights.heat", "--set", "weights.cone_deg=40"], env=env, timeout=900)
    m = re.search(r"weights: (\d+) of \d+ vertices see no bone", r.stderr)
    if c.check(r.returncode == 0 and m, "weights.heat with fallback vertices: hanimkit run exits 0"):
        glb = os.path.join(out, "body.glb")
        r = run(["node", os.path.join(HERE, "check_gltf.mjs"), glb, os.path.join(out, "joints.tsv")],
                timeout=600)
        print(r.stdout, end="")
        c.check(r.returncode == 0, "_HK_FALLBACK: validator and three.js checks pass" +
                ("" if r.returncode == 0 else ": " + r.stderr.strip()[-2000:]))
        doc, binary = read_glb(glb)
        prim = doc["meshes"][0]["primitives"][0]
        flags = [f[0] for f in accessor(doc, binary, prim["attributes"]["_HK_FALLBACK"])]
        n = int(m.group(1))
        c.check(sum(1 for f in flags if f == 1.0) == n == prim["extras"]["fallback_vertices"]
                and all(f in (0.0, 1.0) for f in flags),
                f"_HK_FALLBACK marks the {n} vertices weights.heat reported")
    # a motion that was not retargeted onto the body is refused, naming the joint and the fix
    bad = os.path.join(work, "raw-motion.yaml")
    with open(bad, "w") as f:
        f.write("hanimkit: 1\nname: raw\noutputs:\n  glb: body.glb\nstages:\n"
                "  - id: synth.body\n  - id: orient.landmarks\n  - id: skeleton.landmarks\n"
                f"  - id: read.bvh\n    options: {{path: \"{BVH}\"}}\n"
                "  - id: export.gltf\n    options: {path: \"${output.glb}\"}\n")
    r = run([hanimkit, "-q", "run", bad, "-o", os.path.join(work, "raw")], env=env, timeout=600)
    c.check(r.returncode == 1 and "is not in the body's skeleton: put motion.retarget before "
            "export.gltf" in r.stderr and not os.path.exists(os.path.join(work, "raw", "body.glb")),
            f"a raw BVH is refused (exit {r.returncode}: {r.stderr.strip()[-300:]})")
    print(f"gltf: {c.passed} passed, {c.failed} failed")
    return 1 if c.failed else 0


if __name__ == "__main__":
    sys.exit(main())
