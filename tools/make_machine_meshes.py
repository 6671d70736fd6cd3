#!/usr/bin/env python3
"""Writes the body meshes of the shipped machines (content/meshes/<machine>/<body>.obj).

Each mesh is in its body's frame (the frame of the machine file: x forward, y left, z up, metres),
built from boxes, bars and cylinders that follow the machine file's geometry. The machine files
draw them with `visual` entries; assimp reads them. Run from anywhere:
    python3 tools/make_machine_meshes.py
"""
import math
import os

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "content", "meshes")


# Materials of the drawn machines (one .mtl per machine folder; the scene view reads their diffuse
# colours, the physics ignores them). Distinct on purpose: tractor, loader, bucket and tyres at a glance.
MATERIALS = {
    "body": (0.18, 0.49, 0.20),    # the tractor: bonnet, transmission, fenders (green)
    "tyre": (0.07, 0.07, 0.07),    # tyres
    "cab": (0.30, 0.32, 0.35),     # cabin frame, roof, pillars, floor (grey)
    "seat": (0.10, 0.10, 0.11),
    "axle": (0.22, 0.22, 0.24),    # axle, steering pivots, tie rod
    "loader": (0.95, 0.74, 0.10),  # the loader's arms and links (yellow)
    "bucket": (0.85, 0.33, 0.10),  # the bucket (orange)
}


class Mesh:
    def __init__(self):
        self.v, self.f = [], []
        self.material = "body"
        self.groups = []  # (first face, material)

    def use(self, material):
        """Faces added from now on are of this material."""
        self.material = material

    def tag(self):
        if not self.groups or self.groups[-1][1] != self.material:
            self.groups.append((len(self.f), self.material))

    def quad(self, a, b, c, d):
        self.tag()
        n = len(self.v)
        self.v += [a, b, c, d]
        self.f += [(n, n + 1, n + 2), (n, n + 2, n + 3)]

    def box(self, lo, hi):
        (x0, y0, z0), (x1, y1, z1) = lo, hi
        p = lambda i, j, k: ((x0, x1)[i], (y0, y1)[j], (z0, z1)[k])
        self.quad(p(0, 0, 0), p(0, 1, 0), p(1, 1, 0), p(1, 0, 0))  # bottom
        self.quad(p(0, 0, 1), p(1, 0, 1), p(1, 1, 1), p(0, 1, 1))  # top
        self.quad(p(0, 0, 0), p(1, 0, 0), p(1, 0, 1), p(0, 0, 1))  # -y
        self.quad(p(0, 1, 0), p(0, 1, 1), p(1, 1, 1), p(1, 1, 0))  # +y
        self.quad(p(0, 0, 0), p(0, 0, 1), p(0, 1, 1), p(0, 1, 0))  # -x
        self.quad(p(1, 0, 0), p(1, 1, 0), p(1, 1, 1), p(1, 0, 1))  # +x

    def bar(self, a, b, w, h, y=0.0):
        """A bar of width w (along y) and height h between points a and b of the x-z plane (at lateral y)."""
        (ax, az), (bx, bz) = a, b
        dx, dz = bx - ax, bz - az
        L = math.hypot(dx, dz)
        nx, nz = -dz / L * h / 2, dx / L * h / 2
        c = [(ax + nx, az + nz), (bx + nx, bz + nz), (bx - nx, bz - nz), (ax - nx, az - nz)]
        y0, y1 = y - w / 2, y + w / 2
        v = lambda i, yy: (c[i][0], yy, c[i][1])
        for i in range(4):
            j = (i + 1) % 4
            self.quad(v(i, y0), v(j, y0), v(j, y1), v(i, y1))
        self.quad(v(0, y0), v(3, y0), v(2, y0), v(1, y0))
        self.quad(v(0, y1), v(1, y1), v(2, y1), v(3, y1))

    def wheel(self, centre, radius, width, segments=32):
        cx, cy, cz = centre
        ring = [(cx + radius * math.cos(2 * math.pi * k / segments), cz + radius * math.sin(2 * math.pi * k / segments))
                for k in range(segments)]
        y0, y1 = cy - width / 2, cy + width / 2
        for k in range(segments):
            (x0, z0), (x1, z1) = ring[k], ring[(k + 1) % segments]
            self.quad((x0, y0, z0), (x1, y0, z1), (x1, y1, z1), (x0, y1, z0))
            self.tag()
            n = len(self.v)
            self.v += [(cx, y0, cz), (x1, y0, z1), (x0, y0, z0), (cx, y1, cz), (x0, y1, z0), (x1, y1, z1)]
            self.f += [(n, n + 1, n + 2), (n + 3, n + 4, n + 5)]

    def write(self, path, note):
        with open(path, "w") as out:
            out.write(f"# {note}\n# written by tools/make_machine_meshes.py; body frame, metres, z up\n")
            out.write("mtllib materials.mtl\n")
            for x, y, z in self.v:
                out.write(f"v {x:.4f} {y:.4f} {z:.4f}\n")
            starts = dict(self.groups)
            for k, (a, b, c) in enumerate(self.f):
                if k in starts:
                    out.write(f"usemtl {starts[k]}\n")
                out.write(f"f {a + 1} {b + 1} {c + 1}\n")


