// aniso hde: adaptation by higher-dimensional embedding (no metric), issue 4.
#include <cmath>
#include <cstdio>
#include <memory>

#include <nlohmann/json.hpp>

#include "adapt/adapt_surface.hpp"
#include "cli.hpp"
#include "core/error.hpp"
#include "io/mesh_io.hpp"
#include "io/svg.hpp"
#include "pipeline/hde.hpp"
#include "report.hpp"

namespace aniso::cli {

namespace {

struct HdeArgs {
  std::string input, function, field, output, svg;
  HdeOptions opt;
  bool no_angle = false, json = false, check = false;
  int verbose = 1;
  std::string surface;  // a surface mesh's exact geometry (HDE in R6)
};

/// aniso hde SURF.mesh: a surface lifted to (x, y, z, s h n) in R6 (adapt_surface.hpp).
int run_hde_surface(HdeArgs& a, const Mesh& in, const Stopwatch& total) {
  if (!a.function.empty() || !a.field.empty() || !a.svg.empty())
    throw InputError(a.input, 0, "a surface mesh is lifted by its normals: --function, --field and --svg are for planar meshes");
  SurfaceHdeOptions so;
  so.surface = a.surface;
  so.scale = a.opt.scale > 0 ? a.opt.scale : so.scale;
  so.target = a.opt.target;
  so.length = a.opt.length;
  so.cycles = std::min(a.opt.cycles, 3);
  so.angle_deg = a.opt.angle_deg;
  so.detect_angles = !a.no_angle;
  so.check_each_phase = a.check;
  so.mesh_source = a.input;
  so.log = a.opt.log;
  const SurfaceHdeResult r = adapt_surface_hde(in, so);
  OutputBatch batch;
  write_mesh(batch.add(a.output), r.mesh);
  batch.commit();
  const SurfaceDistance& d = r.distance;
  if (a.json) {
    nlohmann::json j;
    j["input"] = a.input;
    j["output"] = a.output;
    j["surface"] = a.surface.empty() ? "discrete" : a.surface;
    j["after"] = summary_json(r.after);
    j["lift"] = {{"weight", r.weight}, {"scale", so.scale}, {"length", r.length}, {"lifted_area", r.lifted_area}};
    j["cycles"] = r.cycle_elements;
    j["distance"] = distance_json(d);
    j["seconds_total"] = total.seconds();
    j["targets_met"] = r.unmet.empty();
    std::printf("%s\n", j.dump().c_str());
  } else if (a.verbose >= 1) {
    std::printf("%s", r.after.text("output " + a.output + " (lengths and quality in R6, over L)").c_str());
    std::printf("  lift         (x, y, z, w n), w = s h = %.4g (s %.3g), L %.4g\n", r.weight, so.scale, r.length);
    std::printf("%s", distance_text(d).c_str());
    std::printf("  time         %.3f s\n", total.seconds());
  }
  return finish_outputs(r.unmet);
}

/// The first scalar field of --field, every value finite.
std::vector<double> read_scalar_values(const HdeArgs& a, const Mesh& mesh, const Log& log) {
  std::vector<std::string> warnings;
  const std::vector<VertexField> fields = read_fields(a.field, mesh, &warnings);
  warn_about(log, a.field, warnings);
  for (const VertexField& f : fields)
    if (f.kind == VertexField::kScalar) {
      for (Index v = 0; v < f.size(); ++v)
        if (!std::isfinite(f.values[v]))
          throw InputError(a.field, 0, "vertex " + std::to_string(v + 1) + ": value is not finite");
      return f.values;
    }
  throw InputError(a.field, 0, "holds no scalar field");
}

std::unique_ptr<LiftSource2> make_source(const HdeArgs& a, const Mesh& mesh, const Log& log) {
  if (!a.function.empty() == !a.field.empty()) throw InputError("hde", 0, "give exactly one of --function EXPR and --field IN.sol");
  if (!a.function.empty()) return std::make_unique<ExpressionLift>(Expression::parse(a.function));
  return std::make_unique<FieldLift>(mesh, read_scalar_values(a, mesh, log));
}

int run_hde(HdeArgs& a) {
  a.opt.log.verbosity = a.verbose;
  a.opt.detect_angles = !a.no_angle;
  a.opt.check_each_phase = a.check;
  Stopwatch total;
  if (a.output.empty()) a.output = default_output_path(a.input);
  check_output_path(a.output, {".mesh", ".meshb", ".msh", ".vtu"});  // before any work
  if (!a.svg.empty()) check_output_path(a.svg, {".svg"});
  const Mesh in = load_mesh(a.input, a.opt.log);
  check_output_is_not_input(a.output, a.input);
  if (in.dim == 3 && in.n_tetrahedra() == 0 && in.n_triangles() > 0) return run_hde_surface(a, in, total);
  const bool volume = in.dim == 3 && in.n_tetrahedra() > 0;
  if (!volume && (in.dim != 2 || in.n_triangles() == 0))
    throw InputError(a.input, 0, "hde adapts planar triangle meshes, surfaces and tetrahedral meshes");
  if (volume && !a.svg.empty()) throw InputError("--svg", 0, "pictures are planar");
  if (volume && a.function.empty() == a.field.empty()) throw InputError("hde", 0, "give exactly one of --function EXPR and --field IN.sol");
  std::unique_ptr<LiftSource2> source;
  std::unique_ptr<LiftSource<3>> source3;
  if (volume && !a.function.empty()) source3 = std::make_unique<ExpressionLift3>(Expression::parse(a.function));
  else if (volume) source3 = std::make_unique<FieldLift3>(in, read_scalar_values(a, in, a.opt.log));
  else source = make_source(a, in, a.opt.log);
  const HdeResult r = volume ? adapt_hde_volume(in, *source3, a.opt) : adapt_hde(in, *source, a.opt);
  OutputBatch batch;
  write_mesh(batch.add(a.output), r.mesh);
  if (!a.svg.empty()) {
    PictureOptions po;
    po.title = "aniso hde: " + std::to_string(r.mesh.n_triangles()) + " triangles";
    write_svg(batch.add(a.svg), r.mesh, {}, po);
  }
  batch.commit();
  if (a.json) {
    nlohmann::json j = hde_report_json(r);
    j["seconds_total"] = total.seconds();
    j["targets_met"] = r.unmet.empty();
    std::printf("%s\n", j.dump().c_str());
  } else if (a.verbose >= 1) {
    std::printf("%s", r.after.text("output " + a.output + (volume ? " (lengths and quality in R7, over L)" : " (lengths and quality in R5, over L)")).c_str());
    std::printf("  lift         s_f %.4g  s_g %.4g  L %.4g\n", r.scales.s_f, r.scales.s_g, r.scales.length);
    if (!volume)
      std::printf("  stretching   anisotropy max %.1f mean %.2f; longest edge / height max %.1f mean %.2f\n",
                  r.anisotropy_max, r.anisotropy_mean, r.sigma_max, r.sigma_mean);
    std::printf("  time         %.3f s\n", total.seconds());
  }
  return finish_outputs(r.unmet);
}

}  // namespace

Command add_hde(CLI::App& root) {
  auto args = std::make_shared<HdeArgs>();
  CLI::App* app = root.add_subcommand("hde", "adapt to a function (planar mesh) or a surface by higher-dimensional embedding (no metric)");
  app->add_option("input", args->input, "input planar or surface mesh")->required();
  app->add_option("--function", args->function, "f(x, y), e.g. \"tanh(60*x)-tanh(60*(x-y)-30)\"");
  app->add_option("--field", args->field, "f at the vertices (.sol scalar): ∇f and H recovered");
  app->add_option("--scale", args->opt.scale,
                  "s: lift (x, y, s f, s f_x, s f_y) in the data's units (default: normalised); a surface: (x, y, z, s h n), "
                  "h the mean side of its box (default 0.5)");
  app->add_option("--surface", args->surface, "a surface mesh's exact geometry, the implicit F(x, y, z) = 0 (default: the input made smooth)");
  auto* strength =
      app->add_option("--strength", args->opt.strength, "s0 of the normalised lift (fixed; default: from --area-ratio)")
          ->each([args](const std::string&) { args->opt.area_ratio = 0; });
  // one rule for s0: given both, whichever CLI11 applied last would silently win
  app->add_option("--area-ratio", args->opt.area_ratio,
                  "kappa: s0 chosen on every cycle so that the lifted area is kappa times the planar one (default 4)")
      ->excludes(strength);
  app->add_option("--length", args->opt.length, "target edge length L in R5");
  app->add_option("--target", args->opt.target, "target element count N (L from the lifted area)");
  app->add_option("--cycles", args->opt.cycles, "adaptations, the area measured again each time (default 4)");
  app->add_option("-o,--output", args->output, "output mesh (default IN.o.mesh)");
  app->add_option("--svg", args->svg, "also write a picture");
  app->add_option("--hmin", args->opt.hmin, "planar size floor: no element is asked to be thinner");
  app->add_option("--hausd", args->opt.hausd, "max distance a curved boundary may move");
  app->add_option("--angle", args->opt.angle_deg, "ridge angle in degrees");
  app->add_flag("--no-angle", args->no_angle, "no angle detection");
  app->add_flag("--json", args->json, "print one JSON object");
  app->add_flag("--check", args->check, "validate the mesh after every phase");
  app->add_option("-v,--verbose", args->verbose, "verbosity: -1 silent, 0 warnings and errors only, 1 summary (default), 2 detail");
  return {app, [args] { return run_hde(*args); }};
}

}  // namespace aniso::cli
