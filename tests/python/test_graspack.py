"""The Python module against the command line: same inputs, same numbers.

Run by ctest (python.pytest) with PYTHONPATH at the built package and
GRASPACK_BIN the built command.
"""
import csv
import io
import json
import math
import re
import os
import subprocess
import sys
import threading

import numpy as np
import pytest

import graspack

GP = os.environ.get("GRASPACK_BIN", "graspack")
SOURCE = os.environ.get("GRASPACK_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))


def cli(*args, cwd=None):
    return subprocess.run([GP, *args], check=True, capture_output=True, text=True, cwd=cwd).stdout


def rows(text):
    return list(csv.DictReader(io.StringIO(text)))


def test_version_and_commit_are_the_commands():
    first = cli("--version").split("\n")[0]
    assert first.startswith(f"graspack {graspack.__version__} (commit {graspack.__commit__},")


def test_generate_matches_the_cli_stream():
    d = graspack.generate("BR3", problem=[1, 2], seed=7)
    want = rows(cli("generate", "--class", "BR3", "--problems", "1-2", "--stream", "--stream-seed", "7"))
    assert len(d["seq"]) == len(want)
    assert d["problem"].dtype == np.int64
    for i, r in enumerate(want):
        assert (d["problem"][i], d["seq"][i], d["type"][i]) == (int(r["problem"]), int(r["seq"]), int(r["type"]))
        assert (d["length_mm"][i], d["width_mm"][i], d["height_mm"][i]) == (
            float(r["length_mm"]), float(r["width_mm"]), float(r["height_mm"]))


def test_generate_box_types_count_the_stream():
    types = graspack.generate("BR1", problem=5, stream=False)
    stream = graspack.generate("BR1", problem=5)
    assert types["quantity"].sum() == len(stream["seq"])


@pytest.mark.parametrize("algorithm,margins,policy", [("bestfitDist", None, "paper"), ("firstfit", "gripper", "paper"),
                                                      ("bestfitDist", "gripper", "jaws"), ("maxrects_bssf", None, "paper")])
def test_pack_matches_the_cli(tmp_path, algorithm, margins, policy):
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
    placed = layout.placements[layout.placements[:, 0] == 1]
    for got, t in zip(placed, trace):
        assert tuple(got[1:5]) == (float(t["x_mm"]), float(t["y_mm"]), float(t["w_mm"]), float(t["h_mm"]))
        assert "xy"[int(got[6])] == t["jaw_axis"]


def test_the_streaming_packer_places_as_pack_does_and_refuses_overlaps():
    items = graspack.items(graspack.generate("BR2", problem=3))
    layout = graspack.pack(items, margins="gripper")
    packer = graspack.Packer(margins="gripper")
    for row, (length, width) in zip(layout.placements, items):
        got = packer.place(length, width)
        assert (got is None) == (row[0] == 0)
        if got is not None:
            assert got[:4] == tuple(row[1:5])
    assert np.array_equal(packer.free_regions(), layout.free_regions)
    fresh = graspack.Packer()
    fresh.occupy(0, 0, 100, 50)
    with pytest.raises(ValueError, match="overlaps"):
        fresh.occupy(50, 20, 100, 50)
    assert fresh.place(587, 233) is None  # the tray is no longer empty


def test_validate_reports_the_exact_check():
    layout = graspack.pack(graspack.generate("BR5", problem=2), margins="gripper", policy="shared", free_jaw_axis=True)
    report = graspack.validate(layout)
    assert report["valid"] and report["violations"] == []
    assert abs(report["density"] - layout.density) < 1e-12
    p, q = map(int, report["density_exact"].split("/"))
    assert abs(p / q - layout.density) < 1e-12


def test_knapsack_bound_bounds_every_algorithm():
    items = graspack.items(graspack.generate("BR1", problem=2))
    bound = graspack.knapsack_bound(items, margins="gripper")
    assert bound["status"] in ("optimal", "bound", "time-out")
    for a in ("bestfitDist", "firstfit", "bestfitVol", "maxrects_bssf", "skyline_bl"):
        assert graspack.pack(items, algorithm=a, margins="gripper").density <= bound["density"] + 1e-12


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
    (lambda: graspack.plan_grasp(np.zeros((4, 4))), r"\(H, W, 3\)"),
    (lambda: graspack.Packer().occupy(-1, 0, 1, 1), ">= 0"),
    (lambda: graspack.pack([[10, 3]], algorithm="skyline_bl", policy="shared", margins="gripper"), "shared"),
])
def test_bad_input_raises_value_error_with_the_cli_message(call, message):
    with pytest.raises(ValueError, match=message):
        call()


_IMAGE, _TRUTH = graspack.render("box", seed=2)


