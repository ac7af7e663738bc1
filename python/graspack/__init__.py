"""graspack from Python: instances, the delivery planner, exact validation,
scenes, grasp planning and experiments, on numpy arrays.

Units are millimetres and radians; names are the command line's (jaw_mm,
clearance_mm, x_mm, jaw_axis, ...). Results are dataclasses and numpy
structured arrays with named fields; choices are enums that are also their
names (Policy.jaws == "jaws"). Errors raise ValueError (bad values; its
subclass graspack.InputError for malformed files, naming file and line) or
RuntimeError, with the messages of the graspack command line.

    import graspack
    items = graspack.generate("BR3", problem=1)          # a Table: items["length_mm"]
    layout = graspack.pack(items, algorithm="bestfitDist", margins="gripper")
    layout.density, graspack.validate(layout).valid, layout.placements["x_mm"]
"""
from __future__ import annotations

import io as _io
import json as _json
from typing import Any, Callable, Optional, Sequence, Union

import numpy as _np
import numpy.typing as _npt

from . import _graspack
from ._graspack import Camera, Candidate, Grasp, InputError, ObjectModel, Truth
from ._types import (BoundStatus, Bound, Corner, Evaluation, Exact, Gripper, GraspPlan, JawAxis, Layout, LookaheadRule, Margins, Outcome,
                     Placement, PlanStatus, Policy, Render, Split, Table, Validation, _deprecated, rect_table, table)

__version__: str = _graspack.__version__  # graspack's version, as `graspack --version` prints it
__commit__: str = _graspack.__commit__    # the git commit it was built from

__all__ = ["generate", "items", "pack", "Packer", "Layout", "validate", "knapsack_bound", "exact_layout", "render", "model", "plan_grasp",
           "evaluate", "bound_grasp", "run", "to_dataframe", "Grasp", "Truth", "ObjectModel", "InputError", "truth_dict",
           "register_objective", "register_planner", "registered", "compare", "Comparison", "Candidate", "Camera",
           "Table", "Margins", "Gripper", "Placement", "Validation", "Bound", "Exact", "GraspPlan", "Evaluation", "Render",
           "Policy", "Split", "JawAxis", "Corner", "PlanStatus", "Outcome", "BoundStatus", "LookaheadRule"]

MarginsLike = Union[None, str, Margins, dict[str, float]]
GripperLike = Union[None, Gripper, dict[str, float]]
ItemsLike = Union[Table, _npt.ArrayLike, dict[str, Any]]
Image = _npt.NDArray[_np.uint8]


def generate(cls: str = "BR3", problem: Union[None, int, Sequence[int]] = None, stream: bool = True,
             seed: int = 1) -> Table:
    """Bischoff-Ratcliff instances as a Table (one structured row each).

    cls: "BR0".."BR15" (BR1-BR7 exactly as published); problem: one number,
    a list, or None for all 100; stream=True gives the online item stream
    (one row per box in arrival order, seeded shuffle `seed`: problem, seq,
    type, length_mm, width_mm, height_mm), stream=False the box types
    (problem, type, length_mm, width_mm, height_mm, quantity), the columns
    of `graspack generate`.
    """
    if problem is None:
        problems = list(range(1, 101))
    elif isinstance(problem, (int, _np.integer)) and not isinstance(problem, bool):
        problems = [int(problem)]
    elif isinstance(problem, (list, tuple, range, _np.ndarray)):
        problems = [_integer(p, "problem") for p in problem]
    else:
        raise TypeError(f"problem: an int, a list of ints or None, not {type(problem).__name__}")
    cols = _graspack._generate(str(cls), problems, bool(stream), int(seed))
    return table(cols, {name: (float if name.endswith("_mm") else _np.int64) for name in cols})


def _integer(value: Any, what: str) -> int:
    if isinstance(value, bool) or not isinstance(value, (int, _np.integer)):
        raise TypeError(f"{what}: an int, not {type(value).__name__}")
    return int(value)


