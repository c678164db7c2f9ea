// Acceptance cases of the planar engine (issue 2): a 20x20 grid of the unit square adapted
// through 5 cycles of (adapt; re-sample the analytic metric at the new vertices), measured
// against the analytic metric as ../shared/tools/meshcheck.py measures it.
#include <gtest/gtest.h>

#include <cmath>

#include "metric/ellipse.hpp"
#include "adapt/adapt_to_metric.hpp"
#include "analytic.hpp"
#include "mesh/check.hpp"
#include "mesh/generate.hpp"

namespace aniso {
namespace {

using testing::AnalyticReport;
using testing::PlanarMetric;

Mesh run_protocol(const PlanarMetric& metric, int n, int cycles, const AdaptToMetricOptions& opt) {
  Mesh mesh = square_grid(n, n);
  for (int c = 0; c < cycles; ++c) {
    AdaptToMetricResult r = adapt_to_metric<2>(mesh, testing::sample_metric(mesh, metric), "analytic", opt);
    EXPECT_TRUE(r.unmet.empty()) << "cycle " << c + 1 << ": " << r.unmet;
    mesh = std::move(r.mesh);
  }
  return mesh;
}

/// Every boundary edge lies on the side of the square its ref names.
void expect_boundary_on_square(const Mesh& m) {
  for (Index e = 0; e < m.n_edges(); ++e) {
    const double* a = m.point(m.edges[2 * e]);
    const double* b = m.point(m.edges[2 * e + 1]);
    switch (m.edge_ref[e]) {
      case 1: EXPECT_TRUE(a[1] == 0.0 && b[1] == 0.0) << "edge " << e; break;
      case 2: EXPECT_TRUE(a[0] == 1.0 && b[0] == 1.0) << "edge " << e; break;
      case 3: EXPECT_TRUE(a[1] == 1.0 && b[1] == 1.0) << "edge " << e; break;
      case 4: EXPECT_TRUE(a[0] == 0.0 && b[0] == 0.0) << "edge " << e; break;
      default: ADD_FAILURE() << "boundary edge " << e << " lost its ref: " << m.edge_ref[e];
    }
  }
}

AdaptToMetricOptions checked_options() {
  AdaptToMetricOptions opt;
  opt.check_each_phase = true;  // check_mesh after every phase of every cycle
  opt.log.verbosity = 0;
  return opt;
}

TEST(Acceptance2D, Linear2dFiveCycles) {
  const Mesh m = run_protocol(testing::linear_2d_metric, 20, 5, checked_options());
  const AnalyticReport r = testing::analytic_report(m, testing::linear_2d_metric);
  RecordProperty("in_band", std::to_string(r.in_band));
  RecordProperty("q_min", std::to_string(r.q_min));
  EXPECT_EQ(r.inverted, 0);
  EXPECT_NEAR(r.area, 1.0, 1e-12);
  expect_boundary_on_square(m);
  EXPECT_GE(r.in_band, 0.98);
  EXPECT_GE(r.q_min, 0.6);
  EXPECT_GE(r.elements, 0.8 * r.complexity_target);
  EXPECT_LE(r.elements, 1.4 * r.complexity_target);
  std::printf("linear-2d: %ld triangles (%.2f x target), %.2f%% in band, q_min %.3f, q_mean %.3f\n", r.elements,
              r.elements / r.complexity_target, 100 * r.in_band, r.q_min, r.q_mean);
}

// The constant metric with sizes 0.05 and 0.005 at 30° maps the square onto a parallelogram
// whose two acute corners, (1,0) and (0,1), measure 13.1° in the metric. A triangle holding such
// a corner has an angle of at most 13.1° and so a mean-ratio quality of at most 0.383 (the
// isosceles one); and within metric distance 1/(2 tan 6.55°) = 4.4 of the tip the wedge is
// narrower than a unit edge, so every triangle there has a short side. The quality bound of
// the issue (0.6) is asserted outside those two wedge tips, and the corner triangles against
// the 0.383 ceiling.
TEST(Acceptance2D, RotatedConstantFiveCycles) {
  const Mesh m = run_protocol(testing::rotated_2d_metric, 20, 5, checked_options());
  const AnalyticReport r = testing::analytic_report(m, testing::rotated_2d_metric);
  EXPECT_EQ(r.inverted, 0);
  EXPECT_NEAR(r.area, 1.0, 1e-12);
  expect_boundary_on_square(m);
  EXPECT_GE(r.in_band, 0.98);
  EXPECT_GE(r.elements, 0.8 * r.complexity_target);
  EXPECT_LE(r.elements, 1.4 * r.complexity_target);
  const Sym2 M = testing::rotated_2d_metric(Vec2{});
  const Vec2 acute[2] = {Vec2{{1, 0}}, Vec2{{0, 1}}};
  const double tip = 1.0 / (2.0 * std::tan(0.5 * 13.1 * 3.14159265358979323846 / 180.0));
  double q_tip = 1e300, q_other = 1e300;
  long n_tip = 0;
  for (Index t = 0; t < m.n_triangles(); ++t) {
    const Vec2 a = Vec2::load(m.point(m.triangles[3 * t])), b = Vec2::load(m.point(m.triangles[3 * t + 1])),
               c = Vec2::load(m.point(m.triangles[3 * t + 2]));
    bool near_tip = false;
    for (const Vec2& p : {a, b, c})
      for (const Vec2& k : acute) near_tip = near_tip || std::sqrt(quad_form(M, p - k)) < tip;
    const double s = quad_form(M, b - a) + quad_form(M, c - b) + quad_form(M, a - c);
    const double q = 4 * std::sqrt(3.0) * std::sqrt(det(M)) * 0.5 * cross(b - a, c - a) / s;
    if (near_tip) {
      q_tip = std::min(q_tip, q);
      ++n_tip;
    } else {
      q_other = std::min(q_other, q);
    }
  }
  EXPECT_GE(q_other, 0.6);
  EXPECT_GE(q_tip, 0.9 * 0.383);
  EXPECT_LT(n_tip, 40);  // the excluded region is the two wedge tips, nothing more
  std::printf("rotated-2d: %ld triangles (%.2f x target), %.2f%% in band, q_min %.3f at the acute tips "
              "(%ld triangles), %.3f elsewhere\n",
              r.elements, r.elements / r.complexity_target, 100 * r.in_band, q_tip, n_tip, q_other);
}

/// Sizes `across` along the radius about (0.5, 0.5) and `along` around it, at every vertex.
std::vector<double> circles_metric(const Mesh& m, double across, double along) {
  std::vector<double> out;
  for (Index v = 0; v < m.n_vertices(); ++v) {
    const Sym2 g = metric_from_ellipse(across, along, std::atan2(m.point(v)[1] - 0.5, m.point(v)[0] - 0.5));
    out.insert(out.end(), g.m.begin(), g.m.end());
  }
  return out;
}

TEST(Acceptance2D, AFieldWithNoUnitMeshStopsAtTenTimesItsEstimateAndSaysSo) {
  // Sizes 3e-3 across circles and 1 along them: a straight edge along a circle of radius R
  // strays h²/(8R) from it, so the edges that fit the sizes across are about 0.1 long, ten times
  // shorter than the field asks. Ungraded, the splits went on pass after pass (33-40x the
  // estimate in the randomized stress); the refinement now stops at 10x and says why.
  const Mesh start = square_grid(20, 20);
  AdaptToMetricOptions opt = checked_options();
  opt.check_each_phase = false;  // check_mesh at the end: this run is the slowest of the file
  opt.hgrad = -1;
  const AdaptToMetricResult r = adapt_to_metric<2>(start, circles_metric(start, 3e-3, 1.0), "circles", opt);
  EXPECT_TRUE(check_mesh(r.mesh).ok());
  EXPECT_NE(r.unmet.find("stopped at 10 times"), std::string::npos) << r.unmet;
  // the limit holds inside a split round too (one round tripled such a mesh), and the polish
  // after it removes a few cells (measured: 9.94x)
  const double ratio = r.mesh.n_cells() / r.expected_elements;
  EXPECT_GT(ratio, 9.0);
  EXPECT_LT(ratio, 10.1);
}

}  // namespace
}  // namespace aniso