@pytest.mark.parametrize("call,message", [
    (lambda: graspack.pack(np.ones((5, 3)) * 10), r"want an \(N, 2\) array"),
    (lambda: graspack.pack(np.ones((100_001, 2)) * 10), "more than 100000 items"),
    (lambda: graspack.knapsack_bound(np.ones((200_001, 2)) * 10), "more than 100000 items"),
    (lambda: graspack.model(_IMAGE, '{"width": 100, "height": 100}'), "the camera is 100 x 100 pixels, the image 640 x 480"),
    (lambda: graspack.plan_grasp(_IMAGE, _TRUTH, gripper={"friction": 1e308}), "friction"),
    (lambda: graspack.plan_grasp(_IMAGE, _TRUTH, gripper={"jaw_length_mm": 0}), "jaw-length-mm: 0 is outside"),
    (lambda: graspack.run("x.toml", jobs=-1), "jobs: -1 is outside 0..1024"),
] + [(lambda s=shape: graspack.model(np.zeros(s, np.uint8)), "images must be 32..8192 px")
     for shape in [(0, 0, 3), (1, 1, 3), (2, 2, 3), (1, 640, 3), (480, 5, 3)]]
  + [(lambda s=shape: graspack.plan_grasp(np.zeros(s, np.uint8)), "images must be 32..8192 px")
     for shape in [(0, 0, 3), (1, 1, 3), (2, 2, 3), (1, 640, 3)]])
def test_python_refuses_what_the_cli_refuses(call, message):
    with pytest.raises(ValueError, match=message):
        call()


@pytest.mark.parametrize("call", [
    lambda: graspack.generate("BR1", problem="12"),
    lambda: graspack.items(None),
    lambda: graspack.to_dataframe(None),
    lambda: graspack.generate("BR1", problem=[1.5]),
])
def test_wrong_types_raise_type_error(call):
    with pytest.raises(TypeError):
        call()


