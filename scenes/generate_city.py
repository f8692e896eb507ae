#!/usr/bin/env python3
"""Writes city.json and head-paths/city_walk.csv: a night street for view-dependent level of detail.

A street 160 m long runs along -z between two rows of buildings (tessellated facade grids, so the
helicopter's spot light shows on them), with street lamps, parked cars, trees and benches on both
pavements: a few hundred objects and well over 200,000 triangles at full detail, most of them far
from where the viewer looks. The helicopter of helicopter.json circles over the street with its
beam lamp. The viewer walks down the pavement looking left, right and up (10 s at 100 Hz).
Everything comes from a fixed random seed, so the files are the same on every run.

Run: python3 scenes/generate_city.py   (writes scenes/city.json, scenes/head-paths/city_walk.csv)
"""
import importlib.util
import json
import math
import os
import random

HERE = os.path.dirname(os.path.abspath(__file__))


def _head_path_helpers():
    # The office head path's generator: its quaternions and keyframe easing (its folder name is not
    # a module name).
    path = os.path.join(HERE, "head-paths", "generate_office_lookaround.py")
    spec = importlib.util.spec_from_file_location("generate_office_lookaround", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


_HELPERS = _head_path_helpers()
qmul = _HELPERS.qmul
axis_angle = _HELPERS.axis_angle
RANDOM = random.Random(20261224)
STREET_HALF_WIDTH = 9.0   # kerb to kerb, metres
PAVEMENT = 4.0            # pavement width in front of the facades
BLOCKS = 12               # buildings per side
BLOCK_LENGTH = 13.0


def lit(ambient, diffuse, emission=None, specular=None, shininess=None):
    material = {"ambient": [*ambient, 1], "diffuse": [*diffuse, 1]}
    if emission:
        material["emission"] = [*emission, 1]
    if specular:
        material["specular"] = [*specular, 1]
        material["shininess"] = shininess or 32
    return material


def grey(value):
    return (value, value, value)


def buildings(objects):
    facade_texture = {"image": "textures/office_facade.png", "filter": "bilinear", "env": "modulate"}
    for side in (-1, 1):
        x = side * (STREET_HALF_WIDTH + PAVEMENT)
        for b in range(BLOCKS):
            height = RANDOM.choice([12, 15, 18, 21, 24])
            z = 10.0 - b * BLOCK_LENGTH - BLOCK_LENGTH / 2
            name = f"building_{'l' if side < 0 else 'r'}{b}"
            # The facade faces the street (+x on the left side, -x on the right), 0.5 m cells.
            objects.append({
                "name": name + "_facade",
                "primitive": {"type": "grid", "size": [BLOCK_LENGTH - 1.0, height],
                              "segments": [int((BLOCK_LENGTH - 1.0) * 2), height * 2]},
                "transform": {"translate": [x, height / 2, z], "rotate_deg": [90, -90 * side, 0]},
                "texture": facade_texture,
                "material": lit(grey(0.4), grey(0.85), emission=grey(0.45 + 0.1 * RANDOM.random()))})
            objects.append({
                "name": name + "_roof",
                "primitive": {"type": "grid", "size": [12.0, BLOCK_LENGTH - 1.0], "segments": [6, 6]},
                "transform": {"translate": [x + side * 6.0, height, z]},
                "material": lit(grey(0.15), grey(0.25))})


def street_furniture(objects):
    # Lamps every 16 m on both kerbs: a pole and a glowing (unlit) globe.
    for side in (-1, 1):
        for k in range(10):
            x = side * (STREET_HALF_WIDTH + 0.6)
            z = 6.0 - k * 16.0
            name = f"lamp_{'l' if side < 0 else 'r'}{k}"
            objects.append({"name": name + "_pole",
                            "primitive": {"type": "cylinder", "radius": 0.09, "height": 5.0, "segments": 48},
                            "transform": {"translate": [x, 2.5, z]},
                            "material": lit(grey(0.2), grey(0.3), specular=grey(0.5), shininess=40)})
            objects.append({"name": name + "_globe",
                            "primitive": {"type": "sphere", "radius": 0.35, "segments": 40, "rings": 20},
                            "transform": {"translate": [x, 5.2, z]}, "color": [1.0, 0.86, 0.55, 1]})
    # Parked cars along both kerbs: a rounded body, a cabin and four wheels.
    for side in (-1, 1):
        for k in range(15):
            x = side * (STREET_HALF_WIDTH - 1.2)
            z = 2.0 - k * 10.5 - RANDOM.uniform(0.0, 3.0)
            name = f"car_{'l' if side < 0 else 'r'}{k}"
            paint = RANDOM.choice([(0.5, 0.05, 0.04), (0.1, 0.15, 0.4), (0.6, 0.6, 0.6), (0.08, 0.08, 0.08),
                                   (0.2, 0.35, 0.2)])
            body = lit(tuple(c * 0.6 for c in paint), paint, specular=grey(0.6), shininess=60)
            objects.append({"name": name + "_body",
                            "primitive": {"type": "sphere", "radius": 1.0, "segments": 40, "rings": 20},
                            "transform": {"translate": [x, 0.75, z], "scale": [0.9, 0.45, 2.2]},
                            "material": body})
            objects.append({"name": name + "_cabin", "primitive": {"type": "box", "size": [1.5, 0.6, 2.0]},
                            "transform": {"translate": [x, 1.35, z + 0.2]},
                            "material": lit(grey(0.05), grey(0.1), specular=grey(0.8), shininess=90)})
            for w, (dx, dz) in enumerate([(-0.8, -1.3), (0.8, -1.3), (-0.8, 1.3), (0.8, 1.3)]):
                objects.append({"name": f"{name}_wheel{w}",
                                "primitive": {"type": "cylinder", "radius": 0.33, "height": 0.25, "segments": 32},
                                "transform": {"translate": [x + dx, 0.33, z + dz], "rotate_deg": [0, 0, 90]},
                                "material": lit(grey(0.03), grey(0.05))})
    # Trees between the lamps, on the pavements: a trunk and a crown.
    for side in (-1, 1):
        for k in range(12):
            x = side * (STREET_HALF_WIDTH + 2.2)
            z = -2.0 - k * 13.0 + RANDOM.uniform(-1.5, 1.5)
            size = RANDOM.uniform(1.6, 2.4)
            name = f"tree_{'l' if side < 0 else 'r'}{k}"
            objects.append({"name": name + "_trunk",
                            "primitive": {"type": "cylinder", "radius": 0.18, "height": 3.0, "segments": 24},
                            "transform": {"translate": [x, 1.5, z]},
                            "material": lit((0.12, 0.08, 0.05), (0.25, 0.16, 0.1))})
            objects.append({"name": name + "_crown",
                            "primitive": {"type": "sphere", "radius": size, "segments": 40, "rings": 20},
                            "transform": {"translate": [x, 3.0 + size * 0.8, z], "scale": [1.0, 1.2, 1.0]},
                            "material": lit((0.03, 0.08, 0.03), (0.08, 0.25, 0.08))})
    # Benches facing the street.
    for side in (-1, 1):
        for k in range(6):
            x = side * (STREET_HALF_WIDTH + 3.2)
            z = -10.0 - k * 25.0
            objects.append({"name": f"bench_{'l' if side < 0 else 'r'}{k}", "primitive": {"type": "box",
                            "size": [0.5, 0.45, 1.8]}, "transform": {"translate": [x, 0.45, z]},
                            "material": lit((0.15, 0.1, 0.06), (0.35, 0.22, 0.12))})


def helicopter(objects):
    metal = lit(grey(0.3), (0.35, 0.37, 0.4), emission=(0.06, 0.06, 0.07))
    objects += [
        {"name": "helicopter_body", "primitive": {"type": "sphere", "radius": 1.0, "segments": 16, "rings": 8},
         "transform": {"scale": [1.2, 1.0, 2.0]}, "material": metal},
        {"name": "helicopter_tail", "primitive": {"type": "box", "size": [0.3, 0.3, 4.0]},
         "transform": {"translate": [0, 0.3, 3.6]}, "material": metal},
        {"name": "helicopter_rotor", "primitive": {"type": "box", "size": [5.6, 0.08, 0.3]},
         "transform": {"translate": [0, 1.1, 0]}, "material": lit(grey(0.2), grey(0.2))},
        {"name": "helicopter_beacon", "primitive": {"type": "sphere", "radius": 0.22, "segments": 8, "rings": 4},
         "transform": {"translate": [0, 0.5, 5.5]}, "color": [1.0, 0.12, 0.08, 1]},
        {"name": "beam_cone", "primitive": {"type": "cone", "radius": 4.0, "height": 16.0, "segments": 24,
                                             "cap": False},
         "transform": {"translate": [0, -8.0, 0]}, "color": [0.05, 0.047, 0.04, 1],
         "vertex_colors": {"axis": "y", "from": [0, 0, 0, 1], "to": [1, 1, 1, 1]},
         "render": {"cull": "none", "blend": "additive", "depth_write": False}},
    ]


def scene():
    objects = [{"name": "ground", "primitive": {"type": "grid", "size": 240, "segments": 120},
                "transform": {"translate": [0, 0, -70]},
                "texture": {"image": "textures/night_ground.png", "filter": "bilinear", "wrap": "repeat",
                            "env": "modulate", "uv_scale": [24, 24]},
                "material": lit(grey(0.5), grey(0.8))}]
    buildings(objects)
    street_furniture(objects)
    helicopter(objects)
    return {
        "version": 1,
        "camera": {"position": [4.0, 1.7, 8.0], "target": [2.0, 3.0, -20.0], "up": [0, 1, 0], "fov_y_deg": 50,
                   "near": 0.3, "far": 400},
        "background": [0.01, 0.012, 0.03],
        "light_model": {"ambient": [0.08, 0.08, 0.1, 1]},
        "lights": [
            {"name": "helicopter_lamp", "position": [0, 0, 0, 1], "spot_direction": [0, -1, 0], "spot_cutoff": 14,
             "spot_exponent": 8, "diffuse": [0.16, 0.15, 0.13, 1], "specular": [0.1, 0.1, 0.1, 1]},
            {"name": "moon", "position": [-0.3, 0.6, 0.5, 0], "diffuse": [0.08, 0.09, 0.14, 1]},
        ],
        # Levels of detail: full detail within 10 degrees of the gaze and for anything larger than
        # 48 px in radius; coarser beyond 10, 25 and 45 degrees, or below 48, 24 and 12 px.
        "lod": {"eccentricity_deg": [10, 25, 45], "radius_px": [48, 24, 12], "hysteresis": 0.15},
        "objects": objects,
        "scene_graph": {
            "head_path": "head-paths/city_walk.csv",
            "nodes": [
                {"name": "helicopter", "orbit": {"centre": [0, 0, -30], "radius": 14, "height": 16, "period": -24,
                                                 "phase": 270},
                 "spin": {"axis": [0, 1, 0], "period": -24, "phase": 90}},
                {"name": "helicopter_body", "parent": "helicopter"},
                {"name": "helicopter_tail", "parent": "helicopter"},
                {"name": "helicopter_beacon", "parent": "helicopter"},
                {"name": "helicopter_rotor", "parent": "helicopter", "spin": {"axis": [0, 1, 0], "period": 0.45}},
                {"name": "lamp_mount", "parent": "helicopter",
                 "transform": {"translate": [0, -1.0, -1.2], "rotate_deg": [0, -150, 0]},
                 "swing": {"axis": [0, 1, 0], "amplitude": 60, "period": 4, "phase": 30}},
                {"name": "lamp_aim", "parent": "lamp_mount", "transform": {"rotate_deg": [60, 0, 0]}},
                {"name": "beam_cone", "parent": "lamp_aim"},
            ],
            "lights": [{"light": 0, "parent": "lamp_aim",
                        "controller": {"type": "beam", "dist_min": 1, "dist_max": 10, "c0": 5, "c1": 5, "c2": 6}}],
            "beams": [{"object": "beam_cone", "light": 0}],
            "flares": [{"light": 0, "color": [1.0, 0.95, 0.85], "gain": 0.7, "core_deg": 1.0, "radius_deg": 35,
                        "facing_exponent": 16, "rays": 6, "ray_length_deg": 5}],
        },
    }


# --- the head path: walking down the left pavement, looking around ---------------------------
RATE_HZ = 100
DURATION_S = 10.0
# (time s, azimuth deg, elevation deg): azimuth > 0 turns right, elevation > 0 looks up.
KEYFRAMES = [(0.0, 0.0, 2.0), (1.5, -40.0, 5.0), (2.5, -40.0, 8.0), (4.0, 35.0, 4.0), (5.0, 35.0, 4.0),
             (6.5, 5.0, 30.0), (7.5, 10.0, 32.0), (9.0, -10.0, 0.0), (10.0, 0.0, 2.0)]


def head_path_lines():
    yield "# gazelight head trace: city_walk (scripted; see scenes/generate_city.py)."
    yield "# Walking down the left pavement of city.json at 1 m/s, looking left, right and up; 10 s at 100 Hz."
    yield "t,x,y,z,qw,qx,qy,qz"
    for i in range(int(DURATION_S * RATE_HZ) + 1):
        t = i / RATE_HZ
        azimuth, elevation = _HELPERS.head_angles(t, KEYFRAMES)
        q = qmul(axis_angle((0.0, 1.0, 0.0), -azimuth), axis_angle((1.0, 0.0, 0.0), elevation))
        x = -(STREET_HALF_WIDTH + 1.5) + 0.03 * math.sin(2.0 * math.pi * 0.9 * t)
        y = 1.70 + 0.02 * math.sin(2.0 * math.pi * 1.8 * t)
        z = 8.0 - 1.0 * t
        yield f"{t:.2f},{x:.6f},{y:.6f},{z:.6f},{q[0]:.7f},{q[1]:.7f},{q[2]:.7f},{q[3]:.7f}"


def main():
    header = ("// gazelight city scene, written by scenes/generate_city.py (do not edit: run it): a night street of\n"
              "// buildings, street lamps, parked cars and trees with the helicopter of helicopter.json overhead,\n"
              "// for view-dependent level of detail (\"lod\", docs/scene-format.md).\n"
              "//   gazelight run city --frames 120\n")
    with open(os.path.join(HERE, "city.json"), "w", encoding="utf-8") as out:
        out.write(header)
        out.write(json.dumps(scene(), indent=1))
        out.write("\n")
    with open(os.path.join(HERE, "head-paths", "city_walk.csv"), "w", encoding="utf-8") as out:
        out.write("\n".join(head_path_lines()) + "\n")


if __name__ == "__main__":
    main()
