// aniso stats: the adaptation summary for an existing mesh and metric, with what a checker of
// the benchmark protocol also reports: the area or volume covered, and the metric's complexity
// C = ∫√det M with the element count a unit mesh of it has (elements / that = the protocol's
// "elements over target").
#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "adapt/adapt_surface.hpp"
#include "adapt/adapt_to_metric.hpp"
#include "cli.hpp"
#include "core/error.hpp"
#include "io/mesh_io.hpp"
#include "mesh/measure.hpp"
#include "metric/complexity.hpp"
#include "report.hpp"

namespace aniso::cli {

namespace {
struct StatsArgs {
  std::string input, metric;
  double h = std::numeric_limits<double>::infinity();
  std::string surface;  // a surface mesh: also its distance to F = 0
  bool json = false;
  int verbose = 1;
};

/// A surface mesh: lengths and quality (Euclidean, or in its 3×3 metric), its area, and with
/// --surface its distance to F = 0 both ways.
int surface_stats(const StatsArgs& a, const Mesh& mesh, const std::vector<double>& metric, const std::string& source) {
  const MeshSummary s = summarize_surface(mesh, metric, a.input);
  double area = 0;
  for (Index t = 0; t < mesh.n_triangles(); ++t) {
    const Vec3 p = Vec3::load(mesh.point(mesh.triangles[3 * t])), q = Vec3::load(mesh.point(mesh.triangles[3 * t + 1])),
               r = Vec3::load(mesh.point(mesh.triangles[3 * t + 2]));
    area += 0.5 * norm(cross(q - p, r - p));
  }
  SurfaceDistance d;
  if (!a.surface.empty()) d = surface_distance_to(mesh, a.surface);
  if (a.json) {
    nlohmann::json j = summary_json(s);
    j["area"] = area;
    j["metric"] = metric.empty() ? "euclidean" : source;
    if (!a.surface.empty())
      j["distance"] = distance_json(d);
    std::printf("%s\n", j.dump().c_str());
  } else {
    std::printf("metric  %s\n%s", source.c_str(), s.text(a.input + " (a surface)").c_str());
    std::printf("  area         %.12g\n", area);
    if (!a.surface.empty())
      std::printf("  distance     to %s: max %.3g mean %.3g, surface to mesh max %.3g; normals within %.1f deg\n",
                  a.surface.c_str(), d.to_surface_max, d.to_surface_mean, d.to_mesh_max, d.normal_angle_max_deg);
  }
  return kDone;
}

int run_stats(const StatsArgs& a) {
  Log log;
  log.verbosity = a.verbose;
  const Mesh loaded = load_mesh(a.input, log);
  const FlatMesh flat = flatten_if_planar(loaded);  // a planar mesh in Dimension 3: measured as planar
  const Mesh& mesh = flat.flat ? flat.mesh : loaded;
  // Without any metric (no file, no --hmax) the figures are Euclidean: lengths as they are,
  // quality in the identity metric.
  std::string used;
  std::vector<double> metric = load_metric(loaded, a.input, a.metric, std::isfinite(a.h) ? a.h : 1.0, log, &used);
  if (flat.flat) metric = planar_block(metric);
  const bool euclidean = used.empty() && !std::isfinite(a.h);
  const std::string source = euclidean ? "none (Euclidean lengths and quality)" : used.empty() ? "--hmax " + number(a.h) : used;
  const bool volume = mesh.dim == 3 && mesh.n_tetrahedra() > 0;
  if (!volume && mesh.dim == 3 && mesh.n_triangles() > 0) return surface_stats(a, mesh, euclidean ? std::vector<double>() : metric, source);
  if (!volume && mesh.dim != 2) throw InputError(a.input, 0, "stats need a planar triangle mesh, a surface mesh or a tetrahedral mesh");
  if (!a.surface.empty()) throw InputError("--surface", 0, "for surface meshes");
  // Both summaries first validate the mesh (check_mesh: exact orientation, at most two cells
  // per facet): an inverted, degenerate or non-manifold mesh is refused with exit 2.
  const MeshSummary s = summarize_with_metric(mesh, metric);
  const int d = volume ? 3 : 2;
  const double measure = volume ? tetrahedra_volume(mesh) : planar_area(mesh);
  const double complexity = metric_complexity(mesh, metric);
  const double expected = expected_element_count(d, complexity);
  if (a.json) {
    nlohmann::json j = summary_json(s);
    j["measure"] = measure;
    j["complexity"] = complexity;
    j["expected_elements"] = expected;
    j["elements_over_expected"] = s.elements / expected;
    j["metric"] = euclidean ? "euclidean" : source;
    std::printf("%s\n", j.dump().c_str());
  } else {
    std::printf("metric  %s\n%s", source.c_str(), s.text(a.input).c_str());
    std::printf("  %-12s %.12g\n", volume ? "volume" : "area", measure);
    std::printf("  complexity   %.6g: a unit mesh has about %.0f elements (this one %.3f x that)\n", complexity,
                expected, s.elements / expected);
  }
  return kDone;
}
}  // namespace

Command add_stats(CLI::App& root) {
  auto args = std::make_shared<StatsArgs>();
  CLI::App* app = root.add_subcommand("stats", "edge lengths and quality of a mesh in a metric, its measure, the metric's complexity");
  app->add_option("input", args->input, "mesh (.mesh, .meshb, .msh)")->required();
  app->add_option("--metric", args->metric, "metric at the vertices (default: IN.solb, then IN.sol)");
  app->add_option("--hmax", args->h, "measure against the isotropic size H when there is no metric");
  app->add_option("--surface", args->surface, "a surface mesh: also its distance to the implicit surface F(x, y, z) = 0");
  app->add_flag("--json", args->json, "print one JSON object");
  app->add_option("-v,--verbose", args->verbose, "verbosity: -1 only the result, 0 and up also warnings");
  return {app, [args] { return run_stats(*args); }};
}

}  // namespace aniso::cli
