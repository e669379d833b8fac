#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
# scenes/generators/blobby.py — writes scenes/blobby.json: Blinn's exponential blobs and
# cylinder components (docs/scene-format.md, "blob").
#
# Usage: python3 scenes/generators/blobby.py > scenes/blobby.json
# The components are placed by geometry here (a benzene ring's atoms, a trefoil knot's polyline,
# a cube's edges, a seeded foam on a torus), so no coordinate is typed by hand.
import json
import math
import random


def r3(v):
    return [round(x, 5) for x in v]


def sphere(c, radius, strength=1.0):
    return {"center": r3(c), "radius": radius, "strength": strength}


def cylinder(a, b, radius, strength=1.0):
    return {"from": r3(a), "to": r3(b), "radius": radius, "strength": strength}


# Benzene, C6H6, in Blinn's exponential field: six carbons on a ring of radius 1.4 and a hydrogen
# 1.1 beyond each.
benzene = []
for k in range(6):
    a = math.pi / 3 * k
    benzene.append(sphere([1.4 * math.cos(a), 0, 1.4 * math.sin(a)], 0.62, 1.0))
    benzene.append(sphere([2.5 * math.cos(a), 0, 2.5 * math.sin(a)], 0.42, 0.75))

# A trefoil knot as a closed polyline of 48 cylinders (polynomial field: a smooth tube).
def trefoil(u):
    return [math.sin(u) + 2 * math.sin(2 * u), math.cos(u) - 2 * math.cos(2 * u), -math.sin(3 * u)]


knot_points = [trefoil(2 * math.pi * k / 48) for k in range(48)]
knot = [cylinder(knot_points[k], knot_points[(k + 1) % 48], 0.55, 1.0) for k in range(48)]

# A cube's twelve edges as exponential cylinders, with a negative sphere hollowing its centre.
corners = [[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)]
edges = [cylinder(p, q, 0.32, 1.0) for i, p in enumerate(corners) for q in corners[i + 1:]
         if sum(abs(a - b) for a, b in zip(p, q)) == 2]
frame = edges + [sphere([0, 0, 0], 0.9, -0.6)]

# Foam: 1,500 exponential spheres scattered on a torus (major 2.4, minor 0.55), seeded.
rng = random.Random(26)
foam = []
for _ in range(1500):
    u, v = rng.uniform(0, 2 * math.pi), rng.uniform(0, 2 * math.pi)
    rad = 0.55 * math.sqrt(rng.uniform(0, 1))
    p = [(2.4 + rad * math.cos(v)) * math.cos(u), rad * math.sin(v), (2.4 + rad * math.cos(v)) * math.sin(u)]
    foam.append(sphere(p, round(rng.uniform(0.07, 0.13), 4), 1.0))

scene = {
    "lanecast": 1,
    "image": {"width": 960, "height": 540},
    "camera": {"eye": [0, 7.5, -13], "target": [0, 1.0, 0.8], "fov": 46},
    "background": [0.04, 0.05, 0.08],
    "ambient": [0.12, 0.12, 0.14],
    "materials": {
        "carbon": {"color": [0.35, 0.75, 0.55], "ks": 0.5, "shininess": 70},
        "rope": {"color": [0.85, 0.45, 0.25], "ks": 0.5, "shininess": 50},
        "steel": {"color": [0.6, 0.65, 0.8], "ks": 0.7, "shininess": 110},
        "foam": {"color": [0.92, 0.88, 0.75], "ks": 0.3, "shininess": 30},
        "floor": {"color": [0.5, 0.5, 0.48], "ka": 0.2, "kd": 0.8}
    },
    "lights": [
        {"type": "point", "position": [-6, 11, -8], "intensity": 0.85},
        {"type": "point", "position": [8, 7, -6], "intensity": 0.35, "shadows": False}
    ],
    "objects": [
        {"type": "plane", "material": "floor", "normal": [0, 1, 0], "point": [0, 0, 0]},
        {"type": "blob", "field": "exponential", "threshold": 0.3, "material": "carbon", "components": benzene,
         "transform": [{"rotate": [-35, 0, 0]}, {"scale": 0.85}, {"translate": [-4.6, 2.0, 2.2]}]},
        {"type": "blob", "threshold": 0.5, "material": "rope", "components": knot,
         "transform": [{"rotate": [-60, 0, 0]}, {"scale": 0.62}, {"translate": [0.2, 1.7, 3.4]}]},
        {"type": "blob", "field": "exponential", "threshold": 0.35, "material": "steel", "components": frame,
         "transform": [{"rotate": [20, 35, 0]}, {"translate": [4.4, 1.75, 2.0]}]},
        {"type": "blob", "field": "exponential", "threshold": 0.45, "material": "foam", "components": foam,
         "transform": [{"rotate": [-8, 0, 0]}, {"translate": [0, 0.9, -2.8]}]}
    ]
}

header = """// Blinn's exponential blobs and cylinder components (docs/scene-format.md, "blob"), written by
// scenes/generators/blobby.py: back row, a benzene ring (exponential spheres), a trefoil knot of
// 48 cylinders (polynomial field) and a cube's edges as exponential cylinders hollowed by a
// negative sphere; in front, a foam of 1,500 exponential spheres on a torus (split into cells).
"""
text = json.dumps(scene, separators=(",", ":"))
for key in ('{"type"', '{"center"', '{"from"'):  # an object or a component per line
    text = text.replace(key, "\n " + key)
print(header + text)
