"""aniso.Mesh: built from arrays, seen through views, bad arrays refused with the entry named."""
import numpy as np
import pytest

import aniso
from conftest import square_mesh


def test_views_share_the_mesh_storage():
    m = square_mesh(2)
    assert m.kind == "planar" and m.dim == 2 and m.n_vertices == 9 and m.n_cells == 8
    p = m.points
    assert p.shape == (9, 2) and p.dtype == np.float64 and not p.flags.owndata
    p[4, 0] = 0.4  # the view writes into the mesh
    assert m.points[4, 0] == 0.4
    assert m.cells.shape == (8, 3) and m.facets.shape == (8, 2)
    assert list(np.unique(m.facet_refs)) == [1, 2, 3, 4]
    assert sorted(m.corners) == [0, 2, 6, 8]
    assert m.check() == []


def test_a_view_keeps_the_mesh_alive():
    p = square_mesh(3).points  # the mesh has no other reference
    assert p.shape == (16, 2) and p[-1, 1] == 1.0


def test_tetrahedra_and_surfaces():
    pts = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1.0]])
    vol = aniso.Mesh(pts, [[0, 1, 2, 3]])
    assert vol.kind == "volume" and vol.cells.shape == (1, 4)
    surf = aniso.Mesh(pts, [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    assert surf.kind == "surface" and surf.check() == []
    assert vol.check() != []  # its boundary triangles are not listed


@pytest.mark.parametrize("points, cells, kw, message", [
    (np.zeros((3, 4)), [[0, 1, 2]], {}, "points: expected shape (n, 2 or 3), got (3, 4)"),
    ([[0, 0], [1, 0], [0, np.nan]], [[0, 1, 2]], {}, "points[2, 1] is not finite (nan)"),
    ([[0, 0], [1, 0], [0, 1]], [[0, 1, 3]], {}, "cells[0, 2] = 3 is out of range [0, 3)"),
    ([[0, 0], [1, 0], [0, 1]], [[0, -1, 2]], {}, "cells[0, 1] = -1 is out of range [0, 3)"),
    ([[0, 0], [1, 0], [0, 1]], [[0, 1.0, 2]], {}, "cells: expected integers (got dtype float64)"),
    ([[0, 0], [1, 0], [0, 1]], [[0, 1, 2, 0]], {}, "tetrahedra need points in 3D"),
    ([[0, 0], [1, 0], [0, 1]], [[0, 1, 2]], {"refs": [1, 2]}, "refs: expected shape (1,), got (2,)"),
    ([[0, 0], [1, 0], [0, 1]], [[0, 1, 2]], {"facets": [[0, 7]]}, "facets[0, 1] = 7 is out of range [0, 3)"),
    ([[0, 0], [1, 0], [0, 1]], [[0, 1, 2]], {"corners": [5]}, "corners[0] = 5 is out of range [0, 3)"),
    ("abc", [[0, 1, 2]], {}, "points: expected"),
])
def test_bad_arrays_raise_value_error_naming_the_entry(points, cells, kw, message):
    with pytest.raises(ValueError) as e:
        aniso.Mesh(points, cells, **kw)
    assert message in str(e.value)
    assert isinstance(e.value, aniso.InputError)


def test_meshio_round_trip(tmp_path):
    meshio = pytest.importorskip("meshio")
    m = square_mesh(4)
    mm = m.to_meshio()
    assert isinstance(mm, meshio.Mesh)
    back = aniso.from_meshio(mm)
    assert np.array_equal(back.points, m.points) and np.array_equal(back.cells, m.cells)
    assert np.array_equal(back.facets, m.facets) and np.array_equal(back.facet_refs, m.facet_refs)
    # through a file meshio writes, read back by Aniso's own reader
    meshio.write(tmp_path / "m.vtu", mm)
    again = aniso.from_meshio(meshio.read(tmp_path / "m.vtu"))
    assert np.array_equal(again.cells, m.cells)
