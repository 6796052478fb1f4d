#!/usr/bin/env python3
"""Writes scenes/street/street.json: the course's TP2 street with the course's numbers.

The scene is generated (12 trees at a seeded random scale) and the output is committed; a test
runs this script again and checks that the committed file is what it writes.
Usage: make_street_scene.py [OUTPUT]   (default: scenes/street/street.json beside this repo)
"""
import json
import random
import sys
from pathlib import Path

TREE_SEED = 2705  # the course number: any fixed seed would do


def vec(*v):
    return [round(float(x), 6) for x in v]


def translate(x, y, z):
    return {"translate": vec(x, y, z)}


def rotate_y(degrees):
    return {"rotate": {"axis": [0, 1, 0], "degrees": degrees}}


def rotate_x(degrees):
    return {"rotate": {"axis": [1, 0, 0], "degrees": degrees}}


def scale(s):
    return {"scale": s}


def meshes():
    return {
        "ground": {"primitive": "plane", "size": [100, 50], "uvRepeat": [10, 5]},
        "road": {"primitive": "plane", "size": [100, 5], "uvRepeat": [20, 1]},
        "treeTrunk": {"primitive": "cylinder", "radius": 0.15, "height": 1.2, "segments": 12},
        "treeFoliage": {"primitive": "cone", "radius": 0.8, "height": 2.0, "segments": 16},
        "lampPole": {"primitive": "cylinder", "radius": 0.08, "height": 5.45, "segments": 12},
        "lampArm": {"primitive": "box", "size": [2.9, 0.08, 0.08]},
        "lampBulb": {"primitive": "sphere", "radius": 0.15, "segments": 12, "rings": 6},
        "carBody": {"primitive": "box", "size": [3.4, 0.5, 1.2]},
        "carCabin": {"primitive": "box", "size": [1.8, 0.5, 1.1]},
        "wheel": {"primitive": "cylinder", "radius": 0.3, "height": 0.2, "segments": 20},
        "windowFrontBack": {"primitive": "box", "size": [0.02, 0.4, 1.0]},
        "windowSide": {"primitive": "box", "size": [0.8, 0.38, 0.02]},
        "carLight": {"primitive": "box", "size": [0.04, 0.12, 0.25]},
    }


def textures():
    def tex(file, wrap, filt, mipmaps=False):
        return {"file": f"../textures/{file}", "wrap": wrap, "filter": filt, "mipmaps": mipmaps}

    return {
        "grass": tex("grass.png", "repeat", "linear", True),
        "road": tex("road.png", "repeat", "linear", True),
        "tree": tex("tree.png", "repeat", "nearest"),
        "lamp": tex("lamp.png", "repeat", "linear"),
        "lampBulb": tex("lamp_bulb.png", "clamp", "nearest"),
        "window": tex("window.png", "clamp", "nearest"),
        "carPaint": tex("car_paint.png", "clamp", "linear"),
        "tire": tex("tire.png", "clamp", "linear"),
        "headlight": tex("headlight.png", "clamp", "linear"),
        "brakelight": tex("brakelight.png", "clamp", "linear"),
    }


def cubemaps():
    def faces(prefix):
        return {f"{sign}{axis}": f"../textures/sky/{prefix}_{'p' if sign == '+' else 'n'}{axis}.png"
                for axis in "xyz" for sign in "+-"}

    return {"day": {"faces": faces("day")}, "night": {"faces": faces("night")}}


def materials():
    # (ambient, specular, shininess) as the course gives them; diffuse 1 throughout.
    def mat(ambient, specular, shininess, emission=0):
        return {"emission": emission, "ambient": ambient, "diffuse": 1, "specular": specular,
                "shininess": shininess}

    return {
        "default": mat(1, 0.7, 10),
        "grass": mat(0.8, 0.05, 100),
        "street": mat(0.7, 0.025, 300),
        "lamp": mat(0.8, 0.7, 10),
        "window": mat(1, 1, 2),
        "bulb": mat(0.8, 0.7, 10),  # emissive at night (variant "night")
    }


LAMP_X = [-40, -20, 0, 20, 40]
LAMP_Z = -3.5
CAR_POSITION = (2.0, 0.0, 1.1)


