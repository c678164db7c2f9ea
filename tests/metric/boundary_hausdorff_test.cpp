// Sizes along curved boundaries from the Hausdorff bound (metric/boundary_hausdorff.hpp).
#include <gtest/gtest.h>

#include <cmath>

#include "mesh/generate.hpp"
#include "metric/boundary_hausdorff.hpp"
#include "metric/eigen.hpp"

namespace aniso {
namespace {

/// A regular N-gon of radius R fanned from its centre: every boundary vertex has curvature 1/R
/// (the circle through three consecutive vertices), the centre none.
Mesh polygon_fan(int n, double radius) {
  Mesh m;
  m.dim = 2;
  m.add_vertex(std::vector<double>{0, 0}.data(), 0, 0);
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n;
    m.add_vertex(std::vector<double>{radius * std::cos(a), radius * std::sin(a)}.data(), 0, 0);
  }
  for (int i = 0; i < n; ++i) {
    m.add_triangle(0, 1 + i, 1 + (i + 1) % n, 0, 0);
    m.add_edge(1 + i, 1 + (i + 1) % n, 1, 0);
  }
  return m;
}

TEST(BoundaryHausdorff, CircleGetsTheChordSizeAlongItsTangentOnly) {
  const double r = 0.3, eps = 1e-4;
  const Mesh m = polygon_fan(26, r);
  const std::vector<double> b = boundary_hausdorff_metric(m, {eps, 45.0, true});
  for (int k = 0; k < 3; ++k) EXPECT_EQ(b[k], 0.0);  // the centre is no boundary vertex
  for (Index v = 1; v < m.n_vertices(); ++v) {
    const SymEigen<2> e = sym_eigen(Sym2::load(&b[3 * v]));
    // h = √(2.4 ε R) along the curve: a chord of √2 h strays 0.6 ε from it
    EXPECT_NEAR(1 / std::sqrt(e.values[1]), std::sqrt(2.4 * eps * r), 1e-9);
    // along the tangent (normal to the radius)
    const double* p = m.point(v);
    EXPECT_NEAR(std::fabs(e.vectors[1][0] * p[0] + e.vectors[1][1] * p[1]), 0.0, 1e-9);
    // across it nothing smaller than the mesh's extent
    EXPECT_GE(1 / std::sqrt(e.values[0]), 2 * r * 0.99);
  }
}

TEST(BoundaryHausdorff, StraightSidesAndCornersGetNone) {
  const Mesh m = square_grid(4, 4);
  const std::vector<double> b = boundary_hausdorff_metric(m, {1e-6, 45.0, true});
  for (double x : b) EXPECT_EQ(x, 0.0);
  // a polygon whose every vertex turns by more than the ridge angle: all corners
  const Mesh tri = polygon_fan(5, 1.0);  // turns by 72°
  for (double x : boundary_hausdorff_metric(tri, {1e-3, 45.0, true})) EXPECT_EQ(x, 0.0);
  // without angle detection the same pentagon is a coarse curve
  const std::vector<double> c = boundary_hausdorff_metric(tri, {1e-3, 45.0, false});
  EXPECT_GT(c[3], 0.0);
}

TEST(BoundaryHausdorff, IntersectionShrinksOnlyAlongTheCurve) {
  const Mesh m = polygon_fan(26, 0.3);
  std::vector<double> metric(3 * m.n_vertices(), 0.0);
  for (Index v = 0; v < m.n_vertices(); ++v) metric[3 * v] = metric[3 * v + 2] = 1 / (0.05 * 0.05);
  const int n = intersect_boundary_hausdorff(m, metric, {1e-4, 45.0, true});
  EXPECT_EQ(n, 26);
  const SymEigen<2> e = sym_eigen(Sym2::load(&metric[3]));
  EXPECT_NEAR(1 / std::sqrt(e.values[1]), std::sqrt(2.4e-4 * 0.3), 1e-9);  // along the curve
  EXPECT_NEAR(1 / std::sqrt(e.values[0]), 0.05, 1e-9);                     // across: the field's
  EXPECT_EQ(metric[0], 1 / (0.05 * 0.05));                                 // the centre untouched
}

TEST(BoundaryHausdorff, SphereGetsTheChordSizeInItsTangentPlane) {
  // the cube's boundary pushed onto the sphere of radius 1 (vertices only: faces stay flat)
  Mesh m = cube_grid(4, 4, 4, std::vector<double>{-1, -1, -1}.data(), std::vector<double>{1, 1, 1}.data());
  for (Index v = 0; v < m.n_vertices(); ++v) {
    double* p = m.point(v);
    const double inf = std::max({std::fabs(p[0]), std::fabs(p[1]), std::fabs(p[2])});
    if (inf < 1 - 1e-12) continue;
    const double l = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    for (int d = 0; d < 3; ++d) p[d] /= l;
    m.vertex_tags[v] = 0;  // no corners: the sphere is smooth
  }
  for (int& r : m.triangle_ref) r = 1;
  const std::vector<double> b = boundary_hausdorff_metric(m, {1e-3, 60.0, true});
  int sized = 0;
  for (Index v = 0; v < m.n_vertices(); ++v) {
    if (b[6 * v] == 0) continue;
    ++sized;
    const SymEigen<3> e = sym_eigen(Sym3::load(&b[6 * v]));
    // the largest normal curvature towards a neighbour is at least the sphere's, 1
    EXPECT_LE(1 / std::sqrt(e.values[2]), std::sqrt(2.4e-3) * 1.0001);
    const double* p = m.point(v);
    EXPECT_NEAR(std::fabs(e.vectors[0][0] * p[0] + e.vectors[0][1] * p[1] + e.vectors[0][2] * p[2]), 1.0, 0.05);
  }
  EXPECT_GT(sized, 40);  // the smooth part of the 98 boundary vertices (the cube's 8 corners turn too sharply)
}

}  // namespace
}  // namespace aniso
