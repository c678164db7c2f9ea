#include "metric/hessian_metric.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "core/error.hpp"
#include "mesh/generate.hpp"
#include "metric/complexity.hpp"
#include "metric/recovery.hpp"
#include "metric_test_util.hpp"

namespace aniso {
namespace {

using testing::rel_diff;

// u = 1 + 2x − 3y + 0.5x² − 1.5xy + 2y²: H = [1 −1.5; −1.5 4] (eigenvalues 4.62, 0.38, PD).
double quad2(const double* p) {
  const double x = p[0], y = p[1];
  return 1 + 2 * x - 3 * y + 0.5 * x * x - 1.5 * x * y + 2 * y * y;
}
const Sym2 kQuad2Hessian{{1, -1.5, 4}};

// u = x² − 0.5xy + 1.5y² + 0.7xz − 2yz + 0.25z² − x: an indefinite H (eigenvalue signs + + −).
double quad3(const double* p) {
  const double x = p[0], y = p[1], z = p[2];
  return x * x - 0.5 * x * y + 1.5 * y * y + 0.7 * x * z - 2 * y * z + 0.25 * z * z - x;
}
const Sym3 kQuad3Hessian{{2, -0.5, 3, 0.7, -2, 0.5}};

std::vector<double> sample(const Mesh& m, double (*f)(const double*)) {
  std::vector<double> u(m.n_vertices());
  for (Index v = 0; v < m.n_vertices(); ++v) u[v] = f(m.point(v));
  return u;
}

template <int D>
std::vector<double> constant_field(Index n, const Sym<D>& m) {
  std::vector<double> f;
  for (Index v = 0; v < n; ++v) f.insert(f.end(), m.m.begin(), m.m.end());
  return f;
}

HessianMetricOptions max_norm_options(double eps) {
  HessianMetricOptions o;
  o.norm = HUGE_VAL;
  o.error = eps;
  o.hgrad = -1;
  o.clip.hmax = 1e3;
  return o;
}

TEST(HessianMetric, AbsKeepsAxes) {
  const Sym2 h{{1, 2, -3}};  // indefinite
  const SymEigen<2> e = sym_eigen(h);
  const SymEigen<2> a = sym_eigen(abs_sym(h));
  EXPECT_NEAR(a.values[0], std::min(std::fabs(e.values[0]), std::fabs(e.values[1])), 1e-12);
  EXPECT_NEAR(a.values[1], std::max(std::fabs(e.values[0]), std::fabs(e.values[1])), 1e-12);
  // The eigenvalues are −1 ± √8: the largest |λ| (3.83) is the smallest signed one.
  EXPECT_NEAR(std::fabs(dot(a.vectors[1], e.vectors[0])), 1.0, 1e-12);
}

TEST(HessianMetric, Constants) {
  EXPECT_DOUBLE_EQ(max_norm_constant(2), 2.0 / 9.0);
  EXPECT_DOUBLE_EQ(max_norm_constant(3), 9.0 / 32.0);
  // Circumradius² of the unit equilateral triangle and of the unit regular tetrahedron.
  EXPECT_DOUBLE_EQ(gradient_max_norm_constant(2), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(gradient_max_norm_constant(3), 3.0 / 8.0);
}

// Recovered Hessian of a quadratic → the max-norm metric c/ε|H| exactly, at every vertex.
TEST(HessianMetric, MaxNormExactOnQuadratic2D) {
  const Mesh m = square_grid(9, 7);
  const RecoveredDerivatives r = recover_derivatives(m, sample(m, quad2));
  const double eps = 1e-3;
  const HessianMetricResult res = hessian_metric_field(m, r.hessian, max_norm_options(eps));
  const Sym2 want = (2.0 / 9.0 / eps) * abs_sym(kQuad2Hessian);
  for (Index v = 0; v < m.n_vertices(); ++v) EXPECT_LT(rel_diff<2>(Sym2::load(&res.metric[3 * v]), want), 1e-8) << v;
  EXPECT_NEAR(res.complexity, std::sqrt(det(want)), 1e-6 * res.complexity);
  EXPECT_TRUE(res.unmet.empty());
}

TEST(HessianMetric, MaxNormExactOnQuadratic3D) {
  const Mesh m = cube_grid(4, 4, 4);
  const RecoveredDerivatives r = recover_derivatives(m, sample(m, quad3));
  const double eps = 1e-2;
  const HessianMetricResult res = hessian_metric_field(m, r.hessian, max_norm_options(eps));
  const Sym3 want = (9.0 / 32.0 / eps) * abs_sym(kQuad3Hessian);
  for (Index v = 0; v < m.n_vertices(); ++v) EXPECT_LT(rel_diff<3>(Sym3::load(&res.metric[6 * v]), want), 1e-7) << v;
}

// Where no bound is active the bounded optimum is the formula K det(T)^(−1/(2q+d)) T.
template <int D>
void expect_bounded_equals_formula(unsigned seed) {
  std::mt19937 rng(seed);
  for (double q : {0.5, 1.0, 2.0, 7.0}) {
    for (int trial = 0; trial < 50; ++trial) {
      const Sym<D> t = testing::random_spd<D>(rng, 1e-3, 1e3);
      const double log_k = std::uniform_real_distribution<double>(-3, 3)(rng);
      SymEigen<D> e = sym_eigen(t);
      e.values = bounded_lp_eigenvalues<D>(e.values, log_k, q, 1e-300, HUGE_VAL);
      EXPECT_LT(rel_diff<D>(sym_from_eigen(e), lp_metric<D>(t, q, std::exp(log_k))), 1e-10) << q;
    }
  }
}
TEST(HessianMetric, BoundedOptimumWithoutActiveBoundIsTheFormula) {
  expect_bounded_equals_formula<2>(5);
  expect_bounded_equals_formula<3>(6);
}

/// The pointwise objective (Σ λ_i/μ_i)^q + ν √Π μ_i that bounded_lp_eigenvalues minimises.
double pointwise_objective(const std::array<double, 2>& lambda, const std::array<double, 2>& mu, double q,
                           double log_k) {
  const double log_beta = (q - 1.0) * std::log(2.0) - (q + 1.0) * log_k;  // ν = 2q β
  const double s = lambda[0] / mu[0] + lambda[1] / mu[1];
  return std::pow(s, q) + 2.0 * q * std::exp(log_beta) * std::sqrt(mu[0] * mu[1]);
}

// With active bounds: no point of a fine grid of the box does better than the returned optimum.
TEST(HessianMetric, BoundedOptimumBeatsAGridSearch) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-4, 4);
  int active = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const std::array<double, 2> lambda = {trial % 5 == 0 ? 0.0 : std::exp(u(rng)), std::exp(u(rng) + 3)};
    const double q = trial % 3 == 0 ? 1.0 : (trial % 3 == 1 ? 2.0 : 4.0);
    const double lo = std::exp(u(rng) - 1), hi = lo * std::exp(3 + std::fabs(u(rng)));
    const double log_k = u(rng);
    const std::array<double, 2> mu = bounded_lp_eigenvalues<2>(lambda, log_k, q, lo, hi);
    ASSERT_TRUE(mu[0] >= lo && mu[0] <= hi && mu[1] >= lo && mu[1] <= hi);
    if (mu[0] == lo || mu[0] == hi || mu[1] == lo || mu[1] == hi) ++active;
    const double best = pointwise_objective(lambda, mu, q, log_k);
    const int n = 200;
    for (int i = 0; i <= n; ++i)
      for (int j = 0; j <= n; ++j) {
        const std::array<double, 2> g = {lo * std::pow(hi / lo, double(i) / n), lo * std::pow(hi / lo, double(j) / n)};
        ASSERT_GE(pointwise_objective(lambda, g, q, log_k), best * (1 - 1e-9))
            << "trial " << trial << " q " << q << " mu " << mu[0] << " " << mu[1] << " beaten by " << g[0] << " "
            << g[1];
      }
  }
  EXPECT_GT(active, 50);  // the test exercised the bounds
}