def objects():
    objs = {
        "ground": {"mesh": "ground", "material": "grass", "texture": "grass",
                   "transform": [translate(0, -0.1, 0)]},
        "road": {"mesh": "road", "material": "street", "texture": "road"},
    }
    rng = random.Random(TREE_SEED)
    for i in range(12):
        side = 1 if i % 2 == 0 else -1
        x = -44 + i * 8 + rng.uniform(-1.5, 1.5)
        z = side * rng.uniform(4.5, 7.0)
        s = rng.uniform(0.6, 1.2)
        objs[f"tree{i}"] = {"transform": [scale(round(s, 4)), translate(round(x, 3), 0, round(z, 3))]}
        objs[f"tree{i}Trunk"] = {"parent": f"tree{i}", "mesh": "treeTrunk", "material": "grass",
                                 "texture": "tree", "outlined": True}
        objs[f"tree{i}Foliage"] = {"parent": f"tree{i}", "mesh": "treeFoliage",
                                   "material": "grass", "texture": "tree", "outlined": True,
                                   "transform": [translate(0, 1.0, 0)]}
    for i, x in enumerate(LAMP_X):
        # The lamp's arm points to lamp-local -x; a quarter turn about +Y puts it over the road.
        objs[f"lamp{i}"] = {"transform": [rotate_y(90), translate(x, 0, LAMP_Z)]}
        objs[f"lamp{i}Pole"] = {"parent": f"lamp{i}", "mesh": "lampPole", "material": "lamp",
                                "texture": "lamp", "outlined": True}
        objs[f"lamp{i}Arm"] = {"parent": f"lamp{i}", "mesh": "lampArm", "material": "lamp",
                               "texture": "lamp", "outlined": True,
                               "transform": [translate(-1.42, 5.41, 0)]}
        objs[f"lamp{i}Bulb"] = {"parent": f"lamp{i}", "mesh": "lampBulb", "material": "bulb",
                                "texture": "lampBulb", "outlined": True,
                                "transform": [translate(-2.77, 5.38, 0)]}
    objs["car"] = {"transform": [rotate_y(0), translate(*CAR_POSITION)]}
    objs["carBody"] = {"parent": "car", "mesh": "carBody", "material": "default",
                       "texture": "carPaint", "outlined": True,
                       "transform": [translate(0, 0.6, 0)]}
    objs["carCabin"] = {"parent": "car", "mesh": "carCabin", "material": "default",
                        "texture": "carPaint", "transform": [translate(0.1, 1.1, 0)]}
    for i, (x, z) in enumerate([(-1.1, -0.6), (-1.1, 0.6), (1.1, -0.6), (1.1, 0.6)]):
        # The cylinder's axis is +Y: a quarter turn about +X lays it along the axle (z).
        objs[f"wheel{i}"] = {"parent": "car", "mesh": "wheel", "material": "default",
                             "texture": "tire", "outlined": True,
                             "transform": [translate(0, -0.1, 0), rotate_x(90), translate(x, 0.3, z)]}
    windows = [
        ("windowFront", "windowFrontBack", (-0.815, 1.1, 0)),
        ("windowBack", "windowFrontBack", (1.015, 1.1, 0)),
        ("windowLeftFront", "windowSide", (-0.35, 1.1, 0.565)),
        ("windowLeftBack", "windowSide", (0.55, 1.1, 0.565)),
        ("windowRightFront", "windowSide", (-0.35, 1.1, -0.565)),
        ("windowRightBack", "windowSide", (0.55, 1.1, -0.565)),
    ]
    for name, mesh, (x, y, z) in windows:
        objs[name] = {"parent": "car", "mesh": mesh, "material": "window", "texture": "window",
                      "glass": True, "transform": [translate(x, y, z)]}
    for side, z in (("Left", 0.45), ("Right", -0.45)):
        objs[f"headlight{side}"] = {"parent": "car", "mesh": "carLight", "material": "default",
                                    "texture": "headlight", "transform": [translate(-1.71, 0.64, z)]}
        objs[f"brakelight{side}"] = {"parent": "car", "mesh": "carLight", "material": "default",
                                     "texture": "brakelight", "transform": [translate(1.71, 0.64, z)]}
    return objs


def lights():
    spots = {}
    for i in range(len(LAMP_X)):
        spots[f"lamp{i}Spot"] = {"parent": f"lamp{i}", "position": [-2.77, 5.2, 0],
                                 "direction": [0, -1, 0], "exponent": 6, "openingAngle": 60,
                                 "ambient": 0.02, "diffuse": 0.8, "specular": 0.4,
                                 "enabled": False}
    # Car-local: the car's front is -x; "Left" names its +z side. The course's ∓0.45.
    for side, z in (("Right", -0.45), ("Left", 0.45)):
        spots[f"headlight{side}Spot"] = {"parent": "car", "position": [-1.6, 0.64, z],
                                         "direction": [-10, -1, 0], "exponent": 4,
                                         "openingAngle": 30, "ambient": 0.01, "diffuse": 1,
                                         "specular": 0.4}
    for side, z in (("Right", -0.45), ("Left", 0.45)):
        spots[f"brakelight{side}Spot"] = {"parent": "car", "position": [1.6, 0.64, z],
                                          "direction": [10, -1, 0], "exponent": 4,
                                          "openingAngle": 60, "ambient": [0.01, 0, 0],
                                          "diffuse": [1, 0, 0], "specular": [0.4, 0, 0]}
    return {
        "globalAmbient": [0.05, 0.05, 0.05],
        "sun": {"direction": [0.5, -1, 0.5], "ambient": 0.2, "diffuse": 1, "specular": 0.5},
        "spots": spots,
    }


def cameras():
    return {
        "overview": {"position": [-12, 6, 12], "yaw": -45, "pitch": -19.5, "fovY": 70,
                     "near": 0.1, "far": 100},
        "close": {"position": [-3, 1.5, 5], "yaw": -52, "pitch": -8, "fovY": 70,
                  "near": 0.1, "far": 100},
        "street": {"position": [-15, 1.7, 0.5], "yaw": -90, "pitch": -5, "fovY": 70,
                   "near": 0.1, "far": 100},
        "above": {"position": [2, 14, 12], "yaw": 0, "pitch": -50, "fovY": 70,
                  "near": 0.1, "far": 100},
    }


def variants():
    return {
        "night": {
            "lights": {"sun": None,
                       "spots": {f"lamp{i}Spot": {"enabled": True} for i in range(len(LAMP_X))}},
            "materials": {"bulb": {"emission": [0.8, 0.7, 0.5]}},
            "skybox": "night",
        }
    }


def scene():
    return {
        "format": "truelight-scene/1",
        "name": "street",
        "description": "The course's TP2 street: road, ground, 12 trees, 5 lamps and a car.",
        "meshes": meshes(),
        "textures": textures(),
        "cubemaps": cubemaps(),
        "materials": materials(),
        "objects": objects(),
        "lights": lights(),
        "skybox": "day",
        "cameras": cameras(),
        "variants": variants(),
    }


def main():
    out = Path(sys.argv[1]) if len(sys.argv) > 1 else (
        Path(__file__).resolve().parent.parent / "scenes" / "street" / "street.json")
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(scene(), indent=2) + "\n")


if __name__ == "__main__":
    main()
