#!/usr/bin/env python3
"""ctest driver: a second real X3D client, view3dscene (Castle Game Engine, Debian package), renders
the paper pipeline's body.x3d under Xvfb to a PNG, once at rest and once animated.

  check_render.py HANIMKIT PIPELINES_DIR WORK_DIR

Checks that the rest picture shows a body (enough non-background pixels, tall enough), and that
at t=1 s of the animation (humanoid_root moved 1 m towards the camera, l_elbow bent, see
check_humanoid.ANIMATION) the body is drawn larger: view3dscene moves our skin with the joints.
Exit 0 pass, 1 fail, 77 skip (view3dscene or xvfb-run not installed)."""
import os
import shutil
import struct
import subprocess
import sys
import zlib

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import check_humanoid  # noqa: E402  (shares the export and the animation snippet)

SKIP = 77
WIDTH, HEIGHT = 480, 640


def read_png(path):
    """8-bit greyscale/RGB/RGBA non-interlaced PNG -> (width, height, channels, rows of bytes)."""
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError(f"{path}: not a PNG file")
    pos, idat, hdr = 8, b"", None
    while pos + 8 <= len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            hdr = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        elif kind == b"IEND":
            break
        pos += 12 + length
    if hdr is None:
        raise ValueError(f"{path}: no IHDR chunk")
    w, h, depth, ctype, _, _, interlace = hdr
    channels = {0: 1, 2: 3, 4: 2, 6: 4}.get(ctype)
    if depth != 8 or channels is None or interlace:
        raise ValueError(f"{path}: unsupported PNG (depth {depth}, colour type {ctype}, interlace {interlace})")
    raw = zlib.decompress(idat)
    stride = w * channels
    rows, prev = [], bytearray(stride)
    for y in range(h):
        f = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - channels] if i >= channels else 0
            b = prev[i]
            c = prev[i - channels] if i >= channels else 0
            if f == 1:
                line[i] = (line[i] + a) & 255
            elif f == 2:
                line[i] = (line[i] + b) & 255
            elif f == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
            elif f != 0:
                raise ValueError(f"{path}: bad PNG filter {f} in row {y}")
        rows.append(bytes(line))
        prev = line
    return w, h, channels, rows


def foreground(path):
    """Pixels that differ from the top-left (background) pixel: count and bounding box."""
    w, h, ch, rows = read_png(path)
    bg = rows[0][:3] if ch >= 3 else rows[0][:1]
    n, x0, y0, x1, y1 = 0, w, h, -1, -1
    for y, row in enumerate(rows):
        for x in range(w):
            px = row[x * ch:x * ch + len(bg)]
            if max(abs(px[i] - bg[i]) for i in range(len(bg))) > 24:
                n += 1
                x0, y0, x1, y1 = min(x0, x), min(y0, y), max(x1, x), max(y1, y)
    return {"width": w, "height": h, "pixels": n, "bbox": (x0, y0, x1, y1),
            "bbox_height": (y1 - y0 + 1) if n else 0}


def render(x3d, time, png, viewpoint=None):
    # --viewpoint only counts before the file name
    vp = ["--viewpoint", str(viewpoint)] if viewpoint is not None else []
    cmd = ["xvfb-run", "-a", "-s", "-screen 0 1024x768x24", "view3dscene"] + vp + [x3d,
           "--geometry", f"{WIDTH}x{HEIGHT}", "--screenshot", str(time), png]
    r = check_humanoid.run(cmd, timeout=300)
    if r.returncode != 0 or not os.path.isfile(png) or os.path.getsize(png) == 0:
        print(r.stdout[-3000:])
        print(r.stderr[-3000:])
        raise SystemExit(f"FAIL: view3dscene exited {r.returncode} without a picture {png}")


def main():
    if len(sys.argv) < 4:
        print(__doc__)
        return 2
    hanimkit, pipelines, work = sys.argv[1:4]
    for tool in ("view3dscene", "xvfb-run"):
        if shutil.which(tool) is None:
            check_humanoid.skip(f"{tool} is not installed (Debian packages view3dscene, xvfb, xauth)")
    body = check_humanoid.export_body(hanimkit, pipelines, work)
    with open(body, encoding="utf-8") as f:
        text = f.read()
    anim = os.path.join(work, "body_animated.x3d")
    with open(anim, "w", encoding="utf-8") as f:
        f.write(text.replace("</Scene>", check_humanoid.ANIMATION + "  </Scene>"))
    rest_png = os.path.join(work, "rest.png")
    anim_png = os.path.join(work, "animated_t1.png")
    render(body, 0, rest_png)
    render(anim, 1, anim_png)
    rest, moved = foreground(rest_png), foreground(anim_png)
    print(f"rest: {rest}\nanimated t=1: {moved}")
    c = check_humanoid.Checks()
    c.check((rest["width"], rest["height"]) == (WIDTH, HEIGHT), f"picture is {WIDTH}x{HEIGHT}")
    area = rest["width"] * rest["height"]
    c.check(rest["pixels"] > 0.01 * area, f"the body covers more than 1% of the picture ({rest['pixels']} of {area} pixels)")
    c.check(rest["bbox_height"] > 0.25 * rest["height"],
            f"the body is more than a quarter of the picture tall ({rest['bbox_height']} px)")
    c.check(rest["pixels"] < 0.6 * area, "the picture is not filled by one surface")
    c.check(moved["bbox_height"] > 1.1 * rest["bbox_height"],
            f"at t=1 s (1 m closer) the body is drawn taller ({moved['bbox_height']} px vs {rest['bbox_height']} px)")
    print(f"render: {c.passed} passed, {c.failed} failed")
    return 1 if c.failed else 0


if __name__ == "__main__":
    sys.exit(main())
