"""The examples of examples/python run as documented and show what they claim."""
import os
import re
import subprocess
import sys

import pytest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


def run(name, *args):
    r = subprocess.run([sys.executable, os.path.join(ROOT, "examples", "python", name), *args],
                       capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    return r.stdout


def test_adapt_meshio(tmp_path):
    meshio = pytest.importorskip("meshio")
    out = run("adapt_meshio.py", str(tmp_path / "adapted.vtu"))
    band = [float(x) for x in re.findall(r"([\d.]+)% of the edges", out)]
    assert len(band) == 3 and band[-1] >= 99.0
    assert len(meshio.read(tmp_path / "adapted.vtu").cells_dict["triangle"]) > 1000


def test_solve_adapt_loop():
    out = run("solve_adapt_loop.py")
    errors = [float(x) for x in re.findall(r"max error at the vertices ([\d.e+-]+)", out)]
    adapted, uniform = errors[-2], errors[-1]
    # the layer resolved along its normal: 10x smaller than a uniform grid of the same count
    # (measured 1.08e-2 against 1.79e-1)
    assert adapted < uniform / 10, out
