#!/usr/bin/env python3
"""Renders each SVG to PNG with rsvg-convert and checks the picture: a PNG of
the SVG's own width and height, and not blank (a white canvas of that size
compresses to a few hundred bytes; a figure with marks, labels and lines
takes kilobytes). Exit 1 naming the first figure that fails.

    svg_renders.py OUT_DIR FILE.svg...
"""
import os
import re
import struct
import subprocess
import sys


def main():
    out, figures = sys.argv[1], sys.argv[2:]
    os.makedirs(out, exist_ok=True)
    for svg in figures:
        head = open(svg, encoding="utf-8").read(2000)
        size = re.search(r'<svg[^>]* width="(\d+)" height="(\d+)"', head)
        if not size:
            sys.exit("%s: no width and height on <svg>" % svg)
        png = os.path.join(out, os.path.basename(svg)[:-4] + ".png")
        done = subprocess.run(["rsvg-convert", "-o", png, svg], capture_output=True, text=True)
        if done.returncode != 0 or done.stderr.strip():
            sys.exit("%s: rsvg-convert: %s" % (svg, done.stderr.strip() or "exit %d" % done.returncode))
        data = open(png, "rb").read()
        if data[:8] != b"\x89PNG\r\n\x1a\n" or data[12:16] != b"IHDR":
            sys.exit("%s: %s is not a PNG" % (svg, png))
        w, h = struct.unpack(">II", data[16:24])
        if (w, h) != (int(size.group(1)), int(size.group(2))):
            sys.exit("%s: rendered %dx%d, the SVG says %sx%s" % (svg, w, h, size.group(1), size.group(2)))
        if len(data) < 4000:
            sys.exit("%s: the render is blank (%d bytes)" % (svg, len(data)))
        print("%s: %dx%d, %d bytes" % (png, w, h, len(data)))


if __name__ == "__main__":
    main()
