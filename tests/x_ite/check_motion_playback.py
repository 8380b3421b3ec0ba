#!/usr/bin/env python3
"""X_ITE plays the animated body: pipelines/paper-motion.yaml with CMU 01_01 writes body.x3d
(TimeSensor + interpolators) and motion.bvh (the retargeted motion on the H-Anim skeleton);
the harness advances X_ITE's clock to several frame times and reads every joint's rotation,
which must match motion.bvh's rotation for that frame within 0.5 degrees.

  check_motion_playback.py HANIMKIT PIPELINES_DIR WORK_DIR
Exit 77 (skipped) without node, the harness's node_modules or the Debian BVH files.
"""
import json
import math
import os
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
BVH = "/usr/share/assimp/models/BVH/01_01.bvh"
FRAMES = [0, 1, 97, 250, 401, 555, 687]
TOLERANCE_DEG = 0.5


def skip(msg):
    print("skipped:", msg)
    sys.exit(77)


def quat_axis(axis, deg):
    h = math.radians(deg) / 2
    s = math.sin(h)
    return {"X": (math.cos(h), s, 0, 0), "Y": (math.cos(h), 0, s, 0),
            "Z": (math.cos(h), 0, 0, s)}[axis]


def qmul(a, b):
    w1, x1, y1, z1 = a
    w2, x2, y2, z2 = b
    return (w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2, w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
            w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2, w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2)


def axis_angle_quat(r):
    x, y, z, a = r
    n = math.sqrt(x * x + y * y + z * z)
    if n == 0 or a == 0:
        return (1.0, 0.0, 0.0, 0.0)
    s = math.sin(a / 2) / n
    return (math.cos(a / 2), x * s, y * s, z * s)


def angle_between(q1, q2):
    d = abs(sum(a * b for a, b in zip(q1, q2)))
    return math.degrees(2 * math.acos(min(1.0, d)))


def read_bvh(path):
    """Joint names with their rotation channels (column, axis) and the frames."""
    tokens = open(path).read().split()
    joints, i, col = [], 0, 0
    while tokens[i] != "MOTION":
        t = tokens[i]
        if t in ("ROOT", "JOINT"):
            joints.append({"name": tokens[i + 1], "rot": []})
            i += 2
        elif t == "CHANNELS":
            n = int(tokens[i + 1])
            for k in range(n):
                ch = tokens[i + 2 + k]
                if ch.endswith("rotation"):
                    joints[-1]["rot"].append((col, ch[0]))
                col += 1
            i += 2 + n
        else:
            i += 1
    nframes = int(tokens[i + 2])
    ft = float(tokens[i + 5])
    data = [float(x) for x in tokens[i + 6:]]
    assert len(data) == nframes * col, (len(data), nframes, col)
    return joints, ft, [data[f * col:(f + 1) * col] for f in range(nframes)]


def main():
    if len(sys.argv) != 4:
        raise SystemExit(__doc__)
    hanimkit, pipelines, work = sys.argv[1:4]
    if not shutil.which("node"):
        skip("node is not installed")
    if not os.path.isfile(os.path.join(HERE, "node_modules", "x_ite", "package.json")):
        skip("tests/x_ite/node_modules is missing (sh scripts/setup-node.sh)")
    if not os.path.isfile(BVH):
        skip(BVH + " is missing (apt-get install assimp-testmodels)")
    shutil.rmtree(work, ignore_errors=True)
    r = subprocess.run([hanimkit, "run", os.path.join(pipelines, "paper-motion.yaml"),
                        "-i", "motion=" + BVH, "-o", work, "-q"], capture_output=True, text=True)
    if r.returncode != 0:
        print(r.stderr)
        raise SystemExit("FAIL: paper-motion.yaml did not run")
    joints, ft, frames = read_bvh(os.path.join(work, "motion.bvh"))
    times = [f * ft for f in FRAMES]
    r = subprocess.run(["node", os.path.join(HERE, "xite_check.mjs"),
                        os.path.join(work, "body.x3d"), "--no-deform", "--times",
                        ",".join("%.9f" % t for t in times)],
                       capture_output=True, text=True, timeout=900)
    if r.returncode != 0:
        print(r.stdout[-3000:], r.stderr[-3000:])
        raise SystemExit("FAIL: the X_ITE harness failed")
    d = json.loads(r.stdout)
    if not d.get("ok") or d.get("errors"):
        raise SystemExit("FAIL: X_ITE reported errors: %s" % d.get("errors"))
    worst, compared, moving = 0.0, 0, 0
    for f, t in zip(FRAMES, times):
        got = d["rotations"]["%.9f" % t]
        for j in joints:
            if not j["rot"]:
                continue
            q = (1.0, 0.0, 0.0, 0.0)
            for col, axis in j["rot"]:  # BVH: rotations apply in the listed order
                q = qmul(q, quat_axis(axis, frames[f][col]))
            if j["name"] not in got:
                raise SystemExit("FAIL: X_ITE has no rotation for joint %s" % j["name"])
            err = angle_between(q, axis_angle_quat(got[j["name"]]))
            worst = max(worst, err)
            compared += 1
            moving += angle_between(q, (1.0, 0.0, 0.0, 0.0)) > 1.0
            if err > TOLERANCE_DEG:
                raise SystemExit("FAIL: frame %d joint %s: X_ITE %s vs motion %.2f deg apart"
                                 % (f, j["name"], got[j["name"]], err))
    # The check means something only if the clip really moves the joints at these frames.
    if moving < compared // 3:
        raise SystemExit("FAIL: only %d of %d sampled rotations differ from rest" % (moving, compared))
    print("X_ITE playback: %d joint rotations at %d frame times, worst %.4f deg (limit %.1f), "
          "%d away from rest" % (compared, len(FRAMES), worst, TOLERANCE_DEG, moving))


if __name__ == "__main__":
    main()
