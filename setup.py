# SPDX-License-Identifier: Apache-2.0
"""Builds the asmplan extension with the project's CMake build and packs it as a wheel.

The wheel holds the package asmplan (the extension asmplan._asmplan, __init__.py, the type
stubs and py.typed) and the rules and data under asmplan/share, where the package's __init__
points the module. The extension links the Debian 12 libraries the project builds with, so the
wheel is for a Debian 12 system with them installed (scripts/install-deps.sh).
ASMPLAN_WHEEL_BUILD_DIR names a CMake build folder to reuse (default: setuptools' own).
"""
import os
import re
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = os.path.dirname(os.path.abspath(__file__))


def project_version():
    with open(os.path.join(ROOT, "CMakeLists.txt"), encoding="utf-8") as f:
        return re.search(r"project\(asmplan VERSION (\S+)", f.read()).group(1)


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build = os.environ.get("ASMPLAN_WHEEL_BUILD_DIR") or os.path.abspath(os.path.join(self.build_temp, "cmake"))
        configure = ["cmake", "-S", ROOT, "-B", build, "-DCMAKE_BUILD_TYPE=Release", "-DASMPLAN_BUILD_TESTS=OFF",
                     "-DASMPLAN_BUILD_BENCH=OFF", "-DASMPLAN_BUILD_FUZZERS=OFF", "-DPython_EXECUTABLE=" + sys.executable]
        if shutil.which("ccache"):
            configure.append("-DCMAKE_CXX_COMPILER_LAUNCHER=ccache")
        subprocess.run(configure, check=True)
        subprocess.run(["cmake", "--build", build, "--target", "asmplan_python", "-j", os.environ.get("JOBS", "2")], check=True)
        package = os.path.join(os.path.abspath(self.build_lib), "asmplan")
        shutil.rmtree(package, ignore_errors=True)
        shutil.copytree(os.path.join(build, "python", "asmplan"), package)
        shutil.copytree(os.path.join(ROOT, "rules"), os.path.join(package, "share", "rules"))
        shutil.copytree(os.path.join(ROOT, "data"), os.path.join(package, "share", "data"))


# setuptools' own working files go to build/wheel, beside the project's build, not the source.
WORK = os.path.join("build", "wheel")
os.makedirs(WORK, exist_ok=True)

setup(
    version=project_version(),
    options={"build": {"build_base": WORK}, "egg_info": {"egg_base": WORK}},
    ext_modules=[Extension("asmplan._asmplan", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    zip_safe=False,
)
