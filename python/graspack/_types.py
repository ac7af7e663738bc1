"""graspack's Python results and choices: dataclasses, named tuples, numpy
structured arrays and string enums, one name per quantity, the CLI's (its
flags and CSV columns: jaw_mm, clearance_mm, x_mm, jaw_axis, ...).

Each enum is a str: it compares equal to its name, and every call takes
either. The results of graspack 0.1 (dicts, positional columns) still work
for one release, with a DeprecationWarning.
"""
from __future__ import annotations

import enum
import functools
import warnings
from dataclasses import asdict, dataclass, field
from typing import Any, Mapping, NamedTuple, Optional

import numpy as np
import numpy.typing as npt

from . import _graspack


class _Choice(str, enum.Enum):
    """A choice that is also its name: Policy.jaws == "jaws", f"{Policy.jaws}" == "jaws"."""

    def __str__(self) -> str:
        return str(self.value)

    def __format__(self, spec: str) -> str:
        return format(str(self.value), spec)


class Policy(_Choice):
    """What the regrasp margins keep free (graspack pack --policy)."""
    paper = "paper"
    shared = "shared"
    jaws = "jaws"
    jaws_outer = "jaws_outer"


class Split(_Choice):
    """The free-region split rule of the paper's objectives (--split)."""
    maximal = "maximal"
    guillotine = "guillotine"


class LookaheadRule(_Choice):
    """How a lookahead window chooses its item (--lookahead-rule)."""
    greedy = "greedy"
    rollout = "rollout"


class JawAxis(_Choice):
    """The tray axis the jaws close along (the trace CSV's jaw_axis)."""
    x = "x"
    y = "y"


class Corner(_Choice):
    """The tray corner a candidate placement sits nearest."""
    bottom_left = "bottom_left"
    bottom_right = "bottom_right"
    top_left = "top_left"
    top_right = "top_right"


class PlanStatus(_Choice):
    """Why a grasp planner proposed what it did (the grasp CSV's status)."""
    ok = "ok"
    no_contour = "no_contour"
    no_parallel_pair = "no_parallel_pair"
    edges_too_short = "edges_too_short"
    too_wide = "too_wide"
    collision = "collision"


class Outcome(_Choice):
    """The judge's verdict on one grasp (the grasp CSV's outcome)."""
    success = "success"
    collision_on_descent = "collision_on_descent"
    no_contact = "no_contact"
    too_wide = "too_wide"
    not_antipodal = "not_antipodal"
    contact_too_short = "contact_too_short"


class BoundStatus(_Choice):
    """How far the knapsack bound's solver got."""
    optimal = "optimal"
    bound = "bound"
    time_out = "time-out"


def _deprecated(old: str, new: str) -> None:
    warnings.warn(f"graspack: {old} is deprecated and goes in the next release; use {new}", DeprecationWarning,
                  stacklevel=3)


class _Record:
    """graspack 0.1 returned these results as dicts: result["key"] still
    reads the field, with a DeprecationWarning."""

    def __getitem__(self, key: str) -> Any:
        _deprecated(f"{type(self).__name__}[{key!r}]", f".{key}")
        try:
            return getattr(self, key)
        except AttributeError:
            raise KeyError(key) from None


class Table(np.ndarray):  # type: ignore[type-arg]
    """Rows with named fields (a numpy structured array): placements["x_mm"].
    Indexing by position, table[:, k] as in graspack 0.1's matrices, still
    works on a float copy, with a DeprecationWarning."""

    def __getitem__(self, key: Any) -> Any:
        if isinstance(key, tuple) and len(key) == 2 and self.dtype.names and self.ndim == 1:
            _deprecated("indexing a result by column number", "its field names, e.g. placements['x_mm']")
            return self.matrix()[key]
        return super().__getitem__(key)

    def matrix(self) -> npt.NDArray[np.float64]:
        """The fields as float columns, in order: booleans 0/1, jaw_axis x 0, y 1, "" NaN."""
        names = self.dtype.names or ()
        out = np.empty((len(self), len(names)))
        plain = self.view(np.ndarray)
        for k, name in enumerate(names):
            col = plain[name]
            if col.dtype.kind == "U":
                out[:, k] = np.select([col == "y", col == "x"], [1.0, 0.0], np.nan)
            else:
                out[:, k] = col.astype(float)
        return out


def table(columns: Mapping[str, npt.NDArray[Any]], dtypes: Mapping[str, Any]) -> Table:
    """A Table from equally long columns, fields in the mapping's order."""
    n = len(next(iter(columns.values()))) if columns else 0
    out = np.zeros(n, dtype=[(name, dtypes[name]) for name in columns])
    for name, col in columns.items():
        out[name] = col
    return out.view(Table)


def rect_table(rects: npt.NDArray[np.float64]) -> Table:
    """(K, 4) rectangles x, y, w, h as a Table of x_mm, y_mm, w_mm, h_mm."""
    r = np.asarray(rects, float).reshape(-1, 4)
    return table({"x_mm": r[:, 0], "y_mm": r[:, 1], "w_mm": r[:, 2], "h_mm": r[:, 3]}, dict.fromkeys(
        ("x_mm", "y_mm", "w_mm", "h_mm"), float))


