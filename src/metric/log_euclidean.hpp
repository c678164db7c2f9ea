#pragma once
/// The log-Euclidean calculus of metrics (Arsigny et al.): logarithms and exponentials of SPD
/// tensors in closed form in 2D and by eigenvalues in 3D, and the fast "shape" exponential
/// that the length models' quality needs.
///
/// The log-Euclidean mean of k metrics is exp(Σ log M_i / k). Mean-ratio quality and the ideal
/// apex of a simplex do not depend on the scale of the metric, so the models only need
/// exp(S − (tr S / D) I), a metric of determinant 1: `log_euclidean_shape`.
#include <cmath>

#include "core/vec.hpp"
#include "metric/spd.hpp"
#include "metric/spd2.hpp"

namespace aniso {

/// log M of an SPD metric: closed form in 2D, eigen-decomposition in 3D.
inline Sym2 metric_log(const Sym2& m) { return log_sym2(m); }
inline Sym3 metric_log(const Sym3& m) { return sym_log(m); }
/// exp S of a symmetric matrix (an SPD metric).
inline Sym2 metric_exp(const Sym2& s) { return exp_sym2(s); }
inline Sym3 metric_exp(const Sym3& s) { return sym_exp(s); }

namespace detail {
/// a b for symmetric a, b that commute (polynomials in one matrix), whose product is symmetric.
/// Storage order m11 m12 m22 m13 m23 m33.
inline Sym3 commuting_product(const Sym3& a, const Sym3& b) {
  const double a11 = a.m[0], a12 = a.m[1], a22 = a.m[2], a13 = a.m[3], a23 = a.m[4], a33 = a.m[5];
  const double b11 = b.m[0], b12 = b.m[1], b22 = b.m[2], b13 = b.m[3], b23 = b.m[4], b33 = b.m[5];
  Sym3 r;
  r.m[0] = a11 * b11 + a12 * b12 + a13 * b13;
  r.m[1] = a12 * b11 + a22 * b12 + a23 * b13;
  r.m[2] = a12 * b12 + a22 * b22 + a23 * b23;
  r.m[3] = a13 * b11 + a23 * b12 + a33 * b13;
  r.m[4] = a13 * b12 + a23 * b22 + a33 * b23;
  r.m[5] = a13 * b13 + a23 * b23 + a33 * b33;
  return r;
}
}  // namespace detail

/// exp(S − (tr S / 2) I) of a symmetric 2x2 S: for the traceless part T, T² = r² I, so
/// exp T = cosh r I + (sinh r / r) T, determinant 1.
inline Sym2 log_euclidean_shape(const Sym2& s) {
  const double d = 0.5 * (s.m[0] - s.m[2]);
  return exp_sym2(Sym2{{d, s.m[1], -d}});
}

/// exp(S − (tr S / 3) I) of a symmetric 3x3 S by scaling and squaring a degree-8 Taylor
/// polynomial: S is halved until ‖S‖_F ≤ 1/2 (truncation ≤ 0.5⁹/9! ≈ 5e-12, amplified by the
/// squarings to ~1e-10 for aspect ratios of 10⁴). About 4x cheaper than the eigen-decomposition
/// of sym_exp, which is what the hot quality evaluation needs.
inline Sym3 log_euclidean_shape(Sym3 s) {
  const double tr = (s.m[0] + s.m[2] + s.m[5]) / 3.0;
  s.m[0] -= tr;
  s.m[2] -= tr;
  s.m[5] -= tr;
  double f2 = 0;
  for (int k = 0; k < 6; ++k) f2 += (k == 0 || k == 2 || k == 5 ? 1.0 : 2.0) * s.m[k] * s.m[k];
  // the halvings are exact, as ldexp would be, without its library call (2% of a 3D run)
  int squarings = 0;
  double scale = 1.0;
  while (f2 > 0.25 && squarings < 60) {
    f2 *= 0.25;
    scale *= 0.5;
    ++squarings;
  }
  s = scale * s;
  auto add_identity = [](Sym3& a) {
    a.m[0] += 1.0;
    a.m[2] += 1.0;
    a.m[5] += 1.0;
  };
  // Horner: I + S (I + S/2 (I + S/3 ( … (I + S/8))))
  Sym3 p = (1.0 / 8.0) * s;
  add_identity(p);
  for (int k = 7; k >= 1; --k) {
    p = (1.0 / k) * detail::commuting_product(s, p);
    add_identity(p);
  }
  for (int k = 0; k < squarings; ++k) p = detail::commuting_product(p, p);
  return p;
}

}  // namespace aniso
