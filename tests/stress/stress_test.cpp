// Randomized stress of metric-driven adaptation (issue 15): random smooth SPD fields in 2D and
// 3D (directions rotating in space, sizes over up to four decades in 2D and two in 3D, anisotropy
// up to 10⁴ in 2D and 10² in 3D, gradation on or off) on random starts (structured, jittered, a
// Gmsh mesh of a curved domain — tests/data/hole.msh, the square minus a disc — or a mesh already
// adapted to another random field), one adaptation each; after each: the mesh is valid
// (check_mesh), the boundary kept (every boundary facet on its side of the box or on the circle
// within 1e-5, the measure unchanged, or on the curved domain between the disc's and the
// start's), every
// coordinate finite, the count within a band of the metric's estimate — or, for fields that
// change within the output's elements (no unit mesh), the run saying so (run_case) — and no
// exception. A failure prints its seed; ANISO_STRESS_SEED=s replays case s alone,
// ANISO_STRESS_CASES=n changes the number of cases (default 200), ANISO_STRESS_FIRST=s the first
// seed, ANISO_STRESS_VERBOSE=1 prints one line per case.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>

#include "metric/ellipse.hpp"
#include "adapt/adapt_to_metric.hpp"
#include "metric/complexity.hpp"
#include "core/error.hpp"
#include "core/predicates.hpp"
#include "mesh/check.hpp"
#include "io/mesh_io.hpp"
#include "mesh/generate.hpp"

namespace aniso {
namespace {

/// One smooth scalar s(x) in [0, 1]: ½ + ½ sin(k·x + φ), k up to 3π per axis.
struct Wave {
  double k[3], phase;
  double operator()(const double* x, int d) const {
    double a = phase;
    for (int i = 0; i < d; ++i) a += k[i] * x[i];
    return 0.5 + 0.5 * std::sin(a);
  }
};

Wave random_wave(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> k(-3 * M_PI, 3 * M_PI), ph(0, 2 * M_PI);
  return {{k(rng), k(rng), k(rng)}, ph(rng)};
}

/// A random smooth metric field: sizes h_i = hmax · 10^(−decades_i · s_i(x)), directions rotated
/// by angles that vary smoothly in space.
struct RandomField {
  int dim = 2;
  double decades[3] = {0, 0, 0};
  Wave size[3], angle[3];
  double angle_amplitude[3] = {0, 0, 0};

