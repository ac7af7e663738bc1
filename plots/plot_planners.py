#!/usr/bin/python3
"""Success per object and grasp planner, with the bound (the share of scenes
that admit any grasp the judge accepts), from the grasp_planners experiment:
   /usr/bin/python3 plots/plot_planners.py results/grasp_planners.csv plots/grasp_planners.png
Needs only matplotlib (Debian: python3-matplotlib); no network."""
import csv
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

src, out = sys.argv[1], sys.argv[2]
with open(src, newline="") as f:
    rows = [r for r in csv.DictReader(f) if r["cell_status"] == "ok"]
noises = sorted({r["noise"] for r in rows}, key=float)
planners = list(dict.fromkeys(r["planner"] for r in rows))
objects = list(dict.fromkeys(r["object"] for r in rows))

fig, axes = plt.subplots(len(noises), 1, figsize=(13, 3.6 * len(noises)), squeeze=False)
for ax, noise in zip(axes[:, 0], noises):
    ok, n, bound = defaultdict(int), defaultdict(int), defaultdict(int)
    for r in rows:
        if r["noise"] != noise:
            continue
        key = (r["planner"], r["object"])
        n[key] += 1
        ok[key] += r["outcome"] == "success"
        bound[r["object"]] += r["graspable"] == "1" and r["planner"] == planners[0]
    width = 0.8 / len(planners)
    for i, p in enumerate(planners):
        xs = [k + (i - (len(planners) - 1) / 2) * width for k in range(len(objects))]
        ax.bar(xs, [100 * ok[(p, o)] / max(1, n[(p, o)]) for o in objects], width, label=p)
    per = {o: sum(1 for r in rows if r["noise"] == noise and r["object"] == o and r["planner"] == planners[0]) for o in objects}
    ax.scatter(range(len(objects)), [100 * bound[o] / max(1, per[o]) for o in objects], marker="_", s=300, c="k",
               label="bound (any grasp exists)", zorder=3)
    ax.set_xticks(range(len(objects)), objects, rotation=35, ha="right")
    ax.set_ylabel("success (%)")
    ax.set_ylim(0, 105)
    ax.set_title(f"grasp success per object, sensor noise sigma = {noise}")
    ax.grid(axis="y", alpha=0.3)
handles, labels = axes[0, 0].get_legend_handles_labels()
fig.legend(handles, labels, ncol=len(planners) + 1, loc="upper center", fontsize=9)
fig.tight_layout(rect=(0, 0, 1, 0.96))
fig.savefig(out, dpi=110)
print(out)
