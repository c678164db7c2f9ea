// aniso render: a picture of a planar mesh coloured by quality in the metric, or by a field.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <vector>

#include "adapt/adapt_to_metric.hpp"
#include "cli.hpp"
#include "io/mesh_io.hpp"
#include "io/surface_picture.hpp"
#include "io/svg.hpp"

namespace aniso::cli {

namespace {
struct RenderArgs {
  std::string input, metric, output, field;
  std::vector<double> window, view;
  int width = 1000;
  int verbose = 1;
};

int run_render(const RenderArgs& a) {
  SvgOptions o;
  if (!a.window.empty()) {
    const auto& w = a.window;
    if (w.size() != 4 || !std::isfinite(w[0] + w[1] + w[2] + w[3]) || !(w[2] > w[0]) || !(w[3] > w[1]))
      throw InputError("--window", 0, "wants X0 Y0 X1 Y1 with X1 > X0 and Y1 > Y0");
    o.window = {w[0], w[1], w[2], w[3]};
  }
  if (a.width < 16 || a.width > 100000) throw InputError("--width", 0, "must be between 16 and 100000 pixels");
  o.width = a.width;
  Log log;
  log.verbosity = a.verbose;
  check_output_path(a.output, {".svg", ".png"});  // before any work
  check_output_is_not_input(a.output, a.input);
  const Mesh mesh = load_mesh(a.input, log);
  if (mesh.dim == 3 && mesh.n_tetrahedra() == 0 && mesh.n_triangles() > 0) {
    // a surface: an orthographic, shaded view (PNG)
    if (a.output.size() < 4 || a.output.substr(a.output.size() - 4) != ".png")
      throw InputError(a.output, 0, "a surface is drawn as .png");
    SurfaceView v;
    v.width = a.width;
    if (!a.view.empty()) {
      if (a.view.size() != 2 || !std::isfinite(a.view[0] + a.view[1])) throw InputError("--view", 0, "wants AZIMUTH ELEVATION in degrees");
      v.azimuth_deg = a.view[0];
      v.elevation_deg = a.view[1];
    }
    write_surface_png(a.output, mesh, v);
    return kDone;
  }
  if (mesh.dim != 2) throw InputError(a.input, 0, "render draws planar meshes and surfaces (not tetrahedra)");
  std::vector<double> quality;
  const bool have_metric = a.field.empty() && (!a.metric.empty() || !default_metric_path(a.input).empty());
  if (!a.field.empty()) {
    if (!a.metric.empty()) throw InputError("--field", 0, "give --field or --metric, not both");
    // a scalar P1 field (u of aniso solve): each triangle coloured by the mean of its vertices,
    // the bar from the field's smallest to its largest value
    std::vector<std::string> warnings;
    const std::vector<VertexField> fields = read_fields(a.field, mesh, &warnings);
    warn_about(log, a.field, warnings);
    if (fields.empty() || fields[0].kind != VertexField::kScalar)
      throw InputError(a.field, 0, "holds no scalar field (render --field draws one value per vertex)");
    const std::vector<double>& u = fields[0].values;
    quality.resize(mesh.n_triangles());
    for (Index t = 0; t < mesh.n_triangles(); ++t)
      quality[t] = (u[mesh.triangles[3 * t]] + u[mesh.triangles[3 * t + 1]] + u[mesh.triangles[3 * t + 2]]) / 3;
    const auto [lo, hi] = std::minmax_element(u.begin(), u.end());
    o.value_min = *lo;
    o.value_max = *hi > *lo ? *hi : *lo + 1;
    o.legend_label = std::filesystem::path(a.field).filename().string();
  } else if (have_metric) {
    try {
      quality = cell_qualities(mesh, load_metric(mesh, a.input, a.metric, 0, log, nullptr));
    } catch (const InputError& e) {
      // A .sol found next to the mesh need not be a metric (`aniso solve` writes the solution
      // u as solution.sol): draw without colours then. A metric given with --metric must load.
      if (!a.metric.empty()) throw;
      log.warn(std::string("not colouring by quality: ") + e.what());
    }
  }
  const std::string ext = a.output.size() > 4 ? a.output.substr(a.output.size() - 4) : "";
  o.title = a.input;
  if (ext == ".png")
    write_png(a.output, mesh, quality, o);
  else if (ext == ".svg")
    write_svg(a.output, mesh, quality, o);
  else
    throw InputError(a.output, 0, "render writes .svg or .png");
  return kDone;
}
}  // namespace

Command add_render(CLI::App& root) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* app = root.add_subcommand("render", "draw a planar mesh as SVG or PNG, coloured by quality, or a surface mesh as a shaded PNG");
  app->add_option("input", args->input, "mesh")->required();
  app->add_option("--metric", args->metric, "metric for the colours (default: IN.solb / IN.sol if present)");
  app->add_option("--field", args->field, "colour by this scalar field instead (.sol, e.g. u.sol of aniso solve)");
  app->add_option("-o,--output", args->output, "picture (.svg or .png)")->required();
  app->add_option("--window", args->window, "X0 Y0 X1 Y1: draw only this rectangle of the plane (a zoom)")
      ->expected(4);
  app->add_option("--width", args->width, "pixels across the picture (default 1000)");
  app->add_option("--view", args->view, "a surface: AZIMUTH ELEVATION of the viewer in degrees (default 30 35)")->expected(2);
  app->add_option("-v,--verbose", args->verbose, "verbosity: -1 silent, 0 warnings and errors only, 1 summary (default), 2 detail");
  return {app, [args] { return run_render(*args); }};
}

}  // namespace aniso::cli
