#!/usr/bin/env python3
"""An independent PNG reader (struct + zlib, none of libpng) and the pixel statistics the
render tests assert on. Usage: png_stats.py FILE.png

Prints `key value...` lines:
  size W H                       from IHDR (8-bit RGB required, CRCs checked, filters undone)
  background R G B               the top-left pixel
  views N                        column bands holding non-background pixels, split by
                                 background gaps of 4 columns or more
  view I X0 X1 Y0 Y1             bounding box of band I's non-background pixels (inclusive, y
                                 from the top)
  class I NAME COUNT MEANX MEANY pixels of band I classed NAME (red, blue, green, yellow, hot,
                                 cold), mean position (-1 -1 when none)
  hues I N                       distinct 30-degree hue bins among band I's saturated pixels
                                 (each bin with at least 200 pixels)
  profile I TOPX BOTTOMX         mean x of band I's non-background pixels in the top and in the
                                 bottom eighth of its box (a leaning body has them apart)
"""
import struct
import sys
import zlib


def read_png(path):
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise SystemExit("%s: not a PNG (bad signature)" % path)
    pos, idat, ihdr, seen_end = 8, [], None, False
    while pos < len(data):
        if pos + 8 > len(data):
            raise SystemExit("%s: truncated chunk header at byte %d" % (path, pos))
        length, ctype = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        crc = struct.unpack(">I", data[pos + 8 + length:pos + 12 + length])[0]
        if zlib.crc32(ctype + body) & 0xFFFFFFFF != crc:
            raise SystemExit("%s: bad CRC in chunk %r" % (path, ctype))
        if ctype == b"IHDR":
            ihdr = struct.unpack(">IIBBBBB", body)
        elif ctype == b"IDAT":
            idat.append(body)
        elif ctype == b"IEND":
            seen_end = True
            break
        pos += 12 + length
    if not ihdr or not idat or not seen_end:
        raise SystemExit("%s: missing IHDR, IDAT or IEND" % path)
    w, h, depth, ctype, comp, filt, interlace = ihdr
    if (depth, ctype, comp, filt, interlace) != (8, 2, 0, 0, 0):
        raise SystemExit("%s: expected 8-bit RGB, not interlaced; got %r" % (path, ihdr))
    raw = zlib.decompress(b"".join(idat))
    stride = 3 * w
    if len(raw) != h * (stride + 1):
        raise SystemExit("%s: %d bytes of image data, expected %d" % (path, len(raw),
                                                                      h * (stride + 1)))
    rows, prev = [], bytearray(stride)
    for y in range(h):
        f = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        if f == 1:
            for i in range(3, stride):
                line[i] = (line[i] + line[i - 3]) & 255
        elif f == 2:
            line = bytearray((a + b) & 255 for a, b in zip(line, prev))
        elif f == 3:
            for i in range(stride):
                left = line[i - 3] if i >= 3 else 0
                line[i] = (line[i] + ((left + prev[i]) >> 1)) & 255
        elif f == 4:
            for i in range(stride):
                a = line[i - 3] if i >= 3 else 0
                b = prev[i]
                c = prev[i - 3] if i >= 3 else 0
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                pr = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
                line[i] = (line[i] + pr) & 255
        elif f != 0:
            raise SystemExit("%s: row %d has unknown filter %d" % (path, y, f))
        rows.append(bytes(line))
        prev = line
    return w, h, rows


def classify(r, g, b):
    out = []
    if r >= 70 and g < 0.35 * r and b < 0.35 * r:
        out.append("red")
    if b >= 70 and r < 0.35 * b and g < 0.5 * b:
        out.append("blue")
    if g >= 70 and r < 0.4 * g and b < 0.6 * g:
        out.append("green")
    if r > 200 and g > 150 and b < 110:
        out.append("yellow")
    if r > 150 and g < 0.6 * r and b < 0.35 * r:
        out.append("hot")
    if b > 120 and r < 0.3 * b and g < 0.8 * b:
        out.append("cold")
    return out


def hue_bin(r, g, b):
    mx, mn = max(r, g, b), min(r, g, b)
    if mx < 60 or mx - mn < 0.35 * mx:
        return None
    d = float(mx - mn)
    if mx == r:
        h = ((g - b) / d) % 6
    elif mx == g:
        h = (b - r) / d + 2
    else:
        h = (r - g) / d + 4
    return int(h * 60) // 30


def main():
    w, h, rows = read_png(sys.argv[1])
    print("size", w, h)
    bg = rows[0][0:3]
    print("background", *bg)
    col_has = [False] * w
    for row in rows:
        for x in range(w):
            if row[3 * x:3 * x + 3] != bg:
                col_has[x] = True
    bands, x = [], 0
    while x < w:
        if not col_has[x]:
            x += 1
            continue
        x0 = x
        last = x
        while x < w:
            if col_has[x]:
                last = x
            elif x - last >= 4:
                break
            x += 1
        bands.append([x0, last])
    print("views", len(bands))
    names = ["red", "blue", "green", "yellow", "hot", "cold"]
    for i, (x0, x1) in enumerate(bands):
        y0, y1 = h, -1
        acc = {n: [0, 0, 0] for n in names}
        hues = {}
        for y, row in enumerate(rows):
            for x in range(x0, x1 + 1):
                px = row[3 * x:3 * x + 3]
                if px == bg:
                    continue
                y0, y1 = min(y0, y), max(y1, y)
                r, g, b = px
                for n in classify(r, g, b):
                    a = acc[n]
                    a[0] += 1
                    a[1] += x
                    a[2] += y
                hb = hue_bin(r, g, b)
                if hb is not None:
                    hues[hb] = hues.get(hb, 0) + 1
        print("view", i, x0, x1, y0, y1)
        for n in names:
            c, sx, sy = acc[n]
            if c:
                print("class", i, n, c, "%.1f" % (sx / c), "%.1f" % (sy / c))
            else:
                print("class", i, n, 0, -1, -1)
        print("hues", i, sum(1 for v in hues.values() if v >= 200))
        eighth = max(1, (y1 - y0 + 1) // 8)
        ends = []
        for ya, yb in ((y0, y0 + eighth), (y1 + 1 - eighth, y1 + 1)):
            n = sx = 0
            for y in range(ya, yb):
                row = rows[y]
                for x in range(x0, x1 + 1):
                    if row[3 * x:3 * x + 3] != bg:
                        n += 1
                        sx += x
            ends.append(sx / n if n else -1)
        print("profile", i, "%.1f" % ends[0], "%.1f" % ends[1])


if __name__ == "__main__":
    main()
