#pragma once
/// Measures of a mesh's cells: triangle areas (planar meshes), tetrahedron volumes.
#include <cmath>

#include "mesh/mesh.hpp"

namespace aniso {

/// The area of planar triangle t (unsigned).
inline double triangle_area(const Mesh& mesh, Index t) {
  const Index* v = &mesh.triangles[3 * static_cast<size_t>(t)];
  const double* p = mesh.point(v[0]);
  const double* q = mesh.point(v[1]);
  const double* r = mesh.point(v[2]);
  return 0.5 * std::fabs((q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]));
}

/// The area covered by a planar mesh.
inline double planar_area(const Mesh& mesh) {
  double a = 0;
  for (Index t = 0; t < mesh.n_triangles(); ++t) a += triangle_area(mesh, t);
  return a;
}

/// The volume of tetrahedron t of a volume mesh (unsigned).
inline double tetrahedron_volume(const Mesh& mesh, Index t) {
  const Index* v = &mesh.tetrahedra[4 * static_cast<size_t>(t)];
  const double* p = mesh.point(v[0]);
  double e[3][3];
  for (int k = 0; k < 3; ++k)
    for (int i = 0; i < 3; ++i) e[k][i] = mesh.point(v[k + 1])[i] - p[i];
  const double det = e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) -
                     e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
                     e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0]);
  return std::fabs(det) / 6.0;
}

/// The volume covered by the tetrahedra of a volume mesh.
inline double tetrahedra_volume(const Mesh& mesh) {
  double s = 0;
  for (Index t = 0; t < mesh.n_tetrahedra(); ++t) s += tetrahedron_volume(mesh, t);
  return s;
}

}  // namespace aniso
