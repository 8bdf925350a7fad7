#!/usr/bin/env python3
"""Compares two PNGs: exits 1 unless they have the same size and at most MAX_PERCENT of their
pixels differ (by more than TOLERANCE in any channel). Prints the sizes and the share that differs.

usage: png_diff.py A.png B.png [MAX_PERCENT=1] [TOLERANCE=0]
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from png_stats import read_png  # noqa: E402


def main():
    a, b = sys.argv[1], sys.argv[2]
    max_percent = float(sys.argv[3]) if len(sys.argv) > 3 else 1.0
    tolerance = int(sys.argv[4]) if len(sys.argv) > 4 else 0
    wa, ha, ca, ra = read_png(a)
    wb, hb, cb, rb = read_png(b)
    if (wa, ha) != (wb, hb):
        print(f"{a} is {wa}x{ha} but {b} is {wb}x{hb}")
        return 1
    differ = 0
    for y in range(ha):
        la, lb = ra[y], rb[y]
        for x in range(wa):
            pa, pb = la[x * ca:x * ca + 3], lb[x * cb:x * cb + 3]
            if pa != pb and max(abs(pa[i] - pb[i]) for i in range(3)) > tolerance:
                differ += 1
    share = 100.0 * differ / (wa * ha)
    print(f"{wa}x{ha}: {differ} pixels ({share:.3f}%) differ by more than {tolerance}")
    return 0 if share <= max_percent else 1


if __name__ == "__main__":
    sys.exit(main())
