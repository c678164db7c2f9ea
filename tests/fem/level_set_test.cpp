// P1 level sets (fem/level_set.hpp) and transport by characteristics (fem/characteristics.hpp):
// exact areas of linear and piecewise-linear regions, re-initialisation of non-distance level
// sets, the mass correction, the shape error against known symmetric differences, and
// characteristics that carry linear fields exactly.
#include "fem/level_set.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "fem/characteristics.hpp"
#include "mesh/generate.hpp"

namespace aniso {
namespace {

std::vector<double> sample(const Mesh& m, const std::string& text) {
  const Expression e = Expression::parse(text);
  std::vector<double> v(m.n_vertices());
  for (Index i = 0; i < m.n_vertices(); ++i) v[i] = e.value(m.point(i), 2);
  return v;
}

TEST(NegativeFraction, CornersEdgesAndSigns) {
  EXPECT_EQ(negative_fraction(1, 2, 3), 0.0);
  EXPECT_EQ(negative_fraction(-1, -2, -3), 1.0);
  EXPECT_DOUBLE_EQ(negative_fraction(-1, 1, 1), 0.25);   // the corner triangle halves both sides
  EXPECT_DOUBLE_EQ(negative_fraction(1, -1, -1), 0.75);
  EXPECT_DOUBLE_EQ(negative_fraction(1, -1, 1), 0.25);   // the lone vertex in any position
  EXPECT_DOUBLE_EQ(negative_fraction(1, 1, -1), 0.25);
  EXPECT_DOUBLE_EQ(negative_fraction(-3, 1, 1), 0.5625);
  EXPECT_EQ(negative_fraction(0, 0, 0), 0.0);             // zero counts as outside
  EXPECT_DOUBLE_EQ(negative_fraction(-1, 0, 0), 1.0);     // ... so the zero edge bounds the region
}

TEST(EnclosedArea, ExactForLinearLevelSets) {
  const Mesh m = square_grid(7, 5);
  // x + 0.5y < 0.6: a trapezoid of area ∫0^1 (0.6 − 0.5y) dy = 0.35, cut through cells at angles
  EXPECT_NEAR(enclosed_measure(m, sample(m, "x + 0.5*y - 0.6")), 0.35, 1e-14);
  EXPECT_NEAR(enclosed_measure(m, sample(m, "-1")), 1.0, 1e-14);
  EXPECT_EQ(enclosed_measure(m, sample(m, "1")), 0.0);
}

TEST(EnclosedArea, ConvergesOnADiscAtSecondOrder) {
  double previous = 0;
  for (int n : {20, 40, 80}) {
    const Mesh m = square_grid(n, n);
    const double error = std::fabs(enclosed_measure(m, sample(m, "sqrt((x-0.5)^2+(y-0.5)^2)-0.3")) - M_PI * 0.09);
    if (previous > 0) {
      EXPECT_LT(error, previous / 3) << n;
    }
    previous = error;
  }
  EXPECT_LT(previous, 2e-4);
}

TEST(Redistance, MakesADistanceOfAScaledLevelSetWithoutMovingAStraightInterface) {
  const Mesh m = square_grid(16, 16);
  std::vector<double> phi = sample(m, "5*(x - 0.4) + 2*(y - 0.3)");  // |∇φ| = √29, zero set straight
  const std::vector<double> before = phi;
  const Index cut = redistance(m, phi, 0.25);
  EXPECT_GT(cut, 0);
  const double norm = std::sqrt(29.0);
  Index checked = 0;
  for (Index i = 0; i < m.n_vertices(); ++i) {
    EXPECT_EQ(phi[i] < 0, before[i] < 0) << i;  // signs kept
    // the zero set ends at the domain's sides: where the closest point of the infinite line is
    // outside the square, the distance is to the segment's end instead
    const double d = before[i] / norm, fx = m.point(i)[0] - d * 5 / norm, fy = m.point(i)[1] - d * 2 / norm;
    if (fx < 0 || fx > 1 || fy < 0 || fy > 1) continue;
    EXPECT_NEAR(phi[i], std::clamp(d, -0.25, 0.25), 1e-12) << i;
    ++checked;
  }
  EXPECT_GT(checked, 100);
  // the area moves only where the line meets the sides (the distance to the segment's end bends
  // the zero set in the two cut triangles there): 6.5e-6 of 0.32
  EXPECT_NEAR(enclosed_measure(m, phi), enclosed_measure(m, before), 1e-5);
}

TEST(Redistance, OfACircleIsTheDistanceToItsPolygon) {
  const Mesh m = square_grid(40, 40);
  std::vector<double> phi = sample(m, "((x-0.5)^2+(y-0.5)^2) - 0.09");  // not a distance
  redistance(m, phi, 0.1);
  const Expression d = Expression::parse("sqrt((x-0.5)^2+(y-0.5)^2)-0.3");
  for (Index i = 0; i < m.n_vertices(); ++i) {
    const double exact = d.value(m.point(i), 2);
    if (std::fabs(exact) < 0.08) {
      EXPECT_NEAR(phi[i], exact, 2e-3) << i;  // the polygon's sag, h²/8R
    } else {
      EXPECT_GE(std::fabs(phi[i]), 0.07) << i;
    }
  }
  EXPECT_THROW(redistance(m, phi, 0.0), InputError);
}

TEST(ShiftToArea, RestoresTheAreaByAUniformShift) {
  const Mesh m = square_grid(30, 30);
  std::vector<double> phi = sample(m, "sqrt((x-0.5)^2+(y-0.5)^2)-0.3");
  const double target = enclosed_measure(m, phi);
  std::vector<double> shrunk = sample(m, "sqrt((x-0.5)^2+(y-0.5)^2)-0.28");
  const double c = shift_to_area(m, shrunk, target, 0.1);
  EXPECT_NEAR(c, -0.02, 2e-3);  // the radius given back
  EXPECT_NEAR(enclosed_measure(m, shrunk), target, 1e-12 * target + 1e-15);
  std::vector<double> empty = sample(m, "1");
  EXPECT_EQ(shift_to_area(m, empty, target, 0.1), 0.0);  // out of reach: left as it is
  EXPECT_EQ(empty[0], 1.0);
}

TEST(ShapeErrorL1, IsTheSymmetricDifference) {
  const Mesh m = square_grid(25, 25);
  const Expression disc = Expression::parse("sqrt((x-0.5)^2+(y-0.5)^2)-0.3");
  // the P1 field of the disc itself: only the polygon's sag, 2πR·(2/3)(h²/8R)-ish, far below 1e-3
  EXPECT_LT(shape_error_l1(m, sample(m, "sqrt((x-0.5)^2+(y-0.5)^2)-0.3"), disc), 1e-3);
  // a disc of radius 0.25 against 0.3: the annulus π(0.09 − 0.0625)
  EXPECT_NEAR(shape_error_l1(m, sample(m, "sqrt((x-0.5)^2+(y-0.5)^2)-0.25"), disc), M_PI * 0.0275, 2e-3);
  // the half-plane x < 0.5 against x < 0.52 (linear: exact up to the sub-sampling of none)
  EXPECT_NEAR(shape_error_l1(m, sample(m, "x - 0.5"), Expression::parse("x - 0.52")), 0.02, 1e-12);
  // a translated disc: |A Δ B| ≈ 4R·δ for a small shift δ
  EXPECT_NEAR(shape_error_l1(m, sample(m, "sqrt((x-0.51)^2+(y-0.5)^2)-0.3"), disc), 4 * 0.3 * 0.01, 1e-3);
}

TEST(Characteristics, CarryALinearFieldExactlyUnderARotation) {
  const Mesh m = square_grid(12, 12);
  const std::vector<double> phi = sample(m, "2*x - 3*y + 0.5");
  // rigid rotation about (0.5, 0.5): φ(x, t + dt) = φ(R(−ω dt)(x − c) + c, t)
  const VelocityField v("-(y-0.5)", "x-0.5");
  const P1Interpolator from(m);
  std::vector<double> points = {0.5, 0.5, 0.6, 0.5, 0.45, 0.62, 0.3, 0.7};
  const double dt = 0.3;
  const std::vector<double> out = characteristics_step(from, phi, points, v, 0.0, dt, 16);
  for (size_t i = 0; i < out.size(); ++i) {
    const double x = points[2 * i] - 0.5, y = points[2 * i + 1] - 0.5;
    const double fx = 0.5 + std::cos(dt) * x + std::sin(dt) * y, fy = 0.5 - std::sin(dt) * x + std::cos(dt) * y;
    EXPECT_NEAR(out[i], 2 * fx - 3 * fy + 0.5, 1e-9) << i;  // RK4 with 16 steps of 0.019
  }
}

TEST(Characteristics, TimeDependentVelocityAndBadExpressions) {
  const VelocityField v("t", "0");  // x(t) = x0 + t²/2: the foot of x at t = 2 from t = 1 is x − 1.5
  const double p[2] = {3.0, 0.0};
  const auto foot = v.foot(p, 2.0, 1.0, 1);
  EXPECT_NEAR(foot[0], 1.5, 1e-14);  // RK4 is exact for a velocity linear in time
  EXPECT_THROW(VelocityField("x +", "0"), InputError);
  EXPECT_THROW(VelocityField("0", "s"), InputError);  // only x, y and t
}

}  // namespace
}  // namespace aniso
