#pragma once
/// Functions of symmetric positive definite (SPD) matrices, and the validity test every metric
/// from outside Aniso goes through.
///
/// The matrix functions act on the eigenvalues, R f(Λ) Rᵀ (see eigen.hpp). A metric M has units
/// of 1/length², so sym_sqrt(M) is 1/length, sym_log(M) is dimensionless up to an additive
/// −2 ln(unit) on the eigenvalues, and sym_inverse(M) is length² (the "size tensor").
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/vec.hpp"
#include "metric/eigen.hpp"

namespace aniso {

/// Matrix logarithm of an SPD matrix (NaN entries when an eigenvalue is ≤ 0).
template <int D>
Sym<D> sym_log(const Sym<D>& m) {
  return sym_apply(m, [](double x) { return std::log(x); });
}

/// Matrix exponential of any symmetric matrix; the result is SPD.
template <int D>
Sym<D> sym_exp(const Sym<D>& m) {
  return sym_apply(m, [](double x) { return std::exp(x); });
}

/// The SPD square root S (S² = M) of an SPD matrix.
template <int D>
Sym<D> sym_sqrt(const Sym<D>& m) {
  return sym_apply(m, [](double x) { return std::sqrt(x); });
}

/// M^(-1/2), the SPD inverse of sym_sqrt(M).
template <int D>
Sym<D> sym_inv_sqrt(const Sym<D>& m) {
  return sym_apply(m, [](double x) { return 1.0 / std::sqrt(x); });
}

/// M^p for an SPD matrix and any real p (p = 1 returns M up to round-off).
template <int D>
Sym<D> sym_pow(const Sym<D>& m, double p) {
  return sym_apply(m, [p](double x) { return std::pow(x, p); });
}

/// How far apart two metrics are, as the largest |ln λ| over the eigenvalues λ of
/// A^(-1/2) B A^(-1/2): the sizes of B, in every direction, lie within a factor e^(r/2) of A's.
/// Zero when A = B, symmetric in A and B, unchanged under a common scaling or rotation; it sees
/// a turn of the axes as well as a change of the sizes (two metrics of aspect ratio a turned by
/// 90° are ln a² apart). A unit mesh needs each element's metric nearly constant: across the
/// edges of the meshes that follow their fields r is of order 1 or below (UGAWG polar-1's
/// settled mesh: median 1.36); a gradation β in metric space bounds it by 2 ln(1 + ln β) across
/// a unit edge, 0.46 at β = 1.3.
template <int D>
double metric_log_ratio(const Sym<D>& a, const Sym<D>& b) {
  const Sym<D> s = sym_inv_sqrt(a);
  Sym<D> c;  // S B S, symmetric
  for (int i = 0; i < D; ++i)
    for (int j = 0; j <= i; ++j) {
      double sum = 0;
      for (int k = 0; k < D; ++k)
        for (int l = 0; l < D; ++l) sum += s(i, k) * b(k, l) * s(l, j);
      c(i, j) = sum;
    }
  const SymEigen<D> e = sym_eigen(c);
  double r = 0;
  for (int i = 0; i < D; ++i) r = std::max(r, std::fabs(std::log(e.values[i])));
  return r;
}

/// Inverse of an SPD matrix (units: 1/M). 2D by the adjugate, whose one cancellation (the
/// determinant) costs ε·κ, the best any method can do. 3D by M = L D Lᵀ: the 3x3 adjugate's
/// determinant cancels down to ε·λmax²/(λmin λmid) and lost 6 digits on a metric of aspect
/// 1e3; LDLᵀ is backward stable for SPD input, so its error stays near ε·κ.
inline Sym2 sym_inverse(const Sym2& m) {
  const double inv_det = 1.0 / det(m);
  return Sym2{{m.m[2] * inv_det, -m.m[1] * inv_det, m.m[0] * inv_det}};
}
inline Sym3 sym_inverse(const Sym3& m) {
  const double d1 = m(0, 0);
  const double l21 = m(1, 0) / d1, l31 = m(2, 0) / d1;
  const double d2 = m(1, 1) - l21 * m(1, 0);
  const double l32 = (m(2, 1) - l31 * m(1, 0)) / d2;
  const double d3 = m(2, 2) - l31 * m(2, 0) - l32 * l32 * d2;
  // M⁻¹ = L⁻ᵀ D⁻¹ L⁻¹ = Σ_k u_k u_kᵀ / d_k with u_k the rows of L⁻¹ (unit lower triangular).
  const double u21 = -l21, u31 = l21 * l32 - l31, u32 = -l32;
  const double i1 = 1.0 / d1, i2 = 1.0 / d2, i3 = 1.0 / d3;
  Sym3 r;
  r(0, 0) = i1 + u21 * u21 * i2 + u31 * u31 * i3;
  r(1, 0) = u21 * i2 + u31 * u32 * i3;
  r(1, 1) = i2 + u32 * u32 * i3;
  r(2, 0) = u31 * i3;
  r(2, 1) = u32 * i3;
  r(2, 2) = i3;
  return r;
}

/// Determinant of an SPD matrix (units 1/length^(2D) for a metric), accurate to ~ε·κ, the
/// floor set by the rounding of the entries. 2D: ac − b². 3D: the product of the LDLᵀ pivots —
/// the cofactor expansion of core det(Sym3) cancels down to ε·λmax³/det and was off by 0.9% on
/// random metrics of aspect ratio 1e4 (eigenvalue ratio 1e8).
inline double spd_det(const Sym2& m) { return det(m); }
inline double spd_det(const Sym3& m) {
  const double d1 = m(0, 0);
  const double l21 = m(1, 0) / d1, l31 = m(2, 0) / d1;
  const double d2 = m(1, 1) - l21 * m(1, 0);
  const double l32 = (m(2, 1) - l31 * m(1, 0)) / d2;
  const double d3 = m(2, 2) - l31 * m(2, 0) - l32 * l32 * d2;
  return d1 * d2 * d3;
}

/// True when every coefficient is finite and every eigenvalue is > 0.
template <int D>
bool is_spd(const Sym<D>& m) {
  for (double x : m.m)
    if (!std::isfinite(x)) return false;
  return sym_eigen(m).values[0] > 0.0;
}

/// Checks a metric field read from `source` (a file name, or a description like "--metric"):
/// `m` holds n_vertices * sym_size(dim) values (dim 2 or 3). Throws
/// InputError(source, 0, "vertex 17: metric is not positive definite (eigenvalues -1, 2)") or
/// "vertex 17: metric is not finite", naming the first bad vertex 1-based, as the files count.
void validate_metric_field(int dim, const std::vector<double>& m, const std::string& source);

}  // namespace aniso
