"""The Python module against the command line: same inputs, same numbers.

Run by ctest (python.pytest) with PYTHONPATH at the built package and
GRASPACK_BIN the built command.
"""
import csv
import enum
import io
import json
import math
import re
import os
import subprocess
import sys
import threading
import warnings
from pathlib import Path
from typing import Any, Callable

import numpy as np
import numpy.typing as npt
import pytest

import graspack
from graspack import _graspack

GP = os.environ.get("GRASPACK_BIN", "graspack")
SOURCE = os.environ.get("GRASPACK_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))


def cli(*args: str, cwd: Any = None) -> str:
    return subprocess.run([GP, *args], check=True, capture_output=True, text=True, cwd=cwd).stdout


def rows(text: str) -> list[dict[str, str]]:
    return list(csv.DictReader(io.StringIO(text)))


def test_version_and_commit_are_the_commands() -> None:
    first = cli("--version").split("\n")[0]
    assert first.startswith(f"graspack {graspack.__version__} (commit {graspack.__commit__},")


def test_generate_matches_the_cli_stream() -> None:
    d = graspack.generate("BR3", problem=[1, 2], seed=7)
    want = rows(cli("generate", "--class", "BR3", "--problems", "1-2", "--stream", "--stream-seed", "7"))
    assert len(d["seq"]) == len(want)
    assert d["problem"].dtype == np.int64
    for i, r in enumerate(want):
        assert (d["problem"][i], d["seq"][i], d["type"][i]) == (int(r["problem"]), int(r["seq"]), int(r["type"]))
        assert (d["length_mm"][i], d["width_mm"][i], d["height_mm"][i]) == (
            float(r["length_mm"]), float(r["width_mm"]), float(r["height_mm"]))


def test_generate_box_types_count_the_stream() -> None:
    types = graspack.generate("BR1", problem=5, stream=False)
    stream = graspack.generate("BR1", problem=5)
    assert types["quantity"].sum() == len(stream["seq"])


@pytest.mark.parametrize("algorithm,margins,policy", [("bestfitDist", None, "paper"), ("firstfit", "gripper", "paper"),
                                                      ("bestfitDist", "gripper", "jaws"), ("maxrects_bssf", None, "paper")])
def test_pack_matches_the_cli(tmp_path: Path, algorithm: str, margins: str, policy: str) -> None:
    args = ["pack", "--class", "BR3", "--problems", "4", "--algorithm", algorithm, "--policy", policy, "--no-timing",
            "--out", str(tmp_path / "rows.csv"), "--trace", str(tmp_path / "trace.csv")]
    if margins:
        args += ["--margins", margins]
    cli(*args)
    want = rows((tmp_path / "rows.csv").read_text())[0]
    trace = rows((tmp_path / "trace.csv").read_text())
    layout = graspack.pack(graspack.generate("BR3", problem=4), algorithm=algorithm, margins=margins, policy=policy)
    assert layout.density == float(want["density"])
    assert layout.placed == int(want["placed"]) == len(trace)
    placed = layout.placements[layout.placements["placed"]]
    for got, t in zip(placed, trace):  # the trace CSV's names
        for name in ("x_mm", "y_mm", "w_mm", "h_mm"):
            assert got[name] == float(t[name])
        assert got["jaw_axis"] == t["jaw_axis"] and got["rotated"] == (t["rotated"] == "1")


def test_the_streaming_packer_places_as_pack_does_and_refuses_overlaps() -> None:
    items = graspack.items(graspack.generate("BR2", problem=3))
    layout = graspack.pack(items, margins=graspack.Margins.gripper())
    packer = graspack.Packer(margins="gripper")
    for row, (length, width) in zip(layout.placements, items):
        got = packer.place(length, width)
        assert (got is None) == (not row["placed"])
        if got is not None:
            assert (got.x_mm, got.y_mm, got.w_mm, got.h_mm) == (row["x_mm"], row["y_mm"], row["w_mm"], row["h_mm"])
            assert got.jaw_axis == row["jaw_axis"] and isinstance(got.jaw_axis, graspack.JawAxis)
    assert np.array_equal(packer.free_regions(), layout.free_regions)
    fresh = graspack.Packer()
    fresh.occupy(0, 0, 100, 50)
    with pytest.raises(ValueError, match="overlaps"):
        fresh.occupy(50, 20, 100, 50)
    assert fresh.place(587, 233) is None  # the tray is no longer empty


def test_validate_reports_the_exact_check() -> None:
    layout = graspack.pack(graspack.generate("BR5", problem=2), margins="gripper", policy=graspack.Policy.shared,
                           free_jaw_axis=True)
    report = graspack.validate(layout)
    assert report.valid and report.violations == []
    assert abs(report.density - layout.density) < 1e-12
    p, q = map(int, report.density_exact.split("/"))
    assert abs(p / q - layout.density) < 1e-12


def test_knapsack_bound_bounds_every_algorithm() -> None:
    items = graspack.items(graspack.generate("BR1", problem=2))
    bound = graspack.knapsack_bound(items, margins="gripper")
    assert isinstance(bound.status, graspack.BoundStatus)
    for a in ("bestfitDist", "firstfit", "bestfitVol", "maxrects_bssf", "skyline_bl"):
        assert graspack.pack(items, algorithm=a, margins="gripper").density <= bound.density + 1e-12


def test_exact_layout_is_optimal_valid_and_above_every_heuristic() -> None:
    # The first six arrivals of a BR3 stream in a tray of about their area,
    # under jaws_outer with a free jaw axis.
    items = graspack.items(graspack.generate("BR3", problem=1))[:6]
    tray = (220, 140)
    kw = dict(margins="gripper", policy=graspack.Policy.jaws_outer, free_jaw_axis=True)
    exact = graspack.exact_layout(items, tray, **kw)  # type: ignore[arg-type]
    assert exact.optimal and exact.bound == pytest.approx(exact.layout.density)
    assert graspack.validate(exact.layout).valid
    for a in ("bestfitDist", "firstfit", "bestfitVol"):
        assert graspack.pack(items, tray, algorithm=a, **kw).density <= exact.layout.density + 1e-12  # type: ignore[arg-type]
    stopped = graspack.exact_layout(items, tray, node_limit=1, **kw)  # type: ignore[arg-type]
    assert not stopped.optimal and stopped.bound >= exact.bound and stopped.layout.placed == 0


@pytest.mark.parametrize("call,message", [
    (lambda: graspack.pack([[700, 300]]), "does not fit the tray"),
    (lambda: graspack.pack([[float("nan"), 3]]), "nan mm is not a length"),
    (lambda: graspack.pack([[10, 3]], algorithm="nope"), "unknown algorithm 'nope'"),
    (lambda: graspack.pack([[10, 3]], policy="loose"), "unknown margin policy 'loose'"),
    (lambda: graspack.pack([[10, 3]], margins={"jaw": 3}), "unknown key 'jaw'"),
    (lambda: graspack.pack([[10, 3]], tray=(0, 233)), "tray length"),
    (lambda: graspack.pack(np.zeros(3)), r"\(N, 2\) array"),
    (lambda: graspack.generate("BR99"), "BR99"),
    (lambda: graspack.generate("BR1", problem=101), "not in 1..100"),
    (lambda: graspack.render("no_such_shape"), "no_such_shape"),
    (lambda: graspack.plan_grasp(np.zeros((4, 4))), r"\(H, W, 3\)"),  # type: ignore[arg-type]
    (lambda: graspack.Packer().occupy(-1, 0, 1, 1), ">= 0"),
    (lambda: graspack.pack([[10, 3]], algorithm="skyline_bl", policy="shared", margins="gripper"), "shared"),
])
def test_bad_input_raises_value_error_with_the_cli_message(call: Callable[[], Any], message: str) -> None:
    with pytest.raises(ValueError, match=message):
        call()


_IMAGE, _TRUTH = graspack.render("box", seed=2)
_CAMERA = _TRUTH.camera


@pytest.mark.parametrize("call,message", [
    (lambda: graspack.pack(np.ones((5, 3)) * 10), r"want an \(N, 2\) array"),
    (lambda: graspack.pack(np.ones((100_001, 2)) * 10), "more than 100000 items"),
    (lambda: graspack.knapsack_bound(np.ones((200_001, 2)) * 10), "more than 100000 items"),
    (lambda: graspack.exact_layout(np.ones((9, 2))), "at most 8 items"),
    (lambda: graspack.exact_layout(np.ones((2, 2)), node_limit=0), "node and time limits must be positive"),
    (lambda: graspack.model(_IMAGE, graspack.Camera.load('{"width": 100, "height": 100}')),
     "the camera is 100 x 100 pixels, the image 640 x 480"),
    (lambda: graspack.plan_grasp(_IMAGE, _CAMERA, gripper={"friction": 1e308}), "friction"),
    (lambda: graspack.plan_grasp(_IMAGE, _CAMERA, gripper=graspack.Gripper(jaw_length_mm=0)), "jaw-length-mm: 0 is outside"),
    (lambda: graspack.plan_grasp(_IMAGE, _CAMERA, gripper={"jaw": 3}), "unknown key 'jaw'"),
    (lambda: graspack.Camera.load("{nope"), "camera"),
    (lambda: graspack.run("x.toml", jobs=-1), "jobs: -1 is outside 0..1024"),
] + [(lambda s=shape: graspack.model(np.zeros(s, np.uint8)), "images must be 32..8192 px")
     for shape in [(0, 0, 3), (1, 1, 3), (2, 2, 3), (1, 640, 3), (480, 5, 3)]]
  + [(lambda s=shape: graspack.plan_grasp(np.zeros(s, np.uint8)), "images must be 32..8192 px")
     for shape in [(0, 0, 3), (1, 1, 3), (2, 2, 3), (1, 640, 3)]])
def test_python_refuses_what_the_cli_refuses(call: Callable[[], Any], message: str) -> None:
    with pytest.raises(ValueError, match=message):
        call()


@pytest.mark.parametrize("call", [
    lambda: graspack.generate("BR1", problem="12"),  # type: ignore[arg-type]
    lambda: graspack.items(None),  # type: ignore[arg-type]
    lambda: graspack.to_dataframe(None),
    lambda: graspack.generate("BR1", problem=[1.5]),  # type: ignore[list-item]
    lambda: graspack.validate(graspack.pack([[10, 3]]).native),  # type: ignore[arg-type]
    lambda: graspack.plan_grasp(_IMAGE, _CAMERA, gripper=(8, 2)),  # type: ignore[arg-type]
    lambda: graspack.model(_IMAGE, 3),  # type: ignore[arg-type]
])
def test_wrong_types_raise_type_error(call: Callable[[], Any]) -> None:
    with pytest.raises(TypeError):
        call()


def test_malformed_experiment_files_raise_input_error_naming_file_and_line(tmp_path: Path) -> None:
    bad = tmp_path / "bad.toml"
    bad.write_text('name = "x"\nkind = "pack"\noutput = "o.csv"\n[instances]\nclasses = "BR1"\n[pack]\nalgorithms = 3\n')
    with pytest.raises(graspack.InputError, match=r"bad\.toml:7"):
        graspack.run(str(bad))
    assert not (tmp_path / "o.csv").exists()


def test_render_plan_and_evaluate_a_grasp() -> None:
    scene = graspack.render("box", seed=3)
    image, truth = scene.image, scene.truth
    assert image.shape == (480, 640, 3) and image.dtype == np.uint8
    assert graspack.truth_dict(truth)["objects"][0]["min_box"]
    result = graspack.plan_grasp(image, truth.camera, planner="hough")
    assert result.status == graspack.PlanStatus.ok and result.grasps
    verdict = graspack.evaluate(result.grasps[0], truth)
    assert verdict.success and verdict.outcome == "success" and verdict.outcome is graspack.Outcome.success
    empty = graspack.plan_grasp(np.full((480, 640, 3), (110, 125, 105), np.uint8))
    assert empty.status == "no_contour" and empty.grasps == []


def test_model_then_plan_a_model() -> None:
    image, truth = graspack.render("box", seed=5)
    models = graspack.model(image, truth.camera)
    assert len(models) == 1 and not models[0].occluded
    box = graspack.truth_dict(truth)["objects"][0]["min_box"]
    cx, cy, w, h, angle = models[0].box_mm
    assert abs(w - max(box["w_mm"], box["h_mm"])) < 2 and abs(h - min(box["w_mm"], box["h_mm"])) < 2
    assert models[0].contour.shape[1] == 2
    plan = graspack.plan_grasp(models[0], truth.camera, planner="antipodal")
    assert plan.status == "ok" and graspack.evaluate(plan.grasps[0], truth).success


def test_a_photoreal_scene_renders_from_the_cache_and_is_modelled_at_its_height() -> None:
    # The committed render of the tests' oblique remote control (photoreal_test.cpp): read, never rendered.
    spec = {"seed": 11, "render": {"engine": "povray"},
            "camera": {"height_mm": 500, "y_mm": 500 * math.tan(math.radians(25)), "tilt": math.radians(25)},
            "objects": [{"shape": "remote_control", "x_mm": 30, "y_mm": -40, "theta": 2.6, "thickness_mm": 30}]}
    cache = os.path.join(SOURCE, "tests", "data", "renders")
    before = sorted(os.listdir(cache))
    image, truth = graspack.render(json.dumps(spec), render_cache=cache)
    assert sorted(os.listdir(cache)) == before
    models = graspack.model(image, truth.camera)
    assert len(models) == 1 and abs(models[0].height_mm - 30) < 3 and models[0].confidence > 0.5
    plan = graspack.plan_grasp(models[0], truth.camera, planner="antipodal")
    assert plan.status == "ok" and graspack.evaluate(plan.grasps[0], truth).success


def test_the_packer_is_told_where_an_object_really_landed() -> None:
    packer = graspack.Packer()
    first = packer.place(100, 50)
    second = packer.place(100, 50)
    assert first is not None and second is not None
    packer.move(0, first.x_mm + 3, first.y_mm + 2, first.w_mm, first.h_mm, first.jaw_axis)  # it landed 3 mm / 2 mm off
    moved = packer.tray_items[0]
    assert (moved["x_mm"], moved["y_mm"], moved["w_mm"]) == (first.x_mm + 3, first.y_mm + 2, first.w_mm)
    with pytest.raises(ValueError, match="overlaps"):
        packer.move(0, second.x_mm, second.y_mm, first.w_mm, first.h_mm, first.jaw_axis)  # onto the second item
    with pytest.raises(ValueError, match="no tray item 5"):
        packer.move(5, 0, 0, 1, 1)


def test_run_writes_the_cli_csv_byte_for_byte(tmp_path: Path) -> None:
    exp = tmp_path / "tiny.toml"
    exp.write_text('name = "tiny"\nkind = "pack"\noutput = "py.csv"\n[instances]\nclasses = "BR1-BR2"\n'
                   'problems = "1-3"\n[pack]\nalgorithms = "paper"\nmargins = ["none", "gripper"]\n')
    cwd = os.getcwd()
    os.chdir(tmp_path)
    try:
        path = graspack.run(str(exp), jobs=2)
        with pytest.raises(ValueError, match="exists"):
            graspack.run(str(exp))  # never replaced without force
        assert graspack.run(str(exp), force=True) == path
    finally:
        os.chdir(cwd)
    cli("run", str(exp), "--out", str(tmp_path / "cli.csv"), "--jobs", "1", cwd=tmp_path)
    assert (tmp_path / path).read_bytes() == (tmp_path / "cli.csv").read_bytes()


def test_long_calls_release_the_gil() -> None:
    # A Python thread keeps running while pack() works in C++.
    items = np.tile(graspack.items(graspack.generate("BR7", problem=1)), (40, 1))
    ticks: list[int] = []
    stop = threading.Event()

    def tick() -> None:
        while not stop.is_set():
            ticks.append(1)
            stop.wait(0.001)

    t = threading.Thread(target=tick)
    t.start()
    for _ in range(5):
        graspack.pack(items, algorithm="bestfitDist", tray=(5000, 5000))
    stop.set()
    t.join()
    assert len(ticks) > 5


def test_to_dataframe() -> None:
    pd = pytest.importorskip("pandas")
    df = graspack.to_dataframe(graspack.generate("BR1", problem=1))
    assert list(df.columns)[:2] == ["problem", "seq"] and len(df) > 0
    layout = graspack.pack(graspack.generate("BR1", problem=1))
    placements = graspack.to_dataframe(layout)
    assert placements["placed"].sum() == layout.placed and list(placements.columns) == list(layout.placements.dtype.names)
    assert graspack.to_dataframe(graspack.validate(layout))["valid"].all()
    image, truth = graspack.render("box", seed=3)
    assert len(graspack.to_dataframe(graspack.plan_grasp(image, truth.camera))) > 0
    assert isinstance(df, pd.DataFrame)


def test_the_example_script_runs(tmp_path: Path) -> None:
    pytest.importorskip("matplotlib")
    script = os.path.join(SOURCE, "examples", "compare_objectives.py")
    env = dict(os.environ, MPLBACKEND="Agg")
    out = subprocess.run([sys.executable, script, "--class", "BR2", "--problems", "5", "--out", str(tmp_path / "f.png")],
                         check=True, capture_output=True, text=True, env=env).stdout
    assert "bestfitDist" in out and (tmp_path / "f.png").stat().st_size > 1000


def test_a_python_objective_goes_through_the_papers_planner() -> None:
    items = graspack.items(graspack.generate("BR3", problem=2))
    for margins, policy in ((None, "paper"), ("gripper", "paper"), ("gripper", "jaws")):
        # Every fit alike: the paper's list order decides, as firstfit's.
        mine = graspack.pack(items, objective=lambda c: 0, margins=margins, policy=policy)
        first = graspack.pack(items, algorithm="firstfit", margins=margins, policy=policy)
        np.testing.assert_array_equal(mine.placements.matrix(), first.placements.matrix())
        assert graspack.validate(mine).valid
    packer = graspack.Packer(objective=lambda c: c.corner_distance_mm)
    assert packer.place(50, 30) is not None


@pytest.mark.parametrize("fn,message", [
    (lambda c: float("nan"), "objective '<lambda>' gave nan for the box"),
    (lambda c: "low", "objective '<lambda>' returned a str for the box"),
    (lambda c: (1, 2, 3, 4, 5), "returned a tuple of 5"),
    (lambda c: 1 / 0, "raised ZeroDivisionError: division by zero for the box"),
])
def test_a_bad_python_objective_names_itself_and_the_candidate(fn: Callable[[graspack.Candidate], Any],
                                                                message: str) -> None:
    with pytest.raises(ValueError, match=message):
        graspack.pack([[50, 30]], objective=fn)


def test_a_candidate_kept_after_the_call_refuses_to_be_read() -> None:
    kept: list[graspack.Candidate] = []
    def keep(c: graspack.Candidate) -> float:
        kept.append(c)
        return 0

    graspack.pack([[50, 30]], objective=keep)
    with pytest.raises(RuntimeError, match="valid only during the objective's call"):
        kept[0].region


def test_registered_python_objectives_and_planners_run_in_experiments(tmp_path: Path) -> None:
    graspack.register_objective("py_left", lambda c: (c.box[0], c.box[1]), "leftmost, then lowest", "0.1")
    assert any(r["name"] == "py_left" and r["origin"] == "python" for r in graspack.registered("objectives"))
    with pytest.raises(ValueError, match="already registered"):
        graspack.register_objective("py_left", lambda c: 0)
    exp = tmp_path / "e.toml"
    exp.write_text('name = "e"\nkind = "pack"\noutput = "e.csv"\n[instances]\nclasses = "BR1"\nproblems = "1-4"\n'
                   '[pack]\nalgorithms = ["bestfitDist", "py_left"]\nvalidate = true\n')
    old = os.getcwd()
    os.chdir(tmp_path)
    try:
        csv = graspack.run(str(exp), jobs=2)
        table = str(graspack.compare(csv, factor="algorithm", baseline="bestfitDist"))
    finally:
        os.chdir(old)
    assert "py_left" in table and " 4 " in table
    meta = json.loads((tmp_path / "e.meta.json").read_text())
    assert {"kind": "objective", "name": "py_left", "version": "0.1", "origin": "python"} in meta["external"]

    def centre(model: graspack.ObjectModel, obstacles: list[npt.NDArray[np.int32]], camera: graspack.Camera,
               gripper: graspack.Gripper) -> list[dict[str, float]]:
        cx, cy, w, h, angle = model.box_mm
        return [{"x_mm": cx, "y_mm": cy, "yaw": angle + math.pi / 2, "width_mm": h,
                 "opening_mm": h + 2 * gripper.clearance_mm, "contact_mm": w}]

    graspack.register_planner("py_centre", centre, "across the box at its centre", "0.1")
    image, truth = graspack.render("box", seed=4)
    plan = graspack.plan_grasp(image, truth.camera, planner="py_centre")
    assert plan.status == "ok" and graspack.evaluate(plan.grasps[0], truth).success
    graspack.register_planner("py_broken", lambda *a: 3, "returns a number")  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="planner 'py_broken' returned a int: expected a list of grasps"):
        graspack.plan_grasp(image, truth.camera, planner="py_broken")


