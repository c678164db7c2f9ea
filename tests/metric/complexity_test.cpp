#include "metric/complexity.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "mesh/generate.hpp"
#include "metric/ellipse.hpp"
#include "metric_test_util.hpp"

namespace aniso {
namespace {

template <int D>
std::vector<double> constant_field(Index n, const Sym<D>& m) {
  std::vector<double> f;
  for (Index v = 0; v < n; ++v) f.insert(f.end(), m.m.begin(), m.m.end());
  return f;
}

TEST(MedianEdgeLogRatio, ZeroOnAConstantFieldLnFourWhereNeighboursDifferByFour) {
  const Mesh m = square_grid(1, 1);  // 4 vertices, 4 sides and 1 diagonal
  ASSERT_EQ(m.n_vertices(), 4);
  std::vector<double> metric;
  for (Index v = 0; v < 4; ++v) {
    const Sym2 g = metric_from_ellipse(0.1, 0.01, 0.4);
    metric.insert(metric.end(), g.m.begin(), g.m.end());
  }
  EXPECT_NEAR(median_edge_log_ratio(m, metric), 0, 1e-9);
  // the metric ×4 at the vertices with x + y odd: the 4 sides join the two kinds, the diagonal
  // does not (it joins two of a kind), so the median of {0, ln 4 ×4} is ln 4
  for (Index v = 0; v < 4; ++v)
    if (static_cast<int>(std::lround(m.point(v)[0] + m.point(v)[1])) % 2 == 1)
      for (int k = 0; k < 3; ++k) metric[3 * v + k] *= 4;
  EXPECT_NEAR(median_edge_log_ratio(m, metric), std::log(4.0), 1e-9);
}

TEST(Complexity, UnitElementsPerComplexity) {
  EXPECT_DOUBLE_EQ(unit_elements_per_complexity(2), 1.0 / (std::sqrt(3.0) / 4.0));
  EXPECT_DOUBLE_EQ(unit_elements_per_complexity(3), 1.0 / (std::sqrt(2.0) / 12.0));
  EXPECT_DOUBLE_EQ(expected_element_count(2, 3.0), 3.0 * 4.0 / std::sqrt(3.0));
}

TEST(Complexity, ConstantMetricIsSqrtDetTimesVolume) {
  const Mesh sq = square_grid(7, 5, 0.0, 0.0, 2.0, 3.0);
  const Sym2 m2 = metric_from_ellipse(0.1, 0.01, 0.4);
  EXPECT_NEAR(metric_complexity(sq, constant_field(sq.n_vertices(), m2)), 6.0 / (0.1 * 0.01), 1e-9);
  const double lo[3] = {0, 0, 0}, hi[3] = {1, 2, 0.5};
  const Mesh cube = cube_grid(3, 4, 2, lo, hi);
  std::mt19937 rng(91);
  const Sym3 m3 = metric_from_ellipsoid({0.5, 0.1, 0.2}, testing::random_rotation<3>(rng));
  EXPECT_NEAR(metric_complexity(cube, constant_field(cube.n_vertices(), m3)), 1.0 / (0.5 * 0.1 * 0.2), 1e-9);
}

TEST(Complexity, IsotropicCountMatchesEquilateralTiling) {
  // Size h over the unit square: N = 1 / (√3/4 h²) equilateral triangles.
  const Mesh sq = square_grid(4, 4);
  const double h = 0.01;
  const double c = metric_complexity(sq, constant_field(sq.n_vertices(), isotropic_metric<2>(h)));
  EXPECT_NEAR(expected_element_count(2, c), 1.0 / (std::sqrt(3.0) / 4.0 * h * h), 1e-6);
}

// Density exp(2αx) (sizes e^(-αx), isotropic): C = (e^(2α) − 1)/(2α) on the unit square.
// The interpolated density is exactly exp(linear) per cell, so only the quadrature errs.
double exponential_case_error(int n, double alpha) {
  const Mesh sq = square_grid(n, n);
  std::vector<double> f;
  for (Index v = 0; v < sq.n_vertices(); ++v) {
    const Sym2 m = Sym2::identity(std::exp(2.0 * alpha * sq.point(v)[0]));
    f.insert(f.end(), m.m.begin(), m.m.end());
  }
  const double exact = (std::exp(2.0 * alpha) - 1.0) / (2.0 * alpha);
  return std::fabs(metric_complexity(sq, f) - exact) / exact;
}

TEST(Complexity, ExponentialDensityConverges) {
  const double e10 = exponential_case_error(10, 1.5), e20 = exponential_case_error(20, 1.5);
  EXPECT_LT(e10, 1e-3);
  EXPECT_GT(e10 / e20, 7.0);  // third order per cell ⇒ ~8× per halving
  // A density ratio e^3 across one cell is still within a few percent.
  EXPECT_LT(exponential_case_error(1, 1.5), 0.05);
}

TEST(Complexity, AffineInvariance) {
  // x → A x with M → A⁻ᵀ M A⁻¹ leaves C unchanged (det M scales by det A⁻², volumes by det A).
  std::mt19937 rng(92);
  const Mesh cube = cube_grid(2, 2, 2);
  std::vector<double> f;
  for (Index v = 0; v < cube.n_vertices(); ++v) {
    const Sym3 m = testing::random_spd<3>(rng, 1.0, 100.0);
    f.insert(f.end(), m.m.begin(), m.m.end());
  }
  const double c = metric_complexity(cube, f);
  const double s[3] = {2.0, 0.5, 3.0};  // A = diag(s)
  Mesh moved = cube;
  std::vector<double> g = f;
  for (Index v = 0; v < cube.n_vertices(); ++v) {
    for (int i = 0; i < 3; ++i) moved.point(v)[i] *= s[i];
    Sym3 m = Sym3::load(&f[6 * v]);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j <= i; ++j) m(i, j) /= s[i] * s[j];
    m.store(&g[6 * v]);
  }
  EXPECT_NEAR(metric_complexity(moved, g), c, 1e-12 * c);
}

TEST(Complexity, DeadCellsAreSkipped) {
  Mesh sq = square_grid(1, 1);
  const std::vector<double> f = constant_field(sq.n_vertices(), Sym2::identity());
  sq.triangles[0] = kNone;
  EXPECT_NEAR(metric_complexity(2, sq.xyz, sq.triangles, f), 0.5, 1e-15);
}

TEST(ScaleToElements, HitsTheTarget) {
  const Mesh sq = square_grid(6, 6);
  std::mt19937 rng(93);
  std::vector<double> f;
  for (Index v = 0; v < sq.n_vertices(); ++v) {
    const Sym2 m = testing::random_spd<2>(rng, 1.0, 1e4);
    f.insert(f.end(), m.m.begin(), m.m.end());
  }
  const double c = metric_complexity(sq, f);
  scale_to_elements(f, 2, c, 5000.0);
  EXPECT_NEAR(expected_element_count(2, metric_complexity(sq, f)), 5000.0, 1e-9);

  const Mesh cube = cube_grid(2, 2, 2);
  std::vector<double> g = constant_field(cube.n_vertices(), isotropic_metric<3>(0.2));
  const double c3 = metric_complexity(cube, g);
  scale_to_elements(g, 3, c3, 1e5);
  EXPECT_NEAR(expected_element_count(3, metric_complexity(cube, g)), 1e5, 1e-6);
  EXPECT_NEAR(complexity_scale_factor(3, c3, 8.0 * expected_element_count(3, c3)), 4.0, 1e-14);
}

}  // namespace
}  // namespace aniso
