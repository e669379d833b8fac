#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
# scenes/generators/implicit_surfaces.py — writes scenes/implicit.json: classic algebraic
# surfaces as "poly" objects (docs/scene-format.md, "polynomial surfaces").
#
# Usage: python3 scenes/generators/implicit_surfaces.py > scenes/implicit.json
# Each surface is written as a polynomial in x, y, z (dicts of exponent triples), expanded here
# and emitted as its non-zero terms [i, j, k, c]: the JSON is the surface's own expansion, not a
# hand-typed coefficient list.
import json
import math


def var(i, j, k, c=1.0):
    return {(i, j, k): c}


X, Y, Z = var(1, 0, 0), var(0, 1, 0), var(0, 0, 1)


def const(c):
    return {(0, 0, 0): float(c)}


def add(*ps):
    out = {}
    for p in ps:
        for e, c in p.items():
            out[e] = out.get(e, 0.0) + c
    return {e: c for e, c in out.items() if c != 0.0}


def scale(p, s):
    return {e: c * s for e, c in p.items()}


def mul(*ps):
    out = const(1)
    for p in ps:
        prod = {}
        for e1, c1 in out.items():
            for e2, c2 in p.items():
                e = (e1[0] + e2[0], e1[1] + e2[1], e1[2] + e2[2])
                prod[e] = prod.get(e, 0.0) + c1 * c2
        out = {e: c for e, c in prod.items() if c != 0.0}
    return out


def power(p, n):
    return mul(*([p] * n)) if n > 0 else const(1)


def sub(a, b):
    return add(a, scale(b, -1.0))


def chebyshev(n, v):
    t0, t1 = const(1), v
    for _ in range(n - 1):
        t0, t1 = t1, sub(scale(mul(v, t1), 2.0), t0)
    return t1


R2 = add(power(X, 2), power(Y, 2), power(Z, 2))  # x^2 + y^2 + z^2

# Steiner's Roman surface (degree 4): x^2 y^2 + y^2 z^2 + z^2 x^2 - xyz = 0.
steiner = sub(add(mul(X, X, Y, Y), mul(Y, Y, Z, Z), mul(Z, Z, X, X)), mul(X, Y, Z))

# Kummer's quartic with 16 nodes: (r^2 - mu^2)^2 - lambda p q r s, the four planes of a
# tetrahedron, lambda = (3 mu^2 - 1) / (3 - mu^2).
mu2 = 1.69
lam = (3 * mu2 - 1) / (3 - mu2)
s2 = math.sqrt(2.0)
planes = [add(const(1), scale(Z, -1), scale(X, -s2)), add(const(1), scale(Z, -1), scale(X, s2)),
          add(const(1), Z, scale(Y, s2)), add(const(1), Z, scale(Y, -s2))]
kummer = sub(power(sub(R2, const(mu2)), 2), scale(mul(*planes), lam))

# Taubin's heart (degree 6), z up: (x^2 + 9/4 y^2 + z^2 - 1)^3 - x^2 z^3 - 9/80 y^2 z^3 = 0.
heart = sub(power(add(power(X, 2), scale(power(Y, 2), 9 / 4), power(Z, 2), const(-1)), 3),
            add(mul(X, X, Z, Z, Z), scale(mul(Y, Y, Z, Z, Z), 9 / 80)))

# Barth's sextic (65 nodes): 4 (p^2 x^2 - y^2)(p^2 y^2 - z^2)(p^2 z^2 - x^2) - (1 + 2p)(r^2 - 1)^2,
# p the golden ratio.
phi = (1 + math.sqrt(5)) / 2
p2 = phi * phi
barth = sub(scale(mul(sub(scale(power(X, 2), p2), power(Y, 2)), sub(scale(power(Y, 2), p2), power(Z, 2)),
                      sub(scale(power(Z, 2), p2), power(X, 2))), 4.0),
            scale(power(sub(R2, const(1)), 2), 1 + 2 * phi))

# Chmutov's octic: T8(x) + T8(y) + T8(z) = 0, T8 the Chebyshev polynomial (degree 8).
chmutov = add(chebyshev(8, X), chebyshev(8, Y), chebyshev(8, Z))

# The piriform (a pear, degree 4): x^4 - x^3 + y^2 + z^2 = 0, x in [0, 1].
piriform = add(power(X, 4), scale(power(X, 3), -1), power(Y, 2), power(Z, 2))

