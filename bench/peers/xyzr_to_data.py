#!/usr/bin/env python3
"""Writes a LAMMPS/LIGGGHTS data file (atom_style sphere/granular) from an x y z r packing.

usage: xyzr_to_data.py PACKING.xyzr[.gz] OUT.data
The box of the packing's '# ... box x0 x1 y0 y1 z0 z1' comment is kept (its top raised, if needed,
to 1 % above the highest sphere), so that the codes' domain decomposition splits the packing itself.
"""
import gzip
import re
import sys

src, dst = sys.argv[1], sys.argv[2]
opener = gzip.open if src.endswith(".gz") else open
spheres, box = [], None
with opener(src, "rt") as f:
    for line in f:
        if line.startswith("#"):
            m = re.search(r"box\s+([^\s;]+)\s+([^\s;]+)\s+([^\s;]+)\s+([^\s;]+)\s+([^\s;]+)\s+([^\s;]+)", line)
            if m and box is None:
                box = [float(v) for v in m.groups()]
            continue
        if line.strip():
            spheres.append([float(v) for v in line.split()[:4]])
zmax = max(s[2] + s[3] for s in spheres)
box[5] = max(box[5], 1.01 * zmax)
with open(dst, "w") as out:
    out.write(f"grainlab dense packing, {len(spheres)} spheres\n\n{len(spheres)} atoms\n1 atom types\n\n")
    out.write(f"{box[0]} {box[1]} xlo xhi\n{box[2]} {box[3]} ylo yhi\n{box[4]} {box[5]} zlo zhi\n\nAtoms\n\n")
    for k, (x, y, z, r) in enumerate(spheres, 1):
        out.write(f"{k} 1 {2.0 * r:.12e} 2650 {x:.12e} {y:.12e} {z:.12e}\n")
