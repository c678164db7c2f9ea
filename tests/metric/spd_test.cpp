#include "metric/spd.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "core/error.hpp"
#include "metric/ellipse.hpp"
#include "metric_test_util.hpp"

namespace aniso {
namespace {

using testing::compose;
using testing::frob;
using testing::random_rotation;
using testing::random_spd;
using testing::rel_diff;

template <int D>
Sym<D> times(const Sym<D>& a, const Sym<D>& b) {
  // Symmetric part of a·b (a·b is symmetric when a and b commute, as functions of one M do).
  const auto p = testing::product<D>(a, b);
  Sym<D> r;
  for (int i = 0; i < D; ++i)
    for (int j = 0; j <= i; ++j) r(i, j) = 0.5 * (p[i][j] + p[j][i]);
  return r;
}

// Eigenvalues in [1e-3, 1e3]: condition κ ≤ 1e6, so anything that undoes a power other than
// the square root is expected to lose about ε·κ ≈ 2e-10 (bounds below allow a factor 5).
template <int D>
void round_trips(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(std::log(1e-3), std::log(1e3));
  for (int trial = 0; trial < 500; ++trial) {
    std::array<double, D> values;
    for (double& x : values) x = std::exp(u(rng));
    const Sym<D> m = compose<D>(values, random_rotation<D>(rng));
    EXPECT_LT(rel_diff(sym_exp(sym_log(m)), m), 1e-12);
    const Sym<D> s = sym_sqrt(m);
    EXPECT_LT(rel_diff(times(s, s), m), 1e-13);
    const Sym<D> is = sym_inv_sqrt(m);
    EXPECT_LT(rel_diff(times(times(is, m), is), Sym<D>::identity()), 1e-9);
    EXPECT_LT(rel_diff(sym_pow(m, 0.5), s), 1e-14);
    EXPECT_LT(rel_diff(sym_pow(m, -0.5), is), 1e-14);
    EXPECT_LT(rel_diff(sym_pow(m, 1.0), m), 1e-14);
    EXPECT_LT(rel_diff(times(sym_pow(m, 0.3), sym_pow(m, 0.7)), m), 1e-13);
    const Sym<D> inv = sym_inverse(m);
    EXPECT_LT(rel_diff(times(inv, m), Sym<D>::identity()), 1e-9);
    EXPECT_LT(rel_diff(inv, sym_pow(m, -1.0)), 1e-9);
    double tr = 0, log_det = 0;
    for (int i = 0; i < D; ++i) tr += sym_log(m)(i, i);
    for (double x : values) log_det += std::log(x);
    // λmin = 1e-3 carries ε·λmax = 2e-13 from the rounded entries: 2e-10 on its log.
    EXPECT_NEAR(tr, log_det, 1e-9);  // tr log M = log det M
  }
}
TEST(Spd2, RoundTrips) { round_trips<2>(21); }
TEST(Spd3, RoundTrips) { round_trips<3>(22); }

TEST(Spd, DiagonalAndIsotropicValuesAreExactEnough) {
  const Sym2 m{{4.0, 0.0, 9.0}};
  const Sym2 s = sym_sqrt(m);
  EXPECT_DOUBLE_EQ(s.m[0], 2.0);
  EXPECT_EQ(s.m[1], 0.0);
  EXPECT_DOUBLE_EQ(s.m[2], 3.0);
  const Sym3 l = sym_log(Sym3::identity(std::exp(2.0)));
  EXPECT_DOUBLE_EQ(l(0, 0), 2.0);
  EXPECT_DOUBLE_EQ(l(2, 2), 2.0);
  EXPECT_EQ(l(0, 1), 0.0);
  const Sym3 z = sym_exp(Sym3{});
  EXPECT_LT(rel_diff(z, Sym3::identity()), 1e-16);
  const Sym2 inv = sym_inverse(Sym2{{2.0, 1.0, 2.0}});
  EXPECT_DOUBLE_EQ(inv.m[0], 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(inv.m[1], -1.0 / 3.0);
  EXPECT_DOUBLE_EQ(inv.m[2], 2.0 / 3.0);
}

TEST(Spd, SymExpOfIndefiniteIsSpd) {
  const Sym2 e = sym_exp(Sym2{{-5.0, 2.0, 3.0}});  // eigenvalues ≈ -5.5, 3.5
  EXPECT_TRUE(is_spd(e));
}

// Regression: core det(Sym3) by cofactors was 0.9% off on such metrics; spd_det stays at the
// ε·κ floor that the rounding of the entries sets.
TEST(SpdDet, AccurateForHighlyAnisotropicMetrics) {
  std::mt19937 rng(24);
  std::uniform_real_distribution<double> u(0.0, std::log(1e8));
  double worst3 = 0, worst2 = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    std::array<double, 3> v;
    for (double& x : v) x = std::exp(u(rng));
    const double exact3 = v[0] * v[1] * v[2];
    worst3 = std::max(worst3, std::fabs(spd_det(compose<3>(v, random_rotation<3>(rng))) - exact3) / exact3);
    const double exact2 = v[0] * v[1];
    worst2 = std::max(worst2, std::fabs(spd_det(compose<2>({v[0], v[1]}, random_rotation<2>(rng))) - exact2) / exact2);
  }
  EXPECT_LT(worst3, 5e-8);
  EXPECT_LT(worst2, 5e-8);
  EXPECT_DOUBLE_EQ(spd_det(Sym3::identity(2.0)), 8.0);
  EXPECT_DOUBLE_EQ(spd_det(Sym3{{4.0, 2.0, 2.0, 0.0, 0.0, 1.0}}), 4.0);  // [4 2 0; 2 2 0; 0 0 1]
}

TEST(IsSpd, AcceptsAndRejects) {
  EXPECT_TRUE(is_spd(Sym2{{1.0, 0.0, 1e-30}}));
  EXPECT_FALSE(is_spd(Sym2{{1.0, 0.0, 0.0}}));
  EXPECT_FALSE(is_spd(Sym2{{1.0, 2.0, 1.0}}));  // positive diagonal, indefinite
  EXPECT_FALSE(is_spd(Sym2{{-1.0, 0.0, -1.0}}));
  EXPECT_FALSE(is_spd(Sym2{{std::numeric_limits<double>::quiet_NaN(), 0.0, 1.0}}));
  EXPECT_FALSE(is_spd(Sym2{{std::numeric_limits<double>::infinity(), 0.0, 1.0}}));
  EXPECT_TRUE(is_spd(Sym3::identity()));
  Sym3 m = Sym3::identity();
  m(0, 2) = 1.5;  // eigenvalues 1 ± 1.5
  EXPECT_FALSE(is_spd(m));
  std::mt19937 rng(23);
  for (int trial = 0; trial < 200; ++trial) {
    EXPECT_TRUE(is_spd(random_spd<3>(rng, 1e-8, 1e8)));
    EXPECT_FALSE(is_spd(compose<3>({-1e-3, 1.0, 2.0}, random_rotation<3>(rng))));
  }
}

std::string message_of(int dim, const std::vector<double>& m) {
  try {
    validate_metric_field(dim, m, "in.sol");
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "in.sol");
    EXPECT_EQ(e.line(), 0);
    return e.what();
  }
  return "";
}

TEST(MetricLogRatio, SizesAndTurns) {
  const Sym2 a = metric_from_ellipse(0.1, 0.001, 0.3);
  EXPECT_NEAR(metric_log_ratio(a, a), 0, 1e-9);
  // every size halved: eigenvalues ×4
  EXPECT_NEAR(metric_log_ratio(a, 4.0 * a), std::log(4.0), 1e-9);
  EXPECT_NEAR(metric_log_ratio(4.0 * a, a), std::log(4.0), 1e-9);
  // aspect 100 turned by 90°: the long size becomes the short one, λ ratio 100² both ways
  const Sym2 b = metric_from_ellipse(0.1, 0.001, 0.3 + M_PI / 2);
  EXPECT_NEAR(metric_log_ratio(a, b), std::log(1e4), 1e-6);
  // symmetric, and blind to a common rotation
  const Sym2 c = metric_from_ellipse(0.05, 0.002, 0.5), ar = metric_from_ellipse(0.1, 0.001, 1.3),
             cr = metric_from_ellipse(0.05, 0.002, 1.5);
  EXPECT_NEAR(metric_log_ratio(a, c), metric_log_ratio(c, a), 1e-9);
  EXPECT_NEAR(metric_log_ratio(a, c), metric_log_ratio(ar, cr), 1e-6);
  // 3D: one size of three changed by 10
  const Sym3 d{{1, 0, 1, 0, 0, 1}}, e{{1, 0, 100, 0, 0, 1}};
  EXPECT_NEAR(metric_log_ratio(d, e), std::log(100.0), 1e-9);
}

TEST(ValidateMetricField, AcceptsGoodField) {
  EXPECT_EQ(message_of(2, {1, 0, 1, 2, 0.5, 3}), "");
  EXPECT_EQ(message_of(3, {1, 0, 1, 0, 0, 1}), "");
  EXPECT_EQ(message_of(2, {}), "");
}

TEST(ValidateMetricField, NamesTheFirstBadVertexOneBased) {
  std::vector<double> m;
  for (int v = 0; v < 20; ++v) m.insert(m.end(), {1.0, 0.0, 1.0});
  m[3 * 16 + 2] = -2.0;  // vertex 17
  m[3 * 18 + 1] = 5.0;   // vertex 19, also bad
  EXPECT_EQ(message_of(2, m), "in.sol: vertex 17: metric is not positive definite (eigenvalues -2, 1)");
  m[3 * 4] = std::numeric_limits<double>::quiet_NaN();  // vertex 5
  EXPECT_EQ(message_of(2, m), "in.sol: vertex 5: metric is not finite");
  EXPECT_EQ(message_of(3, {1, 0, 1, 0, 0, 0}),
            "in.sol: vertex 1: metric is not positive definite (eigenvalues 0, 1, 1)");
}

TEST(ValidateMetricField, RejectsWrongSize) {
  EXPECT_EQ(message_of(3, {1, 0, 1, 0}),
            "in.sol: metric field has 4 values, not a multiple of 6 (a 3D symmetric tensor per vertex)");
}

}  // namespace
}  // namespace aniso
