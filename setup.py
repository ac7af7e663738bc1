"""`python3 -m pip install .`: CMake builds graspack's Python module and its
command, setuptools installs them. Offline with Debian's packages
(python3-setuptools, python3-wheel, pybind11-dev and the -dev packages that
scripts/setup.sh lists): there is deliberately no pyproject.toml, because one
would make pip build in an isolated environment it must first download.

The module is built for the interpreter pip runs under. GRASPACK_BUILD_DIR
names an already configured graspack build to take the module from (the
tests do that, to not build twice); by default the build goes to
build/pip in the checkout.
"""
import os
import re
import subprocess
import sys
import sysconfig
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = Path(__file__).resolve().parent


def cmake_version():
    """The version in CMakeLists.txt's project(), which `graspack --version` prints."""
    found = re.search(r"project\(graspack VERSION ([0-9.]+)", (ROOT / "CMakeLists.txt").read_text())
    if not found:
        sys.exit("setup.py: CMakeLists.txt has no 'project(graspack VERSION x.y.z'")
    return found.group(1)


def git(*args):
    return subprocess.run(["git", "-C", str(ROOT), *args], capture_output=True, text=True, check=True).stdout.strip()


def git_commit():
    """The checkout's commit, "-dirty" when tracked files changed (as
    cmake/write_buildinfo.cmake says it), or "" outside git (an archive)."""
    try:
        commit = git("rev-parse", "--short=12", "HEAD")
        return commit + ("-dirty" if git("status", "--porcelain", "--untracked-files=no") else "")
    except (OSError, subprocess.CalledProcessError):
        return ""


def package_version():
    """x.y.z, with the commit as PEP 440's local label (0.1.0+g2dbff1a0c3e4,
    0.1.0+g2dbff1a0c3e4.dirty), so `pip show graspack` says what is installed."""
    commit = git_commit().replace("-", ".")
    return cmake_version() + (f"+g{commit}" if commit else "")


class CMakeBuild(build_ext):
    """Builds the targets _graspack and graspack with CMake (Ninja) and copies
    the module where setuptools packs it; the command goes to the
    environment's bin/ through data_files."""

    def build_extension(self, ext):
        build_dir = Path(os.environ.get("GRASPACK_BUILD_DIR") or ROOT / "build" / "pip")
        if not (build_dir / "CMakeCache.txt").exists():
            subprocess.run(["cmake", "-S", str(ROOT), "-B", str(build_dir), "-G", "Ninja", "-DCMAKE_BUILD_TYPE=Release",
                            "-DGRASPACK_BUILD_TESTS=OFF", "-DGRASPACK_BUILD_BENCH=OFF",
                            f"-DPython3_EXECUTABLE={sys.executable}"], check=True)
        subprocess.run(["cmake", "--build", str(build_dir), "--target", "_graspack", "graspack"], check=True)
        built = build_dir / "python" / "graspack" / ("_graspack" + sysconfig.get_config_var("EXT_SUFFIX"))
        if not built.exists():
            sys.exit(f"setup.py: {built} was not built: the build in {build_dir} is for another Python "
                     f"(or has the module off); remove it or set GRASPACK_BUILD_DIR")
        target = Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        self.copy_file(str(built), str(target))
        command = build_dir / "graspack"
        staged = Path(self.build_temp) / "bin" / "graspack"
        staged.parent.mkdir(parents=True, exist_ok=True)
        self.copy_file(str(command), str(staged))


# setuptools' own scratch goes beside graspack's builds, not into the checkout's top.
SCRATCH = ROOT / "build" / "setuptools"
SCRATCH.mkdir(parents=True, exist_ok=True)
os.chdir(ROOT)

setup(
    name="graspack",
    version=package_version(),
    description="Grasp and delivery planning for unknown objects (Baumgartl & Henrich), from Python",
    long_description=(ROOT / "docs" / "python.md").read_text(),
    long_description_content_type="text/markdown",
    python_requires=">=3.9",
    install_requires=["numpy"],
    extras_require={"pandas": ["pandas"]},
    packages=["graspack"],
    package_dir={"graspack": "python/graspack"},
    package_data={"graspack": ["py.typed", "*.pyi"]},
    ext_modules=[Extension("graspack._graspack", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    data_files=[("bin", [str(SCRATCH.relative_to(ROOT) / "temp" / "bin" / "graspack")])],
    options={"build": {"build_base": str(SCRATCH.relative_to(ROOT))},
             "egg_info": {"egg_base": str(SCRATCH.relative_to(ROOT))},
             "build_ext": {"build_temp": str(SCRATCH.relative_to(ROOT) / "temp")}},
    zip_safe=False,
)
