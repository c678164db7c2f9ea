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

}  // namespace aniso
