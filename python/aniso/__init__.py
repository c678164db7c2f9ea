"""Aniso: anisotropic mesh adaptation on numpy arrays.

    import aniso
    mesh = aniso.read("in.mesh")                     # or aniso.Mesh(points, cells, refs=...)
    out, metric, report = aniso.adapt(mesh, sizes, hgrad=1.3)
    aniso.write("out.meshb", out, metric=metric)

The same C++ core as the `aniso` command line, with its options as keywords and its defaults:
a run here and the same run on the command line give the same mesh, bit for bit. Bad input
raises aniso.InputError (a ValueError) with the command line's message; the library's warnings
are aniso.AnisoWarning. Long calls release the GIL; Ctrl-C stops them at the next phase.
"""
from . import _aniso
from ._aniso import AnisoWarning, InputError, InternalError, Mesh, adapt, hde, read, read_fields, solve, write
from . import metric

__all__ = ["Mesh", "read", "read_fields", "write", "adapt", "hde", "solve", "metric", "InputError", "InternalError",
           "AnisoWarning", "from_meshio"]

# meshio's cell types by the number of vertices of a cell or facet
_MESHIO_CELLS = {4: "tetra", 3: "triangle", 2: "line"}
_REF_KEYS = ("medit:ref", "gmsh:physical", "cell_tags")


def _to_meshio(self):
    """The mesh as a meshio.Mesh: points (n, dim), the cells and the facets as blocks, their refs
    in cell_data["medit:ref"] (what meshio's Medit writer reads)."""
    import meshio
    import numpy as np

    blocks, refs = [], []
    for cells, cell_refs in ((self.cells, self.refs), (self.facets, self.facet_refs)):
        if len(cells):
            blocks.append(meshio.CellBlock(_MESHIO_CELLS[cells.shape[1]], np.array(cells, dtype=np.int64)))
            refs.append(np.array(cell_refs, dtype=np.int64))
    return meshio.Mesh(np.array(self.points), blocks, cell_data={"medit:ref": refs},
                       point_data={"medit:ref": np.array(self.vertex_refs, dtype=np.int64)})


def from_meshio(m):
    """An aniso.Mesh from a meshio.Mesh: its tetrahedra (else triangles) are the cells, its
    triangles (else lines) the facets; refs from cell_data "medit:ref", "gmsh:physical" or
    "cell_tags" when one is there. Other cell types are dropped (named in an AnisoWarning)."""
    import warnings
    import numpy as np

    points = np.asarray(m.points, dtype=np.float64)
    if points.ndim == 2 and points.shape[1] == 3 and len(points) and np.all(points[:, 2] == 0):
        has_tets = any(b.type == "tetra" for b in m.cells)
        if not has_tets:
            points = points[:, :2]  # meshio writes planar meshes with z = 0
    key = next((k for k in _REF_KEYS if k in m.cell_data), None)
    by_type = {}
    for i, block in enumerate(m.cells):
        refs = np.asarray(m.cell_data[key][i]).reshape(-1) if key else np.zeros(len(block.data), dtype=np.int64)
        by_type.setdefault(block.type, []).append((np.asarray(block.data), refs))
    cell_type = "tetra" if "tetra" in by_type else "triangle"
    if cell_type not in by_type:
        raise InputError("meshio mesh: no tetra or triangle cells (has %s)" % ", ".join(sorted(by_type)) or "none")
    facet_type = "triangle" if cell_type == "tetra" else "line"
    dropped = sorted(set(by_type) - {cell_type, facet_type, "vertex"})
    if dropped:
        warnings.warn("from_meshio: cell types dropped: " + ", ".join(dropped), AnisoWarning, stacklevel=2)

    def stacked(kind, width):
        parts = by_type.get(kind, [])
        if not parts:
            return None, None
        return (np.concatenate([p[0] for p in parts]).reshape(-1, width),
                np.concatenate([p[1] for p in parts]).astype(np.int64))

    cells, refs = stacked(cell_type, 4 if cell_type == "tetra" else 3)
    facets, facet_refs = stacked(facet_type, 3 if facet_type == "triangle" else 2)
    vertex_refs = m.point_data.get("medit:ref")
    return Mesh(points, cells, refs=refs, facets=facets, facet_refs=facet_refs,
                vertex_refs=None if vertex_refs is None else np.asarray(vertex_refs).reshape(-1))


Mesh.to_meshio = _to_meshio
Mesh.from_meshio = staticmethod(from_meshio)
