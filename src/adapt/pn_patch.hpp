#pragma once
/// The PN triangle patch (Vlachos et al. 2001): the cubic Bézier triangle over (p0, p1, p2) that
/// interpolates the corners and is tangent there to the planes of the unit normals n0, n1, n2;
/// neighbouring patches that share an edge's two normals share its boundary curve. What the
/// engine reconstructs a discrete surface with (a volume's boundary, a surface mesh's input).
#include "core/vec.hpp"

namespace aniso {

/// The patch's point at barycentric coordinates (w0, w1, w2).
inline Vec3 pn_patch_point(const Vec3 p[3], const Vec3 n[3], const double w[3]) {
  // control point next to p[i] towards p[j]: (2 p_i + p_j − ((p_j − p_i)·n_i) n_i) / 3
  auto c = [&](int i, int j) { return (1.0 / 3.0) * (2.0 * p[i] + p[j] - dot(p[j] - p[i], n[i]) * n[i]); };
  const Vec3 b01 = c(0, 1), b10 = c(1, 0), b12 = c(1, 2), b21 = c(2, 1), b20 = c(2, 0), b02 = c(0, 2);
  const Vec3 e = (1.0 / 6.0) * (b01 + b10 + b12 + b21 + b20 + b02);
  const Vec3 v = (1.0 / 3.0) * (p[0] + p[1] + p[2]);
  const Vec3 centre = e + 0.5 * (e - v);
  const double u0 = w[0], u1 = w[1], u2 = w[2];
  return (u0 * u0 * u0) * p[0] + (u1 * u1 * u1) * p[1] + (u2 * u2 * u2) * p[2] + (3 * u0 * u0 * u1) * b01 +
         (3 * u0 * u1 * u1) * b10 + (3 * u1 * u1 * u2) * b12 + (3 * u1 * u2 * u2) * b21 + (3 * u2 * u2 * u0) * b20 +
         (3 * u2 * u0 * u0) * b02 + (6 * u0 * u1 * u2) * centre;
}

}  // namespace aniso
