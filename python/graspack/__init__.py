"""graspack from Python: instances, the delivery planner, exact validation,
scenes, grasp planning and experiments, on numpy arrays.

Units are millimetres and radians. Errors raise ValueError (bad values; its
subclass graspack.InputError for malformed files, naming file and line) or
RuntimeError, with the messages of the graspack command line.

    import graspack
    items = graspack.generate("BR3", problem=1)          # dict of numpy columns
    layout = graspack.pack(graspack.items(items), algorithm="bestfitDist", margins="gripper")
    layout.density, graspack.validate(layout)["valid"]
"""
import json as _json

import numpy as _np

from ._graspack import (  # noqa: F401  (the public names)
    Camera,
    Candidate,
    Grasp,
    InputError,
    Layout,
    ObjectModel,
    Packer,
    Truth,
    bound_grasp,
    evaluate,
    knapsack_bound,
    model,
    pack as _pack,
    plan_grasp,
    validate,
)
from . import _graspack

__version__ = _graspack.__version__  # graspack's version, as `graspack --version` prints it
__commit__ = _graspack.__commit__    # the git commit it was built from

__all__ = ["generate", "items", "pack", "Packer", "Layout", "validate", "knapsack_bound", "render", "model", "plan_grasp",
           "evaluate", "bound_grasp", "run", "to_dataframe", "Grasp", "Truth", "ObjectModel", "InputError", "truth_dict",
           "register_objective", "register_planner", "registered", "compare", "Comparison", "Candidate", "Camera"]


def generate(cls="BR3", problem=None, stream=True, seed=1):
    """Bischoff-Ratcliff instances as numpy columns (a dict).

    cls: "BR0".."BR15" (BR1-BR7 exactly as published); problem: one number,
    a list, or None for all 100; stream=True gives the online item stream
    (one row per box in arrival order, seeded shuffle `seed`: problem, seq,
    type, length_mm, width_mm, height_mm), stream=False the box types
    (problem, type, length_mm, width_mm, height_mm, quantity).
    """
    if problem is None:
        problems = list(range(1, 101))
    elif isinstance(problem, (int, _np.integer)) and not isinstance(problem, bool):
        problems = [int(problem)]
    elif isinstance(problem, (list, tuple, range, _np.ndarray)):
        problems = [_integer(p, "problem") for p in problem]
    else:
        raise TypeError(f"problem: an int, a list of ints or None, not {type(problem).__name__}")
    return _graspack._generate(str(cls), problems, bool(stream), int(seed))


def _integer(value, what):
    if isinstance(value, bool) or not isinstance(value, (int, _np.integer)):
        raise TypeError(f"{what}: an int, not {type(value).__name__}")
    return int(value)


def items(table):
    """An (N, 2) array of length, width (mm) from generate()'s dict, a pandas
    DataFrame with length_mm and width_mm, or an (N, 2) array-like."""
    if table is None or isinstance(table, (str, bytes)):
        raise TypeError(f"items: generate()'s dict, a DataFrame or an (N, 2) array, not {type(table).__name__}")
    if isinstance(table, dict) or hasattr(table, "columns"):
        return _np.column_stack([_np.asarray(table["length_mm"], float), _np.asarray(table["width_mm"], float)])
    a = _np.asarray(table, float)
    if a.ndim != 2 or a.shape[1] != 2:
        raise ValueError(f"items: want an (N, 2) array of length, width in mm, got shape {a.shape}")
    return a


def pack(items_mm, tray=(587, 233), algorithm="bestfitDist", margins=None, policy="paper", free_jaw_axis=False,
         split="maximal", tie_seed=0, objective=None):
    """Packs the items in order into the tray; returns a Layout.

    items_mm: (N, 2) length, width in mm (or generate()'s dict); margins:
    None, "gripper", "J/C/S" in mm or a dict (jaw_mm, clearance_mm,
    safety_mm, jaw_length_mm, max_opening_mm); policy: paper, shared, jaws, jaws_outer;
    algorithm: any of `graspack pack --help` (bestfitDist, firstfit,
    bestfitVol, maxrects_bssf, ...). layout.placements is (N, 7): placed, x,
    y, w, h, rotated, jaw axis (0 x, 1 y).

    objective: a function of a Candidate (its region, box, footprint,
    rotated, jaw_axis, corner, corner_distance_mm, tray, items,
    free_regions, zones(k)) returning a number or a tuple of up to four,
    lowest best; it replaces the paper's objective in the same planner (its
    split rule and margin policy apply; ties go by the paper's list order).
    """
    return _pack(items(items_mm), tuple(tray), algorithm, margins, policy, free_jaw_axis, split, tie_seed, objective)


