#!/usr/bin/env python3
"""Writes ply_corpus/: the PLY fuzzer's seeds, laid out as Blender's exporter and other tools
write them (Blender: binary little endian, float x y z nx ny nz s t, uchar red green blue alpha,
"property list uchar uint vertex_indices", quads; MeshLab: ASCII, doubles, vertex_index, extra
elements). Run: python3 scenes/fuzz/make_ply_seeds.py"""
import os
import struct

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "ply_corpus")

# Blender's default cube, 24 vertices (one per face corner) and 6 quads.
FACES = [((1, 0, 0), (0, 1, 0), (0, 0, 1)), ((-1, 0, 0), (0, 0, 1), (0, 1, 0)),
         ((0, 1, 0), (0, 0, 1), (1, 0, 0)), ((0, -1, 0), (1, 0, 0), (0, 0, 1)),
         ((0, 0, 1), (1, 0, 0), (0, 1, 0)), ((0, 0, -1), (0, 1, 0), (1, 0, 0))]
CORNERS = [(-1, -1), (1, -1), (1, 1), (-1, 1)]


def cube():
    vertices, quads = [], []
    for f, (n, u, v) in enumerate(FACES):
        base = len(vertices)
        for c, (a, b) in enumerate(CORNERS):
            p = tuple(n[i] + a * u[i] + b * v[i] for i in range(3))
            uv = ((a + 1) / 4 + f / 8, (b + 1) / 4)
            vertices.append((p, n, uv, (40 * f, 255 - 40 * f, 7 * c, 255)))
        quads.append([base, base + 1, base + 2, base + 3])
    return vertices, quads


def header(fmt, count, faces, normals=True, uv_first=True, comment="Created in Blender version 4.1.1"):
    lines = ["ply", f"format {fmt} 1.0", f"comment {comment}", f"element vertex {count}",
             "property float x", "property float y", "property float z"]
    if normals:
        lines += ["property float nx", "property float ny", "property float nz"]
    uv = ["property float s", "property float t"]
    colours = ["property uchar red", "property uchar green", "property uchar blue",
               "property uchar alpha"]
    lines += uv + colours if uv_first else colours + uv
    lines += [f"element face {faces}", "property list uchar uint vertex_indices", "end_header"]
    return ("\n".join(lines) + "\n").encode()


def binary(name, endian="<", normals=True, uv_first=True):
    vertices, quads = cube()
    fmt = "binary_little_endian" if endian == "<" else "binary_big_endian"
    data = header(fmt, len(vertices), len(quads), normals, uv_first)
    for p, n, uv, colour in vertices:
        data += struct.pack(endian + "3f", *p)
        if normals:
            data += struct.pack(endian + "3f", *n)
        parts = [struct.pack(endian + "2f", *uv), struct.pack("4B", *colour)]
        data += b"".join(parts if uv_first else parts[::-1])
    for q in quads:
        data += struct.pack(endian + "B4I", 4, *q)
    open(os.path.join(OUT, name), "wb").write(data)


def ascii_cube(name):
    vertices, quads = cube()
    data = header("ascii", len(vertices), len(quads))
    for p, n, uv, colour in vertices:
        data += (" ".join(f"{x:.6f}" for x in p + n + uv) + " " +
                 " ".join(str(c) for c in colour) + "\n").encode()
    for q in quads:
        data += ("4 " + " ".join(map(str, q)) + "\n").encode()
    open(os.path.join(OUT, name), "wb").write(data)


def meshlab(name):
    data = (b"ply\r\nformat ascii 1.0\r\ncomment VCGLIB generated\r\nelement vertex 10\r\n"
            b"property double x\r\nproperty double y\r\nproperty double z\r\n"
            b"property float quality\r\nelement face 2\r\nproperty list int int vertex_index\r\n"
            b"property uchar flags\r\nelement edge 1\r\nproperty int vertex1\r\n"
            b"property int vertex2\r\nend_header\r\n"
            b"0 0 0 1\r\n2 1 0 1\r\n4 0 0 1\r\n2 3 0 1\r\n12 1 0 1\r\n11 1 0 1\r\n11 2 0 1\r\n"
            b"10 2 0 1\r\n10 0 0 1\r\n12 0 0 1\r\n4 0 1 2 3 0\r\n6 4 5 6 7 8 9 0\r\n0 1\r\n")
    open(os.path.join(OUT, name), "wb").write(data)


binary("blender_cube.ply")
binary("blender_cube_colours_first.ply", uv_first=False)
binary("blender_cube_flat.ply", normals=False)
binary("cube_big_endian.ply", endian=">")
ascii_cube("blender_cube_ascii.ply")
meshlab("meshlab_concave.ply")
