#pragma once
/// Planar measures of a mesh's triangles (2D meshes).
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

}  // namespace aniso