@pytest.mark.parametrize("script,args,expect", [
    ("python_objective.py", ["--problems", "2"], r"\n8 +contact_py +bestfitDist +14 "),
    ("python_planner.py", ["--trials", "3"], r"\nstar +narrowest_py +antipodal +3 "),
])
def test_the_bring_your_own_examples_run(tmp_path: Path, script: str, args: list[str], expect: str) -> None:
    out = subprocess.run([sys.executable, os.path.join(SOURCE, "examples", script), "--out", str(tmp_path / "r.csv")] + args,
                         check=True, capture_output=True, text=True, cwd=tmp_path).stdout
    assert re.search(expect, out), out


def test_bound_grasp_is_the_exhaustive_search_on_the_exact_footprint() -> None:
    image, truth = graspack.render("box", seed=3)
    found = graspack.bound_grasp(truth)
    assert found is not None and graspack.evaluate(found, truth).success
    # An equilateral triangle: each corner faces a side, no 5 mm contact anywhere.
    triangle = '{"objects": [{"shape": "polygon", "points_mm": [[0, 0], [40, 0], [20, 34.641]]}]}'
    _, truth = graspack.render(triangle, seed=3)
    assert graspack.bound_grasp(truth) is None
    with pytest.raises(ValueError, match="target"):
        graspack.bound_grasp(truth, target=4)


