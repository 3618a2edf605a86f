"""Builds the stplan package with the project's CMake build (the parent
folder): the compiled core stplan._core, the stplan program for figure4()
and the shipped scenarios go into the package beside the Python files.

    pip install --no-build-isolation ./python

CMAKE_BUILD_PARALLEL_LEVEL sets the build jobs (default: every core)."""
import os
import pathlib
import shutil
import subprocess
import sys

from setuptools import Distribution, setup
from setuptools.command.build_py import build_py

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parent


class BuildWithCMake(build_py):
    def run(self):
        super().run()
        build = HERE / "build" / "cmake"
        subprocess.check_call(["cmake", "-S", str(ROOT), "-B", str(build), "-DCMAKE_BUILD_TYPE=Release",
                               "-DSTPLAN_PYTHON=ON", "-DSTPLAN_BUILD_TESTS=OFF", "-DSTPLAN_BUILD_BENCH=OFF",
                               f"-DPython3_EXECUTABLE={sys.executable}"])
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL", str(os.cpu_count() or 2))
        subprocess.check_call(["cmake", "--build", str(build), "--target", "stplan_python", "-j", jobs])
        built = build / "python" / "stplan"
        package = pathlib.Path(self.build_lib) / "stplan"
        for core in built.glob("_core*.so"):
            shutil.copy2(core, package / core.name)
        for folder in ("bin", "scenarios"):
            shutil.copytree(built / folder, package / folder, dirs_exist_ok=True)


class BinaryDistribution(Distribution):
    def has_ext_modules(self):  # the wheel holds a compiled module: tag it for this Python
        return True


setup(
    name="stplan",
    version="0.1.0",
    description="Motion planning among moving convex obstacles (Shih, Lee & Gruver 1990)",
    license="See LICENSE",
    python_requires=">=3.11",
    install_requires=["numpy"],
    packages=["stplan"],
    package_data={"stplan": ["py.typed", "*.pyi"]},
    cmdclass={"build_py": BuildWithCMake},
    distclass=BinaryDistribution,
    zip_safe=False,
)
