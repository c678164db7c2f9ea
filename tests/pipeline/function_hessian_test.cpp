#include "pipeline/function_hessian.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/error.hpp"
#include "mesh/generate.hpp"
#include "mesh/generate_surface.hpp"
#include "metric/eigen.hpp"

namespace aniso {
namespace {

// The fit recovers the Hessian of a quadratic exactly from its interpolation errors, on any triangle.
TEST(FitElementHessian, ExactOnQuadratics) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  const std::vector<double> bary = barycentric_lattice(6, true);
  for (int trial = 0; trial < 100; ++trial) {
    const double scale = std::pow(10.0, -4 + trial % 5);  // element sizes 1e-4 .. 1
    double p[3][2];
    for (auto& q : p) q[0] = scale * u(rng), q[1] = scale * 0.01 * u(rng);  // thin triangles too
    if (std::fabs((p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) - (p[1][1] - p[0][1]) * (p[2][0] - p[0][0])) <
        1e-6 * scale * scale * 0.01)
      continue;
    const Sym2 h{{u(rng) * 1e3, u(rng) * 1e3, u(rng) * 1e3}};
    auto f = [&](double x, double y) { return 0.5 * (h.m[0] * x * x + 2 * h.m[1] * x * y + h.m[2] * y * y) + 3 * x - y; };
    std::vector<double> e;
    for (std::size_t q = 0; q < bary.size(); q += 3) {
      const double* l = &bary[q];
      const double x = l[0] * p[0][0] + l[1] * p[1][0] + l[2] * p[2][0];
      const double y = l[0] * p[0][1] + l[1] * p[1][1] + l[2] * p[2][1];
      e.push_back(f(x, y) - (l[0] * f(p[0][0], p[0][1]) + l[1] * f(p[1][0], p[1][1]) + l[2] * f(p[2][0], p[2][1])));
    }
    const Sym2 fit = fit_element_hessian(p[0], p[1], p[2], bary, e);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(fit.m[k], h.m[k], 1e-6 * 1e3) << trial << " " << k;
  }
}

PlanarFunction expression_function(const Expression& e) { return PlanarFunction::from_expression(e); }

// A quadratic is explained by its vertex Hessians: nothing is flagged and the tensors are |H|.
TEST(FunctionHessians, QuadraticIsNeverFlagged) {
  const Expression e = Expression::parse("1 + x - 2*y + 3*x^2 - x*y + 0.5*y^2");
  const Mesh m = square_grid(12, 9);
  for (HessianSource s : {HessianSource::kRecovered, HessianSource::kExact}) {
    FunctionHessianOptions o;
    o.source = s;
    const FunctionHessian fh = function_hessians(m, expression_function(e), &e, o);
    EXPECT_EQ(fh.n_flagged, 0);
    const SymEigen<2> want = sym_eigen(Sym2{{6, -1, 1}});
    for (Index v = 0; v < m.n_vertices(); ++v) {
      const SymEigen<2> got = sym_eigen(Sym2::load(&fh.hessians[3 * v]));
      EXPECT_NEAR(got.values[0], std::fabs(want.values[0]), 1e-6);
      EXPECT_NEAR(got.values[1], std::fabs(want.values[1]), 1e-6);
    }
  }
}

/// λmax of the tensor at the vertex nearest to (x, y).
double lambda_max_near(const Mesh& m, const FunctionHessian& fh, double x, double y) {
  Index best = 0;
  double d = HUGE_VAL;
  for (Index v = 0; v < m.n_vertices(); ++v) {
    const double dv = std::hypot(m.point(v)[0] - x, m.point(v)[1] - y);
    if (dv < d) d = dv, best = v;
  }
  return sym_eigen(Sym2::load(&fh.hessians[3 * best])).values[1];
}

// The 20×20 start of f2 hides the layer at x = 0: |f''| peaks (2771) at x ≈ 0.011, between the
// grid lines x = 0 and 0.05. Vertex recovery sees a fraction of it; the element check flags the
// column and raises the tensors on both lines to the scale of the true curvature.
TEST(FunctionHessians, FindsTheLayerBetweenGridLines) {
  const Expression e = Expression::parse("tanh(60*x) - tanh(60*(x-y)-30)");
  const Mesh m = square_grid(20, 20);
  FunctionHessianOptions off;
  off.check_elements = false;
  const FunctionHessian plain = function_hessians(m, expression_function(e), &e, off);
  const FunctionHessian checked = function_hessians(m, expression_function(e), &e);
  EXPECT_GT(checked.n_flagged, 0);
  for (double y : {0.1, 0.5, 0.9}) {
    const double before0 = lambda_max_near(m, plain, 0, y), after0 = lambda_max_near(m, checked, 0, y);
    const double after1 = lambda_max_near(m, checked, 0.05, y);
    EXPECT_LT(before0, 800) << y;
    EXPECT_GT(after0, 1000) << y;
    EXPECT_GT(after1, 1000) << y;
    EXPECT_LT(after0, 2771 * 1.2) << y;  // not above the true peak
  }
  // The exact vertex Hessians are 0 and −71 there; the check finds the peak from the samples.
  FunctionHessianOptions exact;
  exact.source = HessianSource::kExact;
  exact.check_elements = false;
  EXPECT_LT(lambda_max_near(m, function_hessians(m, expression_function(e), &e, exact), 0, 0.5), 100);
  exact.check_elements = true;
  EXPECT_GT(lambda_max_near(m, function_hessians(m, expression_function(e), &e, exact), 0, 0.5), 2000);
}

TEST(FunctionHessians, BadInput) {
  const Expression e = Expression::parse("1/(x - 0.5)");
  const Mesh m = square_grid(4, 4);  // vertices on x = 0.5
  EXPECT_THROW(function_hessians(m, expression_function(e), &e), InputError);
  FunctionHessianOptions o;
  o.flag_ratio = 0.5;
  const Expression ok = Expression::parse("x*y");
  EXPECT_THROW(function_hessians(m, expression_function(ok), &ok, o), InputError);
  EXPECT_THROW(function_hessians(sphere_surface(1.0, 2), expression_function(ok), &ok), InputError);  // a surface
}

}  // namespace
}  // namespace aniso