// A rank-one tensor (a 1D layer): the size along the layer is hmax and the size across follows the
// 1D L^q optimum, μ ∝ λ^(2q/(2q+1)) — finite, not divided by det T = 0.
TEST(HessianMetric, RankOneTensorGivesTheOneDimensionalOptimum) {
  for (double q : {1.0, 2.0, 5.0}) {
    const double lo = 1.0 / 0.25 / 0.25;
    const auto a = bounded_lp_eigenvalues<2>({0.0, 100.0}, 2.0, q, lo, HUGE_VAL);
    const auto b = bounded_lp_eigenvalues<2>({0.0, 400.0}, 2.0, q, lo, HUGE_VAL);
    EXPECT_EQ(a[0], lo);
    EXPECT_EQ(b[0], lo);
    EXPECT_NEAR(b[1] / a[1], std::pow(4.0, 2 * q / (2 * q + 1)), 1e-9 * b[1] / a[1]) << q;
  }
}

Mesh graded_layer_mesh() { return square_grid(24, 24); }

/// Hessians of u = tanh(20 (x − 0.5)) + 0.2 y² (a layer plus a mild curvature) at the vertices.
std::vector<double> layer_hessians(const Mesh& m) {
  std::vector<double> h;
  for (Index v = 0; v < m.n_vertices(); ++v) {
    const double t = std::tanh(20 * (m.point(v)[0] - 0.5));
    h.insert(h.end(), {400 * (-2 * t * (1 - t * t)), 0.0, 0.4});
  }
  return h;
}

