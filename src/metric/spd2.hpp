#pragma once
/// Closed-form logarithm and exponential of 2x2 symmetric matrices, for the hot path of the
/// planar metric model (one exp per interpolated metric).
///
/// For S = m I + D with D traceless symmetric, D² = r² I, r² = ((a−c)/2)² + b², so
///   exp(S) = e^m (cosh r · I + sinh r / r · D),
/// and for an SPD M with eigenvalues λ1 ≤ λ2 (mean μ, half-gap r = (λ2−λ1)/2),
///   log(M) = ½ ln(λ1 λ2) I + ln(λ2/λ1) / (λ2 − λ1) · (M − μ I).
#include <cmath>

#include "core/vec.hpp"

namespace aniso {

inline Sym2 exp_sym2(const Sym2& s) {
  const double m = 0.5 * (s.m[0] + s.m[2]);
  const double d = 0.5 * (s.m[0] - s.m[2]);
  const double r = std::sqrt(d * d + s.m[1] * s.m[1]);
  const double em = std::exp(m);
  const double c = std::cosh(r);
  const double k = r > 1e-8 ? std::sinh(r) / r : 1.0 + r * r / 6.0;
  Sym2 out;
  out.m[0] = em * (c + k * d);
  out.m[1] = em * k * s.m[1];
  out.m[2] = em * (c - k * d);
  return out;
}

/// Logarithm of an SPD 2x2 matrix (undefined for a non-SPD input).
inline Sym2 log_sym2(const Sym2& s) {
  const double mu = 0.5 * (s.m[0] + s.m[2]);
  const double d = 0.5 * (s.m[0] - s.m[2]);
  const double r = std::sqrt(d * d + s.m[1] * s.m[1]);
  const double l1 = mu - r, l2 = mu + r;
  const double det = s.m[0] * s.m[2] - s.m[1] * s.m[1];
  const double half_log_det = 0.5 * std::log(det > 0 ? det : l1 * l2);
  // ln(λ2/λ1)/(λ2−λ1) tends to 1/μ as the eigenvalues merge; use a series near there.
  const double x = r / mu;  // in [0, 1)
  double k;
  if (x > 1e-4)
    k = std::log(l2 / l1) / (2.0 * r);
  else
    k = (1.0 + x * x / 3.0) / mu;  // atanh(x)/(x μ) to second order
  Sym2 out;
  out.m[0] = half_log_det + k * d;
  out.m[1] = k * s.m[1];
  out.m[2] = half_log_det - k * d;
  return out;
}

/// M^{-1/2} of an SPD 2x2 matrix: the size tensor, whose eigenvalues are the sizes 1/√λ.
/// With s = √det M and t = √(tr M + 2s), √M = (M + s I)/t, and (√M)^{-1} is its 2x2 inverse.
inline Sym2 inv_sqrt_sym2(const Sym2& m) {
  const double s = std::sqrt(m.m[0] * m.m[2] - m.m[1] * m.m[1]);
  const double t = std::sqrt(m.m[0] + m.m[2] + 2.0 * s);
  const double a = (m.m[0] + s) / t, b = m.m[1] / t, c = (m.m[2] + s) / t;  // √M
  const double inv_det = 1.0 / (a * c - b * b);
  Sym2 out;
  out.m[0] = c * inv_det;
  out.m[1] = -b * inv_det;
  out.m[2] = a * inv_det;
  return out;
}

/// S^{-2} of an SPD 2x2 matrix S (the metric of a size tensor).
inline Sym2 inv_square_sym2(const Sym2& s) {
  const double inv_det = 1.0 / (s.m[0] * s.m[2] - s.m[1] * s.m[1]);
  const double a = s.m[2] * inv_det, b = -s.m[1] * inv_det, c = s.m[0] * inv_det;  // S^{-1}
  Sym2 out;
  out.m[0] = a * a + b * b;
  out.m[1] = b * (a + c);
  out.m[2] = b * b + c * c;
  return out;
}

}  // namespace aniso
