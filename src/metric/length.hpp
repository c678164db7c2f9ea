#pragma once
/// Edge length in a metric field known at the two end points — the hottest function of the
/// mesher, so everything here is inline and allocation-free.
///
/// Model: along the edge e = b − a the length density l(t) = sqrt(eᵀ M(t) e) varies
/// geometrically from la = sqrt(eᵀ Ma e) to lb = sqrt(eᵀ Mb e), l(t) = la (lb/la)^t, which is
/// what sizes varying at a constant gradation rate give. Then
///   L = ∫₀¹ l(t) dt = (la − lb) / ln(la/lb)     (the logarithmic mean of la and lb),
/// exact for a constant metric (L = la) and between sqrt(la lb) and (la + lb)/2 otherwise.
/// Units: la, lb and L are metric lengths (dimensionless, 1 = the wanted size).
#include <cmath>

#include "core/vec.hpp"
#include "metric/log_euclidean.hpp"

namespace aniso {

/// The logarithmic mean (la − lb)/ln(la/lb) of two metric length densities (≥ 0): the one
/// spelling of the geometric edge-length rule, used by every length model (it is the hottest
/// function of the mesher, so it avoids the logarithm where it can).
/// With s = la + lb and x = (la − lb) / s ∈ (−1, 1), L = (s/2) · x / atanh(x), and
///   x / atanh(x) = 1 − y/3 − 4y²/45 − 44y³/945 − …   (y = x²; the reciprocal of Σ yᵏ/(2k+1)).
/// For |x| < 0.3 (densities within a factor 1.86: most edges of a graded mesh) that series is
/// summed to y¹² in Estrin's scheme: no logarithm and a single division; beyond, log1p. Accurate
/// to a few ulps everywhere (3.7e-16 measured), continuous, symmetric to the bit (L(la, lb) ==
/// L(lb, la): the series reads only y), 0 when either density is 0, NaN when either is NaN.
inline double geometric_edge_length(double la, double lb) {
  const double s = la + lb;
  if (s == 0.0) return 0.0;  // a zero-length edge (NaN compares unequal and goes on)
  const double x = (la - lb) / s, y = x * x;
  if (y < 0.09) {
    const double y2 = y * y, y4 = y2 * y2, y8 = y4 * y4;
    const double a = 1.0 - y * (1.0 / 3) + y2 * (-4.0 / 45 - y * (44.0 / 945));
    const double b = (-428.0 / 14175 - y * (10196.0 / 467775)) + y2 * (-0.016787551856334924 - y * 0.013502765051265932);
    const double c = (-0.011203745637718733 - y * 0.009516073194527899) + y2 * (-0.008231206567350501 - y * 0.007224464737393906);
    constexpr double d = -0.006417063031397296;
    return 0.5 * s * (a + y4 * b + y8 * (c + y4 * d));
  }
  // Ternaries, not fmax/fmin, which would drop a NaN density and hide the bad metric.
  // ln(hi/lo) = log1p(d/lo); lo = 0 gives log1p(inf) = inf and L = 0.
  const double hi = la > lb ? la : lb, lo = la > lb ? lb : la, d = hi - lo;
  return d / std::log1p(d / lo);
}

/// Where, as a fraction t ∈ [0, 1] of the edge from a, the metric length from a reaches L/2
/// under the same geometric model: (r^t − 1) = (r − 1)/2, i.e. t = ln((1 + r)/2) / ln r with
/// r = lb/la. t → 1/2 as r → 1 (series 1/2 + y/8 − y²/16 + 7y³/192, y = r − 1, for
/// |y| < 1e-4). t < 1/2 when lb < la (sizes grow towards b, so most of the length is near a);
/// t(la, lb) = 1 − t(lb, la); t = 0 when lb = 0, t = 1 when la = 0.
inline double geometric_midpoint_parameter(double la, double lb) {
  // Evaluate from the smaller density so that y = r − 1 ≥ 0: for r → 0, log1p(y) of y → −1
  // would lose ε·la/lb (1e-11 at a ratio 1e4); t(la, lb) = 1 − t(lb, la) covers the other side.
  const bool flip = lb < la;
  const double lo = flip ? lb : la, hi = flip ? la : lb;
  double t;
  if (lo == 0.0) {
    t = hi == 0.0 ? 0.5 : 1.0;
  } else {
    const double y = (hi - lo) / lo;
    t = y < 1e-4 ? 0.5 + y * (0.125 + y * (-0.0625 + y * (7.0 / 192.0)))
                 : std::log1p(0.5 * y) / std::log1p(y);
  }
  return flip ? 1.0 - t : t;
}

/// sqrt(eᵀ M e): the length of the vector e (length units) in a constant metric M (1/length²).
template <int D>
inline double metric_length(const Sym<D>& m, const Vec<D>& e) {
  return std::sqrt(quad_form(m, e));
}

/// Length of the edge vector e = b − a with metric ma at a and mb at b (geometric model).
template <int D>
inline double metric_edge_length(const Vec<D>& e, const Sym<D>& ma, const Sym<D>& mb) {
  return geometric_edge_length(metric_length(ma, e), metric_length(mb, e));
}

/// Length of the edge from point a to point b (D coordinates each) with metrics ma, mb.
template <int D>
inline double metric_edge_length(const double* a, const double* b, const Sym<D>& ma, const Sym<D>& mb) {
  return metric_edge_length(Vec<D>::load(b) - Vec<D>::load(a), ma, mb);
}

/// The parameter t (from a) of the metric midpoint of the edge e = b − a: the point that splits
/// it into two halves of equal metric length under the geometric model.
template <int D>
inline double metric_midpoint_parameter(const Vec<D>& e, const Sym<D>& ma, const Sym<D>& mb) {
  return geometric_midpoint_parameter(metric_length(ma, e), metric_length(mb, e));
}

/// The length density sqrt(eᵀ M e) of e in the log-Euclidean mean M = exp((Sa + Sb)/2) of two
/// metrics given by their logarithms Sa, Sb: the metric mid-way along an edge whose end metrics
/// need not share their eigenvectors. Where the principal directions turn along the edge (polar
/// and circular layers) the end densities overstate it: a chord of a circle of radius R crosses
/// the radial size h_r at an angle L/2R at both ends and runs along the circle at its middle.
inline double log_euclidean_mid_density(const Sym3& sa, const Sym3& sb, const Vec3& e) {
  const Sym3 s = 0.5 * (sa + sb);
  const double scale = std::exp((s.m[0] + s.m[2] + s.m[5]) / 3.0);  // the shape below has det 1
  return std::sqrt(scale * quad_form(log_euclidean_shape(s), e));
}

/// How far apart the eigenvectors of two metrics are: ‖AB − BA‖²_F / (‖A‖²_F ‖B‖²_F). 0 when
/// they commute (constant frames, isotropic or one-directional fields); for two strongly and
/// equally anisotropic metrics turned by φ about an axis, sin²(2φ)/2 (2φ² for small turns, and 0
/// again at 90°, where the axes swap and the metrics commute). 18 products: cheaper than the
/// exponential it lets the length skip.
inline double frame_turn2(const Sym3& a, const Sym3& b) {
  const double a11 = a.m[0], a12 = a.m[1], a22 = a.m[2], a13 = a.m[3], a23 = a.m[4], a33 = a.m[5];
  const double b11 = b.m[0], b12 = b.m[1], b22 = b.m[2], b13 = b.m[3], b23 = b.m[4], b33 = b.m[5];
  // C = AB − BA is antisymmetric: C_ij = (AB)_ij − (AB)_ji
  const double c12 = (a11 * b12 + a12 * b22 + a13 * b23) - (a12 * b11 + a22 * b12 + a23 * b13);
  const double c13 = (a11 * b13 + a12 * b23 + a13 * b33) - (a13 * b11 + a23 * b12 + a33 * b13);
  const double c23 = (a12 * b13 + a22 * b23 + a23 * b33) - (a13 * b12 + a23 * b22 + a33 * b23);
  auto frob2 = [](const Sym3& m) {
    return m.m[0] * m.m[0] + m.m[2] * m.m[2] + m.m[5] * m.m[5] + 2.0 * (m.m[1] * m.m[1] + m.m[3] * m.m[3] + m.m[4] * m.m[4]);
  };
  return 2.0 * (c12 * c12 + c13 * c13 + c23 * c23) / (frob2(a) * frob2(b));
}

/// Edge length with a third density lm at the middle: the geometric rule on each half,
/// L = (logmean(la, lm) + logmean(lm, lb)) / 2. Equal to geometric_edge_length(la, lb) when
/// lm = sqrt(la lb) (the geometric model's own middle), so it only departs from it where the
/// middle metric says the edge is shorter (or longer) than its ends do.
inline double two_piece_edge_length(double la, double lm, double lb) {
  return 0.5 * (geometric_edge_length(la, lm) + geometric_edge_length(lm, lb));
}

/// Where, as a fraction t of the edge, the length from a reaches the fraction f of the whole
/// under the two-piece rule of two_piece_edge_length (the geometric rule within each half).
inline double two_piece_split_parameter(double la, double lm, double lb, double f) {
  const double l1 = 0.5 * geometric_edge_length(la, lm), l2 = 0.5 * geometric_edge_length(lm, lb);
  const double goal = f * (l1 + l2);
  // in one half, from density p to q: t = ln(1 + g (r − 1)) / ln r, r = q/p, g the fraction of it
  auto within = [](double p, double q, double g) {
    const double r = q / p;
    if (!(r > 0) || !std::isfinite(r)) return g;
    if (std::fabs(r - 1.0) < 1e-3) return g + 0.5 * g * (1.0 - g) * (r - 1.0);
    return std::log1p(g * (r - 1.0)) / std::log(r);
  };
  if (!(l1 + l2 > 0)) return f;
  if (goal <= l1) return 0.5 * within(la, lm, l1 > 0 ? goal / l1 : 0.0);
  return 0.5 + 0.5 * within(lm, lb, l2 > 0 ? (goal - l1) / l2 : 1.0);
}

}  // namespace aniso
