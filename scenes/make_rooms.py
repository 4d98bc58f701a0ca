#!/usr/bin/env python3
"""The furnished rooms of scenes/ (issue 16), written from one description of their geometry.

    python3 scenes/make_rooms.py                          # scenes/long-room.obj, dining-room.obj (+ .mtl)
    python3 scenes/make_rooms.py --reference K --out DIR  # DIR/<room>-ref<K>.obj: the reference meshes

Every room is axis-aligned rectangles in metres, y up. Objects are closed boxes whose faces touch the
walls and floors exactly (a cabinet's back lies in the wall's plane, its bottom in the floor's), as an
exporter writes them: the loader drops such a face as a reversed duplicate inside the wall. A light
or a rug sits in a hole of the ceiling or floor (the surface around it is cut into the rectangles
around its footprint, as the Cornell box's ceiling is), since two faces on one spot count it twice.

The scene a user bakes (the default) has each wall as one quad: the bake's mesher grids it by its
own rule. The reference (--reference K) is the same geometry with every rectangle already cut into
the reference's elements: cut along every line where another face of the same plane begins or ends
(a cabinet's footprint on the floor, its back on the wall, a shelf's back on the wall, a leg's top
under a table top, a light's edges), then each piece between cuts into cells graded from a quarter
of the cell size at each cut up to 0.8/K m on the room's surfaces and 0.2/K m on the furniture (see
subdivide). Faces that lie inside another face of their plane facing the other way (the contact
faces the loader drops) are left out. So no element straddles a contact, and K and 2K show how far
the reference has converged. It is meant to be solved with a patch size larger than every cell
(radbake keeps a quad no larger than the patch size as one patch): scripts/room-reference.

Each face is its own OBJ object, named for what it is (cabinet_top, shelf_bottom, wall_back), so
report.json's surfaces and patches.csv's surface_name say what is what, and a reference surface has
the name of the bake's surface it is compared with.
"""

import argparse
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


class Rect:
    """An axis-aligned rectangle: its normal along `axis` (0 x, 1 y, 2 z) with `sign` (+1/-1), lying
    in the plane axis = `coord`, spanning [lo, hi] on each of the other two axes (dicts by axis)."""

    def __init__(self, name, material, axis, sign, coord, span, holes=(), room=False):
        self.name = name
        self.material = material
        self.axis = axis
        self.sign = sign
        self.coord = coord
        self.span = span  # {axis: (lo, hi)} for the two in-plane axes
        self.holes = list(holes)  # Rects in this plane that this one surrounds
        self.room = room  # a wall, floor or ceiling (coarser reference cells)

    def in_plane(self):
        # (a, b) with a x b along +axis, so (a0,b0) (a1,b0) (a1,b1) (a0,b1) winds counter-clockwise
        # seen from the front; a face looking down -axis swaps them.
        a, b = (self.axis + 1) % 3, (self.axis + 2) % 3
        return (a, b) if self.sign > 0 else (b, a)


def room_rect(name, material, axis, sign, coord, span, holes=()):
    return Rect(name, material, axis, sign, coord, span, holes, room=True)


def box(prefix, material, lo, hi, names):
    """A closed box from corner lo to corner hi, faces outward; names: {(axis, sign): suffix}; a
    face missing from names is called prefix_<axis><sign>."""
    rects = []
    for axis in range(3):
        others = [a for a in range(3) if a != axis]
        span = {a: (lo[a], hi[a]) for a in others}
        for sign, coord in ((-1, lo[axis]), (1, hi[axis])):
            suffix = names.get((axis, sign), "xyz"[axis] + ("+" if sign > 0 else "-"))
            rects.append(Rect(prefix + "_" + suffix, material, axis, sign, coord, span))
    return rects


X, Y, Z = 0, 1, 2
SIDE_NAMES = {(Y, 1): "top", (Y, -1): "bottom", (X, -1): "left", (X, 1): "right", (Z, -1): "back", (Z, 1): "front"}