// The scaled metric's complexity equals the target (N elements ↔ C = N √3/4), with bounds,
// aspect limit and gradation all active.
TEST(HessianMetric, TargetComplexityIsMetAfterGradation2D) {
  const Mesh m = graded_layer_mesh();
  const std::vector<double> h = layer_hessians(m);
  for (double p : {1.0, 2.0, HUGE_VAL}) {
    for (double n : {500.0, 4000.0, 20000.0}) {
      HessianMetricOptions o;
      o.norm = p;
      o.target_elements = n;
      o.clip.hmin = 1e-4;
      o.clip.hmax = 0.3;
      o.clip.max_aspect = 50;
      o.hgrad = 1.2;
      const HessianMetricResult r = hessian_metric_field(m, h, o);
      EXPECT_NEAR(r.expected_elements / n, 1.0, 2 * o.complexity_tolerance) << "p " << p << " N " << n;
      EXPECT_NEAR(metric_complexity(m, r.metric) * 4 / std::sqrt(3.0), r.expected_elements, 1e-9 * n);
      EXPECT_TRUE(r.unmet.empty()) << r.unmet;
      EXPECT_LE(r.rounds, o.max_rounds);
      for (double x : r.metric) ASSERT_TRUE(std::isfinite(x));
    }
  }
}

TEST(HessianMetric, TargetComplexityIsMet3D) {
  const Mesh m = cube_grid(6, 6, 6);
  std::vector<double> h;
  for (Index v = 0; v < m.n_vertices(); ++v) {
    const double t = std::tanh(10 * (m.point(v)[2] - 0.5));
    h.insert(h.end(), {0.5, 0.1, 0.3, 0.0, 0.0, 100 * (-2 * t * (1 - t * t))});
  }
  HessianMetricOptions o;
  o.target_elements = 30000;
  o.clip.hmax = 0.5;
  const HessianMetricResult r = hessian_metric_field(m, h, o);
  EXPECT_NEAR(r.expected_elements / o.target_elements, 1.0, 2 * o.complexity_tolerance);
  EXPECT_NEAR(expected_element_count(3, metric_complexity(m, r.metric)), r.expected_elements, 1e-6 * 30000);
}

// Without bounds, the scaled L^p metric is the closed formula with K = (C/∫det^(p/(2p+d)))^(2/d):
// for a constant T on the unit square ∫ = det^(p/(2p+d)).
TEST(HessianMetric, ScaledFormulaOnConstantTensor) {
  const Mesh m = square_grid(5, 5);
  const Sym2 t = abs_sym(kQuad2Hessian);
  const double n = 1000, p = 2, c = n * std::sqrt(3.0) / 4;
  const double k = std::pow(c / std::pow(det(t), p / (2 * p + 2)), 2.0 / 2);
  HessianMetricOptions o;
  o.target_elements = n;
  o.norm = p;
  o.hgrad = -1;
  o.clip.hmax = 1e3;
  o.complexity_tolerance = 1e-9;
  const HessianMetricResult r = hessian_metric_field(m, constant_field<2>(m.n_vertices(), kQuad2Hessian), o);
  EXPECT_LT(rel_diff<2>(Sym2::load(&r.metric[0]), lp_metric<2>(t, p, k)), 1e-7);
  EXPECT_NEAR(r.expected_elements, n, 1e-6 * n);
}

