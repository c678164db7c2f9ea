#include "pipeline/interpolation_error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/error.hpp"
#include "mesh/generate.hpp"
#include "mesh/generate_surface.hpp"

namespace aniso {
namespace {

PlanarFunction x_squared(bool with_gradient) {
  PlanarFunction f;
  f.value = [](const double* p) { return p[0] * p[0]; };
  if (with_gradient)
    f.gradient = [](const double* p, double* g) {
      g[0] = 2 * p[0];
      g[1] = 0;
    };
  f.description = "x^2";
  return f;
}

TEST(BarycentricLattice, CountsAndSums) {
  for (int m : {1, 2, 6, 8}) {
    const std::vector<double> all = barycentric_lattice(m);
    const std::vector<double> inner = barycentric_lattice(m, true);
    EXPECT_EQ(all.size() / 3, static_cast<std::size_t>((m + 1) * (m + 2) / 2));
    EXPECT_EQ(inner.size() / 3, all.size() / 3 - 3);
    for (std::size_t q = 0; q < all.size(); q += 3) EXPECT_NEAR(all[q] + all[q + 1] + all[q + 2], 1.0, 1e-15);
  }
}

// On the n×n grid (either diagonal), Πx² = h x on each column, so e = x(x − h):
// max h²/4 (mid-edge), ‖e‖²_L2 = n · h⁵/30 = h⁴/30, ‖∇e‖²_L2 = n · h³/3 = h²/3.
TEST(InterpolationError, ExactOnXSquared) {
  for (int n : {4, 10, 25}) {
    const Mesh m = square_grid(n, n);
    const double h = 1.0 / n;
    const InterpolationError r = interpolation_error(m, x_squared(true));
    EXPECT_NEAR(r.max, h * h / 4, 1e-14) << n;
    EXPECT_NEAR(r.l2, h * h / std::sqrt(30.0), 1e-12) << n;
    EXPECT_NEAR(r.h1_semi, h / std::sqrt(3.0), 1e-12) << n;
    EXPECT_GT(r.samples, 40L * m.n_triangles());
  }
}

TEST(InterpolationError, NoGradientGivesNanH1) {
  const InterpolationError r = interpolation_error(square_grid(5, 5), x_squared(false));
  EXPECT_TRUE(std::isnan(r.h1_semi));
  EXPECT_NEAR(r.l2, 0.04 / std::sqrt(30.0), 1e-12);
}

// The refined re-sampling finds the sup of a bump that a coarse lattice straddles: for
// f = exp(−((x − c)/w)²) with the peak off every lattice point, the max is at least the
// order-8 lattice max and within 2% of the sup |f − Πf| computed on a 400-lattice.
TEST(InterpolationError, RefinementApproachesTheSupremum) {
  const Mesh m = square_grid(6, 6);
  PlanarFunction f;
  f.value = [](const double* p) { return std::exp(-std::pow((p[0] - 0.4371) / 0.012, 2) - std::pow((p[1] - 0.5123) / 0.02, 2)); };
  f.description = "bump";
  InterpolationErrorOptions coarse;
  coarse.refine_worst = 0;
  coarse.norms = false;
  InterpolationErrorOptions fine = coarse;
  fine.refine_worst = 8;
  InterpolationErrorOptions reference = coarse;
  reference.lattice_order = 400;
  const double a = interpolation_error(m, f, coarse).max, b = interpolation_error(m, f, fine).max;
  const double sup = interpolation_error(m, f, reference).max;
  EXPECT_GE(b, a);
  EXPECT_LT(a, 0.9 * sup);  // the coarse lattice alone misses the peak
  EXPECT_NEAR(b, sup, 0.02 * sup);
}

// Random triangles: the L2 of a quadratic's error is integrated exactly (degree 4 ≤ 8).
TEST(InterpolationError, L2ExactForQuadraticsOnPerturbedMesh) {
  Mesh m = square_grid(7, 7);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.03, 0.03);
  for (Index v = 0; v < m.n_vertices(); ++v)
    for (int a = 0; a < 2; ++a)
      if (m.point(v)[a] > 0 && m.point(v)[a] < 1) m.point(v)[a] += u(rng);
  PlanarFunction f;
  f.value = [](const double* p) { return 3 * p[0] * p[0] - p[0] * p[1] + 2 * p[1] * p[1]; };
  f.description = "q";
  InterpolationErrorOptions o1, o2;
  o1.subdivisions = 1;
  o2.subdivisions = 3;
  EXPECT_NEAR(interpolation_error(m, f, o1).l2, interpolation_error(m, f, o2).l2, 1e-14);
}

TEST(InterpolationError, BadInput) {
  PlanarFunction f;
  f.value = [](const double* p) { return std::log(p[0]); };  // −inf at x = 0
  f.description = "'log(x)'";
  try {
    interpolation_error(square_grid(3, 3), f);
    ADD_FAILURE() << "accepted a non-finite value";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("log(x)"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("vertex 1"), std::string::npos) << e.what();
  }
  EXPECT_THROW(interpolation_error(sphere_surface(1.0, 2), x_squared(true)), InputError);  // a surface
  InterpolationErrorOptions o;
  o.lattice_order = 0;
  EXPECT_THROW(interpolation_error(square_grid(3, 3), x_squared(true), o), InputError);
}

}  // namespace
}  // namespace aniso