def long_room():
    """8 x 3 m, 2.6 m high, the side at z = 3 open; a cabinet standing on the floor against the back
    wall, a 2 cm shelf fixed to the back wall under the bright light, two ceiling lights whose
    powers (emission x area) are 1000:1."""
    strong = room_rect("light_strong", "light_strong", Y, -1, 2.6, {Z: (1.2, 1.8), X: (1.2, 1.8)})
    weak = room_rect("light_weak", "light_weak", Y, -1, 2.6, {Z: (1.35, 1.65), X: (6.2, 6.5)})
    rects = [
        room_rect("floor", "floor", Y, 1, 0.0, {Z: (0.0, 3.0), X: (0.0, 8.0)}),
        room_rect("ceiling", "ceiling", Y, -1, 2.6, {Z: (0.0, 3.0), X: (0.0, 8.0)}, holes=[strong, weak]),
        strong,
        weak,
        room_rect("wall_back", "wall", Z, 1, 0.0, {X: (0.0, 8.0), Y: (0.0, 2.6)}),
        room_rect("wall_left", "wall", X, 1, 0.0, {Y: (0.0, 2.6), Z: (0.0, 3.0)}),
        room_rect("wall_right", "wall", X, -1, 8.0, {Y: (0.0, 2.6), Z: (0.0, 3.0)}),
    ]
    rects += box("cabinet", "cabinet", (4.0, 0.0, 0.0), (5.0, 0.9, 0.5), SIDE_NAMES)
    rects += box("shelf", "shelf", (0.8, 1.5, 0.0), (2.0, 1.52, 0.25), SIDE_NAMES)
    materials = {
        "floor": ((0.4, 0.4, 0.4), None),
        "ceiling": ((0.85, 0.85, 0.85), None),
        "wall": ((0.8, 0.8, 0.8), None),
        "cabinet": ((0.6, 0.6, 0.6), None),
        "shelf": ((0.7, 0.7, 0.7), None),
        # Powers 30 x 0.36 m^2 = 10.8 and 0.12 x 0.09 m^2 = 0.0108: 1000:1.
        "light_strong": ((0.5, 0.5, 0.5), (30.0, 30.0, 30.0)),
        "light_weak": ((0.5, 0.5, 0.5), (0.12, 0.12, 0.12)),
    }
    about = ("An elongated room, 8 x 3 m and 2.6 m high, open at z = 3: a cabinet on the floor against "
             "the back wall, a 2 cm shelf on the back wall, two ceiling lights 1000:1 in power.")
    return rects, materials, about


def dining_room():
    """A closed room 5 x 4 m, 2.7 m high, RGB: a red west wall, a blue rug, a table whose four legs
    stand on the rug, a box in the south-east corner touching the floor and two walls, one light."""
    light = room_rect("light", "light", Y, -1, 2.7, {Z: (1.7, 2.3), X: (2.2, 2.8)})
    rug = room_rect("rug", "rug", Y, 1, 0.0, {Z: (0.8, 2.4), X: (1.0, 3.0)})
    rects = [
        room_rect("floor", "floor", Y, 1, 0.0, {Z: (0.0, 4.0), X: (0.0, 5.0)}, holes=[rug]),
        rug,
        room_rect("ceiling", "ceiling", Y, -1, 2.7, {Z: (0.0, 4.0), X: (0.0, 5.0)}, holes=[light]),
        light,
        room_rect("wall_north", "white", Z, 1, 0.0, {X: (0.0, 5.0), Y: (0.0, 2.7)}),
        room_rect("wall_south", "white", Z, -1, 4.0, {X: (0.0, 5.0), Y: (0.0, 2.7)}),
        room_rect("wall_west", "red", X, 1, 0.0, {Y: (0.0, 2.7), Z: (0.0, 4.0)}),
        room_rect("wall_east", "white", X, -1, 5.0, {Y: (0.0, 2.7), Z: (0.0, 4.0)}),
    ]
    rects += box("tabletop", "wood", (1.4, 0.72, 1.2), (2.6, 0.76, 2.0), SIDE_NAMES)
    legs = [(1.45, 1.25), (2.50, 1.25), (1.45, 1.90), (2.50, 1.90)]
    for k, (x, z) in enumerate(legs):
        rects += box("leg%d" % (k + 1), "wood", (x, 0.0, z), (x + 0.05, 0.72, z + 0.05), SIDE_NAMES)
    rects += box("box", "cardboard", (4.4, 0.0, 3.4), (5.0, 0.6, 4.0), SIDE_NAMES)
    materials = {
        "floor": ((0.55, 0.38, 0.22), None),
        "rug": ((0.1, 0.2, 0.6), None),
        "ceiling": ((0.8, 0.8, 0.8), None),
        "white": ((0.8, 0.8, 0.78), None),
        "red": ((0.7, 0.12, 0.1), None),
        "wood": ((0.45, 0.3, 0.18), None),
        "cardboard": ((0.6, 0.45, 0.3), None),
        "light": ((0.5, 0.5, 0.5), (20.0, 18.0, 15.0)),
    }
    about = ("A closed room, 5 x 4 m and 2.7 m high: a red west wall, a blue rug, a table whose legs "
             "stand on the rug, a box in the south-east corner, one ceiling light.")
    return rects, materials, about


