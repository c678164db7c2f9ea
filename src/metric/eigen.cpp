#include "metric/eigen.hpp"

#include <algorithm>
#include <cmath>

namespace aniso {

SymEigen<2> sym_eigen(const Sym2& m) {
  const double a = m.m[0], b = m.m[1], c = m.m[2];
  SymEigen<2> e;
  const double half_diff = 0.5 * (a - c);
  const double r = std::hypot(half_diff, b);
  const double mean = 0.5 * (a + c);
  e.values = {mean - r, mean + r};
  if (r == 0.0) {
    e.vectors = {Vec2{{1, 0}}, Vec2{{0, 1}}};
    return e;
  }
  // Eigenvector of the larger eigenvalue, from whichever formula avoids cancellation.
  Vec2 v;
  if (half_diff >= 0)
    v = Vec2{{half_diff + r, b}};
  else
    v = Vec2{{b, r - half_diff}};
  // With an off-diagonal below ~1e-154 (a level set's interface term far from the interface,
  // ~1e-174) the squares in norm() underflow: n was 0 and the vectors NaN. Such tiny vectors
  // are normalised by hypot and a division (the reciprocal of a subnormal overflows); the usual
  // path is kept as it was, bit for bit (a last-bit change of every eigenvector moved the demo's
  // worst quality from 0.678 to 0.628).
  const double n = norm(v);
  if (n > 1e-150)
    v = (1.0 / n) * v;
  else {
    const double h = std::hypot(v[0], v[1]);
    v = Vec2{{v[0] / h, v[1] / h}};
  }
  e.vectors = {Vec2{{-v[1], v[0]}}, v};
  // The eigenvalue of smaller magnitude by the product formula (det = λ0 λ1): mean ∓ r cancels
  // and loses everything below ε·|λmax|, whereas d / λmax is exact for a diagonal matrix and
  // never worse than the difference otherwise (both errors are bounded by ~2ε·λmax²/λmax).
  // Without it diag(1, 1e-7) came back with λ0 wrong in the 9th digit.
  const double d = a * c - b * b;
  if (std::fabs(e.values[0]) <= std::fabs(e.values[1]))
    e.values[0] = d / e.values[1];
  else
    e.values[1] = d / e.values[0];
  if (e.values[0] > e.values[1]) e.values[0] = e.values[1];  // keep ascending when r ~ ε·λ
  return e;
}

namespace {

/// One Jacobi rotation in the (p, q) plane of a symmetric 3x3 matrix held as its diagonal
/// dp, dq, the pair's off-diagonal opq and the couplings orp, orq with the third index r;
/// vp, vq are columns p and q of the accumulated eigenvector matrix. Zeroes opq.
/// The rotation is Golub-Van Loan's symmetric Schur rotation, t = tan φ the smaller root of
/// t² + 2θt − 1 = 0 with θ = (dq − dp)/(2 opq), written as t = 2 opq / (h ± sqrt(h² + 4 opq²)),
/// h = dq − dp, to shorten the chain of dependent divisions and square roots (the cost of this
/// kernel is their latency). The caller skips negligible opq, so h² + 4 opq² > 0.
inline void jacobi_rotate(double& dp, double& dq, double& opq, double& orp, double& orq, double* vp, double* vq) {
  const double h = dq - dp;
  const double r = std::sqrt(h * h + 4.0 * opq * opq);
  const double t = 2.0 * opq / (h >= 0 ? h + r : h - r);
  const double c = 1.0 / std::sqrt(t * t + 1.0), s = t * c;
  dp -= t * opq;
  dq += t * opq;
  opq = 0.0;
  const double rp = orp, rq = orq;
  orp = c * rp - s * rq;
  orq = s * rp + c * rq;
  for (int k = 0; k < 3; ++k) {
    const double kp = vp[k], kq = vq[k];
    vp[k] = c * kp - s * kq;
    vq[k] = s * kp + c * kq;
  }
}

/// An off-diagonal entry negligible against both diagonal entries it couples: rotating it away
/// would move each eigenvalue by less than ~1e-34 of itself. Relative to the pair (not to
/// ‖M‖) so that small eigenvalues of graded metrics (aspect 1e4) keep their relative accuracy.
inline bool negligible(double o, double dp, double dq) {
  return o == 0.0 || o * o <= 1e-34 * std::fabs(dp * dq);
}

}  // namespace

SymEigen<3> sym_eigen(const Sym3& m) {
  // The matrix as scalars (diagonal d, off-diagonal o01 o02 o12) and the rotations accumulated
  // in columns of v: v[c] is column c. Scalars, not a 3x3 array, since each rotation touches
  // only five entries and this is the inner kernel of every 3D metric operation.
  double d0 = m(0, 0), d1 = m(1, 1), d2 = m(2, 2);
  double o01 = m(0, 1), o02 = m(0, 2), o12 = m(1, 2);
  double v[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (int sweep = 0; sweep < 50; ++sweep) {
    const bool n01 = negligible(o01, d0, d1), n02 = negligible(o02, d0, d2), n12 = negligible(o12, d1, d2);
    if (n01 && n02 && n12) break;
    if (!n01) jacobi_rotate(d0, d1, o01, o02, o12, v[0], v[1]);  // r = 2: (o20, o21)
    if (!negligible(o02, d0, d2)) jacobi_rotate(d0, d2, o02, o01, o12, v[0], v[2]);  // r = 1
    if (!negligible(o12, d1, d2)) jacobi_rotate(d1, d2, o12, o01, o02, v[1], v[2]);  // r = 0
  }
  // Sort the three eigenpairs ascending (a three-element network; std::sort trips g++ 12
  // -Warray-bounds on tiny arrays).
  double val[3] = {d0, d1, d2};
  int order[3] = {0, 1, 2};
  auto order_pair = [&](int i, int j) {
    if (val[order[j]] < val[order[i]]) std::swap(order[i], order[j]);
  };
  order_pair(0, 1);
  order_pair(1, 2);
  order_pair(0, 1);
  SymEigen<3> e;
  for (int k = 0; k < 3; ++k) {
    const int c = order[k];
    e.values[k] = val[c];
    e.vectors[k] = Vec3{{v[c][0], v[c][1], v[c][2]}};
  }
  return e;
}

}  // namespace aniso