@dataclass(frozen=True)
class Margins:
    """Regrasp margins around each item (mm), as graspack pack's --jaw-mm,
    --clearance-mm and --safety-mm; jaw_length_mm and max_opening_mm matter
    to the jaws policies and the free jaw axis."""
    jaw_mm: float = 0.0
    clearance_mm: float = 0.0
    safety_mm: float = 0.0
    jaw_length_mm: float = 20.0
    max_opening_mm: float = 110.0

    @classmethod
    def gripper(cls, gripper: Optional[Gripper] = None) -> Margins:
        """The gripper's own margins: its jaw and clearance (--margins gripper)."""
        g = gripper or Gripper()
        return cls(g.jaw_mm, g.clearance_mm, 0.0, g.jaw_length_mm, g.max_opening_mm)


@dataclass(frozen=True)
class Gripper(_Record):
    """The parallel-jaw gripper (mm), as graspack grasp's --jaw-mm,
    --clearance-mm, --jaw-length-mm, --max-opening-mm and --friction."""
    jaw_mm: float = 8.0
    clearance_mm: float = 2.0
    jaw_length_mm: float = 20.0
    max_opening_mm: float = 110.0
    friction: float = 0.4

    def as_dict(self) -> dict[str, float]:
        return asdict(self)


class Placement(NamedTuple):
    """Where Packer.place put one item (mm); unpacks as graspack 0.1's tuple."""
    x_mm: float
    y_mm: float
    w_mm: float
    h_mm: float
    rotated: bool
    jaw_axis: JawAxis


@dataclass(frozen=True)
class Validation(_Record):
    """The exact (CGAL) check of a layout: valid, its density as a float and
    as the exact fraction p/q, and one message per violation."""
    valid: bool
    density: float
    density_exact: str
    violations: list[str] = field(default_factory=list)


@dataclass(frozen=True)
class Bound(_Record):
    """knapsack_bound(): the upper bound on density, its LP relaxation, the
    densest layout found, how the solver ended and the nodes it searched."""
    density: float
    lp_density: float
    layout_density: float
    status: BoundStatus
    nodes: int


@dataclass(frozen=True)
class Exact(_Record):
    """exact_layout(): the densest layout (empty when the node limit stopped
    the search), whether it is proved optimal, the density no layout
    exceeds, and the nodes searched."""
    layout: "Layout"
    optimal: bool
    bound: float
    nodes: int


@dataclass(frozen=True)
class GraspPlan(_Record):
    """plan_grasp(): the planner's status and its grasps, best first."""
    status: PlanStatus
    grasps: list[_graspack.Grasp]


@dataclass(frozen=True)
class Evaluation(_Record):
    """evaluate(): the judge's outcome on the exact footprints."""
    outcome: Outcome
    success: bool
    final_width_mm: float
    centre_offset_mm: float
    collided_with: int


class Render(NamedTuple):
    """render(): the (H, W, 3) uint8 BGR image and the scene's ground truth."""
    image: npt.NDArray[np.uint8]
    truth: _graspack.Truth


@dataclass(frozen=True)
class Layout:
    """One packed tray, what pack() returns and validate() checks.

    placements has one row per offered item: placed, x_mm, y_mm, w_mm, h_mm
    (NaN when rejected), rotated, jaw_axis ("x", "y"; "" when rejected).
    free_regions are the final free rectangles x_mm, y_mm, w_mm, h_mm. Both
    are built on first use: that halves pack()'s cost on short streams.
    """
    tray: tuple[float, float]
    density: float
    enlarged_density: float
    placed: int
    offered: int
    algorithm: str
    order: list[int]  # the placed items' stream positions, in the order placed (lookahead reorders them)
    native: _graspack.Layout = field(repr=False, compare=False)

    @classmethod
    def of(cls, native: _graspack.Layout) -> Layout:
        return cls(native.tray, native.density, native.enlarged_density, native.placed, native.offered, native.algorithm,
                   native.order, native)

    @functools.cached_property
    def placements(self) -> Table:
        m = np.asarray(self.native.placements, float).reshape(-1, 7)
        placed = m[:, 0] == 1
        axis = np.where(placed, np.where(m[:, 6] == 1, "y", "x"), "")
        return table({"placed": placed, "x_mm": m[:, 1], "y_mm": m[:, 2], "w_mm": m[:, 3], "h_mm": m[:, 4],
                      "rotated": placed & (m[:, 5] == 1), "jaw_axis": axis},
                     {"placed": bool, "x_mm": float, "y_mm": float, "w_mm": float, "h_mm": float, "rotated": bool,
                      "jaw_axis": "U1"})

    @functools.cached_property
    def free_regions(self) -> Table:
        return rect_table(self.native.free_regions)
