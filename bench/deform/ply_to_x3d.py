#!/usr/bin/env python3
"""Debug viewer helper: a PLY written by hanimkit's write.ply (binary or ascii; float/double
x y z, optional uchar red green blue, triangle faces) to an X3D file with a viewpoint, so
view3dscene (which reads no PLY) can render it headless:

    python3 bench/deform/ply_to_x3d.py posed.ply posed.x3d [--view front|left|right|back]
        [--center X,Y,Z] [--distance D]       (look at a point, e.g. a wrist, from D metres)
    xvfb-run -a view3dscene posed.x3d --screenshot 0 posed.png
"""
import struct
import sys

TYPES = {"float": "f", "double": "d", "uchar": "B", "int": "i", "uint": "I"}


def read_ply(path):
    with open(path, "rb") as f:
        head = []
        while True:
            line = f.readline().decode("latin-1").strip()
            head.append(line)
            if line == "end_header":
                break
        fmt = next(l.split()[1] for l in head if l.startswith("format"))
        nv = nf = 0
        props = []
        cur = None
        for l in head:
            w = l.split()
            if w[0] == "element":
                cur = w[1]
                if cur == "vertex":
                    nv = int(w[2])
                else:
                    nf = int(w[2])
            elif w[0] == "property" and cur == "vertex":
                props.append((w[2], w[1]))
        names = [p[0] for p in props]
        verts, cols, faces = [], [], []
        if fmt == "ascii":
            rows = f.read().decode("latin-1").split("\n")
            for i in range(nv):
                v = rows[i].split()
                rec = dict(zip(names, v))
                verts.append((float(rec["x"]), float(rec["y"]), float(rec["z"])))
                if "red" in rec:
                    cols.append((int(rec["red"]), int(rec["green"]), int(rec["blue"])))
            for i in range(nf):
                v = rows[nv + i].split()
                faces.append(tuple(int(x) for x in v[1:4]))
        else:
            vf = "<" + "".join(TYPES[t] for _, t in props)
            size = struct.calcsize(vf)
            data = f.read(size * nv)
            for i in range(nv):
                rec = dict(zip(names, struct.unpack_from(vf, data, i * size)))
                verts.append((rec["x"], rec["y"], rec["z"]))
                if "red" in rec:
                    cols.append((rec["red"], rec["green"], rec["blue"]))
            for i in range(nf):
                (n,) = struct.unpack("<B", f.read(1))
                faces.append(struct.unpack("<%di" % n, f.read(4 * n))[:3])
    return verts, cols, faces


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    view = "front"
    if "--view" in sys.argv:
        view = sys.argv[sys.argv.index("--view") + 1]
    verts, cols, faces = read_ply(sys.argv[1])
    lo = [min(v[k] for v in verts) for k in range(3)]
    hi = [max(v[k] for v in verts) for k in range(3)]
    c = [(lo[k] + hi[k]) / 2 for k in range(3)]
    d = 1.6 * max(hi[k] - lo[k] for k in range(3)) + 0.5
    if "--center" in sys.argv:
        c = [float(x) for x in sys.argv[sys.argv.index("--center") + 1].split(",")]
    if "--distance" in sys.argv:
        d = float(sys.argv[sys.argv.index("--distance") + 1])
    # the H-Anim frame faces +Z, left +X
    pos, ori = {
        "front": ((c[0], c[1], c[2] + d), "0 1 0 0"),
        "back": ((c[0], c[1], c[2] - d), "0 1 0 3.14159"),
        "left": ((c[0] + d, c[1], c[2]), "0 1 0 1.5708"),
        "right": ((c[0] - d, c[1], c[2]), "0 1 0 -1.5708"),
    }[view]
    with open(sys.argv[2], "w") as o:
        o.write('<?xml version="1.0" encoding="UTF-8"?>\n<X3D profile="Interchange" version="3.3">'
                "<Scene>\n")
        o.write('<Background skyColor="1 1 1"/>\n')
        o.write('<Viewpoint position="%g %g %g" orientation="%s" fieldOfView="0.6"/>\n'
                % (pos[0], pos[1], pos[2], ori))
        o.write('<Shape><Appearance><Material diffuseColor="0.8 0.7 0.6"/></Appearance>\n')
        o.write('<IndexedFaceSet solid="false" creaseAngle="1" colorPerVertex="true" coordIndex="')
        o.write(" ".join("%d %d %d -1" % f for f in faces))
        o.write('">\n<Coordinate point="')
        o.write(" ".join("%.5f %.5f %.5f" % v for v in verts))
        o.write('"/>\n')
        if cols:
            o.write('<Color color="')
            o.write(" ".join("%.3f %.3f %.3f" % (r / 255, g / 255, b / 255) for r, g, b in cols))
            o.write('"/>\n')
        o.write("</IndexedFaceSet></Shape></Scene></X3D>\n")


if __name__ == "__main__":
    main()
