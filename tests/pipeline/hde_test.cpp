// Higher-dimensional embedding: the lift sources, the model on planes, the count for a target.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "mesh/check.hpp"
#include "mesh/generate.hpp"
#include "model/embedding_model.hpp"
#include "pipeline/hde.hpp"

namespace aniso {
namespace {

TEST(FieldLift, ExactForAQuadraticAtVerticesAndInBetween) {
  // f = 1 + 2x − y + 3x² − xy + 2y²: recovery is exact on quadratics, and the gradient and
  // Hessian are then interpolated linearly (the gradient is linear: exact everywhere).
  const Mesh m = square_grid(8, 8);
  std::vector<double> f(m.n_vertices());
  for (Index v = 0; v < m.n_vertices(); ++v) {
    const double x = m.point(v)[0], y = m.point(v)[1];
    f[v] = 1 + 2 * x - y + 3 * x * x - x * y + 2 * y * y;
  }
  const FieldLift lift(m, f);
  for (const Vec2& p : {Vec2{{0.31, 0.77}}, Vec2{{0.0, 0.5}}, Vec2{{1.0, 1.0}}, Vec2{{0.55, 0.05}}}) {
    const LiftSample s = lift.eval(p, kNone);
    EXPECT_NEAR(s.grad[0], 2 + 6 * p[0] - p[1], 1e-9);
    EXPECT_NEAR(s.grad[1], -1 - p[0] + 4 * p[1], 1e-9);
    EXPECT_NEAR(s.hess.m[0], 6, 1e-8);
    EXPECT_NEAR(s.hess.m[1], -1, 1e-8);
    EXPECT_NEAR(s.hess.m[2], 4, 1e-8);
  }
}

TEST(ExpressionLift, ASingularPointOfTheDerivativesIsSteppedAround) {
  const ExpressionLift lift(Expression::parse("sqrt(x^2 + y^2)"));
  const LiftSample s = lift.eval(Vec2{{0, 0}}, kNone);
  EXPECT_EQ(s.f, 0.0);
  EXPECT_TRUE(std::isfinite(s.grad[0]) && std::isfinite(s.hess.m[0]));
  EXPECT_THROW(ExpressionLift(Expression::parse("1/x")).eval(Vec2{{0, 0.5}}, kNone), InputError);
}

TEST(EmbeddingModel, LengthsOfAPlaneAreItsInducedMetricLengths) {
  // f = a x lifts (x, y) to (x, y, s a x, s a, 0): lengths are those of diag(1 + s²a², 1).
  const ExpressionLift lift(Expression::parse("3*x"));
  EmbeddingScales sc;
  sc.s_f = sc.s_g = 2.0;
  sc.length = 0.1;
  const EmbeddingModel<2> model(lift, sc);
  const auto a = model.make(Vec2{{0.2, 0.3}}, {}), b = model.make(Vec2{{0.5, 0.7}}, {});
  const double want = std::sqrt((1 + 36) * 0.3 * 0.3 + 0.4 * 0.4) / 0.1;
  EXPECT_NEAR(model.length(a, b), want, 1e-12);
  const auto c = model.make(Vec2{{0.25, 0.9}}, {});
  const EmbeddedPoint<2>* abc[3] = {&a, &b, &c};
  const EmbeddedPoint<2>* acb[3] = {&a, &c, &b};
  EXPECT_GT(model.quality(abc), 0);
  EXPECT_LT(model.quality(acb), 0);  // clockwise: negative
}

TEST(EmbeddingModel, AnEdgeAcrossAHiddenLayerIsMeasuredAlongTheLift) {
  // Both ends flat (f = ±1, ∇f ≈ 0), the layer tanh(200 x) between them: the chord sees only
  // the jump of f; the lifted arc also climbs the gradient to 200 s_g and back.
  const ExpressionLift lift(Expression::parse("tanh(200*x)"));
  EmbeddingScales sc;
  sc.s_f = sc.s_g = 0.1;
  const EmbeddingModel<2> model(lift, sc);
  const auto a = model.make(Vec2{{-0.3, 0.5}}, {}), b = model.make(Vec2{{0.3, 0.5}}, {});
  const double chord = std::sqrt(model.chord2(a, b));
  const double arc = model.length(a, b);
  EXPECT_GT(arc, 40.0);  // at least 2 × 200 × 0.1 = 40 of gradient climb...
  EXPECT_GT(arc, 50 * chord);
  EXPECT_LT(arc, 40.0 + 0.6 + 0.2 + 1);  // ...plus the planar 0.6 and the f jump 0.2, roughly
  // and the split goes to the middle of the lifted arc, i.e. into the layer
  EXPECT_NEAR(model.split_parameter(a, b), 0.5, 0.02);
}

/// log-Euclidean mean of the metrics in which each interior triangle is equilateral: the
/// anisotropy the mesh carries, free of each triangle's own shape noise.
double mean_implied_anisotropy(const Mesh& m) {
  std::vector<char> boundary(m.n_vertices(), 0);
  for (Index v : m.edges) boundary[v] = 1;
  double l11 = 0, l12 = 0, l22 = 0;
  int n = 0;
  for (Index t = 0; t < m.n_triangles(); ++t) {
    const Index* v = &m.triangles[3 * t];
    if (boundary[v[0]] || boundary[v[1]] || boundary[v[2]]) continue;
    // M with eᵀ M e = 1 on the three edges: a 3x3 linear system in (m11, m12, m22)
    double A[3][4];
    for (int k = 0; k < 3; ++k) {
      const double* p = m.point(v[k]);
      const double* q = m.point(v[(k + 1) % 3]);
      const double ex = q[0] - p[0], ey = q[1] - p[1];
      A[k][0] = ex * ex;
      A[k][1] = 2 * ex * ey;
      A[k][2] = ey * ey;
      A[k][3] = 1;
    }
    for (int c = 0; c < 3; ++c)  // Gaussian elimination with partial pivoting
      for (int r = c + 1; r < 3; ++r) {
        if (std::fabs(A[r][c]) > std::fabs(A[c][c]))
          for (int j = 0; j < 4; ++j) std::swap(A[r][j], A[c][j]);
        const double f = A[r][c] / A[c][c];
        for (int j = c; j < 4; ++j) A[r][j] -= f * A[c][j];
      }
    double x[3];
    for (int r = 2; r >= 0; --r) {
      double s = A[r][3];
      for (int j = r + 1; j < 3; ++j) s -= A[r][j] * x[j];
      x[r] = s / A[r][r];
    }
    // log of the 2x2 SPD matrix by its eigen-decomposition
    const double tr = x[0] + x[2], d = std::sqrt(0.25 * (x[0] - x[2]) * (x[0] - x[2]) + x[1] * x[1]);
    const double e1 = 0.5 * tr - d, e2 = 0.5 * tr + d;
    const double c = d > 0 ? std::log(e2 / e1) / (2 * d) : 1 / (0.5 * tr);
    const double h = 0.5 * std::log(e1 * e2);
    l11 += h + c * 0.5 * (x[0] - x[2]);
    l12 += c * x[1];
    l22 += h - c * 0.5 * (x[0] - x[2]);
    ++n;
  }
  l11 /= n;
  l12 /= n;
  l22 /= n;
  const double gap = std::sqrt(0.25 * (l11 - l22) * (l11 - l22) + l12 * l12);  // half the log spread
  return std::exp(gap);  // sqrt(λmax/λmin) of the mean metric
}

// Measured for slopes a ≥ 4 (ratios ≥ 4.1). At a = 1 and 2 the result is 17-18% too stretched:
// from the 20x20 start the y-edges are already in [1/√2, √2] and are never split, so the
// mesh keeps the start's row count (see docs/hde.md).
class PlaneStretching : public ::testing::TestWithParam<double> {};

TEST_P(PlaneStretching, InteriorElementsCarryTheLiftsAnisotropy) {
  const double a = GetParam();
  const ExpressionLift lift(Expression::parse(std::to_string(a) + "*x"));
  HdeOptions o;
  o.scale = 1.0;
  o.target = 3000;
  o.check_each_phase = true;
  o.log.verbosity = 0;
  const HdeResult r = adapt_hde(square_grid(20, 20), lift, o);
  EXPECT_TRUE(check_mesh(r.mesh).ok());
  const double want = std::sqrt(1 + a * a);
  const double got = mean_implied_anisotropy(r.mesh);
  RecordProperty("anisotropy", std::to_string(got));
  EXPECT_NEAR(got / want, 1.0, 0.15) << "a = " << a << ": " << got << " for " << want;
  EXPECT_NEAR(r.mesh.n_triangles() / o.target, 1.0, 0.15);
}

INSTANTIATE_TEST_SUITE_P(Slopes, PlaneStretching, ::testing::Values(1.0, 2.0, 4.0, 10.0, 25.0));

TEST(Hde, CountMeetsTheTargetOnF2) {
  const ExpressionLift lift(Expression::parse("tanh(60*x)-tanh(60*(x-y)-30)"));
  HdeOptions o;
  o.target = 4000;
  o.log.verbosity = 0;
  const HdeResult r = adapt_hde(square_grid(20, 20), lift, o);
  EXPECT_NEAR(r.mesh.n_triangles() / o.target, 1.0, 0.15) << r.mesh.n_triangles();
  EXPECT_GE(r.after.in_band, 0.95);
  EXPECT_GT(r.anisotropy_max, 50);  // the layers are resolved by stretched elements
  EXPECT_TRUE(check_mesh(r.mesh).ok());
}

Mesh scaled(Mesh m, double k) {
  for (double& c : m.xyz) c *= k;
  return m;
}

TEST(HdeScales, TheAreaRatioStrengthGivesTheAskedLiftedArea) {
  const ExpressionLift lift(Expression::parse("tanh(60*x)-tanh(60*(x-y)-30)"));
  const Mesh m = square_grid(20, 20);
  const double R = 2.0;  // f's range; any value does: the rule is checked at the scales it returns
  for (double kappa : {2.0, 4.0, 10.0}) {
    const double s0 = strength_for_area_ratio(m, lift, 1.0, R, kappa);
    ASSERT_GT(s0, 0);
    const double area = lifted_area(m, lift, s0 / R, s0 / R);
    EXPECT_NEAR(area / kappa, 1.0, 0.05) << "kappa " << kappa << ", s0 " << s0;
  }
}

TEST(HdeScales, TheAreaRatioStrengthIsFreeOfUnits) {
  // f(x) on the unit square and 1000 f(x / 10) on a square of side 10: the same normalised lift
  HdeOptions o;
  const ExpressionLift unit(Expression::parse("tanh(50*(sqrt((x-0.5)^2+(y-0.5)^2)-0.25))"));
  const ExpressionLift big(Expression::parse("1000*tanh(50*(sqrt((x/10-0.5)^2+(y/10-0.5)^2)-0.25))"));
  const EmbeddingScales a = hde_scales(square_grid(20, 20), unit, o);
  const EmbeddingScales b = hde_scales(scaled(square_grid(20, 20), 10), big, o);
  // s_f = s0 D / R and s_g = s0 D² / R: D is 10 times, R 1000 times larger
  EXPECT_NEAR(b.s_f / (a.s_f * 10 / 1000), 1.0, 1e-6);
  EXPECT_NEAR(b.s_g / (a.s_g * 100 / 1000), 1.0, 1e-6);
}

TEST(HdeScales, TheLiftedAreaSeesALayerThinnerThanTheTriangles) {
  // a layer of width 2e-3 across a 4x4 grid (triangles 0.25 wide): the adaptive quadrature
  // agrees with a 200x200 grid's
  const ExpressionLift lift(Expression::parse("tanh((x - 0.43) / 0.002)"));
  const double coarse = lifted_area(square_grid(4, 4), lift, 1e-2, 5e-3);
  const double fine = lifted_area(square_grid(200, 200), lift, 1e-2, 5e-3);
  EXPECT_GT(fine, 1.5);  // the layer counts
  EXPECT_NEAR(coarse / fine, 1.0, 0.1) << coarse << " vs " << fine;
}

TEST(HdeScales, AFieldsLiftedAreaIsThatOfItsLiftedTriangles) {
  // f = 3x + y sampled on a grid: recovery is exact, the lift (x, y, s f, 3s, s) is a plane
  // of area √(1 + 10 s²) over the unit square, whatever the mesh
  Mesh m = square_grid(7, 5);
  std::vector<double> f(m.n_vertices());
  for (Index v = 0; v < m.n_vertices(); ++v) f[v] = 3 * m.xyz[2 * v] + m.xyz[2 * v + 1];
  const FieldLift lift(m, f);
  EXPECT_NEAR(lifted_area(m, lift, 0.7, 5.0), std::sqrt(1 + 10 * 0.49), 1e-12);
  // and the area rule solves for that area: s0 with √(1 + 10 (s0 D/R)²) = κ, D = 1, R = 4
  const double s0 = strength_for_area_ratio(m, lift, 1.0, 4.0, 3.0);
  EXPECT_NEAR(std::sqrt(1 + 10 * (s0 / 4) * (s0 / 4)), 3.0, 1e-6);
}

TEST(Hde, ASharpLayerDoesNotFloodTheFirstCycle) {
  // The two boundary layers of width 1e-3 of the solver benchmark: with a fixed strength that
  // suits f2 the first cycle made 70x the target; the area rule picks a lift 10x weaker.
  const ExpressionLift lift(Expression::parse(
      "(x - (exp((x - 1) / 0.001) - exp(-1000)) / (1 - exp(-1000))) * "
      "(y - (exp((y - 1) / 0.001) - exp(-1000)) / (1 - exp(-1000)))"));
  HdeOptions o;
  o.target = 4000;
  o.log.verbosity = 0;
  const HdeResult r = adapt_hde(square_grid(20, 20), lift, o);
  ASSERT_FALSE(r.cycles.empty());
  EXPECT_LT(r.cycles.front().elements, 2 * o.target);
  EXPECT_NEAR(r.mesh.n_triangles() / o.target, 1.0, 0.1) << r.mesh.n_triangles();
  EXPECT_GE(r.after.in_band, 0.95);
  EXPECT_GT(r.sigma_max, 100);  // the layers are resolved by stretched elements
  EXPECT_TRUE(check_mesh(r.mesh).ok());
}

TEST(Hde, BadOptionsAreInputErrors) {
  const ExpressionLift lift(Expression::parse("x"));
  const Mesh m = square_grid(2, 2);
  HdeOptions o;
  EXPECT_THROW(adapt_hde(m, lift, o), InputError);  // neither length nor target
  o.target = -5;
  EXPECT_THROW(adapt_hde(m, lift, o), InputError);
  o.target = 100;
  o.scale = -1;
  EXPECT_THROW(adapt_hde(m, lift, o), InputError);
  o.scale = 0;
  o.area_ratio = 0.5;  // a lifted area is never smaller than the planar one
  EXPECT_THROW(adapt_hde(m, lift, o), InputError);
}

}  // namespace
}  // namespace aniso