def items(rows: ItemsLike) -> _npt.NDArray[_np.float64]:
    """An (N, 2) array of length, width (mm) from generate()'s Table, a pandas
    DataFrame with length_mm and width_mm, or an (N, 2) array-like."""
    if rows is None or isinstance(rows, (str, bytes)):
        raise TypeError(f"items: generate()'s Table, a DataFrame or an (N, 2) array, not {type(rows).__name__}")
    named = isinstance(rows, dict) or hasattr(rows, "columns") or (
        isinstance(rows, _np.ndarray) and rows.dtype.names is not None)
    if named:
        r: Any = rows
        return _np.column_stack([_np.asarray(r["length_mm"], float), _np.asarray(r["width_mm"], float)])
    a = _np.asarray(rows, float)
    if a.ndim != 2 or a.shape[1] != 2:
        raise ValueError(f"items: want an (N, 2) array of length, width in mm, got shape {a.shape}")
    return a


def _tray(tray: Sequence[float]) -> tuple[float, float]:
    if isinstance(tray, (str, bytes)) or len(tray) != 2:
        raise TypeError("tray: (length, width) in mm")
    return float(tray[0]), float(tray[1])


def _margins(m: MarginsLike) -> Union[None, str, dict[str, float]]:
    if isinstance(m, Margins):
        return {k: float(v) for k, v in vars(m).items()}
    return m


def _gripper(g: GripperLike) -> Optional[dict[str, float]]:
    """The gripper as the module takes it: the CLI's names (graspack 0.1's
    jaw_thickness_mm and jaw_clearance_mm still accepted, deprecated)."""
    if g is None:
        return None
    if isinstance(g, Gripper):
        return g.as_dict()
    if not isinstance(g, dict):
        raise TypeError(f"gripper: None, a Gripper or a dict of its values, not {type(g).__name__}")
    out = dict(g)
    for old, new in (("jaw_thickness_mm", "jaw_mm"), ("jaw_clearance_mm", "clearance_mm")):
        if old in out:
            _deprecated(f"the gripper key '{old}'", f"'{new}' (as --{new.replace('_', '-')})")
            out[new] = out.pop(old)
    return out


def _camera(camera: Any) -> Any:
    """None or a Camera; graspack 0.1's Truth and JSON text still work, deprecated."""
    if isinstance(camera, Truth):
        _deprecated("a Truth as the camera", "truth.camera")
        return camera.camera
    if isinstance(camera, str):
        _deprecated("a JSON string as the camera", "graspack.Camera.load(text_or_path, width, height)")
    return camera


def pack(items_mm: ItemsLike, tray: tuple[float, float] = (587, 233), algorithm: str = "bestfitDist",
         margins: MarginsLike = None, policy: Union[Policy, str] = Policy.paper, free_jaw_axis: bool = False,
         split: Union[Split, str] = Split.maximal, tie_seed: int = 0,
         objective: Optional[Callable[[Candidate], Any]] = None, lookahead: int = 1,
         lookahead_rule: Union[LookaheadRule, str] = LookaheadRule.greedy) -> Layout:
    """Packs the items in order into the tray; returns a Layout.

    items_mm: (N, 2) length, width in mm (or generate()'s Table); margins:
    None, "gripper", "J/C/S" in mm, a Margins or a dict of its fields;
    policy: a Policy; algorithm: any of `graspack list algorithms`
    (bestfitDist, firstfit, bestfitVol, maxrects_bssf, ..., and those you
    registered).

    objective: a function of a Candidate (its region, box, footprint,
    rotated, jaw_axis, corner, corner_distance_mm, tray, items,
    free_regions, zones(k)) returning a number or a tuple of up to four,
    lowest best; it replaces the paper's objective in the same planner (its
    split rule and margin policy apply; ties go by the paper's list order).

    lookahead: the window K (1: online); each step places one of the next K
    arrivals, chosen by the objective (LookaheadRule.greedy) or by a rollout
    over the window and the last 32 arrivals replayed (as graspack pack
    --lookahead, --lookahead-rule);
    layout.order then lists the stream positions in the order placed.
    """
    native = _graspack.pack(items(items_mm), _tray(tray), str(algorithm), _margins(margins), str(policy),
                            bool(free_jaw_axis), str(split), int(tie_seed), objective, _integer(lookahead, "lookahead"),
                            str(lookahead_rule))
    return Layout.of(native)


