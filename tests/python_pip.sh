#!/usr/bin/env bash
# `python3 -m pip install .` as a Python user runs it, offline: into a fresh
# virtual environment that sees Debian's numpy and pandas
# (--system-site-packages), then import, pack, and the installed command.
#   tests/python_pip.sh PYTHON SOURCE_DIR BUILD_DIR
# BUILD_DIR is this build: setup.py takes the module from it (GRASPACK_BUILD_DIR)
# rather than compiling graspack a second time.
set -euo pipefail
python=$1 src=$2 build=$3
D=$(mktemp -d)
trap 'rm -rf "$D"' EXIT
"$python" -m venv --system-site-packages "$D/venv"
(cd "$D" && GRASPACK_BUILD_DIR="$build" PIP_NO_INDEX=1 "$D/venv/bin/python" -m pip install --no-cache-dir "$src" \
  > "$D/pip.log" 2>&1) || { tail -30 "$D/pip.log"; echo "FAIL: pip install ."; exit 1; }
commit=$(git -C "$src" rev-parse --short=12 HEAD)
cd "$D"
"$D/venv/bin/python" - "$commit" <<'PY'
import sys
from importlib import metadata

import graspack

commit = sys.argv[1]
assert graspack.__file__.startswith(sys.prefix), graspack.__file__  # the venv's copy, not the build tree
assert graspack.__commit__.split("-")[0] == commit, graspack.__commit__
want = f"{graspack.__version__}+g{graspack.__commit__.replace('-', '.')}"
assert metadata.version("graspack") == want, (metadata.version("graspack"), want)
layout = graspack.pack(graspack.generate("BR3", problem=1), margins="gripper")
assert layout.placed > 0 and graspack.validate(layout).valid
print(f"pip: graspack {metadata.version('graspack')} packs BR3 #1 to {layout.density:.3f}, valid")
PY
"$D/venv/bin/graspack" --version | grep -q "commit $commit" || { echo "FAIL: the installed graspack command"; exit 1; }
