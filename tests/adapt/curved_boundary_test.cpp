// A curved boundary (the unit disc): new boundary vertices go on the reconstructed curve and
// removed ones may not take the boundary farther than hausd away.
#include <gtest/gtest.h>

#include <cmath>

#include "metric/ellipse.hpp"
#include "adapt/adapt_to_metric.hpp"
#include "io/mesh_io.hpp"
#include "mesh/check.hpp"
#include "fixtures.hpp"
#include "mesh/generate.hpp"

namespace aniso {
namespace {

/// The unit disc: a grid of [-1,1]² mapped by (x√(1−y²/2), y√(1−x²/2)), which sends the
/// square's sides exactly onto the circle; the four corners become smooth boundary points.
Mesh unit_disc(int n) {
  Mesh m = square_grid(n, n, -1, -1, 1, 1);
  for (Index v = 0; v < m.n_vertices(); ++v) {
    const double x = m.xyz[2 * v], y = m.xyz[2 * v + 1];
    m.xyz[2 * v] = x * std::sqrt(1 - y * y / 2);
    m.xyz[2 * v + 1] = y * std::sqrt(1 - x * x / 2);
    m.vertex_tags[v] &= static_cast<std::uint8_t>(~kTagCorner);
  }
  for (int& r : m.edge_ref) r = 7;  // one curve
  return m;
}

double max_radius_error(const Mesh& m) {
  double e = 0;
  for (Index k = 0; k < 2 * m.n_edges(); ++k) {
    const double* p = m.point(m.edges[k]);
    e = std::max(e, std::fabs(std::hypot(p[0], p[1]) - 1.0));
  }
  return e;
}



TEST(CurvedBoundary, RefinedBoundaryPointsLieOnTheCircle) {
  const Mesh start = unit_disc(8);
  AdaptToMetricOptions opt;
  opt.check_each_phase = true;
  opt.log.verbosity = 0;
  const AdaptToMetricResult r = adapt_to_metric<2>(start, testing::isotropic_metric(start, 0.04), "isotropic", opt);
  EXPECT_TRUE(check_mesh(r.mesh).ok());
  EXPECT_GT(r.mesh.n_edges(), 4 * start.n_edges());  // the boundary was refined
  // The Hermite reconstruction puts new points within O(h^4) of the circle: far below hausd.
  const double err = max_radius_error(r.mesh);
  EXPECT_LT(err, 1e-4) << err;
  // The polygon's area approaches π from below as the chords shorten (sagitta h²/8 per edge).
  const double a = aniso::planar_area(r.mesh);
  EXPECT_LT(std::fabs(a - M_PI), 2e-3) << a;
  // Every boundary edge kept the curve's ref and no corner appeared on the smooth circle.
  for (int ref : r.mesh.edge_ref) EXPECT_EQ(ref, 7);
}

TEST(CurvedBoundary, CoarseningStopsWhereTheChordWouldLeaveTheCircleByMoreThanHausd) {
  const Mesh start = unit_disc(40);
  AdaptToMetricOptions opt;
  opt.hausd = 0.005;
  opt.check_each_phase = true;
  opt.log.verbosity = 0;
  const AdaptToMetricResult r = adapt_to_metric<2>(start, testing::isotropic_metric(start, 0.5), "isotropic", opt);
  EXPECT_TRUE(check_mesh(r.mesh).ok());
  // A chord of length c on the unit circle stands c²/8 from it: hausd 0.005 allows c ≈ 0.2,
  // so at least 2π/0.2 ≈ 31 boundary edges remain although the metric asks for edges of 0.5.
  double longest = 0;
  for (Index e = 0; e < r.mesh.n_edges(); ++e) {
    const double* p = r.mesh.point(r.mesh.edges[2 * e]);
    const double* q = r.mesh.point(r.mesh.edges[2 * e + 1]);
    longest = std::max(longest, std::hypot(q[0] - p[0], q[1] - p[1]));
  }
  EXPECT_GE(r.mesh.n_edges(), 31);
  // each removal is checked against the chord of its two neighbours, so the sagitta of the
  // final chords stays within hausd up to the arc's own curvature over one chord
  EXPECT_LT(longest * longest / 8, 2 * opt.hausd) << longest;
  EXPECT_LT(r.mesh.n_edges(), start.n_edges());  // it did coarsen
  // boundary vertices slide along the reconstructed curve when smoothed: they stay on the
  // circle to the reconstruction's accuracy, far inside hausd
  EXPECT_LT(max_radius_error(r.mesh), 0.01 * opt.hausd);
}

/// Largest distance to the unit circle over 11 points of every boundary edge (ends included).
double max_edge_distance_to_circle(const Mesh& m) {
  double e = 0;
  for (Index k = 0; k < m.n_edges(); ++k) {
    const double* p = m.point(m.edges[2 * k]);
    const double* q = m.point(m.edges[2 * k + 1]);
    for (int i = 0; i <= 10; ++i) {
      const double s = 0.1 * i;
      e = std::max(e, std::fabs(std::hypot(p[0] + s * (q[0] - p[0]), p[1] + s * (q[1] - p[1])) - 1.0));
    }
  }
  return e;
}

TEST(CurvedBoundary, RemovalsAndSlidesTogetherKeepEveryChordWithinHausd) {
  // The square minus a disc of radius 0.2 (a Gmsh mesh, tests/data/hole.msh), sizes 3 along and
  // 0.1 across a direction turning with x: the wall is coarsened, its vertices slide along it.
  // Each collapse checks only its own vertex against the new chord, and a slide lengthens one
  // chord: together they took a wall chord 1.12 hausd from the circle, before the facets carried
  // their drift (Engine::boundary_drift) and slides kept their chords' bulge within hausd.
  const Mesh start = read_mesh(std::string(ANISO_SOURCE_DIR) + "/tests/data/hole.msh");
  std::vector<double> metric;
  for (Index v = 0; v < start.n_vertices(); ++v) {
    const Sym2 g = metric_from_ellipse(3.0, 0.1, 3.0 * start.point(v)[0]);
    metric.insert(metric.end(), g.m.begin(), g.m.end());
  }
  AdaptToMetricOptions opt;
  opt.hausd = 0.005;
  opt.hgrad = -1;
  opt.check_each_phase = true;
  opt.log.verbosity = 0;
  const AdaptToMetricResult r = adapt_to_metric<2>(start, metric, "turning", opt);
  EXPECT_TRUE(check_mesh(r.mesh).ok());
  double worst = 0;
  int wall_edges = 0;
  for (Index k = 0; k < r.mesh.n_edges(); ++k) {
    if (r.mesh.edge_ref[k] != 5) continue;
    ++wall_edges;
    const double* p = r.mesh.point(r.mesh.edges[2 * k]);
    const double* q = r.mesh.point(r.mesh.edges[2 * k + 1]);
    for (int i = 0; i <= 10; ++i) {
      const double x = p[0] + 0.1 * i * (q[0] - p[0]) - 0.5, y = p[1] + 0.1 * i * (q[1] - p[1]) - 0.5;
      worst = std::max(worst, std::fabs(std::hypot(x, y) - 0.2));
    }
  }
  EXPECT_LT(wall_edges, 26) << wall_edges;  // coarsened from the start's 26
  EXPECT_LT(worst, opt.hausd);  // measured: 0.59 hausd
}

TEST(CurvedBoundary, EveryBoundaryEdgeEndsWithinHausdOfTheCircle) {
  // 32 boundary edges of 0.2 (sagitta 5e-3) and a metric of 0.2: only --hausd asks for more
  // boundary vertices, MMG's rule
  const Mesh start = unit_disc(8);
  for (double hausd : {1e-3, 1e-4}) {
    AdaptToMetricOptions opt;
    opt.hausd = hausd;
    opt.check_each_phase = true;
    opt.log.verbosity = 0;
    const AdaptToMetricResult r = adapt_to_metric<2>(start, testing::isotropic_metric(start, 0.2), "isotropic", opt);
    EXPECT_TRUE(check_mesh(r.mesh).ok());
    const double d = max_edge_distance_to_circle(r.mesh);
    EXPECT_LT(d, hausd) << "hausd " << hausd;
    // not far below it either: the rule does not over-refine (sagitta of the longest kept
    // edge at 0.6 hausd, most edges shorter)
    EXPECT_GT(d, 0.2 * hausd) << "hausd " << hausd;
    // the reported deviation is the same measure on the engine's reconstruction
    EXPECT_GT(r.boundary_deviation, 0.5 * d);
    EXPECT_LT(r.boundary_deviation, hausd);
  }
}

TEST(CurvedBoundary, StraightSidesGetNoHausdorffSizes) {
  // a square has no curvature: --hausd changes nothing on it
  const Mesh start = square_grid(6, 6);
  AdaptToMetricOptions loose, tight;
  loose.log.verbosity = tight.log.verbosity = 0;
  loose.hausd = 0.1;
  tight.hausd = 1e-6;
  const AdaptToMetricResult a = adapt_to_metric<2>(start, testing::isotropic_metric(start, 0.3), "iso", loose);
  const AdaptToMetricResult b = adapt_to_metric<2>(start, testing::isotropic_metric(start, 0.3), "iso", tight);
  EXPECT_EQ(a.mesh.n_edges(), b.mesh.n_edges());
  EXPECT_EQ(a.mesh.n_triangles(), b.mesh.n_triangles());
  EXPECT_LT(b.boundary_deviation, 1e-12);  // the chords themselves
}

}  // namespace
}  // namespace aniso