def register_objective(name, fn, summary="", version=""):
    """Makes the objective `fn` (as pack()'s objective) a packing algorithm
    named `name`: pack(algorithm=name), experiment files run() reads and
    `graspack compare` on their CSVs take it like firstfit. The callback
    holds the GIL: with jobs > 1 the cells run in parallel but the calls
    to `fn` one at a time. Sidecars record it as external (origin python)."""
    if not callable(fn):
        raise TypeError("register_objective: fn must be a function of a Candidate")
    _graspack._register_objective(str(name), fn, str(summary or name), str(version))


def register_planner(name, fn, summary="", version=""):
    """Makes `fn(model, obstacles, camera, gripper)` a grasp planner named
    `name` for plan_grasp(planner=name) and grasp experiments: model is an
    ObjectModel, obstacles a list of (N, 2) pixel outlines, camera a Camera,
    gripper a dict (jaw_mm, clearance_mm, jaw_length_mm, max_opening_mm,
    friction); it returns grasps best first, each a Grasp or a dict with
    x_mm, y_mm, yaw, width_mm (and opening_mm, contact_mm, score)."""
    if not callable(fn):
        raise TypeError("register_planner: fn must be a function (model, obstacles, camera, gripper)")
    _graspack._register_planner(str(name), fn, str(summary or name), str(version))


class Comparison:
    """What compare() returns: the paired table as text (`table`, as
    `graspack compare` prints it) and as a DataFrame-ready CSV (`csv`)."""

    def __init__(self, table, csv):
        self.table, self.csv = table, csv

    def __str__(self):
        return self.table

    def to_dataframe(self):
        import io

        import pandas as pd

        return pd.read_csv(io.StringIO(self.csv))


def compare(results_csv, factor, metric="density", baseline="", by=(), keys=(), average=()):
    """`graspack compare` on a results CSV: paired differences of the factor's
    levels (95 % t interval, Wilcoxon signed-rank with Holm, wins/ties/losses)."""
    for what, v in (("by", by), ("keys", keys), ("average", average)):
        if isinstance(v, str):
            raise TypeError(f"{what}: a list of column names, not a string")
    return Comparison(*_graspack._compare(str(results_csv), str(factor), str(metric), str(baseline), list(by), list(keys),
                                          list(average)))


def registered(what="algorithms"):
    """What is registered, as `graspack list WHAT`: algorithms, objectives, planners or kinds (a list of dicts)."""
    header, rows = _graspack._registered(str(what))
    return [dict(zip(header, r)) for r in rows]


def render(scene, seed=1, noise=None, render_cache=None):
    """Renders a scene (a library shape name such as "box", a JSON spec inline
    or a path to one): returns (image, truth), image an (H, W, 3) uint8 BGR
    array, truth a Truth (truth.json is the ground truth as JSON text; see
    truth_dict) to evaluate grasps against and to take the camera from.
    A spec whose render has "engine": "povray" is ray-traced by POV-Ray, or
    read from render_cache (default ~/.cache/graspack/renders), as
    `graspack render --engine povray`."""
    return _graspack._render(str(scene), int(seed), noise, "" if render_cache is None else str(render_cache))


def truth_dict(truth):
    """The ground truth of render() as a dict (objects, poses, footprints, camera)."""
    return _json.loads(truth.json)


def run(experiment_file, out="", jobs=0, shard="1/1", force=False, resume=False):
    """Runs an experiment definition (TOML), as `graspack run`: returns the
    path of the CSV written. Outputs are relative to the working directory,
    as on the command line; force=True replaces existing outputs. Raises
    RuntimeError when a cell failed (the summary says which)."""
    path, ok, summary = _graspack._run(str(experiment_file), str(out), int(jobs), str(shard), bool(force), bool(resume))
    if not ok:
        raise RuntimeError(summary.strip().splitlines()[-1] if summary.strip() else "experiment failed")
    return path


def to_dataframe(result):
    """Any graspack result as a pandas DataFrame (pandas must be installed):
    generate()'s dict, a Layout (one row per offered item), a path to a
    results CSV, or plan_grasp()'s dict (one row per grasp)."""
    import pandas as pd

    if result is None:
        raise TypeError("to_dataframe: a graspack result (dict, Layout, plan_grasp() dict) or a CSV path, not None")
    if isinstance(result, str):
        return pd.read_csv(result)
    if isinstance(result, Layout):
        cols = ["placed", "x_mm", "y_mm", "w_mm", "h_mm", "rotated", "jaw_axis_y"]
        return pd.DataFrame(result.placements, columns=cols)
    if isinstance(result, dict) and "grasps" in result:
        return pd.DataFrame([{k: getattr(g, k) for k in ("x_mm", "y_mm", "yaw", "width_mm", "opening_mm", "contact_mm",
                                                         "score", "refined")} for g in result["grasps"]])
    return pd.DataFrame(result)
