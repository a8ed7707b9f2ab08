#!/usr/bin/env python3
"""Writes the grousered wheel's collision mesh as a binary STL (urdf/meshes/grousered_wheel.stl).

A rim of radius R_RIM with N straight grousers across its width, each G_HEIGHT high and G_THICK
thick, so the grouser tips are at R_RIM + G_HEIGHT (= the smooth wheel's 0.16 m: both wheels have
the same outer radius and width). The profile (in the wheel's x-z plane) is star-shaped about the
axle, so it is extruded along y and each end cap is a fan from the axle: a closed, outward-facing
surface. Units are metres; the axle is the y axis, as the URDF's collision frame expects after its
rotation.

    /usr/bin/python3 tools/make_grousered_wheel.py [--out FILE] [--grousers N] [--height H]
"""
import argparse
import math
import struct


def profile(r_rim, n, height, thick, arc_points):
    """Closed outline, counter-clockwise seen from +y... as (x, z) points."""
    pts = []
    half = 0.5 * thick / r_rim  # half the grouser's angular width at the rim
    for k in range(n):
        a0 = 2.0 * math.pi * k / n
        a1 = 2.0 * math.pi * (k + 1) / n
        # grouser k: up its leading face, across the tip, down its trailing face
        for r, a in ((r_rim, a0 - half), (r_rim + height, a0 - half * r_rim / (r_rim + height)),
                     (r_rim + height, a0 + half * r_rim / (r_rim + height)), (r_rim, a0 + half)):
            pts.append((r * math.cos(a), r * math.sin(a)))
        # the rim between grouser k and k + 1
        for j in range(1, arc_points):
            a = a0 + half + (a1 - a0 - 2.0 * half) * j / arc_points
            pts.append((r_rim * math.cos(a), r_rim * math.sin(a)))
    return pts


def triangles(pts, width, segments):
    """The profile extruded across the width in `segments` strips (so that the tread has vertices
    across it: the hard terrain touches a mesh wheel through probes at its vertices), capped at both
    ends by fans from the axle."""
    ys = [-0.5 * width + width * k / segments for k in range(segments + 1)]
    y0, y1 = ys[0], ys[-1]
    tris = []
    m = len(pts)
    for i in range(m):
        (xa, za), (xb, zb) = pts[i], pts[(i + 1) % m]
        for ya, yb in zip(ys[:-1], ys[1:]):
            a0, b0, a1, b1 = (xa, ya, za), (xb, ya, zb), (xa, yb, za), (xb, yb, zb)
            tris += [(a0, a1, b1), (a0, b1, b0)]  # side quad
        tris.append(((0.0, y1, 0.0), (xb, y1, zb), (xa, y1, za)))  # cap at +y
        tris.append(((0.0, y0, 0.0), (xa, y0, za), (xb, y0, zb)))  # cap at -y
    return tris


def normal(t):
    (ax, ay, az), (bx, by, bz), (cx, cy, cz) = t
    ux, uy, uz, vx, vy, vz = bx - ax, by - ay, bz - az, cx - ax, cy - ay, cz - az
    nx, ny, nz = uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx
    length = math.sqrt(nx * nx + ny * ny + nz * nz) or 1.0
    return nx / length, ny / length, nz / length


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="urdf/meshes/grousered_wheel.stl")
    ap.add_argument("--rim-radius", type=float, default=0.15)
    ap.add_argument("--width", type=float, default=0.15)
    ap.add_argument("--grousers", type=int, default=12)
    ap.add_argument("--height", type=float, default=0.01)
    ap.add_argument("--thickness", type=float, default=0.005)
    ap.add_argument("--arc-points", type=int, default=8, help="rim segments between two grousers")
    ap.add_argument("--width-segments", type=int, default=6, help="strips across the width")
    a = ap.parse_args()
    if not (a.rim_radius > 0 and a.width > 0 and a.grousers >= 2 and a.height > 0 and a.thickness > 0
            and a.width_segments >= 1 and a.arc_points >= 1):
        ap.error("radius, width, height and thickness must be positive, and there must be two grousers or more")
    if a.grousers * a.thickness >= 2 * math.pi * a.rim_radius:
        ap.error("the grousers do not fit round the rim")
    tris = triangles(profile(a.rim_radius, a.grousers, a.height, a.thickness, a.arc_points), a.width,
                     a.width_segments)
    with open(a.out, "wb") as f:
        f.write(b"fedem_terramechanics grousered wheel".ljust(80, b" "))
        f.write(struct.pack("<I", len(tris)))
        for t in tris:
            f.write(struct.pack("<3f", *normal(t)))
            for v in t:
                f.write(struct.pack("<3f", *v))
            f.write(struct.pack("<H", 0))
    print("%s: %d triangles, rim radius %.3f m, %d grousers %.3f m high, tips at %.3f m, width %.3f m"
          % (a.out, len(tris), a.rim_radius, a.grousers, a.height, a.rim_radius + a.height, a.width))


if __name__ == "__main__":
    main()