def write_materials(folder):
    with open(os.path.join(folder, "materials.mtl"), "w") as out:
        out.write("# written by tools/make_machine_meshes.py: the diffuse colours of the machine's parts\n")
        for name, (r, g, b) in MATERIALS.items():
            out.write(f"newmtl {name}\nKd {r:.3f} {g:.3f} {b:.3f}\n")


def machine(name, g):
    """g: the geometry of one machine (numbers from its machine file)."""
    folder = os.path.join(ROOT, name)
    os.makedirs(folder, exist_ok=True)
    s = g["scale"]
    meshes = {}
    m = meshes["frame"] = Mesh()
    m.use("body")
    m.box((-0.45 * s, -0.45 * s, -0.2 * s), (g["wheelbase"] + 0.3 * s, 0.45 * s, 0.45 * s))  # bonnet and transmission
    for side in (1, -1):
        m.use("tyre")
        m.wheel((0, side * g["track"] / 2, 0), g["rear_r"], g["rear_w"])
        m.use("body")
        m.box((-0.5 * s, side * g["track"] / 2 - g["rear_w"] / 2, 0.25 * s),
              (0.5 * s, side * g["track"] / 2 + g["rear_w"] / 2, 0.3 * s))  # fender
    m = meshes["cabin"] = Mesh()
    m.use("cab")
    c = g["cabin"]
    m.box((-c / 2, -c / 2, 0), (c / 2, c / 2, 0.08 * s))  # floor
    m.box((-c / 2, -c / 2, g["cabin_h"] - 0.08 * s), (c / 2, c / 2, g["cabin_h"]))  # roof
    for x in (-c / 2, c / 2 - 0.08 * s):
        for y in (-c / 2, c / 2 - 0.08 * s):
            m.box((x, y, 0), (x + 0.08 * s, y + 0.08 * s, g["cabin_h"]))  # pillars
    m.use("seat")
    m.box((-c / 2, -0.35 * s, 0.08 * s), (-c / 2 + 0.5 * s, 0.35 * s, 0.55 * s))  # seat
    m = meshes["front_axle"] = Mesh()
    m.use("axle")
    m.box((-0.08 * s, -g["kingpin"], -0.08 * s), (0.08 * s, g["kingpin"], 0.08 * s))
    for side, body in ((1, "pivot_left"), (-1, "pivot_right")):
        m = meshes[body] = Mesh()
        m.use("axle")
        m.box((-0.08 * s, -0.05 * s, -0.15 * s), (0.08 * s, 0.05 * s, 0.15 * s))
        ax, ay = g["arm"]
        m.box((min(0, ax), min(0, -side * ay) - 0.02, -0.02), (max(0, ax), max(0, -side * ay) + 0.02, 0.02))
        m.use("tyre")
        m.wheel((0, side * g["wheel_offset"], 0), g["front_r"], g["front_w"])
    m = meshes["tie_rod"] = Mesh()
    m.use("axle")
    m.box((-0.02, -g["tie_rod"], -0.02), (0.02, 0, 0.02))
    tip = g["tip"]
    m = meshes["link1"] = Mesh()
    m.box((-0.1 * s, -0.9 * s, g["lift_base_z"] - 0.05), (0.3 * s, -0.7 * s, g["rod_z"] + 0.1 * s))
    m.box((-0.1 * s, 0.7 * s, g["lift_base_z"] - 0.05), (0.3 * s, 0.9 * s, g["rod_z"] + 0.1 * s))
    m = meshes["link2"] = Mesh()
    m.bar((0, 0), tip, 0.06 * s, 0.05 * s)
    m = meshes["link3"] = Mesh()
    for side in (1, -1):
        m.bar((0, 0), tip, 0.1 * s, 0.16 * s, y=side * 0.8 * s)
    m.box((tip[0] * 0.55 - 0.06 * s, -0.8 * s, tip[1] * 0.55 - 0.06 * s), (tip[0] * 0.55 + 0.06 * s, 0.8 * s, tip[1] * 0.55 + 0.06 * s))
    m = meshes["link4"] = Mesh()
    m.bar((0, 0), (0, g["rod_z"]), 0.9 * s, 0.08 * s)
    m.bar((0, g["rod_z"]), (g["tilt_base"][0], g["tilt_base"][1]), 0.5 * s, 0.06 * s)
    m = meshes["link5"] = Mesh()
    m.bar((0, 0), (0, -g["lever_z"]), 0.08 * s, 0.05 * s)
    m = meshes["link6"] = Mesh()
    m.bar((0, 0), (g["crank"], 0), 0.3 * s, 0.06 * s)
    m.bar((0, 0), (0, g["eye_z"]), 1.3 * s, 0.06 * s)
    m = meshes["bucket"] = Mesh()
    m.use("bucket")
    w, d, h = g["bucket_w"], g["edge"][0], -g["edge"][1]
    m.box((0, -w / 2, -h), (d, w / 2, -h + 0.02))  # floor
    m.box((-0.02, -w / 2, -h), (0.02, w / 2, 0.1 * s))  # back
    for y in (-w / 2, w / 2 - 0.02):
        m.box((0, y, -h), (d * 0.7, y + 0.02, 0.1 * s))  # sides
    for body in ("link1", "link2", "link3", "link4", "link5", "link6"):
        for k, (first, _) in enumerate(meshes[body].groups):
            meshes[body].groups[k] = (first, "loader")
    write_materials(folder)
    for body, mesh in meshes.items():
        mesh.write(os.path.join(folder, body + ".obj"), f"{name}: body {body}")


machine("tractor", dict(scale=1.0, wheelbase=2.5, track=1.85, rear_r=0.8, rear_w=0.5, front_r=0.6, front_w=0.4,
                        cabin=1.4, cabin_h=1.8, kingpin=0.75, wheel_offset=0.175, arm=(-0.1916, 0.0575),
                        tie_rod=1.385, tip=(2.1, -1.15), lift_base_z=-1.3, rod_z=0.4, tilt_base=(-1.2, 0.65),
                        lever_z=0.5, crank=0.3, eye_z=0.35, bucket_w=1.8, edge=(0.8, -0.55)))
machine("compact_tractor", dict(scale=0.8, wheelbase=2.0, track=1.4, rear_r=0.65, rear_w=0.4, front_r=0.45, front_w=0.3,
                                cabin=1.2, cabin_h=1.6, kingpin=0.55, wheel_offset=0.15, arm=(-0.1446, 0.0398),
                                tie_rod=1.0204, tip=(1.75, -0.95), lift_base_z=-1.04, rod_z=0.32,
                                tilt_base=(-0.96, 0.52), lever_z=0.4, crank=0.24, eye_z=0.28, bucket_w=1.4,
                                edge=(0.65, -0.45)))
