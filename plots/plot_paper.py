#!/usr/bin/python3
"""Figures from the CSVs of `graspack paper` (results/paper/): run as
   /usr/bin/python3 plots/plot_paper.py results/paper plots
Needs only matplotlib (Debian: python3-matplotlib); no network."""
import csv
import statistics as st
import sys
from collections import defaultdict
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

res, out = Path(sys.argv[1]), Path(sys.argv[2])
out.mkdir(parents=True, exist_ok=True)


def rows(name):
    with open(res / name, newline="") as f:
        return list(csv.DictReader(f))


density = rows("density.csv")
# Every algorithm the run packed with, in the CSV's order (the registry's), the
# offline reference last; the bound is a number, not a layout.
algs = list(dict.fromkeys(r["algorithm"] for r in density if not r["algorithm"].endswith("_bound")))
classes = [f"BR{c}" for c in range(1, 8)]

# 1. Density per class and algorithm, mean with standard deviation (no margins).
fig, ax = plt.subplots(figsize=(9, 4.5))
for i, a in enumerate(algs):
    m, s = [], []
    for c in classes:
        v = [float(r["density"]) for r in density if r["algorithm"] == a and r["class"] == c and r["jaw_mm"] == "0"]
        m.append(100 * st.mean(v))
        s.append(100 * st.pstdev(v))
    ax.errorbar([x + 0.08 * (i - len(algs) / 2) for x in range(7)], m, yerr=s, marker="o", ms=4, capsize=2, label=a)
ax.set_xticks(range(7), classes)
ax.set_ylabel("tray density (%)")
ax.set_title("Density per Bischoff-Ratcliff class (mean ± sd over 100 streams, no margins)")
ax.legend(fontsize=7, ncol=4)
fig.tight_layout()
fig.savefig(out / "density_per_class.png", dpi=110)

# 2. Density with and without the regrasp margins.
fig, ax = plt.subplots(figsize=(9, 4))
for k, (jaw, label) in enumerate([("0", "no margins"), ("8", "gripper margins (8 + 2 mm)")]):
    v = [100 * st.mean([float(r["density"]) for r in density if r["algorithm"] == a and r["jaw_mm"] == jaw]) for a in algs]
    ax.bar([x + 0.4 * k for x in range(len(algs))], v, width=0.4, label=label)
ax.set_xticks([x + 0.2 for x in range(len(algs))], algs, rotation=30, ha="right", fontsize=8)
ax.set_ylabel("mean density (%)")
ax.set_title("Density versus regrasp margins (BR1-BR7)")
ax.legend()
fig.tight_layout()
fig.savefig(out / "density_vs_margin.png", dpi=110)

# 3. Grasp success per object, stacked by outcome (like the paper's Figure 4).
grasp = rows("grasp_success.csv")
objs = sorted({r["object"] for r in grasp})
outcomes = defaultdict(lambda: defaultdict(int))
for r in grasp:
    outcomes[r["outcome"] or ("plan:" + r["status"])][r["object"]] += 1
fig, ax = plt.subplots(figsize=(9, 4))
bottom = [0] * len(objs)
for o in sorted(outcomes, key=lambda k: (k != "success", k)):
    v = [outcomes[o][x] for x in objs]
    ax.bar(objs, v, bottom=bottom, label=o)
    bottom = [b + x for b, x in zip(bottom, v)]
ax.set_ylabel("trials")
ax.set_title("Grasp outcome per object (fresh scene per trial)")
ax.legend(fontsize=7)
plt.setp(ax.get_xticklabels(), rotation=20, ha="right")
fig.tight_layout()
fig.savefig(out / "grasp_success.png", dpi=110)

# 4. Computation time distributions.
timing = rows("grasp_timing.csv")
fig, ax = plt.subplots(figsize=(8, 4))
for o in sorted({r["object"] for r in timing}):
    ax.hist([float(r["plan_ms"]) for r in timing if r["object"] == o], bins=60, histtype="step", label=o)
ax.set_xlabel("object model + grasp planning (ms, one thread)")
ax.set_ylabel("runs")
ax.set_title("Grasp planning time, 6,000 runs (paper: 26.51 ms mean, 34.45 ms max)")
ax.legend(fontsize=7)
fig.tight_layout()
fig.savefig(out / "timing.png", dpi=110)

# 5. A delivery layout like the paper's Figure 3.
trace, regions = rows("layout_trace.csv"), rows("layout_regions.csv")
fig, ax = plt.subplots(figsize=(10, 4.4))
W, H = float(trace[0]["tray_w_mm"]), float(trace[0]["tray_h_mm"])
side = float(trace[0]["jaw_mm"]) + float(trace[0]["clearance_mm"])
for i, r in enumerate(regions):
    x, y, w, h = (float(r[k]) for k in ("x_mm", "y_mm", "w_mm", "h_mm"))
    ax.add_patch(plt.Rectangle((x, y), w, h, fill=True, alpha=0.12, color=f"C{i % 10}"))
    ax.add_patch(plt.Rectangle((x, y), w, h, fill=False, lw=1.5, color=f"C{i % 10}"))
    ax.text(x + 3, y + h - 10, str(i + 1), color=f"C{i % 10}", fontsize=8)
for r in trace:
    x, y, w, h = (float(r[k]) for k in ("x_mm", "y_mm", "w_mm", "h_mm"))
    ex, ey, ew, eh = (x, y - side, w, h + 2 * side) if r["jaw_axis"] == "y" else (x - side, y, w + 2 * side, h)
    ax.add_patch(plt.Rectangle((ex, ey), ew, eh, color="0.8"))
    ax.add_patch(plt.Rectangle((x, y), w, h, color="0.1"))
ax.add_patch(plt.Rectangle((0, 0), W, H, fill=False, lw=2, color="k"))
ax.set_xlim(-5, W + 5)
ax.set_ylim(-5, H + 5)
ax.set_aspect("equal")
ax.set_title("bestfitDist layout, BR3 problem 1, gripper margins (grey); final free regions numbered in list order")
fig.tight_layout()
fig.savefig(out / "layout_figure3.png", dpi=110)
print("plots:", ", ".join(p.name for p in sorted(out.glob("*.png"))))
