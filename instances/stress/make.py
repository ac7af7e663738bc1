#!/usr/bin/python3
"""Makes instances/stress: silhouettes with many thin parts, drawn
procedurally from seed 3 and never tuned on, where the grasp planners are
known to fall short of the bound (docs/results.md, "Where grasping fails").
Six of each: `spiky` (a disc with 7-12 thin triangular spikes, an urchin or
a burr), `beetle` (an oval body, a head, two antennae 1.2-1.8 mm wide and
six jointed legs 1.5-2 mm wide) and `bird` (a body, a head, two long
triangular wings and a tail). Each outline is the union of its parts,
rasterised at 0.1 mm and traced at the half level, every sixth point kept.

    /usr/bin/python3 instances/stress/make.py

Needs numpy and matplotlib (Debian's python3-numpy, python3-matplotlib).
"""
import os
from math import cos, pi, sin

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.path import Path  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
GRID = np.arange(-70, 70, 0.1)


def outline(parts):
    X, Y = np.meshgrid(GRID, GRID)
    points = np.c_[X.ravel(), Y.ravel()]
    inside = np.zeros(X.shape, bool)
    for p in parts:
        inside |= Path(p).contains_points(points).reshape(X.shape)
    traced = plt.contour(X, Y, inside.astype(float), [0.5])
    longest = max(traced.allsegs[0], key=len)
    plt.close()
    return longest[::6]


def ellipse(cx, cy, a, b, n=72):
    t = np.linspace(0, 2 * pi, n, endpoint=False)
    return np.c_[cx + a * np.cos(t), cy + b * np.sin(t)]


def bar(p, q, width):
    p, q = np.array(p, float), np.array(q, float)
    d = q - p
    n = np.array([-d[1], d[0]]) / np.linalg.norm(d) * width / 2
    return np.array([p + n, q + n, q - n, p - n])


def spiky(rng):
    parts = [ellipse(0, 0, 18, 18)]
    n = int(rng.integers(7, 13))
    for i in range(n):
        a, reach = 2 * pi * i / n + rng.uniform(-0.2, 0.2), rng.uniform(30, 45)
        parts.append(np.array([(18 * cos(a - 0.12), 18 * sin(a - 0.12)), (reach * cos(a), reach * sin(a)),
                               (18 * cos(a + 0.12), 18 * sin(a + 0.12))]))
    return parts


def beetle(rng):
    parts = [ellipse(0, 0, 22 + rng.uniform(-4, 4), 14 + rng.uniform(-3, 3)), ellipse(26, 0, 7, 6)]
    for s in (-1, 1):
        parts.append(bar((30, 3 * s), (45 + rng.uniform(-3, 3), (18 + rng.uniform(0, 8)) * s), 1.2 + rng.uniform(0, 0.6)))
        for x in (-10, 0, 10):
            knee = x + rng.uniform(-4, 4)
            parts.append(bar((x, 10 * s), (knee, 24 * s), 2))
            parts.append(bar((knee, 24 * s), (knee + rng.uniform(-8, 8), (32 + rng.uniform(0, 6)) * s), 1.5))
    return parts


def bird(rng):
    span = rng.uniform(35, 50)
    return [ellipse(0, 0, 20, 8), ellipse(22, 3, 6, 5),
            np.array([(-5, 4), (rng.uniform(-15, 5), span), (8, 5)]),
            np.array([(-5, -4), (rng.uniform(-15, 5), -span), (8, -5)]),
            np.array([(-18, 0), (-35, 8), (-35, -8)])]


def main():
    rng = np.random.default_rng(3)
    for k in range(6):
        for name, make in (("beetle", beetle), ("spiky", spiky), ("bird", bird)):
            with open(os.path.join(HERE, f"{name}{k}.csv"), "w", encoding="utf-8") as f:
                for x, y in outline(make(rng)):
                    f.write(f"{x:.2f},{y:.2f}\n")


if __name__ == "__main__":
    main()
