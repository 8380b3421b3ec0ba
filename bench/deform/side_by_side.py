#!/usr/bin/env python3
"""Debug figure helper: the part of several posings of one mesh within RADIUS of a rest-pose
point, side by side in one X3D file (each shifted by GAP along +X), for view3dscene:

    python3 bench/deform/side_by_side.py X,Y,Z rest.ply posed_a.ply posed_b.ply -o out.x3d
        [--radius 0.16] [--gap 0.30] [--distance 0.62]
    xvfb-run -a -s "-screen 0 1200x480x24" view3dscene out.x3d --geometry 1200x480 \\
        --screenshot 0 out.png

The first PLY is the rest pose: it picks the vertices (the same for every posing) and is
drawn too. docs/img/deform_twist_rest_lbs_dqs.png was made this way (see
plugins/deform/README.md).
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from ply_to_x3d import read_ply  # noqa: E402


def opt(name, default):
    if name in sys.argv:
        i = sys.argv.index(name)
        v = sys.argv[i + 1]
        del sys.argv[i:i + 2]
        return v
    return default


def main():
    out = opt("-o", "side_by_side.x3d")
    radius = float(opt("--radius", "0.16"))
    gap = float(opt("--gap", "0.30"))
    dist = float(opt("--distance", "0.62"))
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    c = [float(x) for x in sys.argv[1].split(",")]
    files = sys.argv[2:]
    rest = read_ply(files[0])[0]
    keep = [sum((p[j] - c[j]) ** 2 for j in range(3)) < radius * radius for p in rest]
    mid = gap * (len(files) - 1) / 2
    with open(out, "w") as o:
        o.write('<?xml version="1.0" encoding="UTF-8"?>\n<X3D profile="Interchange" '
                'version="3.3"><Scene>\n<Background skyColor="1 1 1"/>\n')
        o.write('<Viewpoint position="%g %g %g" orientation="0 1 0 0" fieldOfView="0.7"/>\n'
                % (c[0] + mid, c[1] - 0.01, c[2] + dist))
        for k, f in enumerate(files):
            verts, _, faces = read_ply(f)
            if len(verts) != len(rest):
                sys.exit("%s: %d vertices, the rest pose has %d" % (f, len(verts), len(rest)))
            idx, pts, fs = {}, [], []
            for t in faces:
                if all(keep[i] for i in t):
                    for i in t:
                        if i not in idx:
                            idx[i] = len(pts)
                            pts.append(verts[i])
                    fs.append(tuple(idx[i] for i in t))
            o.write('<Transform translation="%g 0 0"><Shape><Appearance><Material '
                    'diffuseColor="0.8 0.7 0.6"/></Appearance>\n' % (k * gap))
            o.write('<IndexedFaceSet solid="false" creaseAngle="1" coordIndex="')
            o.write(" ".join("%d %d %d -1" % t for t in fs))
            o.write('">\n<Coordinate point="')
            o.write(" ".join("%.5f %.5f %.5f" % p for p in pts))
            o.write('"/>\n</IndexedFaceSet></Shape></Transform>\n')
        o.write("</Scene></X3D>\n")


if __name__ == "__main__":
    main()
