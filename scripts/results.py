#!/usr/bin/python3
"""Regenerate the committed results, or check that the code still writes them.

    scripts/results.py GRASPACK [NAME ...]           rewrite results/ (and plots/ for paper)
    scripts/results.py GRASPACK --check [NAME ...]   rerun in a scratch copy and compare

NAME is an experiment's file stem (`density` for experiments/density.toml)
or `paper` for `graspack paper`; without names, every experiment whose
results are committed, then the paper. A summary is what `graspack run`
prints, kept as results/NAME_summary.txt.

The check runs each experiment in a scratch copy of the checkout's data
folders and compares every result file it writes with the committed one:
CSVs cell by cell, except the timing columns; summaries and SUMMARY.md
line by line, except lines that report times (wall time, ms, µs). Sidecars
are skipped (they hold the date, the host and the wall time), and so are
plots. The first difference is named (file, line, column) and the exit code
is 1. ctest `results.reproduce` (label slow) checks the cheap experiments.
"""
import argparse
import csv
import io
import os
import re
import shutil
import subprocess
import sys
import tempfile

SRC = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DATA = ["experiments", "instances", "results", "plots"]
# Columns that hold measured times: they differ from run to run by design.
TIMING = {"plan_us_mean", "plan_us_max", "plan_ms", "model_ms", "hough_us", "pairing_us", "refine_us",
          "observe_ms", "bound_seconds", "seconds", "wall_seconds"}
TIME_LINE = re.compile(r"( in [0-9.]+ s\b| ms\b| µs\b| us\b|[Ww]all time|\bseconds?\b)")


def committed_experiments():
    names = []
    for f in sorted(os.listdir(os.path.join(SRC, "experiments"))):
        stem = f[:-5]
        if f.endswith(".toml") and (os.path.exists(os.path.join(SRC, "results", stem + "_summary.txt"))
                                    or os.path.exists(os.path.join(SRC, "results", stem + ".csv"))):
            names.append(stem)
    return names + ["paper"]


def run(gp, name, root):
    """Runs one experiment in `root`; returns the result files it wrote (relative paths)."""
    if name == "paper":
        subprocess.run([gp, "paper", "--force"], cwd=root, check=True, stdout=subprocess.DEVNULL)
        return [os.path.join("results", "paper", f) for f in sorted(os.listdir(os.path.join(root, "results", "paper")))
                if not f.endswith(".meta.json") and not f.endswith(".journal")]
    toml = os.path.join("experiments", name + ".toml")
    before = {f: os.path.getmtime(os.path.join(root, "results", f)) for f in os.listdir(os.path.join(root, "results"))}
    out = subprocess.run([gp, "run", toml, "--force"], cwd=root, check=True, capture_output=True, text=True).stdout
    with open(os.path.join(root, "results", name + "_summary.txt"), "w", encoding="utf-8") as f:
        f.write(out)
    written = [f for f in os.listdir(os.path.join(root, "results"))
               if os.path.isfile(os.path.join(root, "results", f)) and before.get(f) != os.path.getmtime(os.path.join(root, "results", f))]
    ignored = subprocess.run(["git", "check-ignore", "--stdin"], cwd=SRC, input="\n".join("results/" + f for f in written),
                             capture_output=True, text=True).stdout.split()
    return sorted("results/" + f for f in written if "results/" + f not in ignored and not f.endswith(".meta.json"))


def first_csv_difference(a, b):
    ra, rb = list(csv.reader(io.StringIO(a))), list(csv.reader(io.StringIO(b)))
    if not ra or not rb or ra[0] != rb[0]:
        return "the header differs"
    if len(ra) != len(rb):
        return f"{len(rb) - 1} rows, committed {len(ra) - 1}"
    header = ra[0]
    for i, (x, y) in enumerate(zip(ra, rb)):
        for j, (u, v) in enumerate(zip(x, y)):
            if u != v and header[j] not in TIMING:
                return f"line {i + 1}, column {header[j]}: {v!r}, committed {u!r}"
    return None


def first_text_difference(a, b):
    la, lb = a.split("\n"), b.split("\n")
    if len(la) != len(lb):
        return f"{len(lb)} lines, committed {len(la)}"
    for i, (x, y) in enumerate(zip(la, lb)):
        if x != y and not (TIME_LINE.search(x) and TIME_LINE.search(y)):
            return f"line {i + 1}: {y!r}, committed {x!r}"
    return None


def check(gp, names):
    work = tempfile.mkdtemp(prefix="results_check_")
    bad = 0
    try:
        for d in DATA:
            shutil.copytree(os.path.join(SRC, d), os.path.join(work, d), symlinks=True)
        for name in names:
            for rel in run(gp, name, work):
                committed = os.path.join(SRC, rel)
                if not os.path.exists(committed):
                    print(f"{rel}: written but not committed")
                    bad += 1
                    continue
                a = open(committed, encoding="utf-8").read()
                b = open(os.path.join(work, rel), encoding="utf-8").read()
                diff = first_csv_difference(a, b) if rel.endswith(".csv") else first_text_difference(a, b)
                if diff:
                    print(f"{rel}: {diff} (scripts/results.py {gp} {name})")
                    bad += 1
            print(f"checked {name}", flush=True)
    finally:
        shutil.rmtree(work, ignore_errors=True)
    return 1 if bad else 0


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("graspack", help="the graspack command to run (copy it out of the build first when checking)")
    parser.add_argument("--check", action="store_true", help="rerun in a scratch copy and compare, instead of rewriting results/")
    parser.add_argument("names", nargs="*", metavar="NAME", help="experiment file stems, or paper (default: every committed one)")
    args = parser.parse_intermixed_args()
    gp = os.path.abspath(args.graspack)
    if not (os.path.isfile(gp) and os.access(gp, os.X_OK)):
        parser.exit(2, f"results.py: {args.graspack}: not an executable file\n")
    known = committed_experiments()
    for name in args.names:
        if name not in known:
            parser.exit(2, f"results.py: {name}: no committed results of that name (known: {', '.join(known)})\n")
    names = args.names or known
    if args.check:
        return check(gp, names)
    for name in names:
        for rel in run(gp, name, SRC):
            print(f"wrote {rel}", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
