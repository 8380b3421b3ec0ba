#!/usr/bin/env python3
"""The counts `hanimkit info` should print for an X3D humanoid, from Python's own XML parser
(xml.etree), as `key value` lines. Usage: x3d_counts.py FILE.x3d"""
import sys
import xml.etree.ElementTree as ET

root = ET.parse(sys.argv[1]).getroot()
hum = next(e for e in root.iter("HAnimHumanoid") if "USE" not in e.attrib)
coord = next(e for e in hum if e.tag == "Coordinate" and e.get("containerField") == "skinCoord")
skin = next(e for e in hum if e.tag == "Shape" and e.get("containerField") == "skin")
ifs = next(skin.iter("IndexedFaceSet"))
idx = [int(v) for v in ifs.get("coordIndex").replace(",", " ").split()]
tris, poly = 0, 0
for v in idx + [-1]:
    if v == -1:
        tris += max(0, poly - 2)
        poly = 0
    else:
        poly += 1
pts = coord.get("point").replace(",", " ").split()
joints = [e for e in hum.iter("HAnimJoint") if "USE" not in e.attrib]
sites = [e for e in hum.iter("HAnimSite") if "USE" not in e.attrib]
entries = sum(len(j.get("skinCoordIndex", "").split()) for j in joints)
print("vertices", len(pts) // 3)
print("triangles", tris)
print("joints", len(joints))
print("loa", hum.get("loa"))
print("sites", len(sites))
print("entries", entries)
ts = [e for e in root.iter("TimeSensor")]
oi = [e for e in root.iter("OrientationInterpolator")]
if ts and oi:
    print("animation_s", ts[0].get("cycleInterval"))
    print("animation_keys", len(oi[0].get("key").split()))