class Packer(_graspack.Packer):
    """The online delivery planner, one item at a time: place() an item,
    occupy() what is already in the tray, move() what landed elsewhere."""

    def __init__(self, tray: tuple[float, float] = (587, 233), algorithm: str = "bestfitDist",
                 margins: MarginsLike = None, policy: Union[Policy, str] = Policy.paper, free_jaw_axis: bool = False,
                 split: Union[Split, str] = Split.maximal, tie_seed: int = 0,
                 objective: Optional[Callable[[Candidate], Any]] = None) -> None:
        super().__init__(_tray(tray), str(algorithm), _margins(margins), str(policy), bool(free_jaw_axis), str(split),
                         int(tie_seed), objective)

    def place(self, length: float, width: float) -> Optional[Placement]:
        """Places one item (mm): its Placement, or None when it fits nowhere."""
        r = super().place(length, width)
        return None if r is None else Placement(r[0], r[1], r[2], r[3], bool(r[4]), JawAxis(r[5]))

    def occupy(self, x: float, y: float, w: float, h: float, jaw_axis: Union[JawAxis, str] = JawAxis.y) -> None:
        """Marks an object already in the tray (its footprint in mm and jaw axis)."""
        super().occupy(x, y, w, h, str(jaw_axis))

    def move(self, index: int, x: float, y: float, w: float, h: float,
             jaw_axis: Union[JawAxis, str] = JawAxis.y) -> None:
        """Tells the planner where tray item `index` (occupied and placed, in order) really is."""
        super().move(index, x, y, w, h, str(jaw_axis))

    def free_regions(self) -> Table:
        """The planner's free rectangles now: x_mm, y_mm, w_mm, h_mm."""
        return rect_table(super().free_regions())

    @property
    def tray_items(self) -> Table:
        """What the tray holds, occupied and placed, in order: x_mm, y_mm, w_mm, h_mm."""
        return rect_table(super().tray_items)


def validate(layout: Layout) -> Validation:
    """The exact (CGAL) check of a layout."""
    if not isinstance(layout, Layout):
        raise TypeError(f"validate: a Layout from pack(), not {type(layout).__name__}")
    r = _graspack._validate(layout.native)
    return Validation(r["valid"], r["density"], r["density_exact"], list(r["violations"]))


def knapsack_bound(items_mm: ItemsLike, tray: tuple[float, float] = (587, 233), margins: MarginsLike = None) -> Bound:
    """Upper bound on any layout's density under the paper's margin rule
    (GLPK; as graspack pack --knapsack-bound)."""
    r = _graspack._knapsack_bound(items(items_mm), _tray(tray), _margins(margins))
    return Bound(r["density"], r["lp_density"], r["layout_density"], BoundStatus(r["status"]), r["nodes"])


def exact_layout(items_mm: ItemsLike, tray: tuple[float, float] = (587, 233), margins: MarginsLike = None,
                 policy: Union[Policy, str] = Policy.paper, free_jaw_axis: bool = False,
                 node_limit: int = 20_000_000) -> Exact:
    """The densest layout of a small stream (up to 8 items) under any margin
    policy, solved exactly (as the exact rows of graspack pack --reference).
    The search stops after node_limit nodes; then optimal is False, the
    layout empty and bound the densest item set not yet ruled out."""
    r = _graspack._exact_layout(items(items_mm), _tray(tray), _margins(margins), str(policy), bool(free_jaw_axis),
                                _integer(node_limit, "node_limit"))
    return Exact(Layout.of(r["layout"]), r["optimal"], r["bound"], r["nodes"])


