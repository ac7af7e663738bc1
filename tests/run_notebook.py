"""Runs a notebook top to bottom with nbclient and fails on any error (ctest
python.notebook). The committed notebook must carry no outputs: git holds
the source, not a run.

    run_notebook.py NOTEBOOK [EXECUTED_COPY]

The kernel is this interpreter's (ipykernel), with this environment
(PYTHONPATH at the built module, MPLBACKEND); TMPDIR is a folder removed
afterwards, so what the notebook writes goes with it.
"""
import os
import sys
import tempfile

import nbformat
from nbclient import NotebookClient
from nbclient.exceptions import CellExecutionError


def main() -> int:
    path = sys.argv[1]
    nb = nbformat.read(path, as_version=4)
    run = [c for c in nb.cells if c.cell_type == "code" and (c.get("outputs") or c.get("execution_count"))]
    if run:
        print(f"{path}: {len(run)} code cells carry outputs; strip them before committing "
              "(jupyter nbconvert --clear-output, or Edit > Clear All Outputs)")
        return 1
    with tempfile.TemporaryDirectory() as tmp:
        os.environ["TMPDIR"] = tmp
        client = NotebookClient(nb, timeout=600, kernel_name="python3", resources={"metadata": {"path": tmp}})
        try:
            client.execute()
        except CellExecutionError as e:
            print(f"{path}: a cell failed\n{e}")
            return 1
    if len(sys.argv) > 2:
        nbformat.write(nb, sys.argv[2])
    print(f"{path}: {sum(c.cell_type == 'code' for c in nb.cells)} code cells ran")
    return 0


if __name__ == "__main__":
    sys.exit(main())
