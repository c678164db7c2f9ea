"""aniso.read / write: every format through the library's readers and writers, round trips
exact, outputs whole or absent."""
import os

import numpy as np
import pytest

import aniso
from conftest import linear_metric, square_mesh


@pytest.mark.parametrize("ext", [".mesh", ".meshb", ".msh"])
def test_round_trip(tmp_path, ext):
    m = square_mesh(5)
    path = str(tmp_path / ("m" + ext))
    aniso.write(path, m)
    back = aniso.read(path)
    assert np.array_equal(back.points, m.points)
    assert np.array_equal(back.cells, m.cells)
    assert np.array_equal(back.facet_refs, m.facet_refs)
    assert sorted(back.corners) == sorted(m.corners)


def test_metric_beside_the_mesh_and_fields(tmp_path):
    m = square_mesh(3)
    metric = linear_metric(m.points)
    aniso.write(str(tmp_path / "m.meshb"), m, metric=metric)
    assert os.path.exists(tmp_path / "m.solb")
    assert np.array_equal(aniso.read(str(tmp_path / "m.solb")), metric)
    assert np.array_equal(aniso.read(str(tmp_path / "m.solb"), mesh=m), metric)
    u = m.points[:, 0] ** 2
    aniso.write(str(tmp_path / "u.sol"), u, mesh=m)
    assert np.allclose(aniso.read(str(tmp_path / "u.sol")), u, rtol=0, atol=1e-15)
    aniso.write(str(tmp_path / "two.solb"), [u, metric], mesh=m)
    both = aniso.read(str(tmp_path / "two.solb"))
    assert isinstance(both, list) and np.array_equal(both[0], u) and np.array_equal(both[1], metric)
    # a .msh holds the metric inside
    aniso.write(str(tmp_path / "m.msh"), m, metric=metric)
    assert np.array_equal(aniso.read_fields(str(tmp_path / "m.msh"), m)[0], metric)


def test_vtu_is_read_by_meshio(tmp_path):
    meshio = pytest.importorskip("meshio")
    m = square_mesh(3)
    aniso.write(str(tmp_path / "m.vtu"), m, metric=linear_metric(m.points), fields={"u": m.points[:, 0]})
    r = meshio.read(tmp_path / "m.vtu")
    assert len(r.points) == 16 and np.allclose(np.ravel(r.point_data["u"]), m.points[:, 0])


def test_bad_files_and_paths(tmp_path):
    with pytest.raises(aniso.InputError, match="cannot open|No such|does not exist"):
        aniso.read(str(tmp_path / "missing.mesh"))
    bad = tmp_path / "bad.mesh"
    bad.write_text("MeshVersionFormatted 2\nDimension 2\nVertices\n2\n0 0 0\n")
    with pytest.raises(aniso.InputError, match="bad.mesh"):
        aniso.read(str(bad))
    with pytest.raises(aniso.InputError):
        aniso.write(str(tmp_path / "nodir" / "m.mesh"), square_mesh(2))
    with pytest.raises(aniso.InputError, match="extension|\\.mesh"):
        aniso.write(str(tmp_path / "m.txt"), square_mesh(2))
    # a metric of the wrong size: nothing written, not even the mesh
    with pytest.raises(aniso.InputError):
        aniso.write(str(tmp_path / "w.mesh"), square_mesh(2), metric=np.ones((3, 3)))
    assert not os.path.exists(tmp_path / "w.mesh") and not os.path.exists(tmp_path / "w.sol")
    assert sorted(os.listdir(tmp_path)) == ["bad.mesh"]  # no temporary left behind