  void sample(const double* x, double* out) const {
    double h[3];
    for (int i = 0; i < dim; ++i) h[i] = std::pow(10.0, -decades[i] * size[i](x, dim));
    if (dim == 2) {
      metric_from_ellipse(h[0], h[1], angle_amplitude[0] * angle[0](x, 2)).store(out);
      return;
    }
    // R = Rz(γ) Ry(β) Rx(α); M = R diag(1/h²) Rᵀ, stored xx xy yy xz yz zz (Medit order)
    const double al = angle_amplitude[0] * angle[0](x, 3), be = angle_amplitude[1] * angle[1](x, 3),
                 ga = angle_amplitude[2] * angle[2](x, 3);
    const double ca = std::cos(al), sa = std::sin(al), cb = std::cos(be), sb = std::sin(be), cg = std::cos(ga),
                 sg = std::sin(ga);
    const double r[3][3] = {{cg * cb, cg * sb * sa - sg * ca, cg * sb * ca + sg * sa},
                            {sg * cb, sg * sb * sa + cg * ca, sg * sb * ca - cg * sa},
                            {-sb, cb * sa, cb * ca}};
    double m[3][3] = {};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        for (int k = 0; k < 3; ++k) m[i][j] += r[i][k] * r[j][k] / (h[k] * h[k]);
    out[0] = m[0][0], out[1] = m[0][1], out[2] = m[1][1], out[3] = m[0][2], out[4] = m[1][2], out[5] = m[2][2];
  }
};

RandomField random_field(std::mt19937_64& rng, int dim) {
  RandomField f;
  f.dim = dim;
  // sizes over up to four (2D) or two (3D) decades, so the axes' exponents are apart by up to
  // 4 decades (anisotropy 10⁴) in 2D and 2 in 3D
  std::uniform_real_distribution<double> dec(0, 4.0), amp(0, 2 * M_PI);
  for (int i = 0; i < dim; ++i) {
    f.decades[i] = dec(rng) * (dim == 3 ? 0.5 : 1.0);
    f.size[i] = random_wave(rng);
    f.angle[i] = random_wave(rng);
    f.angle_amplitude[i] = amp(rng);
  }
  return f;
}

std::vector<double> sample(const Mesh& m, const RandomField& f) {
  const int s = m.dim == 2 ? 3 : 6;
  std::vector<double> out(static_cast<size_t>(m.n_vertices()) * s);
  for (Index v = 0; v < m.n_vertices(); ++v) f.sample(m.point(v), &out[static_cast<size_t>(v) * s]);
  return out;
}

double measure(const Mesh& m) {
  double total = 0;
  if (m.dim == 2) {
    for (Index t = 0; t < m.n_triangles(); ++t) {
      const Index* p = &m.triangles[3 * static_cast<size_t>(t)];
      total += orient2d(m.point(p[0]), m.point(p[1]), m.point(p[2])) / 2;
    }
  } else {
    for (Index t = 0; t < m.n_tetrahedra(); ++t) {
      const Index* p = &m.tetrahedra[4 * static_cast<size_t>(t)];
      total += orient3d(m.point(p[0]), m.point(p[1]), m.point(p[2]), m.point(p[3])) / 6;
    }
  }
  return total;
}

/// Moves interior vertices of a structured start by up to a fifth of the spacing.
void jitter(Mesh& m, int n, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-0.2 / n, 0.2 / n);
  for (Index v = 0; v < m.n_vertices(); ++v) {
    double* x = m.point(v);
    bool interior = true;
    for (int a = 0; a < m.dim; ++a) interior = interior && x[a] > 0 && x[a] < 1;
    if (interior)
      for (int a = 0; a < m.dim; ++a) x[a] += u(rng);
  }
}

/// The curved start: tests/data/hole.msh (made by `gmsh -2 hole.geo -format msh22`), the unit
/// square minus the disc of radius 0.2 at (0.5, 0.5); ref 1 on the square's sides, 5 on the circle.
constexpr double kHoleRadius = 0.2;
Mesh hole_start() { return read_mesh(std::string(ANISO_SOURCE_DIR) + "/tests/data/hole.msh"); }

/// The hole's boundary: ref 1 edges along one side of the square, ref 5 edges on the circle —
/// their ends and midpoints within `hausd` of it, the distance a curved boundary may move
/// (BoundaryOptions::hausd: the engine knows the circle only as the start's polygon, and a wall
/// coarsened by a large field and refined again follows that polygon's reconstruction). The
/// largest distance goes to *deviation.
std::string hole_boundary_problem(const Mesh& m, double hausd, double* deviation) {
  auto off = [](const double* x) { return std::fabs(std::hypot(x[0] - 0.5, x[1] - 0.5) - kHoleRadius); };
  for (Index e = 0; e < m.n_edges(); ++e) {
    const int ref = m.edge_ref[e];
    const double* a = m.point(m.edges[2 * e]);
    const double* b = m.point(m.edges[2 * e + 1]);
    if (ref == 1) {
      bool same_side = false;
      for (int k = 0; k < 2; ++k)
        for (double side : {0.0, 1.0}) same_side = same_side || (a[k] == side && b[k] == side);
      if (!same_side) return "edge " + std::to_string(e) + " (ref 1) left the square's sides";
    } else if (ref == 5) {
      const double mid[2] = {0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])};
      const double worst = std::max({off(a), off(b), off(mid)});
      *deviation = std::max(*deviation, worst);
      if (worst > hausd)
        return "edge " + std::to_string(e) + " (ref 5) is " + std::to_string(worst) + " off the circle (its ends " +
               std::to_string(off(a)) + ", " + std::to_string(off(b)) + ", length " +
               std::to_string(std::hypot(b[0] - a[0], b[1] - a[1])) + ")";
    } else {
      return "edge " + std::to_string(e) + " has ref " + std::to_string(ref);
    }
  }
  return "";
}