# A torus as a poly (degree 4), axis y, R = 1, r = 0.35: (r^2 + R^2 - r^2)^2 - 4 R^2 (x^2 + z^2),
# beside the `torus` object of the same radii (tests/test_poly.cpp holds the two to a bound).
major, minor = 1.0, 0.35
torus = sub(power(add(R2, const(major * major - minor * minor)), 2),
            scale(add(power(X, 2), power(Z, 2)), 4 * major * major))


def poly(p, lo, hi, material, transform, degree=None):
    terms = [[e[0], e[1], e[2], float("%.17g" % c)] for e, c in sorted(p.items(), reverse=True)]
    obj = {"type": "poly", "material": material}
    if degree:
        obj["degree"] = degree
    obj.update({"terms": terms, "clip": {"min": lo, "max": hi}, "transform": transform})
    return obj


def at(x, z, s=1.0, rotate=None):
    steps = [{"rotate": rotate}] if rotate else []
    return steps + [{"scale": s}, {"translate": [x, 1.1, z]}]


scene = {
    "lanecast": 1,
    "image": {"width": 960, "height": 540},
    "camera": {"eye": [0, 5.5, -11], "target": [0, 0.8, 0.6], "fov": 44},
    "background": [0.04, 0.05, 0.08],
    "ambient": [0.12, 0.12, 0.14],
    "materials": {
        "coral": {"color": [0.95, 0.45, 0.35], "ks": 0.5, "shininess": 60},
        "teal": {"color": [0.2, 0.65, 0.62], "ks": 0.5, "shininess": 60},
        "gold": {"color": [0.9, 0.72, 0.25], "ks": 0.6, "shininess": 90},
        "violet": {"color": [0.55, 0.4, 0.85], "ks": 0.5, "shininess": 60},
        "red": {"color": [0.85, 0.12, 0.18], "ks": 0.6, "shininess": 80},
        "sky": {"color": [0.4, 0.6, 0.95], "ks": 0.5, "shininess": 60},
        "pear": {"color": [0.7, 0.8, 0.25], "ks": 0.4, "shininess": 40},
        "silver": {"color": [0.75, 0.75, 0.78], "ks": 0.7, "shininess": 120},
        "floor": {"color": [0.5, 0.5, 0.48], "ka": 0.2, "kd": 0.8}
    },
    "lights": [
        {"type": "point", "position": [-6, 10, -8], "intensity": 0.85},
        {"type": "point", "position": [7, 6, -5], "intensity": 0.35, "shadows": False}
    ],
    "objects": [
        {"type": "plane", "material": "floor", "normal": [0, 1, 0], "point": [0, 0, 0]},
        poly(steiner, [-0.55, -0.55, -0.55], [0.55, 0.55, 0.55], "coral", at(-4.5, 2.2, 2.0, [20, 30, 0])),
        poly(kummer, [-2.2, -2.2, -2.2], [2.2, 2.2, 2.2], "teal", at(-1.5, 2.2, 0.45, [0, 20, 0])),
        poly(barth, [-1.5, -1.5, -1.5], [1.5, 1.5, 1.5], "gold", at(1.5, 2.2, 0.7, [0, 15, 0])),
        poly(chmutov, [-1, -1, -1], [1, 1, 1], "violet", at(4.5, 2.2, 0.85, [25, 35, 0])),
        poly(heart, [-1.3, -0.8, -1.1], [1.3, 0.8, 1.3], "red", at(-4.5, -1.0, 0.9, [-90, 0, 0])),
        poly(piriform, [0, -0.4, -0.4], [1, 0.4, 0.4], "pear", at(-1.0, -1.0, 1.8, [0, 0, 90])),
        poly(torus, [-1.4, -0.4, -1.4], [1.4, 0.4, 1.4], "silver", at(1.5, -1.0, 0.8, [-60, 0, 0])),
        {"type": "torus", "material": "silver", "major": major, "minor": minor,
         "transform": at(4.5, -1.0, 0.8, [-60, 0, 0])}
    ]
}

header = """// Polynomial implicit surfaces (docs/scene-format.md, "polynomial surfaces"), written by
// scenes/generators/implicit_surfaces.py: back row, Steiner's Roman surface (degree 4), Kummer's
// quartic with its 16 nodes, Barth's sextic and Chmutov's octic (degree 8); front row, Taubin's
// heart (degree 6), the piriform (degree 4), a torus written as a poly and the `torus` object of
// the same radii beside it.
"""
print(header + json.dumps(scene, indent=1))