ROOMS = {"long-room": long_room, "dining-room": dining_room}


def inside(lo, hi, span_lo, span_hi):
    return span_lo - 1e-9 <= lo and hi <= span_hi + 1e-9


def cuts_of(rect, rects, reference):
    """Per in-plane axis, the sorted coordinates where the rectangle is cut: its own ends, its holes'
    edges, and (reference) the edges of every other face in its plane that overlaps it."""
    cuts = {a: {rect.span[a][0], rect.span[a][1]} for a in rect.span}
    others = list(rect.holes)
    if reference:
        others += [r for r in rects if r is not rect and r.axis == rect.axis and abs(r.coord - rect.coord) < 1e-9]
    for other in others:
        overlaps = all(other.span[a][0] < rect.span[a][1] - 1e-9 and other.span[a][1] > rect.span[a][0] + 1e-9
                       for a in rect.span)
        if not overlaps:
            continue
        for a in rect.span:
            for c in other.span[a]:
                if rect.span[a][0] + 1e-9 < c < rect.span[a][1] - 1e-9:
                    cuts[a].add(c)
    return {a: sorted(cuts[a]) for a in cuts}


def subdivide(cuts, size):
    """Each piece between consecutive cuts into cells graded toward its ends: a cell's size grows
    with its distance d from the nearest cut as size/4 + d (each cell about twice the one before
    it), up to size, since the radiosity varies fastest and the kernel is singular where faces
    meet. The points follow the integral of 1/size(d), so a piece gets that many cells, rounded up."""
    out = [cuts[0]]
    steps = 2000
    for lo, hi in zip(cuts, cuts[1:]):
        length = hi - lo
        h = [min(size, size / 4 + min(t, 1 - t) * length) for t in ((i + 0.5) / steps for i in range(steps))]
        g = [0.0]
        for hi_ in h:
            g.append(g[-1] + length / steps / hi_)
        n = max(1, math.ceil(g[-1] - 1e-9))
        step = 0
        for i in range(1, n):
            target = g[-1] * i / n
            while g[step + 1] < target:
                step += 1
            frac = (target - g[step]) / (g[step + 1] - g[step])
            out.append(lo + length * (step + frac) / steps)
        out.append(hi)
    return out


def rect_cells(rect, rects, k):
    """The rectangle as a grid: coordinates along its two in-plane axes and the cells kept (not in a
    hole). k = 0: the user's scene (cut only around holes); k > 0: the reference's elements."""
    cuts = cuts_of(rect, rects, reference=k > 0)
    if k > 0:
        size = (0.8 if rect.room else 0.2) / k
        cuts = {a: subdivide(c, size) for a, c in cuts.items()}
    a, b = rect.in_plane()
    cells = []
    for i in range(len(cuts[a]) - 1):
        for j in range(len(cuts[b]) - 1):
            ca = (cuts[a][i] + cuts[a][i + 1]) / 2
            cb = (cuts[b][j] + cuts[b][j + 1]) / 2
            if any(h.span[a][0] < ca < h.span[a][1] and h.span[b][0] < cb < h.span[b][1] for h in rect.holes):
                continue
            cells.append((i, j))
    return a, b, cuts[a], cuts[b], cells