/// Every boundary facet on the side of the unit square / cube its ref names (refs 1-4 of
/// square_grid: bottom, right, top, left; 1-6 of cube_grid: x=0, x=1, y=0, y=1, z=0, z=1).
std::string boundary_problem(const Mesh& m) {
  if (m.dim == 2) {
    static const int axis[5] = {0, 1, 0, 1, 0}, side[5] = {0, 0, 1, 1, 0};
    for (Index e = 0; e < m.n_edges(); ++e) {
      const int ref = m.edge_ref[e];
      if (ref < 1 || ref > 4) return "edge " + std::to_string(e) + " has ref " + std::to_string(ref);
      for (int k = 0; k < 2; ++k)
        if (m.point(m.edges[2 * e + k])[axis[ref]] != side[ref])
          return "edge " + std::to_string(e) + " (ref " + std::to_string(ref) + ") left its side";
    }
    return "";
  }
  for (Index f = 0; f < m.n_triangles(); ++f) {
    const int ref = m.triangle_ref[f];
    if (ref < 1 || ref > 6) return "triangle " + std::to_string(f) + " has ref " + std::to_string(ref);
    const int a = (ref - 1) / 2;
    const double side = (ref - 1) % 2;
    for (int k = 0; k < 3; ++k)
      if (m.point(m.triangles[3 * f + k])[a] != side)
        return "triangle " + std::to_string(f) + " (ref " + std::to_string(ref) + ") left its side";
  }
  return "";
}

struct CaseResult {
  std::string failure;  ///< empty: passed
  double count_ratio = 0;
  bool met = false;
  bool out_of_band = false;  ///< unmet, outside [0.3, 3] × the estimate, its field unrealisable (see run_case)
  bool hole = false;           ///< from the curved Gmsh start
  double wall_deviation = 0;   ///< its wall's largest distance from the circle
};

