#!/usr/bin/env python3
"""Writes plate_with_hole.csv, the particles of plate_with_hole.yaml: a plate 20 x 10 x 1 mm
(x, y, z) with a central hole of radius 2.5 mm, on a cubic lattice of spacing 0.5 mm (cell
centres), in metres. Regenerate: python3 cases/stability/make_plate_with_hole.py"""
import os

SPACING = 0.5e-3
LX, LY, LZ = 20e-3, 10e-3, 1e-3
RADIUS = 2.5e-3


def main():
    nx, ny, nz = (round(L / SPACING) for L in (LX, LY, LZ))
    cx, cy = 0.5 * LX, 0.5 * LY
    rows = []
    for i in range(nx):
        for j in range(ny):
            for k in range(nz):
                x, y, z = ((n + 0.5) * SPACING for n in (i, j, k))
                if (x - cx) ** 2 + (y - cy) ** 2 >= RADIUS ** 2:
                    rows.append(f"{x:.6e},{y:.6e},{z:.6e}")
    out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "plate_with_hole.csv")
    with open(out, "w") as f:
        f.write("# plate 20 x 10 x 1 mm with a hole of radius 2.5 mm, spacing 0.5 mm; metres\n")
        f.write("x,y,z\n")
        f.write("\n".join(rows) + "\n")
    print(f"{out}: {len(rows)} particles")


if __name__ == "__main__":
    main()
