"""`pip install --no-build-isolation .` installs a package that imports and adapts outside the
source tree, nothing downloaded (--no-index). The packaging is tested here with the module the
build made (ANISO_PREBUILT, see setup.py); the compile through CMake that a plain
`pip install` runs is the same build as `make`'s."""
import glob
import os
import shutil
import subprocess
import sys

import pytest

import aniso

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


def test_pip_install_into_a_venv(tmp_path):
    pytest.importorskip("ensurepip")
    src = tmp_path / "src"
    (src / "python").mkdir(parents=True)
    for name in ("setup.py", "pyproject.toml", "README.md"):
        shutil.copy(os.path.join(ROOT, name), src / name)
    shutil.copytree(os.path.join(ROOT, "python", "aniso"), src / "python" / "aniso",
                    ignore=shutil.ignore_patterns("*.so", "__pycache__"))
    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--system-site-packages", str(venv)], check=True)
    built = glob.glob(os.path.join(os.path.dirname(aniso._aniso.__file__), "_aniso*.so"))[0]
    env = dict(os.environ, ANISO_PREBUILT=built, PIP_NO_INDEX="1", PIP_DISABLE_PIP_VERSION_CHECK="1")
    env.pop("PYTHONPATH", None)  # the installed package, not the build's
    r = subprocess.run([str(venv / "bin" / "pip"), "install", "--no-build-isolation", "--no-deps", str(src)],
                       env=env, capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    check = ("import aniso, numpy as np; m = aniso.Mesh([[0, 0], [1, 0], [0, 1.0]], [[0, 1, 2]]);"
             "out, _, rep = aniso.adapt(m, 0.2); print(aniso.__file__, out.n_cells)")
    r = subprocess.run([str(venv / "bin" / "python"), "-c", check], env=env, capture_output=True, text=True, cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    path, cells = r.stdout.split()
    assert path.startswith(str(venv)) and int(cells) > 10
