// aniso stats: the adaptation summary for an existing mesh and metric.
#include <cstdio>

#include "adapt/adapt_to_metric.hpp"
#include "cli.hpp"
#include "core/error.hpp"
#include "report.hpp"

namespace aniso::cli {

namespace {
struct StatsArgs {
  std::string input, metric;
  double h = std::numeric_limits<double>::infinity();
  bool json = false;
  int verbose = 1;
};

int run_stats(const StatsArgs& a) {
  Log log;
  log.verbosity = a.verbose;
  const Mesh mesh = load_mesh(a.input, log);
  const std::vector<double> metric = load_metric(mesh, a.input, a.metric, a.h, log, nullptr);
  if (mesh.dim != 2 && !(mesh.dim == 3 && mesh.n_tetrahedra() > 0))
    throw InputError(a.input, 0, "stats need a planar triangle mesh or a tetrahedral mesh");
  const MeshSummary s = summarize_with_metric(mesh, metric);
  if (a.json)
    std::printf("%s\n", s.json().c_str());
  else
    std::printf("%s", s.text(a.input).c_str());
  return kDone;
}
}  // namespace

Command add_stats(CLI::App& root) {
  auto args = std::make_shared<StatsArgs>();
  CLI::App* app = root.add_subcommand("stats", "edge lengths and quality of a mesh in a metric");
  app->add_option("input", args->input, "mesh (.mesh, .meshb, .msh)")->required();
  app->add_option("--metric", args->metric, "metric at the vertices (default: IN.solb, then IN.sol)");
  app->add_option("--hmax", args->h, "measure against the isotropic size H when there is no metric");
  app->add_flag("--json", args->json, "print one JSON object");
  app->add_option("-v,--verbose", args->verbose, "verbosity");
  return {app, [args] { return run_stats(*args); }};
}

}  // namespace aniso::cli
