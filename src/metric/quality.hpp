#pragma once
/// Mean-ratio quality of simplices in a constant metric M (1/length²), the measure the engine
/// optimises: 1 for the regular simplex with unit edges in M (and any M-scaled copy), → 0 as
/// the element degenerates, negative when inverted (planar triangles and tetrahedra). Invariant
/// under the affine maps that carry M along, so it scores the shape in the metric only.
///   triangle:    q = 4√3 · area_M / Σ l_M²,          area_M = √det M · area
///   tetrahedron: q = 12 · (3 V_M)^(2/3) / Σ l_M²,    V_M = √det M · V
/// with l_M² = eᵀ M e over the 3 or 6 edges. Inline: this runs inside every cavity evaluation.
/// Accuracy: ~ε·κ(M) relative (the quadratic forms cancel that much), so 1e-8 at aspect 1e4.
#include <cmath>

#include "core/vec.hpp"
#include "metric/spd.hpp"

namespace aniso {

/// Signed quality of the planar triangle (a, b, c) (2 coordinates each) in metric m, with
/// sqrt_det = √det m precomputed (callers evaluating many triangles in one metric hoist it;
/// use spd_det, not core det, in 3D).
/// > 0 counter-clockwise; 0 for a degenerate (or all-coincident) triangle.
inline double metric_quality_triangle(const double* a, const double* b, const double* c, const Sym2& m,
                                      double sqrt_det) {
  const Vec2 u{{b[0] - a[0], b[1] - a[1]}}, v{{c[0] - a[0], c[1] - a[1]}}, w{{c[0] - b[0], c[1] - b[1]}};
  const double sum_l2 = quad_form(m, u) + quad_form(m, v) + quad_form(m, w);
  if (!(sum_l2 > 0)) return 0.0;
  const double area_m = 0.5 * cross(u, v) * sqrt_det;
  return 4.0 * std::sqrt(3.0) * area_m / sum_l2;
}
inline double metric_quality_triangle(const double* a, const double* b, const double* c, const Sym2& m) {
  return metric_quality_triangle(a, b, c, m, std::sqrt(spd_det(m)));
}

/// Signed quality of the tetrahedron (a, b, c, d) (3 coordinates each) in metric m: > 0 when
/// (b−a, c−a, d−a) is right-handed (orient3d > 0); sqrt_det = √det m.
inline double metric_quality_tetrahedron(const double* a, const double* b, const double* c, const double* d,
                                         const Sym3& m, double sqrt_det) {
  const Vec3 o = Vec3::load(a);
  const Vec3 u = Vec3::load(b) - o, v = Vec3::load(c) - o, w = Vec3::load(d) - o;
  const double sum_l2 = quad_form(m, u) + quad_form(m, v) + quad_form(m, w) + quad_form(m, v - u) +
                        quad_form(m, w - u) + quad_form(m, w - v);
  if (!(sum_l2 > 0)) return 0.0;
  const double three_vol_m = 0.5 * dot(cross(u, v), w) * sqrt_det;  // 3 V_M = ½ det(u, v, w) √det M
  const double r = std::cbrt(three_vol_m);                           // keeps the sign
  return std::copysign(12.0 * r * r / sum_l2, three_vol_m);
}
inline double metric_quality_tetrahedron(const double* a, const double* b, const double* c, const double* d,
                                         const Sym3& m) {
  return metric_quality_tetrahedron(a, b, c, d, m, std::sqrt(spd_det(m)));
}

/// Unsigned quality of a triangle of a surface in 3D (3 coordinates each) in the 3D metric m:
/// area_M = ½ sqrt(l_u² l_v² − (uᵀ M v)²), the metric area of the triangle in its own plane.
inline double metric_quality_surface_triangle(const double* a, const double* b, const double* c, const Sym3& m) {
  const Vec3 o = Vec3::load(a);
  const Vec3 u = Vec3::load(b) - o, v = Vec3::load(c) - o;
  const double uu = quad_form(m, u), vv = quad_form(m, v), uv = bilinear(m, u, v);
  const double sum_l2 = uu + vv + quad_form(m, v - u);
  if (!(sum_l2 > 0)) return 0.0;
  const double area_m = 0.5 * std::sqrt(std::fmax(0.0, uu * vv - uv * uv));
  return 4.0 * std::sqrt(3.0) * area_m / sum_l2;
}

/// Signed quality of the simplex with vertices x[0..D] (D coordinates each) in metric m, with
/// sqrt_det = √det m: the triangle or tetrahedron formula above.
template <int D>
inline double metric_quality(const double* const* x, const Sym<D>& m, double sqrt_det) {
  if constexpr (D == 2) return metric_quality_triangle(x[0], x[1], x[2], m, sqrt_det);
  else return metric_quality_tetrahedron(x[0], x[1], x[2], x[3], m, sqrt_det);
}

/// The mean ratio of a simplex of dimension D from its measure (area, volume) and the sum of
/// its squared edge lengths, in any space: 4√3 A / Σl² (triangle), 12 (3V)^(2/3) / Σl²
/// (tetrahedron); 1 for the regular simplex.
template <int D>
inline double mean_ratio(double measure, double sum_l2) {
  if (!(sum_l2 > 0)) return 0.0;
  if constexpr (D == 2) return 4.0 * std::sqrt(3.0) * measure / sum_l2;
  else {
    const double r = std::cbrt(3.0 * measure);
    return 12.0 * r * r / sum_l2;
  }
}

/// The apex p of the regular simplex over the facet x[0..D−1] in the metric m, on the side
/// that makes (x[0], …, x[D−1], p) positively oriented.
///   2D: a 90° turn in the metric is √det m · m⁻¹ J (J the 90° rotation), so
///       p = (a + b)/2 + (√3/2) √det m · m⁻¹ J (b − a);
///   3D: the metric's unit normal of abc is m⁻¹n / √(nᵀm⁻¹n), n = (b−a)×(c−a), so
///       p = g + h m⁻¹n / √(nᵀm⁻¹n), g the centroid, h = √(2/3) × the mean metric side.
inline Vec2 regular_apex(const Sym2& m, const Vec2* x) {
  const double d = m.m[0] * m.m[2] - m.m[1] * m.m[1];
  const Vec2 e = x[1] - x[0];
  const Vec2 je{{-e[1], e[0]}};
  const Vec2 inv{{(m.m[2] * je[0] - m.m[1] * je[1]) / d, (-m.m[1] * je[0] + m.m[0] * je[1]) / d}};
  return 0.5 * (x[0] + x[1]) + (0.5 * std::sqrt(3.0) * std::sqrt(d)) * inv;
}
inline Vec3 regular_apex(const Sym3& m, const Vec3* x) {
  const Vec3 ab = x[1] - x[0], ac = x[2] - x[0], bc = x[2] - x[1];
  const Vec3 n = cross(ab, ac);
  const Sym3 inv = sym_inverse(m);
  Vec3 mn;
  for (int i = 0; i < 3; ++i) mn[i] = inv(i, 0) * n[0] + inv(i, 1) * n[1] + inv(i, 2) * n[2];
  const double nn = dot(n, mn);
  const Vec3 g = (1.0 / 3.0) * (x[0] + x[1] + x[2]);
  if (!(nn > 0)) return g;
  const double side = (std::sqrt(quad_form(m, ab)) + std::sqrt(quad_form(m, ac)) + std::sqrt(quad_form(m, bc))) / 3.0;
  return g + (std::sqrt(2.0 / 3.0) * side / std::sqrt(nn)) * mn;
}

/// The apex making (x0, x1, apex) the regular triangle of a surface in the 3D metric m, in the
/// plane of x0, x1 and `toward`, on toward's side of the line x0x1 (the 2D apex in the frame of
/// that plane, with the metric read in it).
inline Vec3 regular_apex_in_plane(const Sym3& m, const Vec3& x0, const Vec3& x1, const Vec3& toward) {
  const Vec3 e = x1 - x0;
  const double len = norm(e);
  const Vec3 e1 = (1.0 / len) * e;
  Vec3 e2 = (toward - x0) - dot(toward - x0, e1) * e1;
  const double n2 = norm(e2);
  if (!(len > 0) || !(n2 > 0)) return toward;  // no plane: leave the vertex where it is
  e2 = (1.0 / n2) * e2;
  const Sym2 m2{{quad_form(m, e1), bilinear(m, e1, e2), quad_form(m, e2)}};
  const Vec2 x[2] = {Vec2{{0.0, 0.0}}, Vec2{{len, 0.0}}};
  const Vec2 a = regular_apex(m2, x);
  return x0 + a[0] * e1 + a[1] * e2;
}

}  // namespace aniso
