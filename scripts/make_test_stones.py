#!/usr/bin/env python3
"""Makes the test stones in examples/stones/: closed triangulated surfaces (ASCII STL, mm) of our
own, for clump templates. No scanned data: each stone is a subdivided icosahedron whose vertices
are moved along their directions from the centre, so the surface stays closed and never crosses
itself (a star-shaped radial function r(direction)).

  rounded   an ellipsoid with a few smooth bumps (low-order waves over the sphere)
  angular   the same ellipsoid cut by random planes: r = the nearest plane along the direction,
            which leaves flat faces and sharp edges like a crushed stone
  flaky     a flat, elongated angular stone (axes 1 : 0.7 : 0.4)

Usage: python3 scripts/make_test_stones.py [folder]   (default examples/stones; deterministic)
"""
import math
import os
import random
import sys


def icosphere(levels):
    g = (1 + 5 ** 0.5) / 2
    v = [(-1, g, 0), (1, g, 0), (-1, -g, 0), (1, -g, 0), (0, -1, g), (0, 1, g),
         (0, -1, -g), (0, 1, -g), (g, 0, -1), (g, 0, 1), (-g, 0, -1), (-g, 0, 1)]
    f = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4),
         (11, 10, 2), (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8),
         (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    v = [normalise(p) for p in v]
    for _ in range(levels):
        mid = {}

        def middle(a, b):
            key = (min(a, b), max(a, b))
            if key not in mid:
                v.append(normalise(tuple((x + y) / 2 for x, y in zip(v[a], v[b]))))
                mid[key] = len(v) - 1
            return mid[key]

        nf = []
        for a, b, c in f:
            ab, bc, ca = middle(a, b), middle(b, c), middle(c, a)
            nf += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        f = nf
    return v, f


def normalise(p):
    n = math.sqrt(sum(x * x for x in p))
    return tuple(x / n for x in p)


def ellipsoid_radius(d, axes):
    # distance from the centre to the ellipsoid surface along unit direction d
    return 1.0 / math.sqrt(sum((x / a) ** 2 for x, a in zip(d, axes)))


def rounded(d, axes, rng_waves):
    r = ellipsoid_radius(d, axes)
    for (k, amp, phase) in rng_waves:
        r *= 1.0 + amp * math.cos(sum(a * b for a, b in zip(k, d)) + phase)
    return r


def angular(d, axes, planes):
    r = ellipsoid_radius(d, axes) * 1.15
    for n, h in planes:  # plane n·x = h cuts the ray x = t d at t = h / (n·d)
        c = sum(a * b for a, b in zip(n, d))
        if c > 1e-9:
            r = min(r, h / c)
    return r


def random_unit(rng):
    while True:
        p = tuple(rng.uniform(-1, 1) for _ in range(3))
        n = math.sqrt(sum(x * x for x in p))
        if 0.1 < n <= 1:
            return tuple(x / n for x in p)


def write_stl(path, name, verts, faces):
    tmp = path + ".tmp"
    with open(tmp, "w") as out:
        out.write(f"solid {name}\n")
        for a, b, c in faces:
            pa, pb, pc = verts[a], verts[b], verts[c]
            u = [pb[i] - pa[i] for i in range(3)]
            w = [pc[i] - pa[i] for i in range(3)]
            n = normalise((u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]))
            out.write(f"facet normal {n[0]:.6f} {n[1]:.6f} {n[2]:.6f}\n outer loop\n")
            for p in (pa, pb, pc):
                out.write(f"  vertex {p[0]:.5f} {p[1]:.5f} {p[2]:.5f}\n")
            out.write(" endloop\nendfacet\n")
        out.write(f"endsolid {name}\n")
    os.replace(tmp, path)


def stone(name, size_mm, axes, kind, seed, folder):
    rng = random.Random(seed)
    dirs, faces = icosphere(3)
    if kind == "rounded":
        waves = [(tuple(3 * x for x in random_unit(rng)), rng.uniform(0.03, 0.07), rng.uniform(0, 6.3))
                 for _ in range(4)]
        radius = [rounded(d, axes, waves) for d in dirs]
    else:
        planes = []
        for _ in range(14):
            n = random_unit(rng)
            planes.append((n, ellipsoid_radius(n, axes) * rng.uniform(0.8, 0.95)))
        radius = [angular(d, axes, planes) for d in dirs]
    scale = 0.5 * size_mm
    verts = [tuple(scale * r * x for x in d) for d, r in zip(dirs, radius)]
    write_stl(os.path.join(folder, name + ".stl"), name, verts, faces)


def main():
    folder = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "examples", "stones")
    os.makedirs(folder, exist_ok=True)
    stone("rounded", 10.0, (1.0, 0.85, 0.7), "rounded", 1, folder)
    stone("angular", 10.0, (1.0, 0.9, 0.75), "angular", 2, folder)
    stone("flaky", 10.0, (1.0, 0.7, 0.4), "angular", 3, folder)


if __name__ == "__main__":
    main()
