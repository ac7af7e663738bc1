#!/usr/bin/python3
"""Write or check the generated parts of README.md and docs/*.md.

A generated part sits between two markers and is made from the built
command or from committed files, never by hand:

    <!-- generated: help pack -->        graspack pack --help, as text
    <!-- generated: keys pack -->        the kind's keys (graspack list keys)
    <!-- generated: list algorithms -->  a registry (graspack list WHAT)
    <!-- generated: file results/density_summary.txt -->   a committed file
    <!-- generated: header t.csv pack --class BR1 --problems 1 --trace t.csv --out p.csv -->
                                          the header line of a file a command writes
    ...
    <!-- end generated -->

    scripts/docs.py GRASPACK_BINARY [--check]

Without --check the parts are rewritten in place; with it, the first part
that differs is named (file, line, marker) and the exit code is 1. ctest
`docs.generated` runs the check, so help, keys, registries and committed
summaries cannot drift from what the docs show.
"""
import csv
import io
import os
import re
import shutil
import subprocess
import sys
import tempfile

SRC = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BEGIN = re.compile(r"^( *)<!-- generated: (\w+) ?(.*?) -->$")
END = "<!-- end generated -->"


def run(gp, *args):
    # No shell: the arguments are the markers' words, passed as a list.
    return subprocess.run([gp, *args], capture_output=True, text=True, check=True).stdout


def fenced(text):
    return ["```text", *text.rstrip("\n").split("\n"), "```"]


def cell(value):
    return value.replace("|", "\\|").replace("\n", " ")


def table(rows, columns):
    out = ["| " + " | ".join(columns) + " |", "|" + "---|" * len(columns)]
    for row in rows:
        out.append("| " + " | ".join(cell(row.get(c, "")) for c in columns) + " |")
    return out


def keys_table(gp, kind):
    rows = list(csv.DictReader(io.StringIO(run(gp, "list", "keys", "--format", "csv"))))
    rows = [r for r in rows if r["kind"] in (kind, "all")]
    for r in rows:
        r["key"] = f"`{r['section'] + '.' if r['section'] else ''}{r['key']}`"
        r["flag"] = " ".join(f"`{f}`" for f in r["flag"].split(",") if f)
        if r["command_default"]:
            r["default"] += f" (command line: {r['command_default']})"
    return table(rows, ["key", "flag", "type", "unit", "default", "doc"])


def header_of(gp, arg):
    """The first line of FILE after running `graspack ARGS...` in a scratch folder."""
    name, *args = arg.split()
    work = tempfile.mkdtemp(prefix="docs_")
    try:
        for d in ("instances", "experiments"):
            shutil.copytree(os.path.join(SRC, d), os.path.join(work, d), symlinks=True)
        subprocess.run([gp, *args], cwd=work, capture_output=True, check=True)
        with open(os.path.join(work, name), encoding="utf-8") as f:
            line = f.readline().rstrip("\n")
    finally:
        shutil.rmtree(work, ignore_errors=True)
    return ["```text", line, "```"]


def generate(gp, what, arg):
    if what == "help":
        return fenced(run(gp, *arg.split(), "--help"))
    if what == "keys":
        return keys_table(gp, arg)
    if what == "list":
        text = run(gp, "list", arg, "--format", "csv")
        reader = csv.DictReader(io.StringIO(text))
        return table(list(reader), reader.fieldnames)
    if what == "header":
        return header_of(gp, arg)
    if what == "file":
        with open(os.path.join(SRC, arg), encoding="utf-8") as f:
            return fenced(f.read())
    raise ValueError(f"unknown generated part '{what}'")


def process(path, gp):
    """The file's text with every part made anew, and the parts' places."""
    lines = open(path, encoding="utf-8").read().split("\n")
    out, parts, i = [], [], 0
    while i < len(lines):
        out.append(lines[i])
        m = BEGIN.match(lines[i])
        i += 1
        if not m:
            continue
        end = next((j for j in range(i, len(lines)) if lines[j].strip() == END), None)
        if end is None:
            raise ValueError(f"{path}:{i}: '{lines[i - 1]}' has no '{END}'")
        indent = m.group(1)  # a part inside a list item keeps the item's indentation
        fresh = [indent + line if line else line for line in generate(gp, m.group(2), m.group(3))]
        parts.append((i, lines[i - 1], lines[i:end] != fresh))
        out.extend(fresh)
        out.append(indent + END)
        i = end + 1
    return "\n".join(out), parts


def main():
    gp = os.path.abspath(sys.argv[1])
    check = "--check" in sys.argv[2:]
    docs = os.path.join(SRC, "docs")
    paths = [os.path.join(SRC, "README.md")] + sorted(
        os.path.join(docs, f) for f in os.listdir(docs) if f.endswith(".md"))
    stale = 0
    for path in paths:
        text, parts = process(path, gp)
        rel = os.path.relpath(path, SRC)
        for line, marker, changed in parts:
            if changed and check:
                print(f"{rel}:{line}: {marker} no longer matches (scripts/docs.py {sys.argv[1]})")
                stale += 1
        if not check and any(c for _, _, c in parts):
            with open(path, "w", encoding="utf-8") as f:
                f.write(text)
            print(f"wrote {rel}")
    return 1 if stale else 0


if __name__ == "__main__":
    sys.exit(main())
