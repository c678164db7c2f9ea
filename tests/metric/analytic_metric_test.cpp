#include "metric/analytic_metric.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "mesh/generate.hpp"
#include "metric/ellipse.hpp"
#include "metric_test_util.hpp"

namespace aniso {
namespace {

const double kPi = std::acos(-1.0);

std::vector<Expression> exprs(const std::vector<std::string>& texts) {
  std::vector<Expression> out;
  for (const auto& t : texts) out.push_back(Expression::parse(t));
  return out;
}

/// The InputError message of f(), or a test failure when f throws nothing or something else.
template <class F>
std::string input_error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected InputError, got: " << e.what();
    return "";
  }
  ADD_FAILURE() << "expected InputError, nothing was thrown";
  return "";
}

bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

template <int D>
double size_along(const Sym<D>& m, const Vec<D>& unit) {
  return 1.0 / std::sqrt(quad_form(m, unit));
}

TEST(AxesFromDirections, NormalisesAndCompletesARightHandedBasis) {
  std::array<Vec2, 2> a2;
  ASSERT_TRUE(axes_from_directions<2>(Vec2{{3, 4}}, Vec2{}, &a2));
  EXPECT_NEAR(a2[0][0], 0.6, 1e-15);
  EXPECT_NEAR(a2[0][1], 0.8, 1e-15);
  EXPECT_NEAR(a2[1][0], -0.8, 1e-15);  // +90°
  EXPECT_NEAR(a2[1][1], 0.6, 1e-15);

  std::array<Vec3, 3> a3;
  // d1 has a part along d0: only its normal part counts
  ASSERT_TRUE(axes_from_directions<3>(Vec3{{0, 0, 2}}, Vec3{{5, 0, 7}}, &a3));
  const Vec3 want[3] = {{{0, 0, 1}}, {{1, 0, 0}}, {{0, 1, 0}}};
  for (int k = 0; k < 3; ++k)
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(a3[k][i], want[k][i], 1e-15) << k << " " << i;

  std::mt19937 rng(7);
  std::normal_distribution<double> g(0, 1);
  for (int trial = 0; trial < 100; ++trial) {
    Vec3 d0, d1;
    for (int i = 0; i < 3; ++i) d0[i] = g(rng), d1[i] = g(rng);
    ASSERT_TRUE(axes_from_directions<3>(d0, d1, &a3));
    for (int k = 0; k < 3; ++k)
      for (int l = 0; l < 3; ++l) EXPECT_NEAR(dot(a3[k], a3[l]), k == l ? 1.0 : 0.0, 1e-14);
    EXPECT_NEAR(dot(cross(a3[0], a3[1]), a3[2]), 1.0, 1e-14);
    EXPECT_NEAR(dot(a3[0], d0), norm(d0), 1e-13);
  }
}

TEST(AxesFromDirections, RefusesZeroParallelAndNonFiniteDirections) {
  std::array<Vec3, 3> a3{};
  EXPECT_FALSE(axes_from_directions<3>(Vec3{}, Vec3{{1, 0, 0}}, &a3));
  EXPECT_FALSE(axes_from_directions<3>(Vec3{{1, 2, 3}}, Vec3{{-2, -4, -6}}, &a3));
  EXPECT_FALSE(axes_from_directions<3>(Vec3{{1, 0, 0}}, Vec3{{0, NAN, 1}}, &a3));
  EXPECT_EQ(a3[0][0], 0.0);  // untouched
  std::array<Vec2, 2> a2{};
  EXPECT_FALSE(axes_from_directions<2>(Vec2{}, Vec2{{1, 0}}, &a2));
  EXPECT_FALSE(axes_from_directions<2>(Vec2{{INFINITY, 0}}, Vec2{}, &a2));
}

TEST(AxesFromAngle, TurnsAboutZ) {
  const auto a2 = axes_from_angle<2>(kPi / 6);
  EXPECT_DOUBLE_EQ(a2[0][0], std::cos(kPi / 6));
  EXPECT_DOUBLE_EQ(a2[0][1], 0.5);
  EXPECT_DOUBLE_EQ(a2[1][0], -0.5);
  const auto a3 = axes_from_angle<3>(kPi / 2);
  EXPECT_NEAR(a3[0][1], 1.0, 1e-15);
  EXPECT_NEAR(a3[1][0], -1.0, 1e-15);
  EXPECT_EQ(a3[2][2], 1.0);
  EXPECT_EQ(a3[0][2], 0.0);
}

