// Corners: from the file, by angle detection, by ref changes; required vertices and edges.
#include <gtest/gtest.h>

#include <cmath>

#include "adapt/adapt_to_metric.hpp"
#include "mesh/check.hpp"
#include "fixtures.hpp"
#include "mesh/generate.hpp"

namespace aniso {
namespace {

/// The unit square with one boundary ref and no corner tags: only angles tell the corners.
Mesh plain_square(int n) {
  Mesh m = square_grid(n, n);
  for (int& r : m.edge_ref) r = 1;
  for (auto& t : m.vertex_tags) t &= static_cast<std::uint8_t>(~kTagCorner);
  return m;
}


bool has_point(const Mesh& m, double x, double y) {
  for (Index v = 0; v < m.n_vertices(); ++v)
    if (m.point(v)[0] == x && m.point(v)[1] == y) return true;
  return false;
}


AdaptToMetricOptions coarsening_options() {
  AdaptToMetricOptions opt;
  opt.hausd = 0.5;  // lax: only the corner rule can keep the corners
  opt.check_each_phase = true;
  opt.log.verbosity = 0;
  return opt;
}

TEST(Corners, AngleDetectionKeepsTheSquaresCorners) {
  const Mesh start = plain_square(12);
  const AdaptToMetricResult r = adapt_to_metric<2>(start, testing::isotropic_metric(start, 0.45), "iso", coarsening_options());
  EXPECT_LT(r.mesh.n_triangles(), start.n_triangles());
  for (double x : {0.0, 1.0})
    for (double y : {0.0, 1.0}) EXPECT_TRUE(has_point(r.mesh, x, y)) << x << "," << y;
  EXPECT_NEAR(aniso::planar_area(r.mesh), 1.0, 1e-12);
}

TEST(Corners, WithoutAngleDetectionAnUntaggedCornerCanGo) {
  const Mesh start = plain_square(12);
  AdaptToMetricOptions opt = coarsening_options();
  opt.detect_angles = false;
  const AdaptToMetricResult r = adapt_to_metric<2>(start, testing::isotropic_metric(start, 0.45), "iso", opt);
  EXPECT_TRUE(check_mesh(r.mesh).ok());
  int corners = 0;
  for (double x : {0.0, 1.0})
    for (double y : {0.0, 1.0}) corners += has_point(r.mesh, x, y) ? 1 : 0;
  EXPECT_LT(corners, 4);           // at least one corner was cut...
  EXPECT_LT(aniso::planar_area(r.mesh), 1.0);    // ...and the area with it
}

TEST(Corners, ARefChangeIsACornerEvenWithoutAngleDetection) {
  // refs 1..4 by side, as square_grid makes them: every side change is a corner
  Mesh start = square_grid(12, 12);
  for (auto& t : start.vertex_tags) t &= static_cast<std::uint8_t>(~kTagCorner);
  AdaptToMetricOptions opt = coarsening_options();
  opt.detect_angles = false;
  const AdaptToMetricResult r = adapt_to_metric<2>(start, testing::isotropic_metric(start, 0.45), "iso", opt);
  for (double x : {0.0, 1.0})
    for (double y : {0.0, 1.0}) EXPECT_TRUE(has_point(r.mesh, x, y)) << x << "," << y;
  EXPECT_NEAR(aniso::planar_area(r.mesh), 1.0, 1e-12);
}

TEST(Required, RequiredVerticesAndEdgesAreNeverTouched) {
  Mesh start = square_grid(8, 8);
  // require the interior vertex (0.5, 0.5) and the bottom edge from (0,0) to (0.125,0)
  Index centre = kNone;
  for (Index v = 0; v < start.n_vertices(); ++v)
    if (start.point(v)[0] == 0.5 && start.point(v)[1] == 0.5) centre = v;
  ASSERT_NE(centre, kNone);
  start.vertex_tags[centre] |= kTagRequired;
  start.edge_tags[0] |= kTagRequiredEntity;  // square_grid's first edge: bottom, from (0,0)
  const double* a = start.point(start.edges[0]);
  const double* b = start.point(start.edges[1]);
  const double ax = a[0], bx = b[0];
  AdaptToMetricOptions opt = coarsening_options();
  // both coarsening (h 0.4) and refinement (h 0.02) pass by them
  for (double h : {0.4, 0.02}) {
    const AdaptToMetricResult r = adapt_to_metric<2>(start, testing::isotropic_metric(start, h), "iso", opt);
    EXPECT_TRUE(has_point(r.mesh, 0.5, 0.5)) << h;
    bool edge_kept = false;
    for (Index e = 0; e < r.mesh.n_edges(); ++e) {
      const double* p = r.mesh.point(r.mesh.edges[2 * e]);
      const double* q = r.mesh.point(r.mesh.edges[2 * e + 1]);
      if (p[1] == 0 && q[1] == 0 && std::min(p[0], q[0]) == std::min(ax, bx) &&
          std::max(p[0], q[0]) == std::max(ax, bx))
        edge_kept = (r.mesh.edge_tags[e] & kTagRequiredEntity) != 0;
    }
    EXPECT_TRUE(edge_kept) << h;
  }
}

}  // namespace
}  // namespace aniso