def test_malformed_experiment_files_raise_input_error_naming_file_and_line(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text('name = "x"\nkind = "pack"\noutput = "o.csv"\n[instances]\nclasses = "BR1"\n[pack]\nalgorithms = 3\n')
    with pytest.raises(graspack.InputError, match=r"bad\.toml:7"):
        graspack.run(str(bad))
    assert not (tmp_path / "o.csv").exists()


def test_render_plan_and_evaluate_a_grasp():
    image, truth = graspack.render("box", seed=3)
    assert image.shape == (480, 640, 3) and image.dtype == np.uint8
    assert graspack.truth_dict(truth)["objects"][0]["min_box"]
    result = graspack.plan_grasp(image, truth, planner="hough")
    assert result["status"] == "ok" and result["grasps"]
    assert graspack.evaluate(result["grasps"][0], truth)["success"]
    empty = graspack.plan_grasp(np.full((480, 640, 3), (110, 125, 105), np.uint8))
    assert empty["status"] == "no_contour" and empty["grasps"] == []


def test_model_then_plan_a_model():
    image, truth = graspack.render("box", seed=5)
    models = graspack.model(image, truth)
    assert len(models) == 1 and not models[0].occluded
    box = graspack.truth_dict(truth)["objects"][0]["min_box"]
    cx, cy, w, h, angle = models[0].box_mm
    assert abs(w - max(box["w_mm"], box["h_mm"])) < 2 and abs(h - min(box["w_mm"], box["h_mm"])) < 2
    assert models[0].contour.shape[1] == 2
    plan = graspack.plan_grasp(models[0], truth, planner="antipodal")
    assert plan["status"] == "ok" and graspack.evaluate(plan["grasps"][0], truth)["success"]


def test_a_photoreal_scene_renders_from_the_cache_and_is_modelled_at_its_height():
    # The committed render of the tests' oblique remote control (photoreal_test.cpp): read, never rendered.
    spec = {"seed": 11, "render": {"engine": "povray"},
            "camera": {"height_mm": 500, "y_mm": 500 * math.tan(math.radians(25)), "tilt": math.radians(25)},
            "objects": [{"shape": "remote_control", "x_mm": 30, "y_mm": -40, "theta": 2.6, "thickness_mm": 30}]}
    cache = os.path.join(SOURCE, "tests", "data", "renders")
    before = sorted(os.listdir(cache))
    image, truth = graspack.render(json.dumps(spec), render_cache=cache)
    assert sorted(os.listdir(cache)) == before
    models = graspack.model(image, truth)
    assert len(models) == 1 and abs(models[0].height_mm - 30) < 3 and models[0].confidence > 0.5
    plan = graspack.plan_grasp(models[0], truth, planner="antipodal")
    assert plan["status"] == "ok" and graspack.evaluate(plan["grasps"][0], truth)["success"]


def test_the_packer_is_told_where_an_object_really_landed():
    packer = graspack.Packer()
    first = packer.place(100, 50)
    second = packer.place(100, 50)
    packer.move(0, first[0] + 3, first[1] + 2, first[2], first[3], first[5])  # it landed 3 mm / 2 mm off
    assert tuple(packer.tray_items[0]) == (first[0] + 3, first[1] + 2, first[2], first[3])
    with pytest.raises(ValueError, match="overlaps"):
        packer.move(0, second[0], second[1], first[2], first[3], first[5])  # onto the second item
    with pytest.raises(ValueError, match="no tray item 5"):
        packer.move(5, 0, 0, 1, 1)


def test_run_writes_the_cli_csv_byte_for_byte(tmp_path):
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


def test_long_calls_release_the_gil():
    # A Python thread keeps running while pack() works in C++.
    items = np.tile(graspack.items(graspack.generate("BR7", problem=1)), (40, 1))
    ticks = []
    stop = threading.Event()

    def tick():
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


def test_to_dataframe():
    pd = pytest.importorskip("pandas")
    df = graspack.to_dataframe(graspack.generate("BR1", problem=1))
    assert list(df.columns)[:2] == ["problem", "seq"] and len(df) > 0
    layout = graspack.to_dataframe(graspack.pack(graspack.generate("BR1", problem=1)))
    assert layout["placed"].sum() > 0
    assert isinstance(df, pd.DataFrame)


def test_the_example_script_runs(tmp_path):
    pytest.importorskip("matplotlib")
    script = os.path.join(SOURCE, "examples", "compare_objectives.py")
    env = dict(os.environ, MPLBACKEND="Agg")
    out = subprocess.run([sys.executable, script, "--class", "BR2", "--problems", "5", "--out", str(tmp_path / "f.png")],
                         check=True, capture_output=True, text=True, env=env).stdout
    assert "bestfitDist" in out and (tmp_path / "f.png").stat().st_size > 1000


def test_a_python_objective_goes_through_the_papers_planner():
    items = graspack.items(graspack.generate("BR3", problem=2))
    for margins, policy in ((None, "paper"), ("gripper", "paper"), ("gripper", "jaws")):
        # Every fit alike: the paper's list order decides, as firstfit's.
        mine = graspack.pack(items, objective=lambda c: 0, margins=margins, policy=policy)
        first = graspack.pack(items, algorithm="firstfit", margins=margins, policy=policy)
        np.testing.assert_array_equal(mine.placements, first.placements)
        assert graspack.validate(mine)["valid"]
    packer = graspack.Packer(objective=lambda c: c.corner_distance_mm)
    assert packer.place(50, 30) is not None


@pytest.mark.parametrize("fn,message", [
    (lambda c: float("nan"), "objective '<lambda>' gave nan for the box"),
    (lambda c: "low", "objective '<lambda>' returned a str for the box"),
    (lambda c: (1, 2, 3, 4, 5), "returned a tuple of 5"),
    (lambda c: 1 / 0, "raised ZeroDivisionError: division by zero for the box"),
])
def test_a_bad_python_objective_names_itself_and_the_candidate(fn, message):
    with pytest.raises(ValueError, match=message):
        graspack.pack([[50, 30]], objective=fn)


def test_a_candidate_kept_after_the_call_refuses_to_be_read():
    kept = []
    graspack.pack([[50, 30]], objective=lambda c: kept.append(c) or 0)
    with pytest.raises(RuntimeError, match="valid only during the objective's call"):
        kept[0].region


def test_registered_python_objectives_and_planners_run_in_experiments(tmp_path):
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

    def centre(model, obstacles, camera, gripper):
        cx, cy, w, h, angle = model.box_mm
        return [{"x_mm": cx, "y_mm": cy, "yaw": angle + math.pi / 2, "width_mm": h,
                 "opening_mm": h + 2 * gripper["clearance_mm"], "contact_mm": w}]

    graspack.register_planner("py_centre", centre, "across the box at its centre", "0.1")
    image, truth = graspack.render("box", seed=4)
    plan = graspack.plan_grasp(image, truth, planner="py_centre")
    assert plan["status"] == "ok" and graspack.evaluate(plan["grasps"][0], truth)["success"]
    graspack.register_planner("py_broken", lambda *a: 3, "returns a number")
    with pytest.raises(ValueError, match="planner 'py_broken' returned a int: expected a list of grasps"):
        graspack.plan_grasp(image, truth, planner="py_broken")


@pytest.mark.parametrize("script,args,expect", [
    ("python_objective.py", ["--problems", "2"], r"\n8 +contact_py +bestfitDist +14 "),
    ("python_planner.py", ["--trials", "3"], r"\nstar +narrowest_py +antipodal +3 "),
])
def test_the_bring_your_own_examples_run(tmp_path, script, args, expect):
    out = subprocess.run([sys.executable, os.path.join(SOURCE, "examples", script), "--out", str(tmp_path / "r.csv")] + args,
                         check=True, capture_output=True, text=True, cwd=tmp_path).stdout
    assert re.search(expect, out), out


def test_bound_grasp_is_the_exhaustive_search_on_the_exact_footprint():
    image, truth = graspack.render("box", seed=3)
    found = graspack.bound_grasp(truth)
    assert found is not None and graspack.evaluate(found, truth)["success"]
    # An equilateral triangle: each corner faces a side, no 5 mm contact anywhere.
    triangle = '{"objects": [{"shape": "polygon", "points_mm": [[0, 0], [40, 0], [20, 34.641]]}]}'
    _, truth = graspack.render(triangle, seed=3)
    assert graspack.bound_grasp(truth) is None
    with pytest.raises(ValueError, match="target"):
        graspack.bound_grasp(truth, target=4)
