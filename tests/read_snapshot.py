#!/usr/bin/env python3
"""Reads one grainlab snapshot with meshio, an independent VTK reader, and compares it with the
engine's state that tests/output_test.cpp wrote as expected.json beside it.

    read_snapshot.py DIR NNNN      (exit status 0: every check held)
"""
import csv
import json
import sys

import meshio
import numpy as np

folder, index = sys.argv[1], sys.argv[2]
expected = json.load(open(f"{folder}/expected.json"))
failures = []


def check(what, ok):
    if not ok:
        failures.append(what)


def close(what, got, want, rtol, atol):
    got, want = np.asarray(got, dtype=float), np.asarray(want, dtype=float)
    ok = got.shape == want.shape and np.allclose(got, want, rtol=rtol, atol=atol)
    check(f"{what}: got {got.ravel()[:6]} want {want.ravel()[:6]}", ok)


# Particles: every value of every particle, found by its ID.
m = meshio.read(f"{folder}/particles_{index}.vtu")
d = m.point_data
want = {p["id"]: p for p in expected["particles"]}
check("particle count", len(m.points) == len(want))
check("one vertex cell per particle", sum(len(c.data) for c in m.cells) == len(want))
order = [want[int(i)] for i in d["id"].ravel()]
close("position", m.points, [p["pos"] for p in order], 0, 1e-15)
close("radius", d["radius"].ravel(), [p["radius"] for p in order], 0, 0)
f32 = dict(rtol=1e-6, atol=1e-12)  # vectors are stored as Float32
close("velocity", d["velocity"], [p["vel"] for p in order], **f32)
close("displacement", d["displacement"], [p["disp"] for p in order], **f32)
close("rotation", d["rotation"], [p["rotation"] for p in order], **f32)
close("contact force", d["contact_force"].ravel(), [p["force"] for p in order], **f32)

# Contacts: every touching pair plus the bonds holding pieces apart; the normal force is the
# force along the centre line, compression positive.
c = meshio.read(f"{folder}/contacts_{index}.vtu")
lines = np.concatenate([b.data for b in c.cells if b.type == "line"])
cd = {k: np.concatenate(v) for k, v in c.cell_data.items()}
check("contact count", len(lines) == expected["touching"] + expected["bonded_apart"])
check("intact bonds", int(np.sum(cd["bond"] == 3)) == expected["intact_bonds"])
n = c.points[lines[:, 1]] - c.points[lines[:, 0]]
n /= np.linalg.norm(n, axis=1)[:, None]
close("normal force", cd["normal_force"].ravel(), np.sum(cd["force"] * n, axis=1), 1e-5, 1e-9)
shear = np.linalg.norm(cd["force"] - cd["normal_force"] * n, axis=1)
close("shear force", cd["shear_force"].ravel(), shear, 1e-4, 1e-6)
check("coordination counts both pieces",
      int(np.sum(d["coordination"])) == 2 * len(lines))
# The contact geometry from the pieces alone: the unit normal along the centre line, the overlap
# R1 + R2 − |x2 − x1|, the contact point in the middle of the overlap.
radius = d["radius"].ravel()  # the contacts' points are the particles', in the same order
dist = np.linalg.norm(c.points[lines[:, 1]] - c.points[lines[:, 0]], axis=1)
overlap = radius[lines[:, 0]] + radius[lines[:, 1]] - dist
close("contact normal", cd["normal"], n, **f32)
close("overlap", cd["overlap"].ravel(), overlap, 1e-5, 1e-12)
close("contact point", cd["contact_point"],
      c.points[lines[:, 0]] + (radius[lines[:, 0]] - 0.5 * overlap)[:, None] * n, 0, 1e-12)
# Sliding: unbonded, compressed and at the Coulomb limit (friction 0.5), within the forces'
# Float32 round-off.
mu, fn, fs = 0.5, cd["normal_force"].ravel(), cd["shear_force"].ravel()
slides = cd["sliding"].ravel() == 1
free = (cd["bond"].ravel() != 3) & (fn > 0)
check("sliding only where unbonded and compressed", not np.any(slides & ~free))
check("sliding at the Coulomb limit", np.all(fs[slides] >= (1 - 1e-4) * mu * fn[slides]))
check("not sliding below it", np.all(fs[free & ~slides] <= (1 + 1e-4) * mu * fn[free & ~slides]))

# Walls: the cells of each wall carry its normal stress.
w = meshio.read(f"{folder}/walls_{index}.vtu")
wall = np.concatenate(w.cell_data["wall"]).ravel()
stress = np.concatenate(w.cell_data["normal_stress"]).ravel()
check("cells per wall", np.bincount(wall).tolist() == expected["wall_cells"])
close("wall stress", [stress[wall == k][0] for k in range(len(expected["walls"]))],
      expected["walls"], 1e-15, 0)
check("some wall is loaded", max(expected["walls"]) > 0)
# walls.csv names each index of the walls' cells.
with open(f"{folder}/walls.csv", newline="") as f:
    rows = list(csv.DictReader(f))
check(f"walls.csv: {rows}", [int(r["wall"]) for r in rows] == list(range(len(expected["walls"])))
      and [r["name"] for r in rows] == expected["wall_names"])

# Cracks: where and how each bond failed.
k = meshio.read(f"{folder}/cracks_{index}.vtu")
close("crack positions", k.points, [x["pos"] for x in expected["cracks"]], 0, 1e-15)
close("crack modes", k.point_data["tensile"].ravel(),
      [x["tensile"] for x in expected["cracks"]], 0, 0)

for f in failures:
    print("FAILED:", f)
print(f"read_snapshot: {len(failures)} failure(s); {len(m.points)} particles, {len(lines)} "
      f"contacts ({int(np.sum(slides))} sliding), {len(k.points)} cracks")
sys.exit(1 if failures else 0)