def register_objective(name: str, fn: Callable[[Candidate], Any], summary: str = "", version: str = "") -> None:
    """Makes the objective `fn` (as pack()'s objective) a packing algorithm
    named `name`: pack(algorithm=name), experiment files run() reads and
    `graspack compare` on their CSVs take it like firstfit. The callback
    holds the GIL: with jobs > 1 the cells run in parallel but the calls
    to `fn` one at a time. Sidecars record it as external (origin python)."""
    if not callable(fn):
        raise TypeError("register_objective: fn must be a function of a Candidate")
    _graspack._register_objective(str(name), fn, str(summary or name), str(version))


Planner = Callable[[ObjectModel, list[_npt.NDArray[_np.int32]], Camera, Gripper], Sequence[Union[Grasp, dict[str, float]]]]


def register_planner(name: str, fn: Planner, summary: str = "", version: str = "") -> None:
    """Makes `fn(model, obstacles, camera, gripper)` a grasp planner named
    `name` for plan_grasp(planner=name) and grasp experiments: model is an
    ObjectModel, obstacles a list of (N, 2) pixel outlines, camera a Camera,
    gripper a Gripper; it returns grasps best first, each a Grasp or a dict
    with x_mm, y_mm, yaw, width_mm (and opening_mm, contact_mm, score)."""
    if not callable(fn):
        raise TypeError("register_planner: fn must be a function (model, obstacles, camera, gripper)")

    def planner(model: ObjectModel, obstacles: list[Any], camera: Camera, gripper: dict[str, float]) -> Any:
        return fn(model, obstacles, camera, Gripper(**gripper))

    planner.__name__ = getattr(fn, "__name__", name)
    _graspack._register_planner(str(name), planner, str(summary or name), str(version))


class Comparison:
    """What compare() returns: the paired table as text (`table`, as
    `graspack compare` prints it) and as a DataFrame-ready CSV (`csv`)."""

    def __init__(self, table: str, csv: str) -> None:
        self.table, self.csv = table, csv

    def __str__(self) -> str:
        return self.table

    def to_dataframe(self) -> Any:
        import pandas as pd

        return pd.read_csv(_io.StringIO(self.csv))


def compare(results_csv: str, factor: str, metric: str = "density", baseline: str = "", by: Sequence[str] = (),
            keys: Sequence[str] = (), average: Sequence[str] = ()) -> Comparison:
    """`graspack compare` on a results CSV: paired differences of the factor's
    levels (95 % t interval, Wilcoxon signed-rank with Holm, wins/ties/losses)."""
    for what, v in (("by", by), ("keys", keys), ("average", average)):
        if isinstance(v, str):
            raise TypeError(f"{what}: a list of column names, not a string")
    return Comparison(*_graspack._compare(str(results_csv), str(factor), str(metric), str(baseline), list(by), list(keys),
                                          list(average)))


def registered(what: str = "algorithms") -> list[dict[str, str]]:
    """What is registered, as `graspack list WHAT`: algorithms, objectives, planners or kinds (a list of dicts)."""
    header, rows = _graspack._registered(str(what))
    return [dict(zip(header, r)) for r in rows]


def render(scene: str, seed: int = 1, noise: Optional[float] = None, render_cache: Optional[str] = None) -> Render:
    """Renders a scene (a library shape name such as "box", a JSON spec inline
    or a path to one): returns Render(image, truth), image an (H, W, 3) uint8
    BGR array, truth a Truth (truth.camera the camera, truth.json the ground
    truth as JSON text; see truth_dict) to evaluate grasps against.
    A spec whose render has "engine": "povray" is ray-traced by POV-Ray, or
    read from render_cache (default ~/.cache/graspack/renders), as
    `graspack render --engine povray`."""
    image, truth = _graspack._render(str(scene), int(seed), noise, "" if render_cache is None else str(render_cache))
    return Render(image, truth)


