// P1 level sets on tetrahedral meshes (fem/level_set.hpp) and transport by characteristics in
// space: exact volumes of linear regions, second-order volumes of a ball, clipping fractions
// against their complements, distances to triangles against a brute-force search, the
// re-initialisation of a scaled plane, the shape error of known symmetric differences, and a
// rotation that carries a linear field exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/error.hpp"
#include "fem/characteristics.hpp"
#include "fem/level_set.hpp"
#include "mesh/generate.hpp"

namespace aniso {
namespace {

std::vector<double> sample(const Mesh& m, const std::string& text) {
  const Expression e = Expression::parse(text);
  std::vector<double> v(m.n_vertices());
  for (Index i = 0; i < m.n_vertices(); ++i) v[i] = e.value(m.point(i), 3);
  return v;
}

TEST(NegativeFraction3, CornersWedgesAndComplements) {
  EXPECT_EQ(negative_fraction(1, 2, 3, 4), 0.0);
  EXPECT_EQ(negative_fraction(-1, -2, -3, -4), 1.0);
  EXPECT_NEAR(negative_fraction(-1, 1, 1, 1), 0.125, 1e-15);  // each edge halved: (1/2)³
  EXPECT_NEAR(negative_fraction(1, 1, -1, 1), 0.125, 1e-15);  // the lone vertex in any position
  EXPECT_NEAR(negative_fraction(1, -1, -1, -1), 0.875, 1e-15);
  EXPECT_NEAR(negative_fraction(-1, -1, 1, 1), 0.5, 1e-15);   // symmetric under the swap of signs
  EXPECT_NEAR(negative_fraction(-3, 1, 1, 1), 27.0 / 64, 1e-15);
  EXPECT_EQ(negative_fraction(0, 0, 0, 0), 0.0);
  EXPECT_NEAR(negative_fraction(-1, 0, 0, 0), 1.0, 1e-15);    // zero counts as outside
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int k = 0; k < 200; ++k) {
    const double a = u(rng), b = u(rng), c = u(rng), d = u(rng);
    EXPECT_NEAR(negative_fraction(a, b, c, d) + negative_fraction(-a, -b, -c, -d), 1.0, 1e-12) << k;
  }
}

TEST(EnclosedMeasure3, ExactForLinearLevelSetsAndSecondOrderOnABall) {
  const Mesh m = cube_grid(5, 4, 6);
  // x + (y + z)/4 < 0.6 in the unit cube: 0.6 − 1/8 − 1/8, cut through cells at angles
  EXPECT_NEAR(enclosed_measure(m, sample(m, "x + 0.25*y + 0.25*z - 0.6")), 0.35, 1e-14);
  EXPECT_NEAR(enclosed_measure(m, sample(m, "-1")), 1.0, 1e-14);
  double previous = 0;
  for (int n : {8, 16, 32}) {
    const Mesh b = cube_grid(n, n, n);
    const double error =
        std::fabs(enclosed_measure(b, sample(b, "sqrt((x-0.5)^2+(y-0.5)^2+(z-0.5)^2)-0.3")) - 4 * M_PI * 0.027 / 3);
    if (previous > 0) {
      EXPECT_LT(error, previous / 3) << n;
    }
    previous = error;
  }
  EXPECT_LT(previous, 1e-3);
}

TEST(DistancesToTriangles, AgreeWithABruteForceSearchWithinTheCap) {
  const Mesh m = cube_grid(6, 6, 6);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.2, 0.8);
  std::vector<double> tri;
  for (int k = 0; k < 30 * 9; ++k) tri.push_back(u(rng));
  for (int k = 0; k < 9; ++k) tri.push_back(0.5);  // a degenerate triangle: a point
  const double cap = 0.25;
  const std::vector<double> d = distances_to_triangles(m, tri, cap);
  for (Index i = 0; i < m.n_vertices(); ++i) {
    // brute force: the closest point on each triangle by a fine barycentric scan
    double best = cap;
    for (size_t t = 0; t < tri.size() / 9; ++t)
      for (int a = 0; a <= 60; ++a)
        for (int b = 0; a + b <= 60; ++b) {
          double q[3];
          for (int k = 0; k < 3; ++k)
            q[k] = tri[9 * t + k] + a / 60.0 * (tri[9 * t + 3 + k] - tri[9 * t + k]) +
                   b / 60.0 * (tri[9 * t + 6 + k] - tri[9 * t + k]);
          best = std::min(best, std::hypot(q[0] - m.point(i)[0], q[1] - m.point(i)[1], q[2] - m.point(i)[2]));
        }
    EXPECT_LE(d[i], best + 1e-12) << i;        // never above a point of the triangles
    EXPECT_GE(d[i], best - 0.02) << i;         // the scan's spacing bounds how far below
  }
  EXPECT_THROW(distances_to_triangles(m, tri, 0.0), InputError);
}

