#pragma once
/// Structured meshes of boxes, the starting meshes of the benchmarks and tests.
#include "mesh/mesh.hpp"

namespace aniso {

/// [x0,x1]x[y0,y1] split into nx*ny squares, two triangles each (diagonal from (i,j) to
/// (i+1,j+1)): for nx = ny the mesh of ../shared/tools/gen.py bit for bit (coordinates rounded
/// as numpy.linspace rounds them, the same numbering, the same order of boundary edges). Boundary
/// edges with refs 1 bottom, 2 right, 3 top, 4 left; the four corners tagged kTagCorner.
Mesh square_grid(int nx, int ny, double x0 = 0, double y0 = 0, double x1 = 1, double y1 = 1);

/// Unit-cube-like box of nx*ny*nz cubes, six tetrahedra each (Kuhn split, conforming, positively
/// oriented), boundary triangles with refs 1..6 (x=x0, x=x1, y=y0, y=y1, z=z0, z=z1), oriented
/// outwards. Vertices and tetrahedra are gen.py's bit for bit (coordinates as numpy.linspace
/// rounds them); the boundary triangles are listed in another order (gen.py keeps numpy's).
Mesh cube_grid(int nx, int ny, int nz, const double* lo = nullptr, const double* hi = nullptr);

}  // namespace aniso
