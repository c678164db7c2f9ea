#include "mesh/generate.hpp"

#include <algorithm>
#include <array>

#include "core/error.hpp"
#include "core/predicates.hpp"

namespace aniso {

namespace {
/// Coordinate i of the n + 1 evenly spaced values from a to b, rounded as numpy.linspace rounds
/// them (a + i·((b − a)/n), b itself at i = n), so that the grids are those of
/// ../shared/tools/gen.py bit for bit (i/n, correctly rounded, differs in the last bit for about
/// half of the points of a 20x20 grid, and adaptation runs from the two differ).
double grid_coordinate(double a, double b, int i, int n) { return i == n ? b : a + i * ((b - a) / n); }
}  // namespace

Mesh square_grid(int nx, int ny, double x0, double y0, double x1, double y1) {
  ANISO_CHECK(nx >= 1 && ny >= 1, "square_grid needs at least one square");
  Mesh m;
  m.dim = 2;
  auto id = [&](int i, int j) { return static_cast<Index>(i * (ny + 1) + j); };
  for (int i = 0; i <= nx; ++i)
    for (int j = 0; j <= ny; ++j) {
      const double p[2] = {grid_coordinate(x0, x1, i, nx), grid_coordinate(y0, y1, j, ny)};
      m.add_vertex(p);
    }
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) {
      const Index a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      m.add_triangle(a, b, c);
      m.add_triangle(a, c, d);
    }
  // gen.py's order: the k-th edge of the bottom, right, top and left sides, k = 0, 1, ...
  for (int k = 0; k < std::max(nx, ny); ++k) {
    if (k < nx) m.add_edge(id(k, 0), id(k + 1, 0), 1);
    if (k < ny) m.add_edge(id(nx, k), id(nx, k + 1), 2);
    if (k < nx) m.add_edge(id(k + 1, ny), id(k, ny), 3);
    if (k < ny) m.add_edge(id(0, k + 1), id(0, k), 4);
  }
  for (Index c : {id(0, 0), id(nx, 0), id(nx, ny), id(0, ny)})
    m.vertex_tags[c] |= kTagCorner | kTagBoundary;
  for (Index e = 0; e < m.n_edges(); ++e)
    for (int k = 0; k < 2; ++k) m.vertex_tags[m.edges[2 * e + k]] |= kTagBoundary;
  return m;
}

Mesh cube_grid(int nx, int ny, int nz, const double* lo_in, const double* hi_in) {
  ANISO_CHECK(nx >= 1 && ny >= 1 && nz >= 1, "cube_grid needs at least one cube");
  const double lo[3] = {lo_in ? lo_in[0] : 0.0, lo_in ? lo_in[1] : 0.0, lo_in ? lo_in[2] : 0.0};
  const double hi[3] = {hi_in ? hi_in[0] : 1.0, hi_in ? hi_in[1] : 1.0, hi_in ? hi_in[2] : 1.0};
  const int n[3] = {nx, ny, nz};
  Mesh m;
  m.dim = 3;
  auto id = [&](int i, int j, int k) { return static_cast<Index>((i * (ny + 1) + j) * (nz + 1) + k); };
  for (int i = 0; i <= nx; ++i)
    for (int j = 0; j <= ny; ++j)
      for (int k = 0; k <= nz; ++k) {
        const int ijk[3] = {i, j, k};
        double p[3];
        for (int a = 0; a < 3; ++a) p[a] = grid_coordinate(lo[a], hi[a], ijk[a], n[a]);
        m.add_vertex(p);
      }
  // Kuhn triangulation: each tetrahedron follows a monotone path of unit steps from the cube's
  // low corner to its high corner, one path per permutation of the axes.
  const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j)
      for (int k = 0; k < nz; ++k)
        for (const auto& p : perms) {
          int cur[3] = {i, j, k};
          Index v[4];
          v[0] = id(cur[0], cur[1], cur[2]);
          for (int s = 0; s < 3; ++s) {
            ++cur[p[s]];
            v[s + 1] = id(cur[0], cur[1], cur[2]);
          }
          if (orient3d(m.point(v[0]), m.point(v[1]), m.point(v[2]), m.point(v[3])) < 0)
            std::swap(v[1], v[2]);
          m.add_tetrahedron(v[0], v[1], v[2], v[3]);
        }
  // Boundary triangles: the two triangles of each boundary square follow from the Kuhn split,
  // read off the tetrahedra's faces that lie on a box side, oriented outwards.
  for (Index t = 0; t < m.n_tetrahedra(); ++t) {
    const Index* v = &m.tetrahedra[4 * static_cast<size_t>(t)];
    for (int f = 0; f < 4; ++f) {
      // face opposite local vertex f, oriented so that its normal points away from v[f]
      static const int face[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
      const Index a = v[face[f][0]], b = v[face[f][1]], c = v[face[f][2]];
      for (int axis = 0; axis < 3; ++axis)
        for (int side = 0; side < 2; ++side) {
          const double val = side ? hi[axis] : lo[axis];
          if (m.point(a)[axis] == val && m.point(b)[axis] == val && m.point(c)[axis] == val)
            m.add_triangle(a, b, c, 1 + 2 * axis + side);
        }
    }
  }
  for (Index v : m.triangles) m.vertex_tags[v] |= kTagBoundary;
  return m;
}

}  // namespace aniso
