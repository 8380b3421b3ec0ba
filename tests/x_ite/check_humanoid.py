#!/usr/bin/env python3
"""ctest driver: export the synthetic body with the paper pipeline, load body.x3d in X_ITE
(xite_check.mjs) and check what a real X3D browser makes of it.

  check_humanoid.py HANIMKIT PIPELINES_DIR WORK_DIR [--animation]

--animation adds a TimeSensor, an OrientationInterpolator on l_elbow and a PositionInterpolator
on humanoid_root (with ROUTEs) to the exported body and checks the joint values xite_check.mjs
reads at given times against the interpolators' keys: the harness's animation mode itself.

Exit 0 pass, 1 fail, 77 skip (no node, or tests/x_ite/node_modules not installed: run
scripts/setup-node.sh)."""
import json
import os
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
SKIP = 77

# H-Anim 2.0 LOA 1 (ISO/IEC 19774-1 Annex A): the 18 joints every LOA-1 humanoid has.
LOA1_JOINTS = [
    "humanoid_root", "sacroiliac", "l_hip", "l_knee", "l_talocrural", "l_metatarsophalangeal_2",
    "r_hip", "r_knee", "r_talocrural", "r_metatarsophalangeal_2", "vl5", "skullbase",
    "l_shoulder", "l_elbow", "l_radiocarpal", "r_shoulder", "r_elbow", "r_radiocarpal",
]


def skip(msg):
    print(f"SKIP: {msg}")
    sys.exit(SKIP)


def run(cmd, **kw):
    print("+ " + " ".join(cmd), flush=True)
    return subprocess.run(cmd, capture_output=True, text=True, **kw)


def harness(args):
    r = run(["node", os.path.join(HERE, "xite_check.mjs")] + args, timeout=600)
    if r.returncode != 0:
        print(r.stdout[-4000:])
        print(r.stderr[-4000:])
        raise SystemExit(f"FAIL: xite_check.mjs exited {r.returncode}")
    try:
        return json.loads(r.stdout)
    except json.JSONDecodeError as e:
        print(r.stdout[-4000:])
        raise SystemExit(f"FAIL: xite_check.mjs printed no JSON: {e}")


class Checks:
    def __init__(self):
        self.failed = 0
        self.passed = 0

    def check(self, cond, what):
        if cond:
            self.passed += 1
            print(f"ok   {what}")
        else:
            self.failed += 1
            print(f"FAIL {what}")
        return cond


def export_body(hanimkit, pipelines, work):
    if os.path.isdir(work):
        shutil.rmtree(work)
    os.makedirs(work)
    env = dict(os.environ, HANIMKIT_PLUGIN_PATH="")
    r = run([hanimkit, "run", os.path.join(pipelines, "paper.yaml"), "-o", work], env=env,
            timeout=600)
    if r.returncode != 0:
        print(r.stdout[-4000:])
        print(r.stderr[-4000:])
        raise SystemExit(f"FAIL: hanimkit run paper.yaml exited {r.returncode}")
    body = os.path.join(work, "body.x3d")
    if not os.path.isfile(body):
        raise SystemExit(f"FAIL: the paper pipeline wrote no {body}")
    return body


def check_humanoid(c, d):
    c.check(d["errors"] == [], f"X_ITE loads body.x3d without errors (errors: {d['errors']})")
    c.check(d["warnings"] == [], f"X_ITE gives no warnings (warnings: {d['warnings']})")
    c.check(d.get("humanoids") == 1, "one HAnimHumanoid")
    h = d.get("humanoid", {})
    c.check(h.get("version") == "2.0" and h.get("loa") == 1, f"version 2.0, LOA 1 (got {h.get('version')}, {h.get('loa')})")
    known = set(d["joints"])
    missing = [j for j in LOA1_JOINTS if j not in known]
    c.check(not missing, f"X_ITE knows all 18 LOA-1 joints (missing: {missing}, known: {len(known)})")
    c.check(h.get("joints_field") == len(d["joints"]),
            f"the joints field lists every skeleton joint ({h.get('joints_field')} of {len(d['joints'])})")
    c.check(h.get("skin", 0) >= 1 and h.get("skin_coord_points", 0) > 1000,
            f"a skin with a skinCoord ({h.get('skin')} shapes, {h.get('skin_coord_points')} points)")
    c.check(h.get("skin_uses_skin_coord") is True, "the skin geometry uses the skinCoord node")
    c.check(h.get("unweighted_vertices") == 0, f"every skin vertex has a joint weight ({h.get('unweighted_vertices')} without)")
    lo, hi = h.get("weight_sum_range", [0, 0])
    c.check(abs(lo - 1) < 1e-3 and abs(hi - 1) < 1e-3, f"per-vertex weights sum to 1 ({lo}..{hi})")
    c.check(d.get("rest_pose_moved_vertices") == 0, "at the identity pose the skin is at skinCoord")
    c.check(h.get("segments", 0) >= 18 and h.get("sites", 0) > 0,
            f"segments and sites present ({h.get('segments')} segments, {h.get('sites')} sites)")
    not_deforming = [j for j in LOA1_JOINTS if not d["deforming"].get(j)]
    for j in not_deforming:
        det = d.get("details", {}).get(j, {})
        print(f"     {j}: in joints field {det.get('in_joints_field')}, skinCoordIndex "
              f"{det.get('skin_coord_index')}, own vertices moved {det.get('own_moved')}, "
              f"all moved {d['moved_vertices'].get(j)}")
    c.check(not not_deforming, f"every LOA-1 joint deforms the skin in X_ITE (not: {not_deforming})")
    moved = d["moved_vertices"]
    c.check(all(moved.get(j, 0) > 0 for j in LOA1_JOINTS),
            "rotating each joint moves skin vertices: " + ", ".join(f"{j} {moved.get(j)}" for j in LOA1_JOINTS))
    # Hierarchy: rotating a joint moves at least its own skin and everything below it.
    c.check(moved.get("humanoid_root") == h.get("skin_coord_points"),
            "rotating humanoid_root moves the whole skin")
    c.check(moved.get("l_elbow", 0) < moved.get("l_shoulder", 0) and
            moved.get("l_knee", 0) < moved.get("l_hip", 0),
            "a parent joint moves more skin than its child (shoulder > elbow, hip > knee)")
    c.check(d.get("ok") is True, "the harness's verdict is ok")


