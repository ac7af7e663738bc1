"""Compare a delivery objective of your own with the paper's, from Python.

    PYTHONPATH=build/release/python /usr/bin/python3 examples/python_objective.py --out contact_py.csv

The objective (contact perimeter: the share of the box's perimeter that
touches the tray's walls and the boxes already there) is 15 lines of Python.
Registered under a name, it runs in a graspack experiment like a built-in:
BR1-BR7, problems 1-20, 10 arrival orders, without and with the gripper's
regrasp margins, every layout validated exactly; then the paired comparison
with bestfitDist, as `graspack compare` prints it.
"""
import argparse
import os
import tempfile

import graspack


def contact(c: graspack.Candidate) -> float:
    """Lowest wins: minus the share of the box's perimeter that touches something."""
    x, y, w, h = c.box
    length, width = c.tray
    touching = (h if x == 0 or x + w == length else 0) + (w if y == 0 or y + h == width else 0)
    for ix, iy, iw, ih in c.boxes:  # what the tray holds, with its margins
        if ix + iw == x or ix == x + w:
            touching += max(0.0, min(iy + ih, y + h) - max(iy, y))
        if iy + ih == y or iy == y + h:
            touching += max(0.0, min(ix + iw, x + w) - max(ix, x))
    return float(-touching / (2 * (w + h)))


EXPERIMENT = """name = "contact_py"
kind = "pack"
output = "{out}"
[instances]
classes = "BR1-BR7"
problems = "1-{problems}"
stream_seeds = [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
[pack]
algorithms = ["bestfitDist", "contact_py"]
margins = ["none", "gripper"]
validate = true
"""


def main() -> None:
    ap = argparse.ArgumentParser(description=(__doc__ or "").splitlines()[0])
    ap.add_argument("--out", default="contact_py.csv", help="results CSV (default contact_py.csv)")
    ap.add_argument("--problems", type=int, default=20, help="problems 1..N of each class (default 20)")
    ap.add_argument("--force", action="store_true", help="replace an existing --out")
    args = ap.parse_args()
    graspack.register_objective("contact_py", contact, "contact perimeter (Python)", "1.0")
    with tempfile.TemporaryDirectory() as d:
        definition = os.path.join(d, "contact_py.toml")
        with open(definition, "w") as f:
            f.write(EXPERIMENT.format(out=os.path.abspath(args.out), problems=args.problems))
        csv = graspack.run(definition, force=args.force)
    print(graspack.compare(csv, factor="algorithm", baseline="bestfitDist", by=["jaw_mm"], average=["stream_seed"]))


if __name__ == "__main__":
    main()
