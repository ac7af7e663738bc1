#!/usr/bin/env bash
# cmake --install gives a tree that find_package(graspack) finds: a small
# outside project builds against it and runs.
#   tests/cli_install.sh BUILD_DIR SOURCE_DIR SANITIZE(ON|OFF) [PYTHON]
# PYTHON is the interpreter the module was built for (CMake's Python3_EXECUTABLE).
set -euo pipefail
build=$1 src=$2 sanitize=${3:-OFF} python=${4:-python3}
D=$(mktemp -d)
trap 'rm -rf "$D"' EXIT
cmake --install "$build" --prefix "$D/prefix" > "$D/install.log"
for m in io instances packing validation vision grasp executor; do
  [ -f "$D/prefix/lib/libgraspack_$m.a" ] || { echo "FAIL: libgraspack_$m.a not installed"; exit 1; }
done
[ -f "$D/prefix/include/graspack/packing/online_packer.hpp" ] || { echo "FAIL: headers not installed"; exit 1; }
flags=()
if [ "$sanitize" = ON ]; then
  flags=(-DCMAKE_CXX_FLAGS="-fsanitize=address,undefined -fno-sanitize=vptr" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined")
fi
cmake -S "$src/tests/consumer" -B "$D/consumer" -G Ninja -DCMAKE_PREFIX_PATH="$D/prefix" "${flags[@]}" > "$D/configure.log" ||
  { cat "$D/configure.log"; exit 1; }
cmake --build "$D/consumer" > "$D/build.log" || { cat "$D/build.log"; exit 1; }
out=$("$D/consumer/pack_and_check")
echo "$out"
[[ "$out" == *", valid" ]] || { echo "FAIL: consumer output: $out"; exit 1; }
# The consumer's code sees no CGAL flags: -frounding-math stays inside graspack::validation.
grep -q -- "-frounding-math" "$D/consumer/build.ninja" && { echo "FAIL: CGAL's flags leak to consumers"; exit 1; }
# A consumer of the packing component alone: OpenCV, Ceres and CGAL cannot
# even be found, and no header path of theirs reaches its compile line.
cmake -S "$src/tests/consumer_packing" -B "$D/packing" -G Ninja -DCMAKE_PREFIX_PATH="$D/prefix" "${flags[@]}" \
  -DCMAKE_DISABLE_FIND_PACKAGE_OpenCV=ON -DCMAKE_DISABLE_FIND_PACKAGE_Ceres=ON -DCMAKE_DISABLE_FIND_PACKAGE_CGAL=ON \
  -DCMAKE_DISABLE_FIND_PACKAGE_Eigen3=ON > "$D/packing.log" || { cat "$D/packing.log"; exit 1; }
cmake --build "$D/packing" >> "$D/packing.log" || { cat "$D/packing.log"; exit 1; }
grep -qiE -- "opencv|ceres|cgal|eigen" "$D/packing/build.ninja" && { echo "FAIL: the packing component carries vision or CGAL paths"; exit 1; }
[ "$("$D/packing/pack_only")" = "placed 3 of 3" ] || { echo "FAIL: the packing-only consumer"; exit 1; }
# The installed command, and a plugin of one's own built against the
# installed tree (examples/plugin): it runs in an experiment and a paired
# comparison with the installed command, as the README shows.
[ -x "$D/prefix/bin/graspack" ] || { echo "FAIL: the graspack command is not installed"; exit 1; }
# The Python package, where the interpreter it was built for finds it under the prefix.
if [ -d "$build/python/graspack" ]; then
  site=$(find "$D/prefix" -path '*/graspack/__init__.py' | head -n 1)
  [ -n "$site" ] || { echo "FAIL: the Python package is not installed"; exit 1; }
  PYTHONPATH=$(dirname "$(dirname "$site")") "$python" -c \
    'import graspack; l = graspack.pack([(120, 80), (95.5, 60.25)], tray=(300, 200)); assert l.density > 0' ||
    { echo "FAIL: the installed Python package does not pack"; exit 1; }
fi
cmake -S "$src/examples/plugin" -B "$D/plugin" -G Ninja -DCMAKE_PREFIX_PATH="$D/prefix" "${flags[@]}" > "$D/plugin.log" ||
  { cat "$D/plugin.log"; exit 1; }
cmake --build "$D/plugin" >> "$D/plugin.log" || { cat "$D/plugin.log"; exit 1; }
mkdir "$D/run"
(cd "$D/run" && "$D/prefix/bin/graspack" --plugin "$D/plugin/libcontact.so" run "$src/examples/plugin/contact.toml" > run.out) ||
  { cat "$D/run/run.out"; exit 1; }
grep -q "validated 5600 layouts .*: 0 failed" "$D/run/run.out" || { echo "FAIL: plugin experiment: $(tail -3 "$D/run/run.out")"; exit 1; }
table=$(cd "$D/run" && "$D/prefix/bin/graspack" compare contact.csv --factor algorithm --baseline bestfitDist --by jaw_mm --average stream_seed)
echo "$table"
[ "$(echo "$table" | grep -c ' contact  *bestfitDist  *140 ')" = 2 ] || { echo "FAIL: the comparison lacks the plugin's rows"; exit 1; }
grep -q '"name": "contact"' "$D/run/contact.meta.json" || { echo "FAIL: the sidecar does not record the plugin"; exit 1; }
# The same objective registered by a program of one's own that runs graspack's command line: the same rows.
(cd "$D/run" && "$D/plugin/my_graspack" run "$src/examples/plugin/contact.toml" --out by_program.csv > /dev/null)
cmp <(cut -d, -f1-18 "$D/run/contact.csv") <(cut -d, -f1-18 "$D/run/by_program.csv") ||
  { echo "FAIL: the program's rows differ from the plugin's"; exit 1; }
echo "install test passed"
