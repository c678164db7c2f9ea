// aniso demo: a real adaptation of a built-in example, no input files needed.
//
// The unit square (20 x 20 grid) adapted to a circular boundary layer: across the circle of
// radius 0.3 about (0.5, 0.5) the size is 0.002, growing linearly with the distance to the
// circle (slope 0.3) up to 0.08, and the size along the circle is 0.04 — an anisotropy of 20
// on the circle. Four cycles of (sample the metric at the vertices; adapt).
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "adapt/adapt_to_metric.hpp"
#include "cli.hpp"
#include "io/mesh_io.hpp"
#include "io/svg.hpp"
#include "io/vtu.hpp"
#include "mesh/generate.hpp"
#include "report.hpp"

namespace aniso::cli {

namespace {

struct DemoArgs {
  std::string outdir = "demo-out";
  int cycles = 4;
  int verbose = 1;
};

Sym2 circle_layer_metric(double x, double y) {
  const double dx = x - 0.5, dy = y - 0.5;
  const double r = std::hypot(dx, dy);
  const double hn = std::min(0.002 + 0.3 * std::fabs(r - 0.3), 0.08);
  const double ht = std::min(0.04, std::max(hn, 0.04));
  const double nx = r > 1e-12 ? dx / r : 1.0, ny = r > 1e-12 ? dy / r : 0.0;
  const double ln = 1.0 / (hn * hn), lt = 1.0 / (ht * ht);
  Sym2 m;
  m.m[0] = ln * nx * nx + lt * ny * ny;
  m.m[1] = (ln - lt) * nx * ny;
  m.m[2] = ln * ny * ny + lt * nx * nx;
  return m;
}

int run_demo(const DemoArgs& a) {
  Mesh mesh = square_grid(20, 20);
  AdaptToMetricOptions opt;
  opt.log.verbosity = a.verbose;
  AdaptToMetricResult res;
  PhaseTimes times;
  Stopwatch total;
  std::printf("aniso demo: unit square, circular boundary layer (size 0.002 across, 0.04 along)\n");
  for (int c = 1; c <= a.cycles; ++c) {
    std::vector<double> metric(3 * static_cast<size_t>(mesh.n_vertices()));
    for (Index v = 0; v < mesh.n_vertices(); ++v)
      circle_layer_metric(mesh.point(v)[0], mesh.point(v)[1]).store(&metric[3 * static_cast<size_t>(v)]);
    Stopwatch sw;
    res = adapt_to_metric<2>(mesh, metric, "demo metric", opt);
    for (auto& p : res.times.phases()) times.add(p.first, p.second);
    std::printf("cycle %d: %7lld triangles, %.2f%% of edges in [0.71, 1.41], quality worst %.3f mean %.3f, %.3f s\n", c,
                static_cast<long long>(res.after.elements), 100 * res.after.in_band, res.after.quality_min, res.after.quality_mean,
                sw.seconds());
    mesh = res.mesh;
  }
  std::filesystem::create_directories(a.outdir);
  const std::string stem = (std::filesystem::path(a.outdir) / "demo").string();
  const std::vector<double> q = cell_qualities(res.mesh, res.metric);
  OutputBatch batch;
  write_mesh(batch.add(stem + ".mesh"), res.mesh);
  write_medit_sol(batch.add(stem + ".sol"), 2, {metric_field(res.metric, 2)});
  write_vtu(batch.add(stem + ".vtu"), res.mesh, {tensor_array("metric", res.metric, 2)}, {{"quality", 1, q}});
  SvgOptions so;
  so.title = "aniso demo: circular boundary layer, " + std::to_string(res.mesh.n_triangles()) + " triangles";
  write_svg(batch.add(stem + ".svg"), res.mesh, q, so);
  batch.commit();
  std::printf("%s", adapt_report_text(adapt_run(res), times, total.seconds(), "demo cycle input", stem + ".mesh").c_str());
  std::printf("wrote %s.mesh, %s.sol, %s.vtu, %s.svg\n", stem.c_str(), stem.c_str(), stem.c_str(), stem.c_str());
  return res.unmet.empty() ? kDone : kUnmet;
}

}  // namespace

Command add_demo(CLI::App& root) {
  auto args = std::make_shared<DemoArgs>();
  CLI::App* app = root.add_subcommand("demo", "adapt a built-in example and write mesh, .vtu and .svg");
  app->add_option("-o,--output", args->outdir, "output directory (default demo-out)");
  app->add_option("--cycles", args->cycles, "adaptation cycles (default 4)")->check(CLI::Range(1, 20));
  app->add_option("-v,--verbose", args->verbose, "verbosity: -1 silent, 0 warnings and errors only, 1 summary (default), 2 detail");
  return {app, [args] { return run_demo(*args); }};
}

}  // namespace aniso::cli
