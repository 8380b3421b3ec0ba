#!/usr/bin/env python3
"""Evaluate (and optionally fit the offsets of) a joint-rule file on the shared bodies.

Usage: calibrate_rules.py RULES.tsv PREPARED_DIR SHARED_BODIES_DIR [--fit]

PREPARED_DIR/<body>/landmarks.tsv and prepared.ply are the landmarks in the H-Anim frame, as written by
pipelines/prepare.yaml (write.landmarks); the reference joints (scanner frame) are brought into
the same frame with the rigid transform that maps scan.lnd onto those landmarks (Horn's
quaternion method), i.e. the orient transform. With --fit, every row's lat/up/ant offsets are
replaced by the mean residual (reference - landmark combination) over the bodies, in units of
the row's scale, which is how the shipped joints_default.tsv was calibrated. Pure Python.
"""
import math, os, sys

def read_lnd(path):
    pts = {}
    for line in open(path, encoding='latin-1'):
        f = line.split()
        if len(f) >= 8 and f[0].isdigit():
            name = ' '.join(f[7:])
            xyz = [float(v) / 1000.0 for v in f[4:7]]
            if any(xyz):
                pts[name] = xyz
    return pts

def stature_of(ply_path):
    """Top of a binary little-endian PLY (float x y z first), as skeleton.landmarks measures it."""
    import struct
    d = open(ply_path, 'rb').read()
    h = d.index(b'end_header\n') + 11
    head = d[:h].decode('latin-1').split('\n')
    n = int([l for l in head if l.startswith('element vertex')][0].split()[2])
    start = head.index([l for l in head if l.startswith('element vertex')][0]) + 1
    props = []
    for l in head[start:]:
        if not l.startswith('property'):
            break
        props.append(l)
    size = sum({'float': 4, 'uchar': 1, 'double': 8}[p.split()[1]] for p in props)
    return max(struct.unpack_from('<3f', d, h + size * i)[1] for i in range(n))

def read_tsv(path):
    pts = {}
    for line in open(path):
        if line.startswith('#') or not line.strip():
            continue
        f = line.rstrip('\n').split('\t')
        try:
            pts[f[0]] = [float(v) for v in f[1:4]]
        except ValueError:
            pass
    return pts

def read_ref(path):
    j = {}
    for line in open(path):
        if line.startswith('#') or line.startswith('name\t'):
            continue
        f = line.rstrip('\n').split('\t')
        j[f[0]] = ([float(v) for v in f[1:4]], int(f[4]))
    return j

def horn(src, dst):
    n = len(src)
    cs = [sum(p[i] for p in src) / n for i in range(3)]
    cd = [sum(p[i] for p in dst) / n for i in range(3)]
    S = [[0.0] * 3 for _ in range(3)]
    for a, b in zip(src, dst):
        for i in range(3):
            for k in range(3):
                S[i][k] += (a[i] - cs[i]) * (b[k] - cd[k])
    (Sxx, Sxy, Sxz), (Syx, Syy, Syz), (Szx, Szy, Szz) = S
    N = [[Sxx + Syy + Szz, Syz - Szy, Szx - Sxz, Sxy - Syx],
         [Syz - Szy, Sxx - Syy - Szz, Sxy + Syx, Szx + Sxz],
         [Szx - Sxz, Sxy + Syx, -Sxx + Syy - Szz, Syz + Szy],
         [Sxy - Syx, Szx + Sxz, Syz + Szy, -Sxx - Syy + Szz]]
    shift = sum(abs(v) for r in N for v in r)
    for i in range(4):
        N[i][i] += shift
    q = [1.0, 0.3, 0.2, 0.1]
    for _ in range(2000):
        q2 = [sum(N[i][k] * q[k] for k in range(4)) for i in range(4)]
        l = math.sqrt(sum(v * v for v in q2))
        q = [v / l for v in q2]
    w, x, y, z = q
    R = [[w*w + x*x - y*y - z*z, 2*(x*y - w*z), 2*(x*z + w*y)],
         [2*(x*y + w*z), w*w - x*x + y*y - z*z, 2*(y*z - w*x)],
         [2*(x*z - w*y), 2*(y*z + w*x), w*w - x*x - y*y + z*z]]
    t = [cd[i] - sum(R[i][k] * cs[k] for k in range(3)) for i in range(3)]
    return lambda p: [sum(R[i][k] * p[k] for k in range(3)) + t[i] for i in range(3)]

