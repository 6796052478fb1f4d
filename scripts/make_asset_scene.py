#!/usr/bin/python3
"""Writes a street built from assets made the way users make them, and a gate suite for it.

    make_asset_scene.py OUT_DIR [--seed N]

Blender-like models (binary little-endian and ASCII PLY, uchar RGBA vertex colours, the texture
coordinates `s t` before the colours in one file and after them in the others, with and without
normals, as Blender's exporters write them), a foliage model of thousands of triangles smaller
than a pixel, and large non-power-of-two textures that look photographic (fractal noise with
structure, not flat colours), JPEG and PNG, mipmapped. OUT_DIR receives:

    assets.json          the scene (default and night variants, several cameras)
    suite.json           the gate suite over it (day and night, every camera)
    models/*.ply         textures/*.jpg|png

The output depends only on the seed: the same bytes on every run (JPEG included: PIL's encoder
is deterministic). Needs Debian's python3-numpy and python3-pil (scripts/install-deps.sh), hence
/usr/bin/python3.
"""

import argparse
import json
import math
import os
import struct
import sys

import numpy as np
from PIL import Image


# ---- Textures ---------------------------------------------------------------------------------

def fractal_noise(rng, width, height, octaves=7, base=4, persistence=0.55):
    """Sum of smooth value-noise octaves in [0, 1]: the 1/f look of photographs."""
    out = np.zeros((height, width), dtype=np.float64)
    amplitude, total = 1.0, 0.0
    cells = base
    for _ in range(octaves):
        grid = rng.random((cells + 1, cells + 1))
        layer = Image.fromarray((grid * 65535).astype(np.uint16).astype(np.int32), mode="I")
        layer = layer.resize((width, height), Image.BICUBIC)
        out += amplitude * np.asarray(layer, dtype=np.float64) / 65535.0
        total += amplitude
        amplitude *= persistence
        cells *= 2
    out /= total
    lo, hi = np.percentile(out, 1), np.percentile(out, 99)
    return np.clip((out - lo) / max(hi - lo, 1e-9), 0.0, 1.0)


def colourize(value, dark, light):
    dark, light = np.asarray(dark, float), np.asarray(light, float)
    return value[..., None] * (light - dark) + dark