# A 2 s loop: l_elbow 0 -> 1.2 rad -> 0 about x; humanoid_root 0 -> 2 m along z.
ANIMATION = """    <TimeSensor DEF='xite_clock' cycleInterval='2' loop='true'/>
    <OrientationInterpolator DEF='xite_elbow' key='0 0.5 1' keyValue='1 0 0 0  1 0 0 1.2  1 0 0 0'/>
    <PositionInterpolator DEF='xite_root' key='0 1' keyValue='0 0 0  0 0 2'/>
    <ROUTE fromNode='xite_clock' fromField='fraction_changed' toNode='xite_elbow' toField='set_fraction'/>
    <ROUTE fromNode='xite_elbow' fromField='value_changed' toNode='hanim_l_elbow' toField='set_rotation'/>
    <ROUTE fromNode='xite_clock' fromField='fraction_changed' toNode='xite_root' toField='set_fraction'/>
    <ROUTE fromNode='xite_root' fromField='value_changed' toNode='hanim_humanoid_root' toField='set_translation'/>
"""


def check_animation(c, body, work):
    with open(body, encoding="utf-8") as f:
        text = f.read()
    if text.count("</Scene>") != 1 or "DEF='hanim_l_elbow'" not in text:
        raise SystemExit("FAIL: body.x3d has no single </Scene> or no DEF hanim_l_elbow")
    anim = os.path.join(work, "body_animated.x3d")
    with open(anim, "w", encoding="utf-8") as f:
        f.write(text.replace("</Scene>", ANIMATION + "  </Scene>"))
    times = [0, 0.25, 0.5, 1.0, 1.5, 2.5, 3.0]
    d = harness([anim, "--times", ",".join(str(t) for t in times)])
    c.check(d["errors"] == [], f"animated body loads without errors ({d['errors']})")
    c.check(d.get("time_sensors") == 1 and d.get("routes") == 4,
            f"X_ITE sees 1 TimeSensor and 4 ROUTEs ({d.get('time_sensors')}, {d.get('routes')})")
    for t in times:
        frac = (t % 2.0) / 2.0
        angle = 2.4 * frac if frac <= 0.5 else 2.4 * (1 - frac)
        r = d["rotations"].get(str(t))
        got = r["l_elbow"] if r else None
        # An angle of 0 comes back with any axis; otherwise the axis must be +x.
        ok = got is not None and abs(got[3] - angle) < 1e-3 and (angle < 1e-3 or abs(got[0] - 1) < 1e-3)
        c.check(ok, f"t={t}: l_elbow rotation 1 0 0 {angle:.4f} (got {got})")
        tr = d["translations"].get(str(t), {}).get("humanoid_root", [0, 0, 0])
        c.check(abs(tr[2] - 2 * frac) < 1e-3, f"t={t}: humanoid_root translation z {2 * frac:.4f} (got {tr})")
        still = [j for j, v in (r or {}).items() if j != "l_elbow" and abs(v[3]) > 1e-9]
        c.check(not still, f"t={t}: no other joint rotates ({still})")
    c.check(d.get("ok") is True and d["deforming"].get("l_elbow") is True,
            "after the animation stops, the deformation check still passes")


def main():
    if len(sys.argv) < 4:
        print(__doc__)
        return 2
    hanimkit, pipelines, work = sys.argv[1:4]
    if shutil.which("node") is None:
        skip("node is not installed (scripts/setup.sh installs the X_ITE harness)")
    if not os.path.isfile(os.path.join(HERE, "node_modules", "x_ite", "dist", "x_ite.js")) or \
       not os.path.isfile(os.path.join(HERE, "node_modules", "x_ite-node", "src", "index.js")):
        skip("tests/x_ite/node_modules is not installed: run scripts/setup-node.sh")
    animation = "--animation" in sys.argv[4:]
    body = export_body(hanimkit, pipelines, work)
    c = Checks()
    if animation:
        check_animation(c, body, work)
    else:
        d = harness([body])
        print(json.dumps({k: d.get(k) for k in ("x_ite", "humanoid", "moved_vertices")}, indent=1))
        check_humanoid(c, d)
    print(f"x_ite: {c.passed} passed, {c.failed} failed")
    return 1 if c.failed else 0


if __name__ == "__main__":
    sys.exit(main())