// As p grows the normalised L^p metric tends to the normalised max-norm metric K|H|.
TEST(HessianMetric, LargePTendsToMaxNormShape) {
  const Mesh m = graded_layer_mesh();
  std::vector<double> h = layer_hessians(m);
  for (std::size_t k = 1; k < h.size(); k += 3) h[k] = 3.0;  // full rank everywhere
  auto field = [&](double p) {
    HessianMetricOptions o;
    o.norm = p;
    o.target_elements = 3000;
    o.hgrad = -1;
    o.clip.hmax = 1e3;
    o.complexity_tolerance = 1e-6;
    return hessian_metric_field(m, h, o).metric;
  };
  const std::vector<double> inf = field(HUGE_VAL);
  double previous = HUGE_VAL;
  for (double p : {1.0, 4.0, 32.0, 1024.0}) {
    const std::vector<double> f = field(p);
    double worst = 0;
    for (Index v = 0; v < m.n_vertices(); ++v)
      worst = std::max(worst, rel_diff<2>(Sym2::load(&f[3 * v]), Sym2::load(&inf[3 * v])));
    EXPECT_LT(worst, previous) << p;
    previous = worst;
  }
  EXPECT_LT(previous, 0.01);
}

// The gradient metric keeps |H|'s shape (aspect √(λ₂/λ₁), as the value metric: the H² shape's
// aspect λ₂/λ₁ aliases, see the header) and is scaled by tr|H|/d: c₁/(d ε²) tr|H| |H|, exact for
// an isotropic H (c₁ the squared circumradius).
TEST(HessianMetric, GradientMetricKeepsTheValueShape) {
  const Mesh m = square_grid(4, 4);
  const std::vector<double> h = constant_field<2>(m.n_vertices(), Sym2{{1.0, 0.0, 100.0}});
  HessianMetricOptions o = max_norm_options(1e-2);
  const Sym2 value = Sym2::load(&hessian_metric_field(m, h, o).metric[0]);
  o.quantity = ErrorQuantity::kGradient;
  const Sym2 grad = Sym2::load(&hessian_metric_field(m, h, o).metric[0]);
  EXPECT_NEAR(std::sqrt(value(1, 1) / value(0, 0)), 10.0, 1e-9);
  EXPECT_NEAR(std::sqrt(grad(1, 1) / grad(0, 0)), 10.0, 1e-9);
  EXPECT_NEAR(grad(1, 1), (1.0 / 3.0) / (1e-2 * 1e-2) * (101.0 / 2.0) * 100.0, 1e-6);
  const Sym2 iso = Sym2::load(&hessian_metric_field(m, constant_field<2>(m.n_vertices(), Sym2{{-7.0, 0.0, -7.0}}), o).metric[0]);
  EXPECT_NEAR(iso(0, 0), (1.0 / 3.0) / (1e-2 * 1e-2) * 49.0, 1e-6);  // c₁ λ²/ε²
  EXPECT_NEAR(iso(0, 0), iso(1, 1), 1e-9);
}

// L^q with a target: the gradient problem is the value one with the weight w = (tr|H|/d)^q,
// q = p/2. Checked on the closed form of the free optimum, μ = K w^(2/(2q+d)) det(T)^(−1/(2q+d)) T,
// at two vertices whose T differ by a factor s: μ(sT)/μ(T) = s^(1 − 2/(2q+d)) for the value,
// times s^(2q/(2q+d)) for the gradient's weight.
TEST(HessianMetric, GradientLpScalesWithTheWeight) {
  const Mesh m = square_grid(8, 8);
  std::vector<double> h = constant_field<2>(m.n_vertices(), Sym2{{4.0, 0.0, 1.0}});
  const double s = 16.0;
  for (int k = 0; k < 3; ++k) h[3 * 5 + k] *= s;  // vertex 5: s T
  for (ErrorQuantity quantity : {ErrorQuantity::kValue, ErrorQuantity::kGradient}) {
    HessianMetricOptions o;
    o.quantity = quantity;
    o.norm = 2;
    o.target_elements = 2000;
    o.hgrad = -1;
    o.clip.hmax = 1e3;
    const std::vector<double> mt = hessian_metric_field(m, h, o).metric;
    const double q = quantity == ErrorQuantity::kValue ? 2.0 : 1.0;
    const double expect = std::pow(s, 1.0 - 2.0 / (2 * q + 2) + (quantity == ErrorQuantity::kGradient ? 2 * q / (2 * q + 2) : 0.0));
    EXPECT_NEAR(mt[3 * 5] / mt[0], expect, 1e-6 * expect) << (quantity == ErrorQuantity::kValue ? "value" : "gradient");
    EXPECT_NEAR(mt[3 * 5 + 2] / mt[3 * 5], 0.25, 1e-9);  // the shape of T, aspect √(4/1)
  }
}