def test_the_enums_and_defaults_are_graspacks_own() -> None:
    choices = _graspack._choices()
    enums: list[type[enum.Enum]] = [graspack.Policy, graspack.Split, graspack.PlanStatus, graspack.Outcome,
                                     graspack.BoundStatus]
    for kind in enums:
        assert [e.value for e in kind] == choices[kind.__name__], kind.__name__
    assert graspack.Gripper().as_dict() == _graspack._gripper_defaults()
    # A choice is its name: either goes in, and it formats as the CLI writes it.
    assert graspack.Policy("jaws") is graspack.Policy.jaws and f"{graspack.Policy.jaws_outer}" == "jaws_outer"
    items = graspack.generate("BR4", problem=3)
    for policy, split in ((graspack.Policy.jaws_outer, graspack.Split.maximal), (graspack.Policy.paper, graspack.Split.guillotine)):
        by_name = graspack.pack(items, margins="gripper", policy=policy.value, split=split.value)
        by_enum = graspack.pack(items, margins=graspack.Margins.gripper(), policy=policy, split=split)
        np.testing.assert_array_equal(by_name.placements.matrix(), by_enum.placements.matrix())
    custom = graspack.pack(items, margins=graspack.Margins(jaw_mm=8, clearance_mm=2, safety_mm=1), policy="shared")
    assert custom.density == graspack.pack(items, margins="8/2/1", policy="shared").density


