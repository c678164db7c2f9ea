#include "metric/length.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "metric/ellipse.hpp"
#include "metric/spd.hpp"
#include "metric_test_util.hpp"

namespace aniso {
namespace {

// References in long double (64-bit mantissa): 2000× finer than double, enough to see ulps.
long double reference_length(long double la, long double lb) {
  if (la == lb) return la;
  const long double hi = std::max(la, lb), lo = std::min(la, lb);
  return (hi - lo) / std::log1p((hi - lo) / lo);
}
long double reference_midpoint(long double la, long double lb) {
  if (la == lb) return 0.5L;
  const long double y = (lb - la) / la;
  return std::log1p(y / 2) / std::log1p(y);
}

TEST(GeometricEdgeLength, ConstantMetricIsExact) {
  for (double l : {0.0, 1e-300, 0.3, 1.0, 7.0, 1e200}) EXPECT_EQ(geometric_edge_length(l, l), l) << l;
}

TEST(GeometricEdgeLength, MatchesReferenceToUlpsAcrossTheSeriesThreshold) {
  // Ratios from 1 − 1e-1 to 1 + 1e-1 on a log scale of |r − 1|, both sides of the 1e-3
  // switch, and on both sides of 1.
  double worst = 0;
  for (double e = -16; e <= -1; e += 0.01) {
    for (double sign : {-1.0, 1.0}) {
      const double la = 1.7, lb = la * (1.0 + sign * std::pow(10.0, e));
      const long double ref = reference_length(la, lb);
      const double got = geometric_edge_length(la, lb);
      worst = std::max(worst, static_cast<double>(std::fabs((got - ref) / ref)));
    }
  }
  EXPECT_LT(worst, 4e-16);
}

TEST(GeometricEdgeLength, ContinuousAtTheSwitch) {
  // Both branches evaluated on either side of x = 1e-3 agree to round-off.
  const double la = 1.0;
  for (double k = 0.9; k <= 1.1; k += 0.001) {
    const double x = 1e-3 * k, lb = la * (1 - x) / (1 + x);
    const long double ref = reference_length(la, lb);
    EXPECT_NEAR(geometric_edge_length(la, lb) / ref, 1.0, 4e-16);
  }
}

TEST(GeometricEdgeLength, LargeRatiosAndZeros) {
  std::mt19937 rng(41);
  std::uniform_real_distribution<double> u(-30, 30);
  for (int trial = 0; trial < 10000; ++trial) {
    const double la = std::exp(u(rng)), lb = std::exp(u(rng));
    const double got = geometric_edge_length(la, lb);
    const long double ref = reference_length(la, lb);
    EXPECT_NEAR(got / ref, 1.0, 1e-15);
    EXPECT_EQ(got, geometric_edge_length(lb, la));
    // Logarithmic mean lies between the geometric and arithmetic means.
    EXPECT_GE(got, std::sqrt(la * lb) * (1 - 1e-15));
    EXPECT_LE(got, 0.5 * (la + lb) * (1 + 1e-15));
  }
  EXPECT_EQ(geometric_edge_length(0.0, 2.0), 0.0);
  EXPECT_EQ(geometric_edge_length(2.0, 0.0), 0.0);
  EXPECT_EQ(geometric_edge_length(0.0, 0.0), 0.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(std::isnan(geometric_edge_length(nan, 1.0)));  // a bad metric is not hidden
  EXPECT_TRUE(std::isnan(geometric_edge_length(1.0, nan)));
}

TEST(GeometricEdgeLength, IsTheIntegralOfTheGeometricDensity) {
  // Composite Simpson of la (lb/la)^t over [0, 1].
  const double la = 0.4, lb = 3.0;
  const int n = 2000;
  double s = 0;
  for (int i = 0; i <= n; ++i) {
    const double w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
    s += w * la * std::pow(lb / la, static_cast<double>(i) / n);
  }
  s /= 3.0 * n;
  EXPECT_NEAR(geometric_edge_length(la, lb), s, 1e-12);
}

TEST(GeometricMidpoint, HalvesTheLength) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(-10, 10);
  for (int trial = 0; trial < 5000; ++trial) {
    const double la = std::exp(u(rng)), lb = std::exp(u(rng));
    const double t = geometric_midpoint_parameter(la, lb);
    ASSERT_GT(t, 0.0);
    ASSERT_LT(t, 1.0);
    // Length of [0, t] under the model = L/2; the density at t is la r^t.
    // The partial length is sensitive to t by a factor up to |ln r|: scale the tolerance.
    const double lt = la * std::pow(lb / la, t);
    EXPECT_NEAR(t * geometric_edge_length(la, lt), 0.5 * geometric_edge_length(la, lb),
                1e-14 * (1 + std::fabs(std::log(lb / la))) * geometric_edge_length(la, lb));
    EXPECT_NEAR(t + geometric_midpoint_parameter(lb, la), 1.0, 2.3e-16);
    EXPECT_EQ(t < 0.5, lb < la);
  }
}

TEST(GeometricMidpoint, MatchesReferenceNearOne) {
  double worst = 0;
  for (double e = -16; e <= -0.5; e += 0.01)
    for (double sign : {-1.0, 1.0}) {
      const double la = 0.8, lb = la * (1 + sign * std::pow(10.0, e));
      const long double ref = reference_midpoint(la, lb);
      worst = std::max(worst, static_cast<double>(std::fabs(geometric_midpoint_parameter(la, lb) - ref)));
    }
  EXPECT_LT(worst, 3e-16);
  EXPECT_EQ(geometric_midpoint_parameter(2.0, 2.0), 0.5);
  EXPECT_EQ(geometric_midpoint_parameter(0.0, 0.0), 0.5);
  EXPECT_EQ(geometric_midpoint_parameter(0.0, 1.0), 1.0);
  EXPECT_EQ(geometric_midpoint_parameter(1.0, 0.0), 0.0);
}

TEST(MetricEdgeLength, ConstantMetric) {
  const Sym2 m = metric_from_ellipse(0.1, 0.01, 0.3);
  const Vec2 e{{0.05, -0.02}};
  EXPECT_DOUBLE_EQ(metric_edge_length(e, m, m), std::sqrt(quad_form(m, e)));
  EXPECT_DOUBLE_EQ(metric_length(m, e), std::sqrt(quad_form(m, e)));
  // Unit edge: one size along the long axis.
  const Vec2 along{{0.1 * std::cos(0.3), 0.1 * std::sin(0.3)}};
  EXPECT_NEAR(metric_edge_length(along, m, m), 1.0, 1e-14);
  const double a[3] = {1, 2, 3}, b[3] = {1, 2, 3.5};
  const Sym3 m3 = isotropic_metric<3>(0.25);
  EXPECT_DOUBLE_EQ(metric_edge_length(a, b, m3, m3), 2.0);
}

TEST(MetricEdgeLength, IsotropicGeometricSizesAreExact) {
  // h = h0 at a and h1 at b: densities |e|/h0, |e|/h1.
  const double a[2] = {0, 0}, b[2] = {3, 4};
  const Sym2 ma = isotropic_metric<2>(0.5), mb = isotropic_metric<2>(2.0);
  const double la = 10.0, lb = 2.5;
  EXPECT_NEAR(metric_edge_length(a, b, ma, mb), (la - lb) / std::log(la / lb), 1e-14);
  EXPECT_DOUBLE_EQ(metric_edge_length(a, b, ma, mb), metric_edge_length(b, a, mb, ma));
  const Vec2 e{{3, 4}};
  EXPECT_NEAR(metric_midpoint_parameter(e, ma, mb), std::log((1 + 0.25) / 2) / std::log(0.25), 1e-15);
}

TEST(MetricEdgeLength, ScalesLinearlyWithTheEdge) {
  std::mt19937 rng(43);
  for (int trial = 0; trial < 1000; ++trial) {
    const Sym3 ma = testing::random_spd<3>(rng), mb = testing::random_spd<3>(rng);
    const Vec3 e{{0.3, -0.1, 0.7}};
    EXPECT_NEAR(metric_edge_length(3.0 * e, ma, mb), 3.0 * metric_edge_length(e, ma, mb),
                3e-14 * metric_edge_length(e, ma, mb));  // quad forms of κ = 1e4 metrics
  }
}

// The polar-1 metric of UGAWG at (x, y): h_r across circles about z, h_t = h_z = 0.1.
Sym3 polar_metric(double x, double y) {
  const double r = std::hypot(x, y), th = std::atan2(y, x);
  const double hr = 1e-3 + 2.0 * (0.1 - 1e-3) * std::fabs(r - 0.5);
  const Vec3 er{{std::cos(th), std::sin(th), 0}}, et{{-std::sin(th), std::cos(th), 0}}, ez{{0, 0, 1}};
  return testing::compose<3>({1 / (hr * hr), 100.0, 100.0}, {er, et, ez});
}
// ∫₀¹ sqrt(eᵀ M(a + t e) e) dt of the polar metric, by the midpoint rule on 4000 pieces.
double polar_integrated_length(const Vec3& a, const Vec3& b) {
  const Vec3 e = b - a;
  double sum = 0;
  const int n = 4000;
  for (int i = 0; i < n; ++i) {
    const Vec3 p = a + ((i + 0.5) / n) * e;
    sum += std::sqrt(quad_form(polar_metric(p.v[0], p.v[1]), e));
  }
  return sum / n;
}

TEST(MidDensity, CommutingMetricsAlongAnAxisGiveTheGeometricMiddle) {
  // Same axes, sizes 0.1 and 0.4 along the edge: the log-Euclidean middle is sqrt(la lb) and
  // the two-piece rule is the geometric one.
  std::mt19937 rng(5);
  const auto axes = testing::random_rotation<3>(rng);
  const Sym3 ma = testing::compose<3>({100.0, 4.0, 1.0}, axes), mb = testing::compose<3>({6.25, 9.0, 2.0}, axes);
  const Vec3 e = 0.3 * axes[0];
  const double la = metric_length(ma, e), lb = metric_length(mb, e);
  const double lm = log_euclidean_mid_density(sym_log(ma), sym_log(mb), e);
  // to the accuracy of log_euclidean_shape's scaled Taylor exponential (~1e-10)
  EXPECT_NEAR(lm, std::sqrt(la * lb), 1e-10 * lm);
  EXPECT_NEAR(two_piece_edge_length(la, lm, lb), geometric_edge_length(la, lb), 1e-10 * la);
  EXPECT_LT(frame_turn2(ma, mb), 1e-24);
}

TEST(MidDensity, TurningAxesAreSeenAndTheChordOfACircleGetsItsLength) {
  // A chord of the circle r = 0.5 of length 0.045 (a tangential edge of polar-1's layer): its
  // ends meet the radial size 1e-3 at an angle 0.045 rad, so their densities say 2.07 while the
  // field integrated along the chord says 1.11. The two-piece rule gives 1.07 (4% short).
  const double half = 0.0225 / 0.5;  // half the angle subtended
  const Vec3 a{{0.5 * std::cos(-half), 0.5 * std::sin(-half), 0.3}}, b{{0.5 * std::cos(half), 0.5 * std::sin(half), 0.3}};
  const Sym3 ma = polar_metric(a.v[0], a.v[1]), mb = polar_metric(b.v[0], b.v[1]);
  // the ends' frames are turned by 2·half = 0.09 rad: sin²(2φ)/2 for strong anisotropy
  EXPECT_NEAR(frame_turn2(ma, mb), 0.5 * std::pow(std::sin(4 * half), 2), 0.02 * frame_turn2(ma, mb));
  const Vec3 e = b - a;
  const double la = metric_length(ma, e), lb = metric_length(mb, e);
  const double lm = log_euclidean_mid_density(sym_log(ma), sym_log(mb), e);
  const double exact = polar_integrated_length(a, b);
  const double ends = geometric_edge_length(la, lb), two = two_piece_edge_length(la, lm, lb);
  EXPECT_GT(ends, 1.8 * exact);
  EXPECT_NEAR(two, exact, 0.05 * exact) << "ends " << ends << " two-piece " << two << " integral " << exact;
  // the middle density itself is the chord's direction in the middle metric: about |e| / h_t
  EXPECT_NEAR(lm, std::sqrt(quad_form(polar_metric(0.5 * (a.v[0] + b.v[0]), 0.5 * (a.v[1] + b.v[1])), e)), 0.05 * lm);
}

TEST(MidDensity, SplitParameterHalvesTheTwoPieceLength) {
  // For random densities, the length from a to t (the two-piece density integrated) is f·L.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(std::log(0.05), std::log(20.0));
  for (int trial = 0; trial < 500; ++trial) {
    const double la = std::exp(u(rng)), lm = std::exp(u(rng)), lb = std::exp(u(rng));
    const double total = two_piece_edge_length(la, lm, lb);
    for (double f : {0.1, 0.5, 0.8}) {
      const double t = two_piece_split_parameter(la, lm, lb, f);
      ASSERT_GT(t, 0.0);
      ASSERT_LT(t, 1.0);
      // density la (lm/la)^(2t) on the first half, lm (lb/lm)^(2t−1) on the second
      double from_a = 0;
      const int n = 20000;
      for (int i = 0; i < n; ++i) {
        const double s = (i + 0.5) / n * t;
        from_a += (s < 0.5 ? la * std::pow(lm / la, 2 * s) : lm * std::pow(lb / lm, 2 * s - 1)) * t / n;
      }
      EXPECT_NEAR(from_a, f * total, 2e-6 * total) << la << " " << lm << " " << lb << " f " << f;
    }
  }
  EXPECT_EQ(two_piece_split_parameter(1.0, 1.0, 1.0, 0.3), 0.3);
}

}  // namespace
}  // namespace aniso