/// One case; `adapted`, when given, receives the adaptation.
CaseResult run_case(std::uint64_t seed, AdaptToMetricResult* adapted = nullptr) {
  std::mt19937_64 rng(seed);
  const int dim = std::uniform_real_distribution<double>(0, 1)(rng) < 0.7 ? 2 : 3;
  const int n = dim == 2 ? std::uniform_int_distribution<int>(3, 20)(rng) : std::uniform_int_distribution<int>(2, 5)(rng);
  Mesh start = dim == 2 ? square_grid(n, n) : cube_grid(n, n, n);
  const double kind = std::uniform_real_distribution<double>(0, 1)(rng);
  const bool hole = dim == 2 && kind >= 0.5 && kind < 0.65;  // the curved Gmsh start
  if (hole) start = hole_start();
  const double target = dim == 2 ? std::uniform_real_distribution<double>(200, 2000)(rng)
                                 : std::uniform_real_distribution<double>(300, 1500)(rng);
  AdaptToMetricOptions o;
  o.log.verbosity = 0;
  o.hgrad = std::uniform_real_distribution<double>(0, 1)(rng) < 0.5 ? 1.3 : -1;
  CaseResult res;
  res.hole = hole;
  auto scaled = [&](const Mesh& m, const RandomField& f) {
    std::vector<double> metric = sample(m, f);
    scale_to_elements(metric, dim, metric_complexity(m, metric), target);
    return metric;
  };
  try {
    if (kind < 0.3) {
      jitter(start, n, rng);
    } else if (kind < 0.5) {  // a start already adapted to another field
      const RandomField first = random_field(rng, dim);
      start = adapt_to_metric(start, scaled(start, first), "first field", o).mesh;
    }
    const RandomField f = random_field(rng, dim);
    // ANISO_STRESS_DUMP=prefix writes the start and its field (prefix.msh, the metric in it) to replay
    // a case with the CLI
    if (const char* dump = std::getenv("ANISO_STRESS_DUMP"))
      write_mesh_with_metric(std::string(dump) + ".msh", start, scaled(start, f));
    const AdaptToMetricResult r = adapt_to_metric(start, scaled(start, f), "random field", o);
    if (std::getenv("ANISO_STRESS_VERBOSE"))
      std::printf("seed %llu: dim %d, start %s n %d kind %.2f, hgrad %g, decades %.2f %.2f %.2f, %d cells, expected %.0f, in band %.3f, q_min %.3f, log-ratio %.3f, unmet '%s'\n",
                  static_cast<unsigned long long>(seed), dim, hole ? "hole" : "grid", n, kind, o.hgrad, f.decades[0], f.decades[1], f.decades[2],
                  static_cast<int>(dim == 2 ? r.mesh.n_triangles() : r.mesh.n_tetrahedra()), r.expected_elements,
                  r.after.in_band, r.after.quality_min, median_edge_log_ratio(r.mesh, r.metric), r.unmet.c_str());
    if (adapted) *adapted = r;
    const MeshCheck check = check_mesh(r.mesh);
    if (!check.ok()) return {"invalid mesh: " + check.summary()};
    for (double x : r.mesh.xyz)
      if (!std::isfinite(x)) return {"a non-finite coordinate"};
    // the curved domain's measure: within the band the wall may move in (hausd) of the exact one
    const double area = measure(r.mesh), exact = 1 - M_PI * kHoleRadius * kHoleRadius;
    if (hole ? !(std::fabs(area - exact) <= 2 * M_PI * kHoleRadius * o.hausd) : std::fabs(area - 1.0) > 1e-9)
      return {"measure " + std::to_string(area)};
    const std::string b = hole ? hole_boundary_problem(r.mesh, o.hausd, &res.wall_deviation) : boundary_problem(r.mesh);
    if (!b.empty()) return {b};
    const Index cells = dim == 2 ? r.mesh.n_triangles() : r.mesh.n_tetrahedra();
    res.count_ratio = cells / r.expected_elements;
    res.met = r.unmet.empty();
    // One pass from a start that may be much coarser or finer than the field, the metric known at
    // the start's vertices only: a wide band, for a count that ran away or collapsed. A run that
    // says it met its targets must be in it. A strongly anisotropic field whose directions turn
    // within one long size has no unit mesh, and the engine splits until its pass budget ends
    // (at anisotropy up to 10³, 17 of 200 cases, all ungraded with aspect ratios over 50, up to
    // 9.8x the estimate; at 10⁴ up to 40x), or, since, until it holds 10 times the estimate
    // (adapt_to_metric's kRunawayFactor; the last pass may overshoot). The default gradation does
    // not prevent it: it grows each size with the distance along its own axis, which bounds how
    // fast sizes change, not how fast axes turn (seeds 688 and 912 of the 1000-case run, graded,
    // ended at 5.5x and 3.0x). Such a run must say so (unmet), stay below 20x (no runaway), and
    // its field must measurably change within the output's elements: a median edge log-ratio of
    // at least 2 (its sizes change by 2.7x or more across half of the edges; of 1000 cases, the
    // 131 outside the band had 2.69 to 10.5). A necessary sign, not a proof: the runs that met
    // their targets had up to 1.65 graded, 2.58 ungraded (22 of 637 above 2).
    const bool in_band = res.count_ratio > 0.3 && res.count_ratio < 3.0;
    res.out_of_band = !in_band;
    if (!in_band) {
      const double log_ratio = median_edge_log_ratio(r.mesh, r.metric);
      if (res.met || !(res.count_ratio < 20) || !(log_ratio >= 2.0)) {
        char why[160];
        std::snprintf(why, sizeof why, ", hgrad %g, median edge log-ratio %.2f)", o.hgrad, log_ratio);
        return {"count " + std::to_string(cells) + " for " + std::to_string(r.expected_elements) + " expected (" +
                    (res.met ? "reported as met" : r.unmet) + why,
                res.count_ratio};
      }
    }
  } catch (const std::exception& e) {
    return {std::string("exception: ") + e.what()};
  }
  return res;
}