TEST(AnalyticMetric, SizesAlongTheCoordinateAxesAreExactDiagonals) {
  // linear-2d of the benchmarks: hx = 0.1, hy = 1e-3 + 2 (0.1 - 1e-3) |y - 0.5|
  const Mesh m = square_grid(4, 4);
  AnalyticMetric s;
  s.sizes = exprs({"0.1", "0.001 + 2*(0.1-0.001)*abs(y-0.5)"});
  const std::vector<double> f = analytic_metric_field(m, s);
  ASSERT_EQ(f.size(), 3u * m.n_vertices());
  for (Index v = 0; v < m.n_vertices(); ++v) {
    const double y = m.point(v)[1], hy = 0.001 + 2 * (0.1 - 0.001) * std::fabs(y - 0.5);
    EXPECT_EQ(f[3 * v], 1 / (0.1 * 0.1)) << v;
    EXPECT_EQ(f[3 * v + 1], 0.0) << v;
    EXPECT_DOUBLE_EQ(f[3 * v + 2], 1 / (hy * hy)) << v;
  }
}

TEST(AnalyticMetric, AnAngleGivesTheEllipse) {
  const Mesh m = square_grid(2, 2);
  AnalyticMetric s;
  s.sizes = exprs({"0.05", "0.005"});
  s.angle = exprs({"pi/6"});
  const std::vector<double> f = analytic_metric_field(m, s);
  const Sym2 want = metric_from_ellipse(0.05, 0.005, kPi / 6);
  for (Index v = 0; v < m.n_vertices(); ++v)
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(f[3 * v + k], want.m[k], 1e-12 * want.m[2]) << v << " " << k;
  // sizes along the axes
  const Sym2 at0 = Sym2::load(&f[0]);
  EXPECT_NEAR(size_along<2>(at0, Vec2{{std::cos(kPi / 6), 0.5}}), 0.05, 1e-15);
  EXPECT_NEAR(size_along<2>(at0, Vec2{{-0.5, std::cos(kPi / 6)}}), 0.005, 1e-16);
}

TEST(AnalyticMetric, PolarSizesInThreeDimensionsByAngleAndByAxesAgree) {
  // UGAWG polar-1: hr along the radius about z, 0.1 around it and along z
  const Mesh m = cube_grid(3, 3, 3);
  AnalyticMetric by_angle, by_axes;
  by_angle.sizes = exprs({"0.001 + 2*(0.1-0.001)*abs(hypot(x,y)-0.5)", "0.1", "0.1"});
  by_angle.angle = exprs({"atan2(y, x)"});
  by_axes.sizes = by_angle.sizes;
  // The radial direction unnormalised (x along it on the axis x = y = 0, as atan2(0, 0) = 0);
  // the second direction has parts along the first and along z: the two sizes normal to the
  // radius are equal, so any basis of that plane gives the same metric.
  by_axes.directions = exprs({"if(hypot(x,y) > 0, x, 1)", "y", "0", "-y + 0.5*x", "x + 0.5*y", "0.3"});
  const std::vector<double> a = analytic_metric_field(m, by_angle), b = analytic_metric_field(m, by_axes);
  ASSERT_EQ(a.size(), 6u * m.n_vertices());
  for (Index v = 0; v < m.n_vertices(); ++v) {
    const double* p = m.point(v);
    const double r = std::hypot(p[0], p[1]), hr = 0.001 + 2 * (0.1 - 0.001) * std::fabs(r - 0.5);
    const Sym3 ma = Sym3::load(&a[6 * v]), mb = Sym3::load(&b[6 * v]);
    for (int k = 0; k < 6; ++k) EXPECT_NEAR(ma.m[k], mb.m[k], 1e-11 / (hr * hr)) << v << " " << k;
    const double t = std::atan2(p[1], p[0]);
    EXPECT_NEAR(size_along<3>(ma, Vec3{{std::cos(t), std::sin(t), 0}}), hr, 1e-13);
    EXPECT_NEAR(size_along<3>(ma, Vec3{{-std::sin(t), std::cos(t), 0}}), 0.1, 1e-12);
    EXPECT_NEAR(size_along<3>(ma, Vec3{{0, 0, 1}}), 0.1, 1e-14);
  }
}

TEST(AnalyticMetric, ATensorIsStoredInTheMeditOrder) {
  const Mesh m = cube_grid(1, 1, 1);
  AnalyticMetric s;
  s.tensor = exprs({"4", "x", "9", "0.5", "y", "16 + z"});
  const std::vector<double> f = analytic_metric_field(m, s);
  for (Index v = 0; v < m.n_vertices(); ++v) {
    const double* p = m.point(v);
    const double want[6] = {4, p[0], 9, 0.5, p[1], 16 + p[2]};
    for (int k = 0; k < 6; ++k) EXPECT_EQ(f[6 * v + k], want[k]) << v << " " << k;
  }
}

