// aniso metric: a metric field from a function, a P1 field, the mesh itself (natural), a level set
// (interface), closed-form sizes or tensor entries (analytic), or by intersecting two metrics.
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>

#include "cli.hpp"
#include "core/error.hpp"
#include "expr/expr.hpp"
#include "io/mesh_io.hpp"
#include "metric/analytic_metric.hpp"
#include "metric/clip.hpp"
#include "metric/complexity.hpp"
#include "metric/interface_metric.hpp"
#include "metric/intersect.hpp"
#include "metric/natural_metric.hpp"
#include "metric/spd.hpp"
#include "metric_options.hpp"
#include "pipeline/function_hessian.hpp"

namespace aniso::cli {

void add_hessian_options(CLI::App* app, HessianCliArgs& a, bool with_bounds) {
  a.target_opt = app->add_option("--target", a.target, "element count N of the metric's unit mesh (L^p optimum)");
  a.err_opt = app->add_option("--err", a.err, "max-norm interpolation error ε instead of a count (BAMG's -err)")
                  ->excludes(a.target_opt);
  a.norm_opt = app->add_option("--norm", a.norm, "p of the L^p norm minimised with --target (default 2)");
  a.error_norm_opt = app->add_option("--error-norm", a.error_norm,
                                     "error controlled: linf (max norm), l2 (L^p of the value, default), h1 (gradient)")
                         ->check(CLI::IsMember({"linf", "l2", "h1"}));
  app->add_flag("--iso", a.iso, "isotropic metric: the largest curvature in every direction (BAMG's -iso)");
  app->add_option("--recovery", a.recovery, "Hessian recovery from vertex values: lsq (default) or l2")
      ->check(CLI::IsMember({"lsq", "l2"}));
  app->add_option("--hessian", a.hessian, "with --function: recovered (from vertex values; the default on planar meshes) or exact (the default on tetrahedra)")
      ->check(CLI::IsMember({"recovered", "exact"}));
  app->add_flag("--no-check", a.no_check, "with --function: no element sampling for under-resolved features");
  if (!with_bounds) return;
  app->add_option("--hmin", a.hmin, "smallest size");
  app->add_option("--hmax", a.hmax, "largest size (default: the bounding box's largest extent)");
  auto* hgrad = app->add_option("--hgrad", a.hgrad, "gradation (default 1.3; -1: off)");
  app->add_option("--ratio", a.ratio, "BAMG's name of the gradation (same as --hgrad)")->excludes(hgrad);
  app->add_option("--anisomax", a.anisomax, "largest aspect ratio of the metric (BAMG's -anisomax)");
}

HessianMetricOptions hessian_metric_options(const HessianCliArgs& a) {
  return hessian_metric_options(a, a.target_opt && a.target_opt->count() > 0, a.err_opt && a.err_opt->count() > 0,
                                a.norm_opt && a.norm_opt->count() > 0);
}

namespace {

struct MetricArgs {
  std::string input, output, field, function, interface_field;
  bool natural = false;
  std::vector<std::string> intersect, background;
  std::vector<std::string> sizes, axes, tensor;
  std::string angle;
  double layers = 0, width = 0;
  HessianCliArgs h;
  int verbose = 1;
  CLI::Option *interface_opt = nullptr, *layers_opt = nullptr;
};

/// The scalar field of a .sol / .msh file for `mesh`, every value finite.
std::vector<double> read_scalar_field(const Mesh& mesh, const std::string& path, const Log& log) {
  std::vector<std::string> warnings;
  const std::vector<VertexField> fields = read_fields(path, mesh, &warnings);
  warn_about(log, path, warnings);
  for (const VertexField& f : fields) {
    if (f.kind != VertexField::kScalar) continue;
    for (Index v = 0; v < f.size(); ++v)
      if (!std::isfinite(f.values[v]))
        throw InputError(path, 0, "vertex " + std::to_string(v + 1) + ": value " + number(f.values[v]) + " is not finite");
    return f.values;
  }
  throw InputError(path, 0, "holds no scalar field");
}

/// The mesh's cell dimension for metrics: 2 (planar triangles) or 3 (tetrahedra).
int metric_dim(const Mesh& mesh, const std::string& path) {
  if (mesh.dim == 2 && mesh.n_triangles() > 0 && mesh.n_tetrahedra() == 0) return 2;
  if (mesh.dim == 3 && mesh.n_tetrahedra() > 0) return 3;
  throw InputError(path, 0, "metrics need a planar triangle mesh or a tetrahedral mesh");
}

/// Vertex Hessians of the expression, with the under-resolution check (function_hessian.hpp),
/// on planar and tetrahedral meshes alike.
std::vector<double> expression_hessians(const Mesh& mesh, const Expression& e, const HessianCliArgs& a, Index* flagged) {
  const int dim = mesh.dim == 3 && mesh.n_tetrahedra() > 0 ? 3 : 2;
  const FunctionHessian fh = function_hessians(mesh, PlanarFunction::from_expression(e, dim), &e, function_hessian_options(a, dim));
  *flagged = fh.n_flagged;
  return fh.hessians;
}

std::vector<double> hessian_mode(const Mesh& mesh, const MetricArgs& a, const Log& log, std::string* unmet, std::string* note) {
  const HessianMetricOptions mo = hessian_metric_options(a.h);
  Index flagged = 0;
  std::vector<double> hessians;
  if (!a.function.empty()) {
    hessians = expression_hessians(mesh, parse_function_option(a.function), a.h, &flagged);
  } else {
    const std::vector<double> u = read_scalar_field(mesh, a.field, log);
    hessians = recover_derivatives(mesh, u, recovery_options(a.h)).hessian;
    clear_roundoff_curvature(mesh, u, hessians);
  }
  const HessianMetricResult r = hessian_metric_field(mesh, hessians, mo);
  *unmet = r.unmet;
  char buf[200];
  std::snprintf(buf, sizeof buf, "%s; %ld under-resolved elements; %d scale rounds", r.zero_tensor ? "zero Hessian: hmax sizes" : "Hessian metric",
                static_cast<long>(flagged), r.rounds);
  *note = buf;
  return r.metric;
}

/// The background metric of the interface mode: natural (default), uniform H, or a file.
std::vector<double> background_metric(const Mesh& mesh, const MetricArgs& a, const Log& log) {
  if (a.background.empty() || a.background[0] == "natural") {
    if (a.background.size() > 1) throw InputError("--background", 0, "natural takes no value");
    return natural_metric(mesh);
  }
  if (a.background[0] == "uniform") {
    double h = 0;
    if (a.background.size() != 2 || !(std::sscanf(a.background[1].c_str(), "%lf", &h) == 1 && h > 0 && std::isfinite(h)))
      throw InputError("--background", 0, "uniform needs a size H > 0, e.g. --background uniform 0.05");
    const int d = mesh.dim, s = sym_size(d);
    std::vector<double> m(static_cast<std::size_t>(mesh.n_vertices()) * s, 0.0);
    for (Index v = 0; v < mesh.n_vertices(); ++v)
      for (int i = 0; i < d; ++i) m[static_cast<std::size_t>(v) * s + Sym3::at(i, i)] = 1.0 / (h * h);
    return m;
  }
  if (a.background.size() != 1) throw InputError("--background", 0, "natural, uniform H or FILE.sol");
  return load_metric(mesh, a.input, a.background[0], HUGE_VAL, log, nullptr);
}

std::vector<double> interface_mode(const Mesh& mesh, const MetricArgs& a, const Log& log) {
  if (!(a.layers_opt->count() > 0) || !(a.layers > 0)) throw InputError("--layers", 0, "the interface needs --layers P > 0");
  if (!(a.width > 0)) throw InputError("--width", 0, "the interface needs --width ε > 0 (the half width, a length)");
  if (a.interface_field.empty() == a.function.empty())
    throw InputError("--interface", 0, "give the level set as --interface FIELD.sol or as --interface --function EXPR");
  InterfaceMetricOptions io;
  io.layers = a.layers;
  io.width = a.width;
  const std::vector<double> m0 = background_metric(mesh, a, log);
  if (!a.function.empty()) return interface_metric(mesh, parse_function_option(a.function), m0, io);
  return interface_metric(mesh, read_scalar_field(mesh, a.interface_field, log), m0, io, recovery_options(a.h));
}

/// --sizes H1 H2 [H3] [--angle θ | --axes ...] or --tensor m11 m12 m22 [m13 m23 m33]: expressions
/// evaluated at the vertices (metric/analytic_metric.hpp).
std::vector<double> analytic_mode(const Mesh& mesh, const MetricArgs& a) {
  auto parse_all = [](const std::vector<std::string>& texts, const char* option) {
    std::vector<Expression> out;
    for (const std::string& t : texts) out.push_back(parse_function_option(t, option));
    return out;
  };
  AnalyticMetric spec;
  spec.sizes = parse_all(a.sizes, "--sizes");
  spec.directions = parse_all(a.axes, "--axes");
  spec.tensor = parse_all(a.tensor, "--tensor");
  if (!a.angle.empty()) spec.angle.push_back(parse_function_option(a.angle, "--angle"));
  return analytic_metric_field(mesh, spec);
}

std::vector<double> intersect_mode(const Mesh& mesh, const MetricArgs& a, const Log& log) {
  const std::vector<double> m1 = load_metric(mesh, a.input, a.intersect[0], HUGE_VAL, log, nullptr);
  const std::vector<double> m2 = load_metric(mesh, a.input, a.intersect[1], HUGE_VAL, log, nullptr);
  validate_metric_field(mesh.dim, m1, a.intersect[0]);
  validate_metric_field(mesh.dim, m2, a.intersect[1]);
  return intersect_metric_fields(mesh.dim, m1, m2);
}

int run_metric(MetricArgs& a) {
  Log log;
  log.verbosity = a.verbose;
  const bool interface_mode_on = a.interface_opt->count() > 0;
  const bool analytic = !a.sizes.empty() || !a.tensor.empty();
  const int modes = (!a.field.empty() || (!a.function.empty() && !interface_mode_on)) + a.natural + interface_mode_on +
                    !a.intersect.empty() + analytic;
  if (!analytic && (!a.angle.empty() || !a.axes.empty()))
    throw InputError(a.angle.empty() ? "--axes" : "--angle", 0, "sets the axes of --sizes, which is missing");
  if (modes != 1)
    throw InputError("aniso metric", 0,
                     "give exactly one of --function/--field (Hessian), --natural, --interface, --sizes/--tensor, --intersect");
  if (!a.field.empty() && !a.function.empty()) throw InputError("--field", 0, "give --field or --function, not both");
  check_output_path(a.output, {".sol", ".solb"});  // before any work
  check_output_is_not_input(a.output, a.input);
  for (const std::string& p : {a.field, a.interface_field})
    if (!p.empty()) check_output_is_not_input(a.output, p);
  for (const std::string& p : a.intersect) check_output_is_not_input(a.output, p);
  const Mesh mesh = load_mesh(a.input, log);
  const int d = metric_dim(mesh, a.input);
  std::string unmet, note;
  std::vector<double> m;
  if (a.natural) {
    NaturalMetricOptions no;
    no.layers = a.layers_opt->count() > 0 ? a.layers : 0.0;
    if (a.layers_opt->count() > 0 && !(a.layers > 0)) throw InputError("--layers", 0, "must be > 0");
    m = natural_metric(mesh, no);
    note = "natural metric";
  } else if (interface_mode_on) {
    m = interface_mode(mesh, a, log);
    note = "interface metric";
  } else if (!a.intersect.empty()) {
    m = intersect_mode(mesh, a, log);
    note = "intersection";
  } else if (analytic) {
    m = analytic_mode(mesh, a);
    note = "analytic metric";
  } else {
    m = hessian_mode(mesh, a, log, &unmet, &note);
  }
  if (a.natural || interface_mode_on || !a.intersect.empty() || analytic) {
    // The Hessian mode bounds its own sizes; the others take --hmin/--hmax/--anisomax as given.
    ClipOptions clip;
    clip.hmin = a.h.hmin;
    clip.hmax = a.h.hmax;
    clip.max_aspect = a.h.anisomax;
    clip_metric_field(d, m, clip);
  }
  validate_metric_field(d, m, "the computed metric");
  OutputBatch batch;
  write_medit_sol(batch.add(a.output), d, {metric_field(m, d)});
  batch.commit();
  if (a.verbose >= 1)
    std::printf("aniso metric: %s: %ld vertices, complexity %.6g (about %.0f elements): %s\n", a.output.c_str(),
                static_cast<long>(mesh.n_vertices()), metric_complexity(mesh, m),
                expected_element_count(d, metric_complexity(mesh, m)), note.c_str());
  if (!unmet.empty()) {
    std::fprintf(stderr, "aniso: targets not fully met: %s\n", unmet.c_str());
    return kUnmet;
  }
  return kDone;
}

}  // namespace

Command add_metric(CLI::App& root) {
  auto a = std::make_shared<MetricArgs>();
  CLI::App* app = root.add_subcommand("metric", "a metric field from a function, a field, the mesh, a level set, closed-form sizes or tensor, or two metrics");
  app->add_option("input", a->input, "mesh (.mesh, .meshb, .msh)")->required();
  app->add_option("-o,--output", a->output, "output metric (.sol, .solb)")->required();
  app->add_option("--function", a->function, "expression of x, y (z): its Hessian metric, or the level set of --interface");
  app->add_option("--field", a->field, "scalar P1 field (.sol type 1, or .msh $NodeData): its recovered Hessian's metric");
  app->add_flag("--natural", a->natural, "the natural metric of the mesh (Coupez)");
  a->layers_opt = app->add_option("--layers", a->layers, "--natural: elements across thin parts; --interface: elements across the layer");
  a->interface_opt = app->add_option("--interface", a->interface_field, "level set FIELD.sol (or with --function EXPR)")->expected(0, 1);
  app->add_option("--width", a->width, "--interface: half width ε of the smoothed Heaviside (a length)");
  app->add_option("--background", a->background, "--interface: natural (default), uniform H, or FILE.sol")
      ->expected(1, 2)
      ->allow_extra_args(false);
  app->add_option("--intersect", a->intersect, "two metrics A.sol B.sol to intersect")->expected(2)->allow_extra_args(false);
  app->add_option("--sizes", a->sizes,
                  "H1 H2 [H3]: sizes (lengths) along the axes, expressions of x, y (z); the axes are x, y, z unless "
                  "--angle or --axes turns them")
      ->expected(2, 3)
      ->allow_extra_args(false);
  app->add_option("--angle", a->angle,
                  "with --sizes: angle THETA in radians (an expression): H1 along (cos THETA, sin THETA), H2 across; "
                  "in 3D both turned about z, H3 along z");
  app->add_option("--axes", a->axes,
                  "with --sizes: H1's direction U1x U1y (2D; H2 across), or U1x U1y U1z U2x U2y U2z (3D; U2 is made "
                  "normal to U1, H3 along U1 x U2); expressions, any length")
      ->expected(2, 6)
      ->allow_extra_args(false);
  app->add_option("--tensor", a->tensor, "the tensor itself: m11 m12 m22 (2D) or m11 m12 m22 m13 m23 m33 (3D), expressions")
      ->expected(3, 6)
      ->allow_extra_args(false);
  add_hessian_options(app, a->h, true);
  app->add_option("-v,--verbose", a->verbose, "verbosity: -1 silent, 0 warnings and errors only, 1 summary (default), 2 detail");
  return {app, [a] { return run_metric(*a); }};
}

}  // namespace aniso::cli
