"""A grasp planner of your own, in Python, against graspack's antipodal planner.

    PYTHONPATH=build/release/python /usr/bin/python3 examples/python_planner.py --out planners_py.csv

The planner closes the jaws across the object's narrowest direction (of 36)
that the gripper opens to, at the middle of the object's extent there. It is
registered under a name and runs in a graspack grasp experiment like a
built-in: the ten seeded shape families, 20 trials each, every grasp judged
on the exact footprint; then the paired comparison of success rates.
"""
import argparse
import math
import os
import tempfile

import numpy as np
import numpy.typing as npt

import graspack


def narrowest(model: graspack.ObjectModel, obstacles: list[npt.NDArray[np.int32]], camera: graspack.Camera,
              gripper: graspack.Gripper) -> list[dict[str, float]]:
    """Grasps best first: across the narrowest direction the jaws open to."""
    mm = np.array([camera.pixel_to_table(float(x), float(y)) for x, y in model.contour[::4]])
    grasps: list[dict[str, float]] = []
    for k in range(36):
        yaw = math.pi * k / 36
        across = mm @ np.array([math.cos(yaw), math.sin(yaw)])
        along = mm @ np.array([-math.sin(yaw), math.cos(yaw)])
        width = across.max() - across.min()
        if width + 2 * gripper.clearance_mm > gripper.max_opening_mm:
            continue
        c, a = (across.max() + across.min()) / 2, (along.max() + along.min()) / 2
        grasps.append({"x_mm": c * math.cos(yaw) - a * math.sin(yaw), "y_mm": c * math.sin(yaw) + a * math.cos(yaw),
                       "yaw": yaw, "width_mm": width, "opening_mm": width + 2 * gripper.clearance_mm, "score": -width})
    return sorted(grasps, key=lambda g: g["width_mm"])


EXPERIMENT = """name = "planners_py"
kind = "grasp"
output = "{out}"
[grasp]
objects = "families"
trials = {trials}
noise = [2.0]
timing = false
planner = ["antipodal", "narrowest_py"]
"""


def main() -> None:
    ap = argparse.ArgumentParser(description=(__doc__ or "").splitlines()[0])
    ap.add_argument("--out", default="planners_py.csv", help="results CSV (default planners_py.csv)")
    ap.add_argument("--trials", type=int, default=20, help="trials per shape family (default 20)")
    ap.add_argument("--force", action="store_true", help="replace an existing --out")
    args = ap.parse_args()
    graspack.register_planner("narrowest_py", narrowest, "across the narrowest direction the jaws open to (Python)", "1.0")
    with tempfile.TemporaryDirectory() as d:
        definition = os.path.join(d, "planners_py.toml")
        with open(definition, "w") as f:
            f.write(EXPERIMENT.format(out=os.path.abspath(args.out), trials=args.trials))
        csv = graspack.run(definition, force=args.force)
    print(graspack.compare(csv, factor="planner", metric="outcome=success", baseline="antipodal", by=["object"]))


if __name__ == "__main__":
    main()