TEST(HessianMetric, IsotropicUsesLargestEigenvalue) {
  const Mesh m = square_grid(4, 4);
  HessianMetricOptions o = max_norm_options(1e-2);
  o.isotropic = true;
  const Sym2 r = Sym2::load(&hessian_metric_field(m, constant_field<2>(m.n_vertices(), kQuad2Hessian), o).metric[0]);
  const double lmax = sym_eigen(abs_sym(kQuad2Hessian)).values[1];
  EXPECT_NEAR(r(0, 0), 2.0 / 9.0 / 1e-2 * lmax, 1e-9);
  EXPECT_NEAR(r(1, 1), r(0, 0), 1e-9);
  EXPECT_NEAR(r(0, 1), 0.0, 1e-9);
}

// A Hessian that vanishes everywhere gives the hmax metric, finite, whatever the target.
TEST(HessianMetric, ZeroHessianGivesHmaxMetric) {
  const Mesh m = square_grid(6, 6);
  const std::vector<double> zero(3 * m.n_vertices(), 0.0);
  for (bool target : {false, true}) {
    HessianMetricOptions o;
    if (target) o.target_elements = 5000;
    else o = max_norm_options(1e-3);
    o.clip.hmax = 0.2;
    const HessianMetricResult r = hessian_metric_field(m, zero, o);
    EXPECT_TRUE(r.zero_tensor);
    for (Index v = 0; v < m.n_vertices(); ++v) {
      EXPECT_DOUBLE_EQ(r.metric[3 * v], 25.0);
      EXPECT_DOUBLE_EQ(r.metric[3 * v + 1], 0.0);
      EXPECT_DOUBLE_EQ(r.metric[3 * v + 2], 25.0);
    }
    EXPECT_EQ(r.unmet.empty(), !target);
  }
  // No hmax: the bounding-box extent.
  HessianMetricOptions o;
  o.target_elements = 100;
  const HessianMetricResult r = hessian_metric_field(square_grid(3, 3, 0, 0, 2, 1), std::vector<double>(48, 0.0), o);
  EXPECT_DOUBLE_EQ(r.hmax, 2.0);
  EXPECT_DOUBLE_EQ(r.metric[0], 0.25);
}

TEST(HessianMetric, BadInput) {
  const Mesh m = square_grid(3, 3);
  const std::vector<double> h = constant_field<2>(m.n_vertices(), kQuad2Hessian);
  auto run = [&](auto edit) {
    HessianMetricOptions o;
    o.target_elements = 100;
    edit(o);
    return hessian_metric_field(m, h, o);
  };
  EXPECT_THROW(run([](auto& o) { o.target_elements = 0; }), InputError);
  EXPECT_THROW(run([](auto& o) { o.target_elements = -5; }), InputError);
  EXPECT_THROW(run([](auto& o) { o.norm = 0; }), InputError);
  EXPECT_THROW(run([](auto& o) { o.norm = -2; }), InputError);
  EXPECT_THROW(run([](auto& o) { o.norm = NAN; }), InputError);
  EXPECT_THROW(run([](auto& o) { o.error = 1e-3; }), InputError);  // both N and ε
  EXPECT_THROW(run([](auto& o) {
                 o.target_elements = 0;
                 o.error = 1e-3;  // ε with p = 2
               }),
               InputError);
  EXPECT_THROW(run([](auto& o) { o.clip.hmin = 2, o.clip.hmax = 1; }), InputError);
  EXPECT_THROW(run([](auto& o) { o.hgrad = 0.5; }), InputError);
  std::vector<double> bad = h;
  bad[7] = NAN;
  HessianMetricOptions o;
  o.target_elements = 100;
  try {
    hessian_metric_field(m, bad, o);
    ADD_FAILURE() << "NaN Hessian accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("vertex 3"), std::string::npos) << e.what();
  }
  EXPECT_THROW(hessian_metric_field(m, std::vector<double>(5, 1.0), o), InputError);
}

}  // namespace
}  // namespace aniso
