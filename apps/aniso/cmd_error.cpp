// aniso error: the P1 interpolation error of a function on a planar mesh (max, L2, H1 semi-norm),
// by dense sampling in every element (pipeline/interpolation_error.hpp), and the stretching σmax.
#include <cstdio>
#include <memory>

#include <nlohmann/json.hpp>

#include "cli.hpp"
#include "core/error.hpp"
#include "core/timer.hpp"
#include "expr/expr.hpp"
#include "fem/norms.hpp"
#include "metric_options.hpp"
#include "pipeline/interpolation_error.hpp"

namespace aniso::cli {

namespace {

struct ErrorArgs {
  std::string input, function;
  InterpolationErrorOptions opt;
  bool json = false;
  int verbose = 1;
};

int run_error(ErrorArgs& a) {
  Log log;
  log.verbosity = a.verbose;
  const Expression e = parse_function_option(a.function);
  const Mesh mesh = load_mesh(a.input, log);
  const bool volume = mesh.dim == 3 && mesh.n_tetrahedra() > 0;
  if (!volume && (mesh.dim != 2 || mesh.n_triangles() == 0))
    throw InputError(a.input, 0, "aniso error measures planar triangle meshes and tetrahedral meshes");
  if (!volume && e.depends_on(2)) throw InputError("--function", 0, "'" + e.text() + "' uses z on a planar mesh");
  Stopwatch sw;
  const InterpolationError r = interpolation_error(mesh, PlanarFunction::from_expression(e, volume ? 3 : 2), a.opt);
  const StretchingStats st = volume ? StretchingStats{} : stretching_stats(mesh);  // (σ: triangles)
  const double seconds = sw.seconds();
  if (a.json) {
    nlohmann::json j;
    j["input"] = a.input;
    j["function"] = e.text();
    j["elements"] = volume ? mesh.n_tetrahedra() : mesh.n_triangles();
    j["vertices"] = mesh.n_vertices();
    j["max"] = r.max;
    j["l2"] = r.l2;
    j["h1_semi"] = r.h1_semi;
    j["max_at"] = volume ? nlohmann::json{r.max_point[0], r.max_point[1], r.max_point[2]} : nlohmann::json{r.max_point[0], r.max_point[1]};
    j["samples"] = r.samples;
    j["sigma_max"] = st.max;
    j["sigma_mean"] = st.mean;
    j["seconds"] = seconds;
    std::printf("%s\n", j.dump().c_str());
  } else {
    std::printf("%s: %ld %s, %ld vertices\n", a.input.c_str(), static_cast<long>(volume ? mesh.n_tetrahedra() : mesh.n_triangles()),
                volume ? "tetrahedra" : "triangles", static_cast<long>(mesh.n_vertices()));
    std::printf("  interpolation error of '%s'\n", e.text().c_str());
    if (volume)
      std::printf("    max      %.6e  at (%.6g, %.6g, %.6g)  (%ld sample points)\n", r.max, r.max_point[0], r.max_point[1],
                  r.max_point[2], r.samples);
    else
      std::printf("    max      %.6e  at (%.6g, %.6g)  (%ld sample points)\n", r.max, r.max_point[0], r.max_point[1], r.samples);
    std::printf("    L2       %.6e\n    H1 semi  %.6e\n", r.l2, r.h1_semi);
    if (!volume) std::printf("  stretching max %.4g mean %.4g\n", st.max, st.mean);
    std::printf("  time         %.3fs\n", seconds);
  }
  return kDone;
}

}  // namespace

Command add_error(CLI::App& root) {
  auto a = std::make_shared<ErrorArgs>();
  CLI::App* app = root.add_subcommand("error", "P1 interpolation error of a function on a planar mesh (max, L2, H1 semi-norm)");
  app->add_option("input", a->input, "mesh (.mesh, .meshb, .msh)")->required();
  app->add_option("--function", a->function, "expression of x, y")->required();
  app->add_option("--order", a->opt.lattice_order, "barycentric lattice order per element for the max (default 8)")
      ->check(CLI::Range(1, 64));
  app->add_option("--refine", a->opt.refine_worst, "elements re-sampled at order 48 (default 64)")->check(CLI::Range(0, 1 << 30));
  app->add_option("--subdivisions", a->opt.subdivisions, "L2/H1: sub-triangles per element side (default 2)")
      ->check(CLI::Range(1, 32));
  app->add_flag("--json", a->json, "print one JSON object");
  app->add_option("-v,--verbose", a->verbose, "verbosity: -1 only the result, 0 and up also warnings");
  return {app, [a] { return run_error(*a); }};
}

}  // namespace aniso::cli
