#!/usr/bin/env python3
"""ctest driver: the VRML97 body with `skin: segments` animates in view3dscene, which has no
H-Anim skinning (the seamless skin stays in the rest pose there).

  check_vrml_segments.py HANIMKIT PIPELINES_DIR WORK_DIR

Runs pipelines/paper-motion.yaml (synthetic body, CMU 01_01, viewing aids off so every drawn
pixel is skin) twice: export.vrml skin: segments (the default) and skin: seamless. Checks
  - the segments file carries every triangle of the seamless skin exactly once (the Segments'
    coordIndex lists add up to the skin's), so at rest nothing is missing;
  - at rest (t = 0) view3dscene draws the segments body like the seamless one (the same
    silhouette within 1 % of its pixels: the seams are closed);
  - at t = 1.5 s the segments body's skin pixels differ from t = 0 (more than 10 % of them),
    while the seamless skin, which view3dscene does not deform, is where it was at t = 0
    (printed for the record, not asserted: a browser that learns skinning would change it).
Exit 0 pass, 1 fail, 77 skip (view3dscene, xvfb-run or the CMU BVH missing)."""
import os
import re
import shutil
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import check_humanoid  # noqa: E402
import check_render  # noqa: E402

BVH = "/usr/share/assimp/models/BVH/01_01.bvh"
WIDTH, HEIGHT = check_render.WIDTH, check_render.HEIGHT


def export(hanimkit, pipelines, out, skin):
    env = dict(os.environ, HANIMKIT_PLUGIN_PATH="")
    r = check_humanoid.run([hanimkit, "-q", "run", os.path.join(pipelines, "paper-motion.yaml"),
                            "-i", f"motion={BVH}", "-o", out, "--set", "export.vrml.aids=false",
                            "--set", f"export.vrml.skin={skin}"], env=env, timeout=900)
    if r.returncode != 0:
        print(r.stderr[-3000:])
        raise SystemExit(f"FAIL: hanimkit run (skin {skin}) exited {r.returncode}")
    return os.path.join(out, "body.wrl")


def render(wrl, t, png):
    # the first viewpoint (Front, fixed) so the root's walk shows in the picture
    check_render.render(wrl, t, png, viewpoint=0)
    return check_render.read_png(png)


def mask(img):
    w, h, ch, rows = img
    bg = rows[0][:3]
    return {(x, y) for y, row in enumerate(rows) for x in range(w)
            if max(abs(row[x * ch + i] - bg[i]) for i in range(3)) > 24}


def changed(a, b):
    """Pixels of either picture's body whose colour differs by more than 24 in a channel."""
    wa, ha, ca, ra = a
    _, _, cb, rb = b
    fg = mask(a) | mask(b)
    return fg, {(x, y) for (x, y) in fg
                if max(abs(ra[y][x * ca + i] - rb[y][x * cb + i]) for i in range(3)) > 24}


def triangles(text):
    return sum(len(re.findall(r"-1", m)) for m in re.findall(r"coordIndex \[(.*?)\]", text, re.S))


def main():
    if len(sys.argv) < 4:
        print(__doc__)
        return 2
    hanimkit, pipelines, work = sys.argv[1:4]
    for tool in ("view3dscene", "xvfb-run"):
        if shutil.which(tool) is None:
            check_humanoid.skip(f"{tool} is not installed (Debian packages view3dscene, xvfb, xauth)")
    if not os.path.isfile(BVH):
        check_humanoid.skip(f"no {BVH} (apt-get install assimp-testmodels)")
    if os.path.isdir(work):
        shutil.rmtree(work)
    os.makedirs(work)
    seg = export(hanimkit, pipelines, os.path.join(work, "segments"), "segments")
    sml = export(hanimkit, pipelines, os.path.join(work, "seamless"), "seamless")
    c = check_humanoid.Checks()
    with open(seg) as f:
        seg_text = f.read()
    with open(sml) as f:
        sml_text = f.read()
    ts, tm = triangles(seg_text), triangles(sml_text)
    c.check(ts == tm and tm > 0, f"the Segments carry {ts} triangles, the seamless skin {tm}")
    c.check(not re.search(r"\n\s*skinCoordWeight \[", seg_text) and "skinCoord DEF" not in seg_text
            and re.search(r"\n\s*skinCoordWeight \[", sml_text) is not None,
            "the segments file has no skinCoord/skinCoordWeight (nothing for a browser to deform twice)")
    s0 = render(seg, 0, os.path.join(work, "segments_t0.png"))
    s1 = render(seg, 1.5, os.path.join(work, "segments_t1.5.png"))
    m0 = render(sml, 0, os.path.join(work, "seamless_t0.png"))
    m1 = render(sml, 1.5, os.path.join(work, "seamless_t1.5.png"))
    fg, diff = changed(s0, m0)
    c.check(len(mask(s0)) > 0.01 * WIDTH * HEIGHT,
            f"the body covers more than 1 % of the picture ({len(mask(s0))} pixels)")
    sil = mask(s0) ^ mask(m0)
    c.check(len(sil) <= 0.01 * len(fg),
            f"at rest the segments body has the seamless silhouette ({len(sil)} of {len(fg)} pixels differ)")
    fg, diff = changed(s0, s1)
    c.check(len(diff) > 0.10 * len(fg),
            f"segments: {len(diff)} of {len(fg)} skin pixels differ between t = 0 and t = 1.5 s")
    fg, diff = changed(m0, m1)
    print(f"(seamless: {len(diff)} of {len(fg)} skin pixels differ between t = 0 and 1.5 s; "
          "view3dscene draws that skin in the rest pose)")
    print(f"vrml segments: {c.passed} passed, {c.failed} failed")
    return 1 if c.failed else 0


if __name__ == "__main__":
    sys.exit(main())