def test_the_0_1_calls_still_work_with_a_deprecation_warning() -> None:
    layout = graspack.pack(graspack.generate("BR2", problem=1), margins="gripper")
    image, truth = graspack.render("box", seed=3)
    with pytest.warns(DeprecationWarning, match=r"Validation\['valid'\]"):
        assert graspack.validate(layout)["valid"] is True
    with pytest.warns(DeprecationWarning, match="by column number"):
        assert layout.placements[:, 0].sum() == layout.placed
    with pytest.warns(DeprecationWarning, match="by column number"):
        np.testing.assert_array_equal(layout.placements[:, 1], layout.placements["x_mm"])
    with pytest.warns(DeprecationWarning, match="a Truth as the camera"):
        old = graspack.plan_grasp(image, truth)  # type: ignore[arg-type]
    with pytest.warns(DeprecationWarning, match="jaw_thickness_mm"):
        renamed = graspack.plan_grasp(image, truth.camera, gripper={"jaw_thickness_mm": 6, "jaw_clearance_mm": 1})
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        new = graspack.plan_grasp(image, truth.camera)
        narrow = graspack.plan_grasp(image, truth.camera, gripper=graspack.Gripper(jaw_mm=6, clearance_mm=1))
    assert [(g.x_mm, g.yaw) for g in old.grasps] == [(g.x_mm, g.yaw) for g in new.grasps]
    assert [g.opening_mm for g in renamed.grasps] == [g.opening_mm for g in narrow.grasps]
    with pytest.warns(DeprecationWarning, match=r"GraspPlan\['status'\]"):
        assert old["status"] == "ok"
    with pytest.warns(DeprecationWarning, match="a JSON string as the camera"):
        assert len(graspack.model(image, '{"height_mm": 500}')) == 1  # type: ignore[arg-type]
    with pytest.warns(DeprecationWarning):
        assert graspack.knapsack_bound(graspack.items(graspack.generate("BR1", problem=2)))["density"] <= 1


