#!/usr/bin/env python3
"""Compares two PNGs by their decoded pixels, not their bytes (LightLab's PNGs carry their settings, so
two files of the same picture differ wherever the settings do).
usage: pixels.py same A B              exit 0 when every channel of every pixel is equal
       pixels.py differ A B [BEYOND]  exit 0 when the pictures have the same size and some pixel's
                                      channel differs by more than BEYOND/255 (default 0)"""
import sys

import png

mode, a_path, b_path = sys.argv[1:4]
beyond = int(sys.argv[4]) if len(sys.argv) > 4 else 0
a, b = png.read(a_path), png.read(b_path)
if a[:3] != b[:3]:
    print("%s is %dx%d x%d, %s %dx%d x%d" % (a_path, *a[:3], b_path, *b[:3]))
    sys.exit(1)
changed = sum(1 for ra, rb in zip(a.rows, b.rows) for i in range(0, len(ra), a.channels)
              if max(abs(p - q) for p, q in zip(ra[i:i + a.channels], rb[i:i + a.channels])) > beyond)
print("%d of %d pixels differ by more than %d/255 between %s and %s"
      % (changed, a.width * a.height, beyond, a_path, b_path))
sys.exit(0 if (changed == 0) == (mode == "same") else 1)
