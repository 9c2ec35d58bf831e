#!/usr/bin/python3
"""A tangent-ogive projectile as a closed binary STL mesh (docs/IMPACT.md, "An STL
projectile"): a cylinder of diameter D and shank length L behind an ogive nose of
calibre-radius-head psi, its axis along +y with the tail at y = 0 and the tip at y = l + L,
in millimetres (use scale = 0.001). The defaults are examples/impact/quick_shot.toml's
projectile (Hanchak's: 25.4 mm, 101.6 mm, psi = 3), which examples/impact/ogive.stl holds.

The nose's rings lie at equal steps of the arc's angle (finer where it curves toward the
tip), every vertex on the true surface; a single vertex at the tip and one at the tail's
centre close the ends. Each triangle winds counter-clockwise seen from outside.

Usage: /usr/bin/python3 scripts/ogive_stl.py OUT.stl [--diameter 25.4] [--shank 101.6]
       [--crh 3] [--facets 48] [--rings 16]"""
import argparse
import math
import struct


def ogive_mesh(diameter, shank, crh, facets, rings):
    a = 0.5 * diameter
    s = 2 * a * crh  # the arc's radius
    nose = a * math.sqrt(4 * crh - 1)  # its length
    tip_angle = math.asin(nose / s)
    # the meridian from the shoulder (k = 0) to just short of the tip: (y, rho)
    meridian = []
    for k in range(rings):
        phi = tip_angle * k / rings
        u = nose - s * math.sin(phi)  # back from the tip
        meridian.append((nose + shank - u, -(s - a) + s * math.cos(phi)))
    vertices = [(0.0, 0.0, 0.0), (0.0, nose + shank, 0.0)]  # the tail's centre, the tip

    def ring_vertex(y, rho, j):
        t = 2 * math.pi * j / facets
        return (rho * math.cos(t), y, rho * math.sin(t))

    # ring 0: the tail's rim, then the meridian's rings
    rings_at = [(0.0, a)] + meridian
    for y, rho in rings_at:
        for j in range(facets):
            vertices.append(ring_vertex(y, rho, j))

    def vid(i, j):
        return 2 + i * facets + j % facets

    triangles = []
    # the tail: a fan about its centre, facing -y
    for j in range(facets):
        triangles.append((0, vid(0, j), vid(0, j + 1)))
    # the bands between rings, outward
    for i in range(len(rings_at) - 1):
        for j in range(facets):
            triangles.append((vid(i, j), vid(i + 1, j), vid(i + 1, j + 1)))
            triangles.append((vid(i, j), vid(i + 1, j + 1), vid(i, j + 1)))
    # the tip: a fan about the tip vertex
    last = len(rings_at) - 1
    for j in range(facets):
        triangles.append((1, vid(last, j + 1), vid(last, j)))
    return vertices, triangles


def signed_volume(vertices, triangles):
    total = 0.0
    for i, j, k in triangles:
        (ax, ay, az), (bx, by, bz), (cx, cy, cz) = vertices[i], vertices[j], vertices[k]
        total += (ax * (by * cz - bz * cy) - ay * (bx * cz - bz * cx) + az * (bx * cy - by * cx)) / 6
    return total


def write_binary_stl(path, vertices, triangles):
    with open(path, "wb") as f:
        f.write(b"demcrete ogive projectile".ljust(80, b"\0"))
        f.write(struct.pack("<I", len(triangles)))
        for tri in triangles:
            p = [vertices[i] for i in tri]
            e1 = [p[1][d] - p[0][d] for d in range(3)]
            e2 = [p[2][d] - p[0][d] for d in range(3)]
            n = [e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                 e1[0] * e2[1] - e1[1] * e2[0]]
            length = math.sqrt(sum(c * c for c in n)) or 1.0
            f.write(struct.pack("<3f", *(c / length for c in n)))
            for v in p:
                f.write(struct.pack("<3f", *v))
            f.write(b"\0\0")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out")
    parser.add_argument("--diameter", type=float, default=25.4)
    parser.add_argument("--shank", type=float, default=101.6)
    parser.add_argument("--crh", type=float, default=3.0)
    parser.add_argument("--facets", type=int, default=48)
    parser.add_argument("--rings", type=int, default=16)
    args = parser.parse_args()
    if args.crh < 0.5 or args.facets < 3 or args.rings < 1:
        raise SystemExit("ogive_stl.py: allowed: --crh >= 0.5, --facets >= 3, --rings >= 1")
    vertices, triangles = ogive_mesh(args.diameter, args.shank, args.crh, args.facets, args.rings)
    volume = signed_volume(vertices, triangles)
    if volume <= 0:
        raise SystemExit(f"ogive_stl.py: the mesh winds inward (volume {volume})")
    write_binary_stl(args.out, vertices, triangles)
    print(f"{args.out}: {len(triangles)} triangles, {len(vertices)} vertices, "
          f"volume {volume:.1f} mm^3")


if __name__ == "__main__":
    main()
