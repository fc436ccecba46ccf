#!/usr/bin/env python3
"""Writes the bad-input corpus: one small file per way a surface can be wrong.

expected.txt maps each file to the text its error message must contain; the core, the
filter and isotet-mesh tests all read it. Run from this folder to regenerate.
"""
import math

# A closed octahedron: 6 vertices, 8 outward triangles.
OCTA_V = [(1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (0, 0, -1)]
OCTA_F = [(0, 2, 4), (2, 1, 4), (1, 3, 4), (3, 0, 4), (2, 0, 5), (1, 2, 5), (3, 1, 5), (0, 3, 5)]


def off(name, verts, faces, raw_header=None):
    with open(name, "w") as f:
        f.write(raw_header or f"OFF\n{len(verts)} {len(faces)} 0\n")
        for v in verts:
            f.write(" ".join(str(c) for c in v) + "\n")
        for face in faces:
            f.write(f"{len(face)} " + " ".join(str(i) for i in face) + "\n")


def legacy_vtk_binary(name, verts, faces):
    """Binary legacy VTK polydata (big-endian): the one text-free way to store NaN and
    infinity that VTK's reader passes through, so they reach IsoTet's own validation."""
    import struct
    with open(name, "wb") as f:
        f.write(f"# vtk DataFile Version 3.0\n{name}\nBINARY\nDATASET POLYDATA\n".encode())
        f.write(f"POINTS {len(verts)} double\n".encode())
        for v in verts:
            f.write(struct.pack(">3d", *(float(c) for c in v)))
        f.write(f"\nPOLYGONS {len(faces)} {sum(len(t) + 1 for t in faces)}\n".encode())
        for t in faces:
            f.write(struct.pack(f">{len(t) + 1}i", len(t), *t))
        f.write(b"\n")


def legacy_vtk(name, verts, faces, lines=()):
    """ASCII legacy VTK polydata: VTK's reader passes bad indices through, so they reach
    IsoTet's own validation (CGAL's OFF reader refuses them itself)."""
    with open(name, "w") as f:
        f.write(f"# vtk DataFile Version 3.0\n{name}\nASCII\nDATASET POLYDATA\n")
        f.write(f"POINTS {len(verts)} double\n")
        for v in verts:
            f.write(" ".join(str(c) for c in v) + "\n")
        f.write(f"POLYGONS {len(faces)} {sum(len(t) + 1 for t in faces)}\n")
        for t in faces:
            f.write(f"{len(t)} " + " ".join(str(i) for i in t) + "\n")
        if lines:
            f.write(f"LINES {len(lines)} {sum(len(l) + 1 for l in lines)}\n")
            for l in lines:
                f.write(f"{len(l)} " + " ".join(str(i) for i in l) + "\n")


def shifted(verts, d):
    return [(x + d[0], y + d[1], z + d[2]) for x, y, z in verts]


def main():
    expected = {}

    # A square sheet of two triangles: a surface with a boundary.
    off("open.off", [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)], [(0, 1, 2), (0, 2, 3)])
    expected["open.off"] = "open surface"

    off("missing_face.off", OCTA_V, OCTA_F[:-1])
    expected["missing_face.off"] = "open surface"

    # A closed surface with one more triangle hanging off an edge: three faces on an edge.
    off("nonmanifold_edge.off", OCTA_V + [(0.5, 0.5, -2)], OCTA_F + [(0, 2, 6)])
    expected["nonmanifold_edge.off"] = "non-manifold edge"

    # Two octahedra touching at one vertex: (1,0,0) of the first is (-1,0,0) of the second.
    second = shifted(OCTA_V, (2, 0, 0))
    verts = OCTA_V + second
    faces = OCTA_F + [tuple((i + 6) if i != 1 else 0 for i in f) for f in OCTA_F]
    off("nonmanifold_vertex.off", verts, faces)
    expected["nonmanifold_vertex.off"] = "non-manifold vertex"

    # Two octahedra overlapping.
    off("self_intersecting.off", OCTA_V + shifted(OCTA_V, (0.5, 0.3, 0.2)),
        OCTA_F + [tuple(i + 6 for i in f) for f in OCTA_F])
    expected["self_intersecting.off"] = "self-intersection"

    off("degenerate.off", OCTA_V, OCTA_F[:3] + [(3, 0, 0)] + OCTA_F[4:])
    expected["degenerate.off"] = "degenerate triangle"

    flat = list(OCTA_V)
    flat[4] = (0.5, 0.5, 0)  # apex pulled onto edge 0-2: triangle (0, 2, 4) is flat
    off("zero_area.off", flat, OCTA_F)
    expected["zero_area.off"] = "degenerate triangle"

    off("duplicated.off", OCTA_V, OCTA_F + [OCTA_F[2]])
    expected["duplicated.off"] = "duplicated triangle"

    flipped = list(OCTA_F)
    a, b, c = flipped[5]
    flipped[5] = (a, c, b)
    off("inconsistent.off", OCTA_V, flipped)
    expected["inconsistent.off"] = "inconsistent orientation"

    nan = list(OCTA_V)
    nan[3] = ("nan", -1, 0)
    off("nan.off", nan, OCTA_F)
    expected["nan.off"] = "cannot read"
    legacy_vtk_binary("nan.vtk", nan, OCTA_F)
    expected["nan.vtk"] = "non-finite coordinate"

    inf = list(OCTA_V)
    inf[2] = (0, "inf", 0)
    off("inf.off", inf, OCTA_F)
    expected["inf.off"] = "cannot read"
    legacy_vtk_binary("inf.vtk", inf, OCTA_F)
    expected["inf.vtk"] = "non-finite coordinate"

    off("index_out_of_range.off", OCTA_V, OCTA_F[:7] + [(0, 3, 42)])
    expected["index_out_of_range.off"] = "cannot read"
    legacy_vtk("index_out_of_range.vtk", OCTA_V, OCTA_F[:7] + [(0, 3, 42)])
    expected["index_out_of_range.vtk"] = "index out of range"

    off("_full.off", OCTA_V, OCTA_F)
    with open("_full.off") as f:
        text = f.read()
    with open("truncated.off", "w") as f:
        f.write(text[: len(text) // 2])
    expected["truncated.off"] = "cannot read"

    with open("garbage.off", "wb") as f:
        f.write(bytes((i * 37 + 11) % 256 for i in range(300)))
    expected["garbage.off"] = "cannot read"

    open("empty.off", "w").close()
    expected["empty.off"] = "empty"

    # A unit cube made of quads: polygons that are not triangles.
    cube_v = [(x, y, z) for x in (0, 1) for y in (0, 1) for z in (0, 1)]
    cube_f = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    off("quads.off", cube_v, cube_f)
    expected["quads.off"] = "not a triangle"

    # The octahedron with a sharp-edge line between opposite vertices 0 and 1.
    legacy_vtk("sharp_edge_off_surface.vtk", OCTA_V, OCTA_F, lines=[(0, 1)])
    expected["sharp_edge_off_surface.vtk"] = "sharp edge not on the surface"

    import os
    os.remove("_full.off")
    with open("expected.txt", "w") as f:
        f.write("# file<TAB>text the error message must contain\n")
        for name in sorted(expected):
            f.write(f"{name}\t{expected[name]}\n")


if __name__ == "__main__":
    main()
