#include "metric/recovery.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "mesh/check.hpp"
#include "mesh/generate.hpp"

namespace aniso {
namespace {

/// Moves every vertex by up to `amount` cell sizes in each coordinate that is not on the box
/// boundary (so boundary vertices slide along their sides and corners stay), fixed seed.
Mesh perturbed(Mesh m, int n, double amount, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-amount / n, amount / n);
  for (Index v = 0; v < m.n_vertices(); ++v)
    for (int a = 0; a < m.dim; ++a) {
      double& x = m.point(v)[a];
      const double du = u(rng);
      if (x != 0.0 && x != 1.0) x += du;
    }
  return m;
}

using Field = std::function<double(const double*)>;

std::vector<double> sample(const Mesh& m, const Field& f) {
  std::vector<double> u(m.n_vertices());
  for (Index v = 0; v < m.n_vertices(); ++v) u[v] = f(m.point(v));
  return u;
}

// u = 1 + 2x − 3y + 0.5x² − 1.5xy + 2y²: ∇u = (2 + x − 1.5y, −3 − 1.5x + 4y), H = [1 −1.5; −1.5 4]
double quad2(const double* p) {
  const double x = p[0], y = p[1];
  return 1 + 2 * x - 3 * y + 0.5 * x * x - 1.5 * x * y + 2 * y * y;
}
// u = 0.5 − x + 2y + 0.3z + x² − 0.5xy + 1.5y² + 0.7xz − 2yz + 0.25z²
double quad3(const double* p) {
  const double x = p[0], y = p[1], z = p[2];
  return 0.5 - x + 2 * y + 0.3 * z + x * x - 0.5 * x * y + 1.5 * y * y + 0.7 * x * z - 2 * y * z +
         0.25 * z * z;
}

void expect_quadratic2_exact(const Mesh& m, const RecoveredDerivatives& r, double tol) {
  for (Index v = 0; v < m.n_vertices(); ++v) {
    const double x = m.point(v)[0], y = m.point(v)[1];
    EXPECT_NEAR(r.gradient[2 * v], 2 + x - 1.5 * y, tol) << "vertex " << v;
    EXPECT_NEAR(r.gradient[2 * v + 1], -3 - 1.5 * x + 4 * y, tol) << "vertex " << v;
    EXPECT_NEAR(r.hessian[3 * v], 1, tol) << "vertex " << v;
    EXPECT_NEAR(r.hessian[3 * v + 1], -1.5, tol) << "vertex " << v;
    EXPECT_NEAR(r.hessian[3 * v + 2], 4, tol) << "vertex " << v;
  }
}

void expect_quadratic3_exact(const Mesh& m, const RecoveredDerivatives& r, double tol) {
  const double hess[6] = {2, -0.5, 3, 0.7, -2, 0.5};  // xx xy yy xz yz zz
  for (Index v = 0; v < m.n_vertices(); ++v) {
    const double x = m.point(v)[0], y = m.point(v)[1], z = m.point(v)[2];
    const double g[3] = {-1 + 2 * x - 0.5 * y + 0.7 * z, 2 - 0.5 * x + 3 * y - 2 * z,
                         0.3 + 0.7 * x - 2 * y + 0.5 * z};
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(r.gradient[3 * v + a], g[a], tol) << "vertex " << v;
    for (int s = 0; s < 6; ++s)
      EXPECT_NEAR(r.hessian[6 * v + s], hess[s], tol) << "vertex " << v << " slot " << s;
  }
}

TEST(VertexGraph, StructuredGridDegrees) {
  const Mesh m = square_grid(4, 4);
  const VertexGraph g = build_vertex_graph(m);
  // Interior vertices of the diagonal split have 6 neighbours, corners 3 or 2, edges 4.
  EXPECT_EQ(g.degree(1 * 5 + 1), 6);
  EXPECT_EQ(g.degree(0), 3);                             // (0,0): (1,0), (1,1), (0,1)
  EXPECT_EQ(g.degree(4), 2);                             // (0,4): (0,3), (1,4)
  EXPECT_EQ(g.degree(2), 4);                             // (0,2) on the left side
  EXPECT_EQ(g.offsets.back(), 2 * (4 * 5 * 2 + 4 * 4));  // twice the number of edges
  const Mesh c = cube_grid(2, 2, 2);
  const VertexGraph gc = build_vertex_graph(c);
  EXPECT_EQ(gc.degree(13), 14);  // the centre vertex of the Kuhn split
  const std::vector<std::uint8_t> b = topological_boundary_vertices(c);
  EXPECT_EQ(std::count(b.begin(), b.end(), 1), 26);
}

TEST(RecoveryLeastSquares, ExactForQuadraticsOnStructuredAndPerturbedGrids2D) {
  for (double amount : {0.0, 0.2}) {
    const Mesh m = perturbed(square_grid(12, 12), 12, amount, 1);
    ASSERT_TRUE(check_mesh(m).ok()) << check_mesh(m).summary();
    const RecoveredDerivatives r = recover_derivatives(m, sample(m, quad2));
    EXPECT_EQ(r.n_fallback, 0);
    EXPECT_GT(r.n_grown, 0);  // the boundary vertices at least
    expect_quadratic2_exact(m, r, 1e-9);
  }
}

TEST(RecoveryLeastSquares, ExactForQuadraticsOnStructuredAndPerturbedGrids3D) {
  for (double amount : {0.0, 0.15}) {
    const Mesh m = perturbed(cube_grid(5, 5, 5), 5, amount, 2);
    ASSERT_TRUE(check_mesh(m).ok()) << check_mesh(m).summary();
    const RecoveredDerivatives r = recover_derivatives(m, sample(m, quad3));
    EXPECT_EQ(r.n_fallback, 0);
    expect_quadratic3_exact(m, r, 1e-9);
  }
}

TEST(RecoveryLeastSquares, ScaleInvariantOnATinyDomain) {
  // Coordinates of order 1e-6: the scaled fit is as well posed as on the unit square.
  const Mesh m = square_grid(6, 6, 0, 0, 1e-6, 1e-6);
  const RecoveredDerivatives r =
      recover_derivatives(m, sample(m, [](const double* p) { return p[0] * p[1]; }));
  EXPECT_EQ(r.n_fallback, 0);
  for (Index v = 0; v < m.n_vertices(); ++v) EXPECT_NEAR(r.hessian[3 * v + 1], 1, 1e-6);
}

TEST(RecoveryLeastSquares, StripOneElementWideFallsBackToALinearFit) {
  // All vertices lie on the lines y = 0 and y = 1: no quadratic in y is determined.
  const Mesh m = square_grid(8, 1);
  const RecoveredDerivatives r =
      recover_derivatives(m, sample(m, [](const double* p) { return 3 * p[0] - p[1]; }));
  EXPECT_EQ(r.n_fallback, m.n_vertices());
  for (Index v = 0; v < m.n_vertices(); ++v) {
    EXPECT_NEAR(r.gradient[2 * v], 3, 1e-12);
    EXPECT_NEAR(r.gradient[2 * v + 1], -1, 1e-12);
    EXPECT_EQ(r.hessian[3 * v], 0);
  }
}

TEST(RecoveryDoubleL2, ExactForLinearFunctionsAndSymmetric) {
  const Mesh m = perturbed(square_grid(10, 10), 10, 0.2, 3);
  RecoveryOptions o;
  o.method = RecoveryMethod::kDoubleL2;
  const RecoveredDerivatives r =
      recover_derivatives(m, sample(m, [](const double* p) { return 2 * p[0] - 5 * p[1]; }), o);
  for (Index v = 0; v < m.n_vertices(); ++v) {
    EXPECT_NEAR(r.gradient[2 * v], 2, 1e-11);
    EXPECT_NEAR(r.gradient[2 * v + 1], -5, 1e-11);
    for (int s = 0; s < 3; ++s) EXPECT_NEAR(r.hessian[3 * v + s], 0, 1e-9);
  }
  const Mesh c = perturbed(cube_grid(4, 4, 4), 4, 0.15, 4);
  const RecoveredDerivatives rc = recover_derivatives(c, sample(c, quad3), o);
  ASSERT_EQ(rc.hessian.size(), 6u * c.n_vertices());
  for (double h : rc.hessian) EXPECT_TRUE(std::isfinite(h));
}

TEST(Recovery, RefusesBadInput) {
  const Mesh m = square_grid(2, 2);
  EXPECT_THROW(recover_derivatives(m, std::vector<double>(3, 0.0)), InputError);
  std::vector<double> u(m.n_vertices(), 0.0);
  u[4] = std::nan("");
  EXPECT_THROW(recover_derivatives(m, u), InputError);
  Mesh surface = m;
  surface.dim = 3;
  EXPECT_THROW(recover_derivatives(surface, std::vector<double>(m.n_vertices(), 0.0)), InputError);
}

// ---- convergence on smooth functions ----

struct HessianError {
  double max_deep = 0;  ///< over vertices two rings or more from the boundary
  double max_all = 0, rms_all = 0;
};

/// Graph distance (in rings) from every vertex to the boundary, capped at 2.
std::vector<int> rings_from_boundary(const Mesh& m) {
  const std::vector<std::uint8_t> b = topological_boundary_vertices(m);
  const VertexGraph g = build_vertex_graph(m);
  std::vector<int> d(m.n_vertices(), 2);
  for (Index v = 0; v < m.n_vertices(); ++v)
    if (b[v]) {
      d[v] = 0;
      for (const Index* p = g.begin(v); p != g.end(v); ++p) d[*p] = std::min(d[*p], 1);
    }
  return d;
}

template <int D>
HessianError hessian_error(const Mesh& m, const RecoveredDerivatives& r,
                           const std::function<void(const double*, double*)>& exact) {
  constexpr int S = D * (D + 1) / 2;
  const std::vector<int> depth = rings_from_boundary(m);
  HessianError e;
  double sum = 0;
  for (Index v = 0; v < m.n_vertices(); ++v) {
    double h[S];
    exact(m.point(v), h);
    double err = 0;
    for (int s = 0; s < S; ++s) err = std::max(err, std::fabs(r.hessian[S * v + s] - h[s]));
    e.max_all = std::max(e.max_all, err);
    if (depth[v] >= 2) e.max_deep = std::max(e.max_deep, err);
    sum += err * err;
  }
  e.rms_all = std::sqrt(sum / m.n_vertices());
  return e;
}

double rate(double e_coarse, double e_fine, int halvings = 1) {
  return std::log2(e_coarse / e_fine) / halvings;
}

// u = sin(2x) cos(3y)
double smooth2(const double* p) { return std::sin(2 * p[0]) * std::cos(3 * p[1]); }
void smooth2_hessian(const double* p, double* h) {
  const double s = std::sin(2 * p[0]), c = std::cos(2 * p[0]), sy = std::sin(3 * p[1]),
               cy = std::cos(3 * p[1]);
  h[0] = -4 * s * cy;
  h[1] = -6 * c * sy;
  h[2] = -9 * s * cy;
}

/// Hessian errors on n = 16, 32, 64, 128, with the observed rates printed.
std::vector<HessianError> convergence2(RecoveryMethod method, double perturbation) {
  std::vector<HessianError> out;
  RecoveryOptions o;
  o.method = method;
  for (int n : {16, 32, 64, 128}) {
    const Mesh m = perturbed(square_grid(n, n), n, perturbation, 10 + n);
    const RecoveredDerivatives r = recover_derivatives(m, sample(m, smooth2), o);
    out.push_back(hessian_error<2>(m, r, smooth2_hessian));
  }
  const char* name = method == RecoveryMethod::kLeastSquares ? "least squares" : "double L2";
  for (std::size_t k = 1; k < out.size(); ++k)
    std::printf(
        "[ rate     ] 2D %s, perturbation %.2f, n %d: max 2+ rings inside %.2e (rate %.2f), max %.2e (%.2f), "
        "rms %.2e (%.2f)\n",
        name, perturbation, 16 << k, out[k].max_deep, rate(out[k - 1].max_deep, out[k].max_deep),
        out[k].max_all, rate(out[k - 1].max_all, out[k].max_all), out[k].rms_all,
        rate(out[k - 1].rms_all, out[k].rms_all));
  return out;
}

TEST(RecoveryConvergence, LeastSquaresStructured2D) {
  const auto e = convergence2(RecoveryMethod::kLeastSquares, 0.0);
  // Centrally symmetric interior patches cancel the cubic terms: second order inside; the
  // one-sided boundary patches are first order, and so the maximum over all vertices.
  EXPECT_GT(rate(e[2].max_deep, e[3].max_deep), 1.9);
  EXPECT_GT(rate(e[2].max_all, e[3].max_all), 0.95);
  EXPECT_GT(rate(e[2].rms_all, e[3].rms_all), 1.4);
}

TEST(RecoveryConvergence, LeastSquaresPerturbed2D) {
  // Random patches: first order everywhere; the maximum over random geometry is noisy, so the
  // rates are averaged over three refinements.
  const auto e = convergence2(RecoveryMethod::kLeastSquares, 0.2);
  EXPECT_GT(rate(e[0].max_deep, e[3].max_deep, 3), 0.75);
  EXPECT_GT(rate(e[0].max_all, e[3].max_all, 3), 0.8);
  EXPECT_GT(rate(e[0].rms_all, e[3].rms_all, 3), 1.1);
}

TEST(RecoveryConvergence, DoubleL2Structured2D) {
  // Second order two rings inside; the boundary extrapolation of the gradient is O(h²), which
  // makes the first interior ring O(h) after one more differentiation.
  const auto e = convergence2(RecoveryMethod::kDoubleL2, 0.0);
  EXPECT_GT(rate(e[2].max_deep, e[3].max_deep), 1.9);
  EXPECT_GT(rate(e[2].max_all, e[3].max_all), 0.95);
  EXPECT_GT(rate(e[2].rms_all, e[3].rms_all), 1.4);
}

TEST(RecoveryConvergence, DoubleL2Perturbed2DIsReportedNotConsistent) {
  // On irregular meshes the double projection is not consistent (O(1) Hessian error): report
  // it, and check only that it stays bounded.
  const auto e = convergence2(RecoveryMethod::kDoubleL2, 0.2);
  EXPECT_LT(e[3].max_all, 20.0);
}

// u = sin(2x) cos(3y) exp(z)
double smooth3(const double* p) { return std::sin(2 * p[0]) * std::cos(3 * p[1]) * std::exp(p[2]); }
void smooth3_hessian(const double* p, double* h) {
  const double s = std::sin(2 * p[0]), c = std::cos(2 * p[0]), sy = std::sin(3 * p[1]),
               cy = std::cos(3 * p[1]);
  const double ez = std::exp(p[2]);
  h[0] = -4 * s * cy * ez;
  h[1] = -6 * c * sy * ez;
  h[2] = -9 * s * cy * ez;
  h[3] = 2 * c * cy * ez;
  h[4] = -3 * s * sy * ez;
  h[5] = s * cy * ez;
}

TEST(RecoveryConvergence, LeastSquaresAndDoubleL2Structured3D) {
  for (RecoveryMethod method : {RecoveryMethod::kLeastSquares, RecoveryMethod::kDoubleL2}) {
    RecoveryOptions o;
    o.method = method;
    std::vector<HessianError> e;
    for (int n : {6, 12, 24}) {
      const Mesh m = cube_grid(n, n, n);
      const RecoveredDerivatives r = recover_derivatives(m, sample(m, smooth3), o);
      e.push_back(hessian_error<3>(m, r, smooth3_hessian));
    }
    const char* name = method == RecoveryMethod::kLeastSquares ? "least squares" : "double L2";
    for (std::size_t k = 1; k < e.size(); ++k)
      std::printf(
          "[ rate     ] 3D %s, n %d: max 2+ rings inside %.2e (rate %.2f), max %.2e (%.2f), rms %.2e "
          "(%.2f)\n",
          name, 6 << k, e[k].max_deep, rate(e[k - 1].max_deep, e[k].max_deep), e[k].max_all,
          rate(e[k - 1].max_all, e[k].max_all), e[k].rms_all, rate(e[k - 1].rms_all, e[k].rms_all));
    EXPECT_GT(rate(e[1].max_deep, e[2].max_deep), 1.8) << name;
    EXPECT_GT(rate(e[1].max_all, e[2].max_all), 0.9) << name;
    EXPECT_GT(rate(e[1].rms_all, e[2].rms_all), 1.2) << name;
  }
}

}  // namespace
}  // namespace aniso