TEST(Redistance3, MakesADistanceOfAScaledPlaneWithoutMovingItAndKeepsSigns) {
  const Mesh m = cube_grid(8, 8, 8);
  std::vector<double> phi = sample(m, "3*(x - 0.4) + 2*(y - 0.3) + 6*(z - 0.55)");  // |∇φ| = 7
  const std::vector<double> before = phi;
  const double volume = enclosed_measure(m, phi);
  EXPECT_GT(redistance(m, phi, 0.3), 0);
  Index checked = 0;
  for (Index i = 0; i < m.n_vertices(); ++i) {
    EXPECT_EQ(phi[i] < 0, before[i] < 0) << i;
    // the zero set ends at the cube's faces: only where the closest point of the whole plane is
    // inside the cube is the distance to the plane's piece the distance to the plane
    const double d = before[i] / 7;
    const double f[3] = {m.point(i)[0] - d * 3 / 7, m.point(i)[1] - d * 2 / 7, m.point(i)[2] - d * 6 / 7};
    if (std::min({f[0], f[1], f[2]}) < 0 || std::max({f[0], f[1], f[2]}) > 1) continue;
    // the distances are propagated from the cut cells (level_set.hpp): exact near the plane, a
    // triangle of the plane a little off the closest farther out — never below the distance
    const double exact = std::clamp(d, -0.3, 0.3);
    EXPECT_GE(std::fabs(phi[i]), std::fabs(exact) - 1e-12) << i;
    EXPECT_NEAR(phi[i], exact, std::fabs(d) < 0.125 ? 1e-12 : 2e-3 * std::fabs(d)) << i;  // 1.1e-3 here
    ++checked;
  }
  EXPECT_GT(checked, 200);
  // the volume moves only where the plane meets the faces
  EXPECT_NEAR(enclosed_measure(m, phi), volume, 1e-4 * volume);
}

TEST(ShiftToArea3, RestoresAVolume) {
  const Mesh m = cube_grid(10, 10, 10);
  std::vector<double> phi = sample(m, "sqrt((x-0.5)^2+(y-0.5)^2+(z-0.5)^2)-0.3");
  const double target = enclosed_measure(m, phi) * 1.05;
  const double c = shift_to_area(m, phi, target, 0.2);
  EXPECT_LT(c, 0);  // a larger volume: φ lowered
  EXPECT_NEAR(enclosed_measure(m, phi), target, 1e-10);
}

TEST(ShapeError3, PlanesAreExactAndBallsConverge) {
  const Mesh m = cube_grid(6, 6, 6);
  // two planes: the slab between them, 0.1 thick, exactly (both linear on every sub-cell)
  EXPECT_NEAR(shape_error_l1(m, sample(m, "x - 0.5"), Expression::parse("x - 0.6")), 0.1, 1e-12);
  EXPECT_NEAR(shape_error_l1(m, sample(m, "y + 0.1*z - 0.5"), Expression::parse("y + 0.1*z - 0.5")), 0.0, 1e-12);
  // the interpolated ball against itself: the P1 error, second order; against a ball 0.02 larger:
  // the shell 4π r² · 0.02 on top
  const Expression ball = Expression::parse("sqrt((x-0.5)^2+(y-0.5)^2+(z-0.5)^2)-0.3");
  double previous = 0;
  for (int n : {8, 16}) {
    const Mesh b = cube_grid(n, n, n);
    const double e = shape_error_l1(b, sample(b, "sqrt((x-0.5)^2+(y-0.5)^2+(z-0.5)^2)-0.3"), ball);
    if (previous > 0) {
      EXPECT_LT(e, previous / 3) << n;
    }
    previous = e;
  }
  // the P1 ball of radius 0.32 holds the exact ball of 0.3 (its faces sag by h²/8r ≈ 0.002 <
  // 0.02), so the symmetric difference is its volume less the exact ball's
  const Mesh b = cube_grid(16, 16, 16);
  const std::vector<double> larger = sample(b, "sqrt((x-0.5)^2+(y-0.5)^2+(z-0.5)^2)-0.32");
  const double shell = enclosed_measure(b, larger) - 4 * M_PI / 3 * std::pow(0.3, 3);
  EXPECT_NEAR(shape_error_l1(b, larger, ball), shell, 0.01 * shell);
}

TEST(Characteristics3, CarryALinearFieldExactlyUnderARotation) {
  const Mesh m = cube_grid(6, 6, 6);
  const std::vector<double> phi = sample(m, "2*x - 3*y + z + 0.5");
  const VelocityField v(std::vector<std::string>{"-(y-0.5)", "x-0.5", "0.2"});  // a screw about the axis x = y = 0.5
  EXPECT_EQ(v.dim(), 3);
  const TetInterpolator from(m);
  const std::vector<double> points = {0.5, 0.5, 0.5, 0.6, 0.5, 0.4, 0.45, 0.62, 0.7, 0.3, 0.7, 0.35};
  const double dt = 0.3;
  const std::vector<double> out = characteristics_step(from, phi, points, v, 0.0, dt, 16);
  ASSERT_EQ(out.size(), 4u);
  for (size_t i = 0; i < out.size(); ++i) {
    const double x = points[3 * i] - 0.5, y = points[3 * i + 1] - 0.5;
    const double fx = 0.5 + std::cos(dt) * x + std::sin(dt) * y, fy = 0.5 - std::sin(dt) * x + std::cos(dt) * y;
    const double fz = points[3 * i + 2] - 0.2 * dt;
    EXPECT_NEAR(out[i], 2 * fx - 3 * fy + fz + 0.5, 1e-9) << i;
  }
  EXPECT_THROW(VelocityField(std::vector<std::string>{"1"}), InputError);
  EXPECT_THROW(characteristics_step(from, phi, points, VelocityField("1", "0"), 0.0, dt), InputError);  // planar field
}

}  // namespace
}  // namespace aniso