def parse_rules(path):
    rows = []
    for ln, line in enumerate(open(path), 1):
        if line.startswith('#') or not line.strip():
            continue
        f = line.rstrip('\n').split('\t')
        if f[0] == 'joint':
            continue
        terms = []
        for t in f[1].split(' + '):
            t = t.strip()
            w, name = t.split(' ', 1)
            terms.append((float(w), name.strip()))
        rows.append({'line': ln, 'joint': f[0], 'terms': terms, 'scale': f[2].strip(),
                     'off': [float(f[3]), float(f[4]), float(f[5])], 'raw': f})
    return rows

def point(name, lm, joints):
    if name.startswith('@'):
        return joints.get(name[1:])
    return lm.get(name)

def scale_of(s, lm, joints, stature):
    if s == 'stature':
        return stature
    if '|' in s:
        a, b = [point(v.strip(), lm, joints) for v in s.split('|')]
        if a is None or b is None:
            return None
        return math.dist(a, b)
    return float(s)

def lat_sign(j):
    return -1.0 if j.startswith('r_') else 1.0

def evaluate(rows, lm, stature, skip=()):
    joints, used = {}, {}
    for r in rows:
        j = r['joint']
        if j in joints:
            continue
        pts = [point(n, lm, joints) for _, n in r['terms']]
        if any(p is None or n in skip for p, (_, n) in zip(pts, r['terms'])):
            continue
        s = scale_of(r['scale'], lm, joints, stature)
        if s is None:
            continue
        base = [sum(w * p[i] for (w, _), p in zip(r['terms'], pts)) for i in range(3)]
        joints[j] = [base[0] + lat_sign(j) * r['off'][0] * s, base[1] + r['off'][1] * s,
                     base[2] + r['off'][2] * s]
        used[j] = (r, base, s)
    return joints, used

def main():
    rules, prep, shared = sys.argv[1:4]
    fit = '--fit' in sys.argv
    rows = parse_rules(rules)
    bodies = []
    for b in sorted(os.listdir(shared)):
        lnd = read_lnd(os.path.join(shared, b, 'scan.lnd'))
        lm = read_tsv(os.path.join(prep, b, 'landmarks.tsv'))
        common = [n for n in lnd if n in lm]
        T = horn([lnd[n] for n in common], [lm[n] for n in common])
        ref = {k: (T(v), loa) for k, (v, loa) in read_ref(os.path.join(shared, b, 'reference_joints.tsv')).items()}
        stature = stature_of(os.path.join(prep, b, 'prepared.ply'))
        bodies.append((b, lm, ref, stature))
    if fit:
        # each row fitted on the bodies where it is applicable, forcing it (other rows first)
        for r in rows:
            res = []
            for b, lm, ref, st in bodies:
                if r['joint'] not in ref:
                    continue
                joints, _ = evaluate(rows, lm, st)
                pts = [point(n, lm, joints) for _, n in r['terms']]
                if any(p is None for p in pts):
                    continue
                s = scale_of(r['scale'], lm, joints, st)
                base = [sum(w * p[i] for (w, _), p in zip(r['terms'], pts)) for i in range(3)]
                d = [ref[r['joint']][0][i] - base[i] for i in range(3)]
                res.append([lat_sign(r['joint']) * d[0] / s, d[1] / s, d[2] / s])
            if res:
                r['off'] = [round(sum(v[i] for v in res) / len(res), 4) for i in range(3)]
        for r in rows:
            print('\t'.join([r['joint'], r['raw'][1], r['scale']] + ['%.4f' % v for v in r['off']]))
    allerr = []
    for b, lm, ref, st in bodies:
        joints, used = evaluate(rows, lm, st)
        errs = []
        for j, (p, loa) in ref.items():
            if loa <= (9 if "-2" in sys.argv else 1) and j in joints:
                e = math.dist(p, joints[j]) * 1000
                errs.append((e, j))
        allerr += errs
        worst = max(errs)
        print('%-24s mean %5.1f max %5.1f (%s) n=%d' % (b, sum(e for e, _ in errs) / len(errs), worst[0], worst[1], len(errs)))
        if '-v' in sys.argv:
            for e, j in errs:
                d = [joints[j][i] - ref[j][0][i] for i in range(3)]
                print('   %-26s %5.1f  d=(%6.1f %6.1f %6.1f)' % (j, e, d[0]*1000, d[1]*1000, d[2]*1000))
    print('ALL mean %.1f max %.1f' % (sum(e for e, _ in allerr) / len(allerr), max(allerr)[0]))

main()
