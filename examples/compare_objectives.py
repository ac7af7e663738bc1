"""Compare two delivery objectives on one Bischoff-Ratcliff class, from Python.

    PYTHONPATH=build/release/python /usr/bin/python3 examples/compare_objectives.py --class BR3 --out objectives.png

Packs every problem of the class with the paper's bestfitDist and firstfit,
with and without the gripper's regrasp margins, checks every tray exactly,
prints the mean densities and plots density per problem (matplotlib).
"""
import argparse
from typing import Optional

import numpy as np
import numpy.typing as npt

import graspack


def main() -> None:
    ap = argparse.ArgumentParser(description=(__doc__ or "").splitlines()[0])
    ap.add_argument("--class", dest="cls", default="BR3", help="instance class, BR1..BR7 (default BR3)")
    ap.add_argument("--problems", type=int, default=100, help="problems 1..N of the class (default 100)")
    ap.add_argument("--out", default="objectives.png", help="figure to write (default objectives.png)")
    args = ap.parse_args()

    objectives = ["bestfitDist", "firstfit"]
    density: dict[tuple[str, str], npt.NDArray[np.float64]] = {}
    margin_settings: tuple[Optional[str], ...] = (None, "gripper")
    for margins in margin_settings:
        for algorithm in objectives:
            values = []
            for problem in range(1, args.problems + 1):
                layout = graspack.pack(graspack.generate(args.cls, problem=problem), algorithm=algorithm, margins=margins)
                assert graspack.validate(layout).valid
                values.append(layout.density)
            density[(algorithm, margins or "none")] = np.array(values)
            print(f"{args.cls} {algorithm:12s} margins {margins or 'none':8s} mean density {100 * np.mean(values):.1f} %")

    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(9, 3.5), sharey=False)
    for ax, margins in zip(axes, ("none", "gripper")):
        a, b = (density[(o, margins)] for o in objectives)
        ax.scatter(100 * b, 100 * a, s=10)
        lo, hi = 100 * min(a.min(), b.min()) - 1, 100 * max(a.max(), b.max()) + 1
        ax.plot([lo, hi], [lo, hi], color="grey", lw=0.8)
        ax.set_xlabel(f"{objectives[1]} density (%)")
        ax.set_ylabel(f"{objectives[0]} density (%)")
        ax.set_title(f"{args.cls}, margins {margins}: {np.mean(a > b):.0%} of trays denser")
    fig.tight_layout()
    fig.savefig(args.out, dpi=120)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
