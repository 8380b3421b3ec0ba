#!/usr/bin/env python3
"""ctest driver (optional client): Blender's own glTF importer on export.gltf's body.glb.

  check_blender.py HANIMKIT PIPELINES_DIR WORK_DIR

Runs pipelines/paper-motion.yaml (synthetic body, CMU 01_01) and imports body.glb headless
(blender_import.py): one armature with the joints of joints.tsv at their centres within 1 mm,
the mesh bound with a group per joint, an action of the motion's length.
Exit 0 pass, 1 fail, 77 skip (no Blender, no python3-numpy for its importer, no CMU BVH)."""
import os
import re
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "x_ite"))
from check_humanoid import skip  # noqa: E402

BVH = "/usr/share/assimp/models/BVH/01_01.bvh"


def main():
    if len(sys.argv) < 4:
        print(__doc__)
        return 2
    hanimkit, pipelines, work = sys.argv[1:4]
    # Blender embeds the system Python; a pyenv interpreter running this script must not leak
    # its PATH and PYENV_* settings into it (Blender would then miss /usr/lib/python3's numpy).
    benv = {k: v for k, v in os.environ.items() if not k.startswith("PYENV")}
    benv["PATH"] = os.pathsep.join(p for p in benv.get("PATH", "").split(os.pathsep)
                                   if ".pyenv" not in p)
    blender = shutil.which("blender", path=benv["PATH"])
    if blender is None:
        skip("Blender is not installed (Debian package blender)")
    probe = subprocess.run([blender, "-b", "--factory-startup", "--python-exit-code", "3",
                            "--python-expr", "import numpy"], env=benv, stdout=subprocess.PIPE,
                           stderr=subprocess.STDOUT, text=True, timeout=300)
    if probe.returncode != 0:
        skip("Blender's Python has no numpy, which its glTF importer needs (python3-numpy)")
    if not os.path.isfile(BVH):
        skip(f"no {BVH} (apt-get install assimp-testmodels)")
    if os.path.isdir(work):
        shutil.rmtree(work)
    os.makedirs(work)
    env = dict(os.environ, HANIMKIT_PLUGIN_PATH="")
    r = subprocess.run([hanimkit, "-q", "run", os.path.join(pipelines, "paper-motion.yaml"),
                        "-i", f"motion={BVH}", "-o", work], env=env, stdout=subprocess.PIPE,
                       stderr=subprocess.PIPE, text=True, timeout=900)
    if r.returncode != 0:
        print(r.stderr[-3000:])
        print(f"FAIL: hanimkit run exited {r.returncode}")
        return 1
    with open(os.path.join(work, "motion.bvh")) as f:
        text = f.read()
    frames = int(re.search(r"Frames:\s*(\d+)", text).group(1))
    dt = float(re.search(r"Frame Time:\s*([0-9.eE+-]+)", text).group(1))
    r = subprocess.run([blender, "-b", "--factory-startup", "--python-exit-code", "1",
                        "--python", os.path.join(HERE, "blender_import.py"), "--",
                        os.path.join(work, "body.glb"), os.path.join(work, "joints.tsv"),
                        str((frames - 1) * dt)], env=benv, stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, text=True, timeout=600)
    lines = [l for l in r.stdout.splitlines() if l.startswith("BLENDER ")]
    print("\n".join(lines) if lines else r.stdout[-4000:])
    ok = r.returncode == 0 and lines and lines[-1].startswith("BLENDER OK")
    print("blender: " + ("pass" if ok else f"FAIL (exit {r.returncode})"))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
