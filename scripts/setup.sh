# Sourced by scripts/graspack and scripts/test: installs graspack's Debian
# packages when they are missing (idempotent), then configures and builds one
# CMake preset. Progress goes to stderr so the commands' own output stays clean.
set -euo pipefail

GRASPACK_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

# One line per dependency; the README says what each one is for.
GRASPACK_PACKAGES=(
  cmake ninja-build g++ git pkg-config
  libeigen3-dev libcgal-dev libgmp-dev libmpfr-dev libceres-dev libopencv-dev
  libcli11-dev libfmt-dev nlohmann-json3-dev libtbb-dev libtomlplusplus-dev libcsv-dev libboost-dev libglpk-dev
  libgtest-dev libgmock-dev libbenchmark-dev librapidcheck-dev
  python3 python3-matplotlib parallel povray
  python3-dev pybind11-dev python3-numpy python3-pytest python3-pandas mypy
  python3-pip python3-venv python3-setuptools python3-wheel python3-nbclient python3-nbformat python3-ipykernel
  slurm-wlm munge
  clang libclang-rt-14-dev
  universal-ctags
)

graspack_install_packages() {
  local missing=() p
  for p in "${GRASPACK_PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if [ ${#missing[@]} -eq 0 ]; then
    echo "graspack setup: [1/3] Debian packages: all present" >&2
    return 0
  fi
  echo "graspack setup: [1/3] Debian packages: installing ${#missing[@]} (${missing[*]}); 2-3 minutes on a fresh machine" >&2
  local sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq >&2
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
}

graspack_build() {
  local preset="$1"
  graspack_install_packages
  cd "$GRASPACK_ROOT"
  if [ ! -f "build/$preset/build.ninja" ]; then
    echo "graspack setup: [2/3] configuring the $preset build" >&2
    cmake --preset "$preset" >&2
  else
    echo "graspack setup: [2/3] $preset build already configured" >&2
  fi
  echo "graspack setup: [3/3] building ($preset; about 3 minutes from scratch on 2 cores)" >&2
  local t0=$SECONDS
  cmake --build --preset "$preset" >&2
  echo "graspack setup: built in $(( SECONDS - t0 )) s" >&2
}