TEST(AnalyticMetric, BadValuesNameTheOptionTheComponentAndTheVertex) {
  const Mesh m = square_grid(2, 2);  // vertex 5 is the centre (0.5, 0.5)
  AnalyticMetric s;
  s.sizes = exprs({"0.1", "y - 0.5"});
  std::string msg = input_error_of([&] { analytic_metric_field(m, s); });
  EXPECT_TRUE(has(msg, "--sizes: H2 'y - 0.5' is -0.5 at vertex 1 (0, 0): a size must be > 0")) << msg;

  s.sizes = exprs({"1/abs(x-0.5)", "0.1"});
  msg = input_error_of([&] { analytic_metric_field(m, s); });
  EXPECT_TRUE(has(msg, "--sizes: H1") && has(msg, "at vertex 4 (0.5, 0)") && has(msg, "not finite")) << msg;

  s.sizes = exprs({"0.1", "0.1"});
  s.angle = exprs({"sqrt(x - 0.75)"});
  msg = input_error_of([&] { analytic_metric_field(m, s); });
  EXPECT_TRUE(has(msg, "--angle") && has(msg, "nan at vertex 1 (0, 0)")) << msg;

  s.angle.clear();
  s.directions = exprs({"x - 0.5", "y - 0.5"});
  msg = input_error_of([&] { analytic_metric_field(m, s); });
  EXPECT_TRUE(has(msg, "--axes: U1 is zero at vertex 5 (0.5, 0.5)")) << msg;

  AnalyticMetric t;
  t.tensor = exprs({"1", "x", "1"});  // det 1 - x², 0 at x = 1
  msg = input_error_of([&] { analytic_metric_field(m, t); });
  EXPECT_TRUE(has(msg, "--tensor: the tensor at vertex 7 (1, 0) is not positive definite (eigenvalues 0, 2)")) << msg;
  t.tensor = exprs({"1", "0", "log(y)"});
  msg = input_error_of([&] { analytic_metric_field(m, t); });
  EXPECT_TRUE(has(msg, "--tensor: m22 'log(y)' is -inf at vertex 1 (0, 0)")) << msg;
}

TEST(AnalyticMetric, MalformedSpecsAreRefused) {
  const Mesh sq = square_grid(1, 1), cube = cube_grid(1, 1, 1);
  AnalyticMetric s;
  EXPECT_TRUE(has(input_error_of([&] { analytic_metric_field(sq, s); }), "--sizes or as --tensor"));
  s.sizes = exprs({"1", "1", "1"});
  EXPECT_TRUE(has(input_error_of([&] { analytic_metric_field(sq, s); }), "--sizes: a planar mesh takes 2 sizes, got 3"));
  s.sizes = exprs({"1", "1"});
  EXPECT_TRUE(has(input_error_of([&] { analytic_metric_field(cube, s); }), "a volume mesh takes 3 sizes"));
  s.tensor = exprs({"1", "0", "1"});
  EXPECT_TRUE(has(input_error_of([&] { analytic_metric_field(sq, s); }), "one of them"));
  s.sizes.clear();
  EXPECT_TRUE(has(input_error_of([&] { analytic_metric_field(cube, s); }), "--tensor: a volume mesh takes 6 components"));
  s.angle = exprs({"0"});
  EXPECT_TRUE(has(input_error_of([&] { analytic_metric_field(sq, s); }), "--angle and --axes go with --sizes"));
  AnalyticMetric both;
  both.sizes = exprs({"1", "1"});
  both.angle = exprs({"0"});
  both.directions = exprs({"1", "0"});
  EXPECT_TRUE(has(input_error_of([&] { analytic_metric_field(sq, both); }), "not both"));
  both.angle.clear();
  both.directions = exprs({"1", "0", "0"});
  EXPECT_TRUE(has(input_error_of([&] { analytic_metric_field(sq, both); }), "--axes: a planar mesh takes 2 components"));
  AnalyticMetric planar;
  planar.sizes = exprs({"1", "1 + z"});
  EXPECT_TRUE(has(input_error_of([&] { analytic_metric_field(sq, planar); }), "'1 + z' reads z, but the mesh is planar"));
}

}  // namespace
}  // namespace aniso
