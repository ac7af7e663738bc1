#!/usr/bin/python3
"""Margin policies (issue 16): mean density per policy and jaw-axis rule
(bestfitDist, per class) from the policies experiment, and one tray per
policy with its jaw zones, from a trace:
   /usr/bin/python3 plots/plot_policies.py results/policies.csv results/policies_trays.csv plots/policies.png
The trace is `graspack pack --class BR3 --problems 2 --margins gripper --policy paper,shared,jaws,jaws_outer
--jaw-axis fixed,free --no-timing --out results/policies_trays_rows.csv --trace results/policies_trays.csv`.
Zones are drawn from the trace's columns by the rule of graspack/packing/online_packer.hpp.
Needs only matplotlib (Debian: python3-matplotlib); no network."""
import csv
import math
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Rectangle  # noqa: E402

density_csv, trace_csv, out = sys.argv[1], sys.argv[2], sys.argv[3]
with open(density_csv, newline="") as f:
    rows = [r for r in csv.DictReader(f) if r["cell_status"] == "ok" and r["algorithm"] == "bestfitDist"]
with open(trace_csv, newline="") as f:
    trace = list(csv.DictReader(f))


def label(policy, free):
    return policy + (" + free jaw axis" if free == "1" else "")


def zones(r):
    """The two jaw zones of a trace row (mm), as the packer defines them."""
    x, y, w, h = (float(r[k]) for k in ("x_mm", "y_mm", "w_mm", "h_mm"))
    d = float(r["jaw_mm"]) + float(r["clearance_mm"])
    if d <= 0:
        return []
    along_y = r["jaw_axis"] == "y"
    side = w if along_y else h
    start, length = 0.0, side
    if r["policy"] in ("jaws", "jaws_outer"):
        length = float(r["jaw_length_mm"]) + 2 * float(r["clearance_mm"])
        start = math.floor((side - length) * 1000 / 2) / 1000  # micrometres, rounded down as the packer does
        if r["policy"] == "jaws_outer" and side > length:
            # At the end nearer the wall the side runs toward (centre left of
            # the tray's centre line: the left end; alike along y).
            twice_centre = 2 * x + w if along_y else 2 * y + h
            tray = float(r["tray_w_mm"] if along_y else r["tray_h_mm"])
            start = 0.0 if twice_centre < tray else side - length
    if along_y:
        return [(x + start, y - d, length, d), (x + start, y + h, length, d)]
    return [(x - d, y + start, d, length), (x + w, y + start, d, length)]


variants = list(dict.fromkeys((r["policy"], r["free_jaw_axis"]) for r in rows))
margins = list(dict.fromkeys(r["safety_mm"] for r in rows))
classes = list(dict.fromkeys(r["class"] for r in rows))
trays = list(dict.fromkeys((r["policy"], r["free_jaw_axis"]) for r in trace))

fig = plt.figure(figsize=(14, 4 + 1.9 * math.ceil(len(trays) / 2)))
grid = fig.add_gridspec(1 + math.ceil(len(trays) / 2), 2, height_ratios=[2.2] + [1] * math.ceil(len(trays) / 2))
for k, safety in enumerate(margins):
    ax = fig.add_subplot(grid[0, k])
    acc = defaultdict(list)
    for r in rows:
        if r["safety_mm"] == safety:
            acc[(r["policy"], r["free_jaw_axis"], r["class"])].append(float(r["density"]))
    width = 0.8 / len(variants)
    for v, (policy, free) in enumerate(variants):
        means = [100 * sum(acc[(policy, free, c)]) / len(acc[(policy, free, c)]) for c in classes]
        ax.bar([i + v * width for i in range(len(classes))], means, width, label=label(policy, free))
    ax.set_xticks([i + 0.4 - width / 2 for i in range(len(classes))], classes)
    ax.set_ylim(50, 80)
    ax.set_ylabel("mean density (%), bestfitDist")
    ax.set_title(f"jaw 8 + clearance 2 mm, safety {safety} mm (100 streams per class)", fontsize=10)
    ax.grid(axis="y", alpha=0.3)
    if k == 0:
        ax.legend(fontsize=8, ncol=2, loc="upper left")
for t, key in enumerate(trays):
    ax = fig.add_subplot(grid[1 + t // 2, t % 2])
    rs = [r for r in trace if (r["policy"], r["free_jaw_axis"]) == key]
    W, H = float(rs[0]["tray_w_mm"]), float(rs[0]["tray_h_mm"])
    ax.add_patch(Rectangle((0, 0), W, H, fill=False, lw=1.5))
    area = 0.0
    for r in rs:
        for z in zones(r):
            ax.add_patch(Rectangle(z[:2], z[2], z[3], color="#ff7f00", alpha=0.35, lw=0))
    for r in rs:
        x, y, w, h = (float(r[c]) for c in ("x_mm", "y_mm", "w_mm", "h_mm"))
        area += w * h
        ax.add_patch(Rectangle((x, y), w, h, color="#303030"))
    ax.set_xlim(-5, W + 5)
    ax.set_ylim(-5, H + 5)
    ax.set_aspect("equal")
    ax.axis("off")
    ax.set_title(f"{rs[0]['class']} problem {rs[0]['problem']}, {label(*key)}: {100 * area / (W * H):.1f} % "
                 "(jaw zones orange; shared strips darker)", fontsize=9)
fig.tight_layout()
fig.savefig(out, dpi=90)
