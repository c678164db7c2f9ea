"""The Python package's build: the CMake project builds the extension aniso._aniso (only that
target, tests and benchmarks off), which is copied into the wheel beside python/aniso/*.py.
ANISO_PREBUILT=path/to/_aniso*.so skips the compile and packages a module built already (the
test of `pip install` uses the build's own)."""
import os
import pathlib
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = pathlib.Path(__file__).parent.resolve()


class CMakeExtension(Extension):
    def __init__(self, name):
        super().__init__(name, sources=[])


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        target = pathlib.Path(self.get_ext_fullpath(ext.name)).resolve()
        target.parent.mkdir(parents=True, exist_ok=True)
        prebuilt = os.environ.get("ANISO_PREBUILT")
        if prebuilt:
            shutil.copy(prebuilt, target)
            return
        build = pathlib.Path(self.build_temp).resolve() / "cmake"
        subprocess.check_call(["cmake", "-S", str(ROOT), "-B", str(build), "-DCMAKE_BUILD_TYPE=Release",
                               "-DANISO_TESTS=OFF", "-DANISO_BENCH=OFF", "-DPython3_EXECUTABLE=" + sys.executable])
        subprocess.check_call(["cmake", "--build", str(build), "--target", "_aniso", "-j", str(os.cpu_count() or 2)])
        built = next((build / "python" / "aniso").glob("_aniso*.so"))
        shutil.copy(built, target)


# setuptools' own folders away from build/ (the CMake build of `make`)
os.makedirs(ROOT / "build-pip", exist_ok=True)
setup(packages=["aniso"], package_dir={"aniso": "python/aniso"},
      ext_modules=[CMakeExtension("aniso._aniso")], cmdclass={"build_ext": CMakeBuild},
      options={"build": {"build_base": str(ROOT / "build-pip")}, "egg_info": {"egg_base": str(ROOT / "build-pip")}})
