#!/usr/bin/python3
"""Delivery with lookahead (issue 44): mean tray density against the window
K, greedy and rollout, per margin setting, with offline_global (the whole
stream visible) and, under the paper's margin rule, the LP bound as lines:
   /usr/bin/python3 plots/plot_lookahead.py results/lookahead.csv plots/lookahead.png
Needs only matplotlib (Debian: python3-matplotlib); no network."""
import csv
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

rows_csv, out = sys.argv[1], sys.argv[2]
with open(rows_csv, newline="") as f:
    rows = [r for r in csv.DictReader(f) if r["cell_status"] == "ok"]


def setting(r):
    if float(r["jaw_mm"]) == 0:
        return "no margins"
    return f"gripper, {r['policy']}" + (", free jaw axis" if r["free_jaw_axis"] == "1" else "")


sums = defaultdict(lambda: [0.0, 0])
for r in rows:
    key = (setting(r), r["algorithm"], r["lookahead"] or "", r["lookahead_rule"] or "")
    sums[key][0] += float(r["density"])
    sums[key][1] += 1
mean = {k: 100 * s / n for k, (s, n) in sums.items()}
settings = list(dict.fromkeys(setting(r) for r in rows))
windows = sorted({int(r["lookahead"]) for r in rows if r["lookahead"]})

fig, axes = plt.subplots(1, len(settings), figsize=(3.2 * len(settings), 3.6), sharey=False)
for ax, s in zip(axes, settings):
    for rule, marker in (("greedy", "o"), ("rollout", "s")):
        ys = [mean.get((s, "bestfitDist", str(k), rule)) for k in windows]
        if all(y is not None for y in ys):
            ax.plot(windows, ys, marker=marker, label=f"bestfitDist, {rule}")
    for ref, style in (("offline_global", "--"), ("lp_bound", ":")):
        if (s, ref, "", "") in mean:
            ax.axhline(mean[(s, ref, "", "")], color="grey", ls=style, label=ref)
    ax.set_xscale("log")
    ax.set_xticks(windows)
    ax.set_xticklabels([str(k) for k in windows])
    ax.set_xlabel("lookahead window K (items)")
    ax.set_title(s, fontsize=9)
    ax.grid(alpha=0.3)
axes[0].set_ylabel("mean density (%)")
axes[0].legend(fontsize=7, loc="center right")
fig.suptitle("BR1-BR7, 7,000 streams: density against the window", fontsize=10)
fig.tight_layout()
fig.savefig(out, dpi=120)
print(f"wrote {out}")