TEST(Stress, GradedFieldsThatChangeWithinTheirElementsSaySoAndTheAdviceHolds) {
  // The two graded cases of the 1000-case run that ended outside [0.3, 3] x the estimate (5.5x
  // and 3.0x, not settled): their median edge log-ratio is 5.6 and 3.7. The run says that the
  // field changes within its elements and names the gradation that bounds turns; that gradation,
  // on the output as the next start, settles with the edges in band (measured: 99.99% and
  // 99.98%, with 82k and 29k triangles).
  for (std::uint64_t seed : {688, 912}) {
    AdaptToMetricResult r;
    const CaseResult c = run_case(seed, &r);
    EXPECT_EQ(c.failure, "") << "seed " << seed;
    EXPECT_TRUE(c.out_of_band) << "seed " << seed;
    EXPECT_NE(r.unmet.find("changes within its elements"), std::string::npos) << "seed " << seed << ": " << r.unmet;
    EXPECT_NE(r.unmet.find("--hgrad-space metric"), std::string::npos) << r.unmet;
    AdaptToMetricOptions o;
    o.log.verbosity = 0;
    o.hgrad_space = GradationSpace::kMetric;
    const AdaptToMetricResult again = adapt_to_metric(r.mesh, r.metric, "graded in metric space", o);
    EXPECT_TRUE(check_mesh(again.mesh).ok()) << "seed " << seed;
    EXPECT_EQ(again.unmet, "") << "seed " << seed;
    EXPECT_GE(again.after.in_band, 0.99) << "seed " << seed;
    EXPECT_LT(median_edge_log_ratio(again.mesh, again.metric), 1.0) << "seed " << seed;
  }
}

TEST(Stress, RandomFieldsAndStarts) {
  const char* one = std::getenv("ANISO_STRESS_SEED");
  const char* count = std::getenv("ANISO_STRESS_CASES");
  const char* from = std::getenv("ANISO_STRESS_FIRST");  // the first seed of a run (default 1)
  const std::uint64_t first = one ? std::strtoull(one, nullptr, 10) : from ? std::strtoull(from, nullptr, 10) : 1;
  // 200 by default keeps make test near its 10 minutes (about 150 s here; 300 took 225 s once
  // anisotropy 10⁴ and the curved start were in); the 1000-case run is recorded in
  // bench/RESULTS.md ("robustness")
  const int cases = one ? 1 : count ? std::atoi(count) : 200;
  int failures = 0, met = 0, out_of_band = 0, holes = 0;
  double ratio_min = 1e300, ratio_max = 0, wall = 0;
  for (int c = 0; c < cases; ++c) {
    const std::uint64_t seed = first + static_cast<std::uint64_t>(c);
    const CaseResult r = run_case(seed);
    if (!r.failure.empty()) {
      ++failures;
      ADD_FAILURE() << "seed " << seed << " (replay: ANISO_STRESS_SEED=" << seed << "): " << r.failure;
      continue;
    }
    met += r.met;
    out_of_band += r.out_of_band;
    holes += r.hole;
    wall = std::max(wall, r.wall_deviation);
    if (r.out_of_band) continue;
    ratio_min = std::min(ratio_min, r.count_ratio);
    ratio_max = std::max(ratio_max, r.count_ratio);
  }
  char ratios[80] = "none";
  if (ratio_max > 0) std::snprintf(ratios, sizeof ratios, "[%.3f, %.3f]", ratio_min, ratio_max);
  std::printf("[ stress   ] %d cases, %d failures, %d met every target; %d runs reported unmet with a count "
              "outside [0.3, 3] x the estimate on a field that changes within its elements; the others' count / estimate in %s; %d from the curved Gmsh start, "
              "their wall within %.1e of the circle\n",
              cases, failures, met, out_of_band, ratios, holes, wall);
  EXPECT_EQ(failures, 0);
}

}  // namespace
}  // namespace aniso