def truth_dict(truth: Truth) -> dict[str, Any]:
    """The ground truth of render() as a dict (objects, poses, footprints, camera)."""
    out: dict[str, Any] = _json.loads(truth.json)
    return out


def model(image: Image, camera: Optional[Camera] = None) -> list[ObjectModel]:
    """The object modeller: every object in the image, unoccluded ones first,
    larger first. camera: None (the simulated wrist camera) or a Camera."""
    return _graspack._model(image, _camera(camera))


def plan_grasp(object: Union[Image, ObjectModel], camera: Optional[Camera] = None, gripper: GripperLike = None,
               planner: str = "hough") -> GraspPlan:
    """Plans grasps for an image's top object (its neighbours as obstacles)
    or for one ObjectModel from model() (no obstacles)."""
    r = _graspack._plan_grasp(object, _camera(camera), _gripper(gripper), str(planner))
    return GraspPlan(PlanStatus(r["status"]), list(r["grasps"]))


def evaluate(grasp: Grasp, truth: Truth, target: int = -1, gripper: GripperLike = None) -> Evaluation:
    """Checks a grasp on the exact footprints (target: the object's index, -1 the top one)."""
    r = _graspack._evaluate(grasp, truth, int(target), _gripper(gripper))
    return Evaluation(Outcome(r["outcome"]), r["success"], r["final_width_mm"], r["centre_offset_mm"],
                      r["collided_with"])


def bound_grasp(truth: Truth, target: int = -1, gripper: GripperLike = None) -> Optional[Grasp]:
    """The bound: a grasp the judge accepts, searched exhaustively on the
    exact footprints, or None where none exists (what graspack grasp
    --bound counts as graspable)."""
    return _graspack._bound_grasp(truth, int(target), _gripper(gripper))


def run(experiment_file: str, out: str = "", jobs: int = 0, shard: str = "1/1", force: bool = False,
        resume: bool = False) -> str:
    """Runs an experiment definition (TOML), as `graspack run`: returns the
    path of the CSV written. Outputs are relative to the working directory,
    as on the command line; force=True replaces existing outputs. Raises
    RuntimeError when a cell failed (the summary says which)."""
    path, ok, summary = _graspack._run(str(experiment_file), str(out), int(jobs), str(shard), bool(force), bool(resume))
    if not ok:
        raise RuntimeError(summary.strip().splitlines()[-1] if summary.strip() else "experiment failed")
    return str(path)


def to_dataframe(result: Any) -> Any:
    """Any graspack result as a pandas DataFrame (pandas must be installed):
    a Table (generate(), placements, free regions), a Layout (one row per
    offered item), a GraspPlan (one row per grasp), a dataclass result (one
    row) or a path to a results CSV."""
    import dataclasses

    import pandas as pd

    if result is None:
        raise TypeError("to_dataframe: a graspack result or a CSV path, not None")
    if isinstance(result, str):
        return pd.read_csv(result)
    if isinstance(result, Layout):
        return pd.DataFrame(result.placements.view(_np.ndarray))
    if isinstance(result, GraspPlan):
        fields = ("x_mm", "y_mm", "yaw", "width_mm", "opening_mm", "contact_mm", "score", "refined")
        return pd.DataFrame([{k: getattr(g, k) for k in fields} for g in result.grasps], columns=list(fields))
    if isinstance(result, _np.ndarray) and result.dtype.names:
        return pd.DataFrame(result.view(_np.ndarray))
    if dataclasses.is_dataclass(result) and not isinstance(result, type):
        return pd.DataFrame([dataclasses.asdict(result)])
    if isinstance(result, dict) and "grasps" in result:  # graspack 0.1's plan_grasp() dict
        return to_dataframe(GraspPlan(result["status"], list(result["grasps"])))
    return pd.DataFrame(result)