def is_contact_face(rect, rects):
    """Lies inside a face of the same plane facing the other way (a cabinet's back in the wall): the
    loader drops it as a reversed duplicate, so the reference leaves it out (its cells would not
    match the wall's, and partial overlaps are kept)."""
    return any(r is not rect and r.axis == rect.axis and abs(r.coord - rect.coord) < 1e-9 and r.sign != rect.sign and
               all(inside(rect.span[a][0], rect.span[a][1], r.span[a][0], r.span[a][1]) for a in rect.span)
               for r in rects)


def fmt(x):
    text = "%.6f" % x
    return text.rstrip("0").rstrip(".") if "." in text else text


def write_room(name, k, out_dir, generator_command):
    rects, materials, about = ROOMS[name]()
    base = name if k == 0 else "%s-ref%d" % (name, k)
    mtl = base + ".mtl"
    lines = ["# %s" % about,
             "# Written by scenes/make_rooms.py (%s); metres, y up. Do not edit: change the generator." % generator_command]
    if k > 0:
        lines.append("# The reference mesh at K = %d: every face cut along its contacts, graded cells at most %s m "
                     "(room) and %s m (furniture); solve with a patch size larger than any cell." %
                     (k, fmt(0.8 / k), fmt(0.2 / k)))
    lines += ["", "mtllib " + mtl]
    vertex_count = 0
    quads = 0
    for rect in rects:
        if k > 0 and is_contact_face(rect, rects):
            continue
        a, b, ua, ub, cells = rect_cells(rect, rects, k)
        lines += ["", "o " + rect.name, "usemtl " + rect.material]
        index = {}
        verts = []
        for i, j in cells:
            for di, dj in ((0, 0), (1, 0), (1, 1), (0, 1)):
                key = (i + di, j + dj)
                if key not in index:
                    p = [0.0, 0.0, 0.0]
                    p[rect.axis] = rect.coord
                    p[a] = ua[key[0]]
                    p[b] = ub[key[1]]
                    verts.append(p)
                    index[key] = vertex_count + len(verts)
        lines += ["v %s %s %s" % tuple(fmt(c) for c in p) for p in verts]
        for i, j in cells:
            lines.append("f %d %d %d %d" % (index[(i, j)], index[(i + 1, j)], index[(i + 1, j + 1)], index[(i, j + 1)]))
        vertex_count += len(verts)
        quads += len(cells)
    with open(os.path.join(out_dir, base + ".obj"), "w") as f:
        f.write("\n".join(lines) + "\n")
    m = ["# Materials of %s.obj (scenes/make_rooms.py). Emission is radiosity in the scene's own scale." % base]
    for mat, (kd, ke) in materials.items():
        m += ["", "newmtl " + mat, "Kd %s %s %s" % tuple(fmt(c) for c in kd)]
        m.append("Ke %s %s %s" % tuple(fmt(c) for c in (ke or (0, 0, 0))))
    with open(os.path.join(out_dir, mtl), "w") as f:
        f.write("\n".join(m) + "\n")
    return os.path.join(out_dir, base + ".obj"), quads


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--reference", type=int, default=0, metavar="K", help="write the reference meshes at K (cells 0.8/K m, furniture 0.2/K m)")
    p.add_argument("--out", default=HERE, help="output folder (default: scenes/)")
    p.add_argument("rooms", nargs="*", default=list(ROOMS), help="which rooms (default: all): " + ", ".join(ROOMS))
    args = p.parse_args()
    os.makedirs(args.out, exist_ok=True)
    command = "python3 scenes/make_rooms.py" + (" --reference %d" % args.reference if args.reference else "")
    for room in args.rooms:
        if room not in ROOMS:
            sys.exit("unknown room '%s' (rooms: %s)" % (room, ", ".join(ROOMS)))
        path, quads = write_room(room, args.reference, args.out, command)
        print("wrote %s (%d quads)" % (path, quads))


if __name__ == "__main__":
    main()