def asphalt(rng, width, height):
    """Road: grey grain, darker tyre tracks, a dashed centre line."""
    grain = fractal_noise(rng, width, height, octaves=8, base=8, persistence=0.7)
    rgb = colourize(grain, (0.18, 0.18, 0.19), (0.45, 0.44, 0.43))
    x = np.linspace(0.0, 1.0, width)[None, :]
    tracks = 1.0 - 0.25 * (np.exp(-((x - 0.3) / 0.06) ** 2) + np.exp(-((x - 0.7) / 0.06) ** 2))
    rgb *= tracks[..., None]
    y = np.arange(height)[:, None]
    line = (np.abs(x - 0.5) < 0.012) & ((y // (height // 8)) % 2 == 0)
    rgb[line[..., :] & np.ones((height, 1), bool)] = (0.85, 0.82, 0.6)
    return rgb


def grass(rng, width, height):
    patches = fractal_noise(rng, width, height, octaves=7, base=6)
    blades = fractal_noise(rng, width, height, octaves=4, base=256, persistence=0.8)
    value = 0.6 * patches + 0.4 * blades
    return colourize(value, (0.08, 0.22, 0.05), (0.42, 0.62, 0.2))


def paint(rng, width, height):
    """Car paint: a red coat with orange peel, scratches and a darker lower half."""
    peel = fractal_noise(rng, width, height, octaves=6, base=32, persistence=0.6)
    rgb = colourize(peel, (0.55, 0.05, 0.04), (0.8, 0.12, 0.08))
    y = np.linspace(0.0, 1.0, height)[:, None, None]
    rgb *= 0.75 + 0.25 * (1.0 - y)
    for _ in range(60):
        r0, c0 = rng.integers(0, height), rng.integers(0, width)
        length, angle = rng.integers(20, 200), rng.random() * math.pi
        t = np.arange(length)
        rr = np.clip((r0 + t * math.sin(angle)).astype(int), 0, height - 1)
        cc = np.clip((c0 + t * math.cos(angle)).astype(int), 0, width - 1)
        rgb[rr, cc] = (0.85, 0.8, 0.78)
    return rgb


def leaves(rng, width, height):
    """Foliage with alpha: leaf blobs over transparent gaps."""
    shape = fractal_noise(rng, width, height, octaves=6, base=16, persistence=0.6)
    tone = fractal_noise(rng, width, height, octaves=5, base=8)
    rgb = colourize(tone, (0.05, 0.2, 0.04), (0.3, 0.55, 0.15))
    alpha = (shape > 0.35).astype(np.float64)
    return np.concatenate([rgb, alpha[..., None]], axis=2)


def write_image(path, pixels, quality=None):
    data = np.clip(np.round(pixels * 255.0), 0, 255).astype(np.uint8)
    mode = "RGBA" if data.shape[2] == 4 else "RGB"
    image = Image.fromarray(data, mode=mode)
    if quality is not None:
        image.save(path, quality=quality, subsampling=0, optimize=False)
    else:
        image.save(path, compress_level=6)


# ---- Models -----------------------------------------------------------------------------------

class Mesh:
    """Triangles with per-vertex position, normal, uv and RGBA colour (uchar)."""

    def __init__(self):
        self.positions, self.normals, self.uvs, self.colours, self.faces = [], [], [], [], []

    def vertex(self, p, n, uv, colour):
        self.positions.append(p)
        self.normals.append(n)
        self.uvs.append(uv)
        self.colours.append(colour)
        return len(self.positions) - 1

    def quad(self, corners, normal, uvs, colour):
        ids = [self.vertex(c, normal, uv, colour) for c, uv in zip(corners, uvs)]
        self.faces.append((ids[0], ids[1], ids[2], ids[3]))  # Blender writes quads as quads

    def triangle(self, corners, normal, uvs, colour):
        ids = [self.vertex(c, normal, uv, colour) for c, uv in zip(corners, uvs)]
        self.faces.append(tuple(ids))


def unit(v):
    n = math.sqrt(sum(c * c for c in v))
    return tuple(c / n for c in v)


def add_box(mesh, centre, size, colour, uv_scale=1.0):
    cx, cy, cz = centre
    hx, hy, hz = (s / 2.0 for s in size)
    faces = [
        ((1, 0, 0), [(hx, -hy, hz), (hx, -hy, -hz), (hx, hy, -hz), (hx, hy, hz)]),
        ((-1, 0, 0), [(-hx, -hy, -hz), (-hx, -hy, hz), (-hx, hy, hz), (-hx, hy, -hz)]),
        ((0, 1, 0), [(-hx, hy, hz), (hx, hy, hz), (hx, hy, -hz), (-hx, hy, -hz)]),
        ((0, -1, 0), [(-hx, -hy, -hz), (hx, -hy, -hz), (hx, -hy, hz), (-hx, -hy, hz)]),
        ((0, 0, 1), [(-hx, -hy, hz), (hx, -hy, hz), (hx, hy, hz), (-hx, hy, hz)]),
        ((0, 0, -1), [(hx, -hy, -hz), (-hx, -hy, -hz), (-hx, hy, -hz), (hx, hy, -hz)]),
    ]
    uvs = [(0, 0), (uv_scale, 0), (uv_scale, uv_scale), (0, uv_scale)]
    for normal, corners in faces:
        mesh.quad([(cx + x, cy + y, cz + z) for x, y, z in corners], normal, uvs, colour)


def add_wheel(mesh, centre, radius, width, segments, colour):
    """A cylinder along X with smooth side normals (Blender's 'shade smooth')."""
    cx, cy, cz = centre
    for i in range(segments):
        a0, a1 = 2 * math.pi * i / segments, 2 * math.pi * (i + 1) / segments
        ring = []
        for a in (a0, a1):
            y, z = math.cos(a), math.sin(a)
            ring.append(((cy + radius * y, cz + radius * z), (0.0, y, z)))
        (p0, n0), (p1, n1) = ring
        ids = [
            mesh.vertex((cx - width / 2, p0[0], p0[1]), n0, (i / segments, 0), colour),
            mesh.vertex((cx + width / 2, p0[0], p0[1]), n0, (i / segments, 1), colour),
            mesh.vertex((cx + width / 2, p1[0], p1[1]), n1, ((i + 1) / segments, 1), colour),
            mesh.vertex((cx - width / 2, p1[0], p1[1]), n1, ((i + 1) / segments, 0), colour),
        ]
        mesh.faces.append(tuple(ids))
        for side, sx in ((-1.0, -width / 2), (1.0, width / 2)):
            cap = [mesh.vertex((cx + sx, cy, cz), (side, 0, 0), (0.5, 0.5), colour)]
            for (p, _) in (ring if side > 0 else ring[::-1]):
                cap.append(mesh.vertex((cx + sx, p[0], p[1]), (side, 0, 0),
                                       (0.5 + 0.5 * (p[0] - cy) / radius,
                                        0.5 + 0.5 * (p[1] - cz) / radius), colour))
            mesh.faces.append(tuple(cap))


def car(rng):
    mesh = Mesh()
    body = (200, 30, 25, 255)
    add_box(mesh, (0, 0.55, 0), (1.8, 0.6, 4.2), body)
    add_box(mesh, (0, 1.1, -0.2), (1.6, 0.5, 2.2), body)
    return mesh


def wheels():
    mesh = Mesh()
    for x in (-0.9, 0.9):
        for z in (-1.35, 1.35):
            add_wheel(mesh, (x, 0.35, z), 0.35, 0.25, 20, (20, 20, 20, 255))
    return mesh


def foliage(rng, count):
    """A tree crown: `count` tiny leaf triangles scattered in an ellipsoid (most cover no pixel
    centre at the suite's sizes), each with its own tilt, normals pointing outwards."""
    mesh = Mesh()
    centres = rng.normal(size=(count, 3))
    centres /= np.linalg.norm(centres, axis=1)[:, None]
    centres *= rng.random((count, 1)) ** (1 / 3)
    centres *= (1.6, 1.9, 1.6)
    for c in centres:
        n = unit(tuple(c / (1.6, 1.9, 1.6)))
        tangent = unit(np.cross(n, (0.3, 1.0, 0.1)))
        bitangent = unit(np.cross(n, tangent))
        size = 0.012 + 0.02 * rng.random()
        corners = [c + size * np.asarray(tangent),
                   c + size * (-0.5 * np.asarray(tangent) + 0.87 * np.asarray(bitangent)),
                   c + size * (-0.5 * np.asarray(tangent) - 0.87 * np.asarray(bitangent))]
        u, v = rng.random(2) * 0.9
        green = int(60 + 100 * rng.random())
        mesh.triangle([tuple(p) for p in corners], n, [(u, v), (u + 0.05, v), (u, v + 0.05)],
                      (30, green, 20, 255))
    return mesh


def trunk():
    mesh = Mesh()
    add_box(mesh, (0, 1.0, 0), (0.25, 2.0, 0.25), (90, 60, 30, 255), uv_scale=2.0)
    return mesh


def house():
    mesh = Mesh()
    add_box(mesh, (0, 1.5, 0), (4.0, 3.0, 3.0), (200, 190, 170, 255), uv_scale=2.0)
    return mesh


def write_ply(path, mesh, binary, uv_first, normals, comment="Created in Blender version 4.1.1"):
    """Writes what Blender's PLY exporters write: vertex x y z [nx ny nz] and s t and
    red green blue alpha (uv before or after the colours), faces as `list uchar uint`."""
    props = ["float x", "float y", "float z"]
    if normals:
        props += ["float nx", "float ny", "float nz"]
    uv = ["float s", "float t"]
    colour = ["uchar red", "uchar green", "uchar blue", "uchar alpha"]
    props += uv + colour if uv_first else colour + uv
    header = ["ply", f"format {'binary_little_endian' if binary else 'ascii'} 1.0",
              f"comment {comment}", f"element vertex {len(mesh.positions)}"]
    header += [f"property {p}" for p in props]
    header += [f"element face {len(mesh.faces)}", "property list uchar uint vertex_indices",
               "end_header"]
    with open(path, "wb") as f:
        f.write(("\n".join(header) + "\n").encode("ascii"))
        for i in range(len(mesh.positions)):
            floats = list(mesh.positions[i]) + (list(mesh.normals[i]) if normals else [])
            st, rgba = mesh.uvs[i], mesh.colours[i]
            if binary:
                record = struct.pack("<%df" % len(floats), *floats)
                st_bytes, rgba_bytes = struct.pack("<2f", *st), struct.pack("<4B", *rgba)
                record += st_bytes + rgba_bytes if uv_first else rgba_bytes + st_bytes
                f.write(record)
            else:
                words = [f"{x:.6f}" for x in floats]
                st_words, rgba_words = [f"{x:.6f}" for x in st], [str(c) for c in rgba]
                words += st_words + rgba_words if uv_first else rgba_words + st_words
                f.write((" ".join(words) + "\n").encode("ascii"))
        for face in mesh.faces:
            if binary:
                f.write(struct.pack("<B%dI" % len(face), len(face), *face))
            else:
                f.write((f"{len(face)} " + " ".join(map(str, face)) + "\n").encode("ascii"))


# ---- The scene --------------------------------------------------------------------------------

def scene_json():
    lamps = [(-4.0, -6.0), (4.0, 2.0), (-4.0, 10.0)]
    objects = {
        "ground": {"mesh": "ground", "material": "ground", "texture": "grass",
                   "transform": [{"translate": [0, -0.01, 0]}]},
        "road": {"mesh": "road", "material": "road", "texture": "asphalt"},
        "house": {"mesh": "house", "material": "wall", "texture": "asphalt",
                  "transform": [{"rotate": {"axis": [0, 1, 0], "degrees": 15}},
                                {"translate": [-9, 0, -4]}]},
        "car": {"mesh": "car", "material": "paint", "texture": "paint", "outlined": True,
                "transform": [{"rotate": {"axis": [0, 1, 0], "degrees": -12}},
                              {"translate": [1.2, 0, 1]}]},
        "wheels": {"mesh": "wheels", "material": "tyre", "parent": "car"},
    }
    for i, (x, z) in enumerate([(-6.5, -9.0), (6.0, -3.0), (7.0, 8.0)]):
        objects[f"tree{i}Trunk"] = {"mesh": "trunk", "material": "bark", "texture": "asphalt",
                                    "transform": [{"translate": [x, 0, z]}]}
        objects[f"tree{i}Crown"] = {"mesh": "crown", "material": "leaf", "texture": "leaves",
                                    "parent": f"tree{i}Trunk",
                                    "transform": [{"scale": [1.0, 1.0 + 0.1 * i, 1.0]},
                                                  {"translate": [0, 3.2, 0]}]}
    for i, (x, z) in enumerate(lamps):
        objects[f"lamp{i}"] = {"mesh": "pole", "material": "metal",
                               "transform": [{"translate": [x, 0, z]}]}
    spots = {
        f"lamp{i}Spot": {"parent": f"lamp{i}", "position": [0, 4.6, 0],
                         "direction": [0.15 if x < 0 else -0.15, -1, 0], "exponent": 8,
                         "openingAngle": 55, "ambient": 0.02, "diffuse": 0.9, "specular": 0.5}
        for i, (x, _) in enumerate(lamps)
    }
    spots["headlight"] = {"parent": "car", "position": [0, 0.6, -2.15], "direction": [0, -0.15, -1],
                          "exponent": 16, "openingAngle": 30, "ambient": 0.0, "diffuse": 1.0,
                          "specular": 0.8}
    return {
        "format": "truelight-scene/1",
        "name": "assets",
        "description": "A street of Blender-like assets (binary and ASCII PLY with uchar vertex colours, uv before and after the colours, with and without normals; a foliage model of sub-pixel triangles) and large non-power-of-two photographic textures with mipmaps.",
        "meshes": {
            "ground": {"primitive": "plane", "size": [60, 60], "uvRepeat": [12, 12]},
            "road": {"primitive": "plane", "size": [5, 60], "uvRepeat": [1, 6]},
            "car": {"file": "models/car.ply"},
            "wheels": {"file": "models/wheels.ply"},
            "crown": {"file": "models/foliage.ply"},
            "trunk": {"file": "models/trunk.ply"},
            "house": {"file": "models/house.ply"},
            "pole": {"primitive": "cylinder", "radius": 0.08, "height": 4.8, "segments": 12},
        },
        "textures": {
            "grass": {"file": "textures/grass.jpg", "wrap": "repeat", "filter": "linear",
                      "mipmaps": True},
            "asphalt": {"file": "textures/asphalt.png", "wrap": "repeat", "filter": "linear",
                        "mipmaps": True},
            "paint": {"file": "textures/paint.jpg", "wrap": "clamp", "filter": "linear",
                      "mipmaps": True},
            "leaves": {"file": "textures/leaves.png", "wrap": "repeat", "filter": "nearest",
                       "mipmaps": True},
        },
        "materials": {
            "ground": {"ambient": 1, "diffuse": 0.9, "specular": 0.05, "shininess": 4},
            "road": {"ambient": 1, "diffuse": 0.8, "specular": 0.2, "shininess": 12},
            "wall": {"ambient": 1, "diffuse": 0.9, "specular": 0.1, "shininess": 6},
            "paint": {"ambient": 1, "diffuse": 0.9, "specular": 0.9, "shininess": 60},
            "tyre": {"ambient": 0.6, "diffuse": 0.3, "specular": 0.2, "shininess": 8},
            "bark": {"ambient": 1, "diffuse": 0.8, "specular": 0.05, "shininess": 3},
            "leaf": {"ambient": 1, "diffuse": 0.9, "specular": 0.3, "shininess": 20},
            "metal": {"ambient": 0.8, "diffuse": 0.6, "specular": 0.9, "shininess": 90},
        },
        "objects": objects,
        "lights": {
            "globalAmbient": [0.06, 0.06, 0.07],
            "sun": {"direction": [0.45, -1, 0.3], "ambient": 0.25, "diffuse": 0.9,
                    "specular": 0.6},
            "spots": spots,
        },
        "cameras": {
            "street": {"position": [0, 1.7, 14], "yaw": 0, "pitch": -4, "fovY": 60},
            "carClose": {"position": [4.2, 1.3, 4.5], "yaw": 38, "pitch": -10, "fovY": 50},
            "foliage": {"position": [1.5, 3.0, 2.0], "yaw": -55, "pitch": 8, "fovY": 55},
            "overview": {"position": [12, 9, 16], "yaw": 35, "pitch": -28, "fovY": 65},
        },
        "variants": {
            "night": {"lights": {"globalAmbient": [0.02, 0.02, 0.03], "sun": None}},
        },
    }


def suite_json():
    return {
        "format": "truelight-suite/1",
        "description": "The asset street (scripts/make_asset_scene.py) by day and by night from every camera.",
        "size": "640x360",
        "thresholds": "thresholds.json",
        "views": [{"scene": "assets.json", "variants": ["default", "night"]}],
    }


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out")
    parser.add_argument("--seed", type=int, default=2705)
    parser.add_argument("--thresholds", help="copied beside the suite as thresholds.json")
    args = parser.parse_args()
    rng = np.random.default_rng(args.seed)
    os.makedirs(os.path.join(args.out, "models"), exist_ok=True)
    os.makedirs(os.path.join(args.out, "textures"), exist_ok=True)
    tex = os.path.join(args.out, "textures")
    write_image(os.path.join(tex, "grass.jpg"), grass(rng, 2048, 2048), quality=90)
    write_image(os.path.join(tex, "asphalt.png"), asphalt(rng, 2048, 1550))
    write_image(os.path.join(tex, "paint.jpg"), paint(rng, 1250, 1282), quality=92)
    write_image(os.path.join(tex, "leaves.png"), leaves(rng, 1024, 1024))
    models = os.path.join(args.out, "models")
    # As Blender 4's exporter writes: binary, uv before the colours, normals.
    write_ply(os.path.join(models, "car.ply"), car(rng), binary=True, uv_first=True, normals=True)
    # As Blender 2.8's Python exporter wrote them: colours before uv.
    write_ply(os.path.join(models, "wheels.ply"), wheels(), binary=True, uv_first=False,
              normals=True, comment="Created by Blender 2.83.5 - www.blender.org")
    write_ply(os.path.join(models, "foliage.ply"), foliage(rng, 6000), binary=True,
              uv_first=False, normals=True)
    # ASCII, with and without normals (flat normals are then the loader's).
    write_ply(os.path.join(models, "trunk.ply"), trunk(), binary=False, uv_first=True,
              normals=True)
    write_ply(os.path.join(models, "house.ply"), house(), binary=False, uv_first=False,
              normals=False)
    with open(os.path.join(args.out, "assets.json"), "w") as f:
        json.dump(scene_json(), f, indent=1)
    with open(os.path.join(args.out, "suite.json"), "w") as f:
        json.dump(suite_json(), f, indent=1)
    if args.thresholds:
        with open(args.thresholds) as src, open(os.path.join(args.out, "thresholds.json"), "w") as dst:
            dst.write(src.read())
    return 0


if __name__ == "__main__":
    sys.exit(main())