def test_a_calibrated_camera_loads_as_the_cli_reads_it(tmp_path: Path) -> None:
    image, truth = graspack.render("box", seed=5)
    spec = tmp_path / "camera.json"
    spec.write_text(truth.json)  # a ground truth is a camera file too, as for --camera
    camera = graspack.Camera.load(str(spec))
    assert camera.size_px == truth.camera.size_px and camera.mm_per_pixel == pytest.approx(truth.camera.mm_per_pixel)
    models = graspack.model(image, camera)
    want = graspack.model(image, truth.camera)
    assert [m.box_mm for m in models] == [m.box_mm for m in want]


def test_lookahead_packs_as_the_cli_and_reorders(tmp_path: Path) -> None:
    cli("pack", "--class", "BR2", "--problems", "3", "--lookahead", "5", "--lookahead-rule", "rollout", "--no-timing",
        "--out", str(tmp_path / "la.csv"))
    want = rows((tmp_path / "la.csv").read_text())[0]
    layout = graspack.pack(graspack.generate("BR2", problem=3), lookahead=5, lookahead_rule=graspack.LookaheadRule.rollout)
    assert layout.density == float(want["density"]) and layout.placed == int(want["placed"])
    assert sorted(layout.order) == list(np.flatnonzero(layout.placements["placed"])) and layout.order != sorted(layout.order)
    assert graspack.validate(layout).valid
    online = graspack.pack(graspack.generate("BR2", problem=3))
    assert online.order == sorted(online.order)
    np.testing.assert_array_equal(graspack.pack(graspack.generate("BR2", problem=3), lookahead=1).placements.matrix(),
                                  online.placements.matrix())
    for bad, message in ((0, "lookahead: a window of 1..64"), (65, "lookahead: a window of 1..64")):
        with pytest.raises(ValueError, match=message):
            graspack.pack([[10, 3]], lookahead=bad)
    with pytest.raises(ValueError, match="objective, which 'maxrects_bssf' has not"):
        graspack.pack([[10, 3]], algorithm="maxrects_bssf", lookahead=3)
    with pytest.raises(ValueError, match="lookahead_rule: greedy or rollout"):
        graspack.pack([[10, 3]], lookahead=3, lookahead_rule="beam")
