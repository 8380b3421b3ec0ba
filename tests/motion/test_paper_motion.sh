#!/bin/sh
# pipelines/paper-motion.yaml end to end on the synthetic body with CMU 01_01: the animated X3D
# passes the X3D 4.0 schema (interpolators) and every ROUTE names a node the file defines; the
# VRML routes to the H-Anim 1.1 joint names; motion.bvh is the retargeted motion on the H-Anim
# skeleton and reads back. Exit 77 (skipped) without the Debian BVH files or ../shared.
set -eu
HOST=$1
SRC=$2
WORK=$3
BVH=/usr/share/assimp/models/BVH/01_01.bvh
XSD="$SRC/../shared/standards/x3d-4.0/x3d-4.0.xsd"
[ -f "$BVH" ] || { echo "no $BVH (apt-get install assimp-testmodels): skipped"; exit 77; }
rm -rf "$WORK"
"$HOST" run "$SRC/pipelines/paper-motion.yaml" -i motion="$BVH" -o "$WORK/interp" -q \
    --report "$WORK/interp.json"
"$HOST" run "$SRC/pipelines/paper-motion.yaml" -i motion="$BVH" -o "$WORK/hmotion" -q \
    --set export.x3d.animation=hanim_motion
if [ -f "$XSD" ]; then
    xmllint --noout --nonet --schema "$XSD" "$WORK/interp/body.x3d"
else
    echo "no ../shared/standards: schema check skipped"
fi
"$HOST" info "$WORK/interp/motion.bvh" > "$WORK/info.txt"
grep -q "^motion: 18 joints, 57 channels, 688 frames, frame time 0.0333333 s (30 Hz)" "$WORK/info.txt"
python3 - "$WORK" <<'PY'
import re, sys, xml.etree.ElementTree as ET
w = sys.argv[1]
root = ET.parse(w + "/interp/body.x3d").getroot()
defs = {e.get("DEF") for e in root.iter() if e.get("DEF")}
joints = [e.get("name") for e in root.iter("HAnimJoint") if e.get("name")]
assert len(joints) == 18, joints
routes = list(root.iter("ROUTE"))
assert routes, "no ROUTEs"
for r in routes:
    assert r.get("fromNode") in defs and r.get("toNode") in defs, r.attrib
driven = {r.get("toNode") for r in routes if r.get("toField") == "set_rotation"}
assert len(driven) >= 17, sorted(driven)
oi = list(root.iter("OrientationInterpolator"))
for o in oi:
    keys = o.get("key").split()
    vals = o.get("keyValue").split()
    assert len(vals) == 4 * len(keys) == 4 * 688, (o.get("DEF"), len(keys), len(vals))
pi = [p for p in root.iter("PositionInterpolator")]
assert any(r.get("toField") == "set_translation" and r.get("toNode") == "hanim_humanoid_root"
           for r in routes), "the root's translation is not driven"
# HAnimMotion variant: one node inside the humanoid, plain-string joints and channels.
hm = ET.parse(w + "/hmotion/body.x3d").getroot()
motions = list(hm.iter("HAnimMotion"))
assert len(motions) == 1 and motions[0].get("joints"), motions
# VRML: routes go to the 1.1 names (l_ankle for l_talocrural).
wrl = open(w + "/interp/body.wrl").read()
assert "TO hanim_l_ankle.set_rotation" in wrl and "TO hanim_l_wrist.set_rotation" in wrl
for m in re.finditer(r"ROUTE (\S+)\.\S+ TO (\S+)\.", wrl):
    for name in m.groups():
        assert ("DEF " + name + " ") in wrl, name
print("paper-motion: %d joints animated, %d ROUTEs, %d keys each" % (len(driven), len(routes), 688))
PY
