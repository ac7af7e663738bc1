#!/usr/bin/env python3
"""Every example in the README, in docs/*.md and in `graspack SUB --help` runs as written.

Each example (a code block of commands, a row of a command table, the
Examples of one --help) runs in its own scratch copy of the
checkout's data folders, with `graspack` on PATH being the built binary, and
must exit 0. `scripts/graspack X` is the same command as `graspack X` once
built; `scripts/test` (this very suite) is left out. A SLURM array script runs
once per array task with the variables SLURM sets. `graspack paper` runs with
100 grasp trials per object (`--trials 100`): every part, the summary and the
plots as in the full run, without the full run's 6,000 timing images, which
take five minutes on one core. Likewise any `--trials N` above 100 runs with
100 (the same code, a twelfth of the modeller example's time), and a block
whose commands are the first commands of another block runs only inside it.

    cli_examples.py GRASPACK_BINARY SOURCE_DIR
"""
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor

DATA = ["experiments", "instances", "results", "plots"]
COMMAND = re.compile(r"^(scripts/)?graspack |^parallel |^#!/bin/bash")


def doc_examples(name, text):
    """(name, script) for each command block and command-table row of a Markdown file."""
    out = []
    lines = text.split("\n")
    i = 0
    while i < len(lines):
        line = lines[i]
        m = re.match(r"^( {4,})\S", line)
        if m and (i == 0 or lines[i - 1].strip() == "" or lines[i - 1].rstrip().endswith(":")):
            indent = len(m.group(1))
            block = []
            start = i
            while i < len(lines) and (lines[i].strip() == "" or lines[i].startswith(" " * indent)):
                block.append(lines[i][indent:])
                i += 1
            while block and block[-1].strip() == "":
                block.pop()
            first = next((b for b in block if b.strip()), "")
            if COMMAND.match(first):
                out.append((f"{name}:{start + 1}", "\n".join(block)))
            continue
        cells = re.match(r"^\| `graspack \w+` \| `(graspack [^`]*)`", line)
        if cells:
            out.append((f"{name}:{i + 1}", cells.group(1)))
        i += 1
    return out


def help_examples(gp):
    out = []
    top = subprocess.run([gp, "--help"], capture_output=True, text=True, check=True).stdout
    subs = re.findall(r"^\s{2}(\w+)\s", top.split("SUBCOMMANDS:")[-1], re.M)
    for sub in subs:
        text = subprocess.run([gp, sub, "--help"], capture_output=True, text=True, check=True).stdout
        m = re.search(r"Examples?:\n((?:  graspack .*\n)+)", text)
        if m:
            out.append((f"graspack {sub} --help", "\n".join(l.strip() for l in m.group(1).splitlines())))
    return out


def run(name, script, gp, src, bindir):
    script = "\n".join(l for l in script.split("\n") if not re.match(r"^\s*scripts/(test|fuzz)\b", l))
    script = re.sub(r"(^|\s)scripts/graspack ", r"\1graspack ", script, flags=re.M)
    script = re.sub(r"^(\s*graspack paper\b)(?![^\n]*--trials)", r"\1 --trials 100", script, flags=re.M)
    script = re.sub(r"--trials (\d+)", lambda m: f"--trials {min(int(m.group(1)), 100)}", script)
    work = tempfile.mkdtemp(prefix="example_")
    try:
        for d in DATA:
            shutil.copytree(os.path.join(src, d), os.path.join(work, d), symlinks=True)
        env = dict(os.environ, PATH=bindir + os.pathsep + os.environ["PATH"])
        runs = [{}]
        if script.startswith("#!/bin/bash"):
            n = int(re.search(r"--array=1-(\d+)", script).group(1))
            runs = [{"SLURM_ARRAY_TASK_ID": str(k), "SLURM_ARRAY_TASK_COUNT": str(n), "SLURM_CPUS_PER_TASK": "1"}
                    for k in range(1, n + 1)]
        t0 = time.time()
        for extra in runs:
            p = subprocess.run(["bash", "-e", "-c", script], cwd=work, env=dict(env, **extra), capture_output=True,
                               text=True, timeout=1200)
            if p.returncode != 0:
                print(f"FAIL {name}: exit {p.returncode}\n--- script\n{script}\n--- stderr\n{p.stderr[-2000:]}", flush=True)
                return False
        print(f"ok   {name} ({time.time() - t0:.1f} s)", flush=True)
        return True
    finally:
        shutil.rmtree(work, ignore_errors=True)


def main():
    gp, src = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    bindir = tempfile.mkdtemp(prefix="graspack_bin_")
    os.symlink(gp, os.path.join(bindir, "graspack"))
    docs = ["README.md"] + sorted(os.path.join("docs", f) for f in os.listdir(os.path.join(src, "docs"))
                                  if f.endswith(".md"))
    examples = []
    for doc in docs:
        with open(os.path.join(src, doc), encoding="utf-8") as f:
            examples += doc_examples(doc, f.read())
    examples += help_examples(gp)
    if shutil.which("parallel") is None:
        print("GNU parallel is not installed (apt-get install parallel)")
        return 1
    seen, unique = set(), []
    for name, script in examples:
        # The same commands (comments and spacing aside) run once.
        lines = [re.sub(r"\s+#.*$", "", l).strip() for l in script.split("\n")]
        lines = [re.sub(r"^scripts/graspack ", "graspack ", re.sub(r"\s+", " ", l)) for l in lines
                 if l and not l.startswith("scripts/test")]
        key = "\n".join(lines)
        if key in seen:
            continue
        seen.add(key)
        unique.append((name, script, key))
    # A block whose commands start another block runs there (in that block's
    # folder, before the rest of its commands).
    unique = [(name, script) for name, script, key in unique
              if not any(other != key and other.startswith(key + "\n") for _, _, other in unique)]
    # Two at a time (each in its own folder): the quick start, which reproduces
    # the paper and is the longest by far, comes first, and the others run
    # beside its single-threaded timing phase instead of after it.
    workers = max(1, min(2, os.cpu_count() or 1))
    with ThreadPoolExecutor(max_workers=workers) as pool:
        results = list(pool.map(lambda e: run(e[0], e[1], gp, src, bindir), unique))
    failed = results.count(False)
    shutil.rmtree(bindir)
    print(f"{len(unique) - failed} passed, {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
