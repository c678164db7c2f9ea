// aniso.adapt and aniso.hde: what `aniso adapt` and `aniso hde` run, on arrays. The options are
// the command line's, spelled as Python keywords, with the same defaults, so that a run here and
// the same run on the command line give the same mesh bit for bit (tests/python/test_cli_identity.py).
#include <cmath>
#include <memory>

#include <nlohmann/json.hpp>

#include "adapt/adapt_surface.hpp"
#include "adapt/adapt_to_metric.hpp"
#include "aniso/cli.hpp"
#include "aniso/metric_options.hpp"
#include "aniso/report.hpp"
#include "bind.hpp"
#include "convert.hpp"
#include "core/error.hpp"
#include "core/timer.hpp"
#include "metric/spd.hpp"
#include "pipeline/hde.hpp"

namespace aniso::py {

namespace {

/// The keywords of adapt(), read into the library's options (the CLI's defaults).
struct AdaptKeywords {
  AdaptToMetricOptions opt;
  bool hgrad_given = false, hausd_given = false, iso = false;
  std::string hgrad_space = "mixed", interp = "log", surface;
  double hausd_rel = 1e-3;
  int verbose = 0;
  pyb::object progress;
};

AdaptKeywords read_adapt_keywords(const pyb::kwargs& kw) {
  AdaptKeywords k;
  Options o(kw, "adapt");
  AdaptToMetricOptions& opt = k.opt;
  k.hgrad_given = o.has("hgrad");
  k.hausd_given = o.has("hausd");
  o.number("hmin", &opt.hmin);
  o.number("hmax", &opt.hmax);
  o.number("hgrad", &opt.hgrad);
  o.number("hausd", &opt.hausd);
  o.number("hausd_rel", &k.hausd_rel);
  o.number("angle", &opt.angle_deg);
  o.flag("detect_angles", &opt.detect_angles);
  o.number("lmax", &opt.split_length);
  o.number("aspect_max", &opt.max_aspect);
  o.text("hgrad_space", &k.hgrad_space, {"mixed", "metric"});
  o.text("interp", &k.interp, {"log", "size"});
  o.flag("insert", &opt.insert);
  o.flag("swap", &opt.swap);
  o.flag("move", &opt.move);
  o.flag("nosurf", &opt.freeze_boundary);
  o.number("max_elements", &opt.max_elements);
  o.number("max_memory", &opt.max_memory_mb);
  o.flag("check", &opt.check_each_phase);
  o.flag("iso", &k.iso);
  o.text("surface", &k.surface);
  o.integer("verbose", &k.verbose);
  o.callable("progress", &k.progress);
  o.finish();
  // the command line's checks of the sizes (apps/aniso/cmd_adapt.cpp, check_size_options)
  if (!(opt.hmax > 0)) throw InputError("hmax", 0, "must be positive (got " + cli::number(opt.hmax) + ")");
  if (!(opt.hmin >= 0) || !std::isfinite(opt.hmin))
    throw InputError("hmin", 0, "must be zero or positive and finite (got " + cli::number(opt.hmin) + ")");
  if (!(opt.max_elements >= 1)) throw InputError("max_elements", 0, "must be at least 1");
  if (!(opt.max_memory_mb >= 0) || !std::isfinite(opt.max_memory_mb))
    throw InputError("max_memory", 0, "must be a positive number of megabytes");
  opt.interpolation = k.interp == "size" ? MetricInterpolation::kSize : MetricInterpolation::kLogEuclidean;
  opt.hgrad_space = k.hgrad_space == "metric" ? GradationSpace::kMetric : GradationSpace::kMixed;
  opt.mesh_source = "mesh";
  return k;
}

/// After every engine phase, with the GIL: Ctrl-C stops the run there (KeyboardInterrupt), and the
/// progress callback (if any) hears the phase and the counts.
std::function<void(const char*, Index, Index)> phase_hook(const pyb::object& progress) {
  return [progress](const char* phase, Index cells, Index vertices) {
    pyb::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) throw pyb::error_already_set();
    if (progress) progress(phase, cells, vertices);
  };
}

pyb::tuple adapt_surface_mesh(const Mesh& in, pyb::handle metric, const AdaptKeywords& k) {
  Stopwatch total;
  SurfaceAdaptOptions so = cli::surface_adapt_options(k.opt, k.surface, k.hausd_given, k.hausd_rel, k.hgrad_given, k.iso);
  if (!metric.is_none()) so.metric = metric_rows(metric, "metric", in, 3);
  SurfaceAdaptResult r;
  {
    pyb::gil_scoped_release nogil;
    r = adapt_surface(in, so);
  }
  nlohmann::json j;
  j["surface"] = k.surface.empty() ? "discrete" : k.surface;
  j["hausd"] = r.hausd;
  j["before"] = cli::summary_json(r.before);
  j["after"] = cli::summary_json(r.after);
  j["distance"] = cli::distance_json(r.after_distance);
  j["passes"] = r.engine.passes;
  j["converged"] = r.engine.converged;
  cli::put_outcome(j, r.unmet, total.seconds());
  pyb::object report = to_python(j);
  pyb::array_t<double> m = metric_array(std::move(r.metric), 3);
  return pyb::make_tuple(std::move(r.mesh), m, report);
}

pyb::tuple adapt(const Mesh& loaded, pyb::handle metric, const pyb::kwargs& kw) {
  AdaptKeywords k = read_adapt_keywords(kw);
  CapturedLog cap(k.verbose);
  k.opt.log = cap.log;
  // a planar mesh in 3D (z = c everywhere) is adapted as the planar mesh it is, as the CLI does;
  // another triangle mesh in 3D is a surface
  const cli::FlatMesh flat = cli::flatten_if_planar(loaded);
  if (loaded.dim == 3 && loaded.n_tetrahedra() == 0 && loaded.n_triangles() > 0 && !flat.flat) {
    pyb::tuple out = adapt_surface_mesh(loaded, metric, k);
    cap.emit();
    return out;
  }
  Stopwatch total;
  const Mesh& in = flat.flat ? flat.mesh : loaded;
  std::vector<double> m;
  std::string source = "metric";
  if (metric.is_none()) {
    if (!std::isfinite(k.opt.hmax))
      throw InputError("metric", 0, "no metric: give one (sizes, tensors) or hmax (one size everywhere)");
    m = metric_rows(pyb::float_(k.opt.hmax), "hmax", loaded, flat.flat ? 3 : in.dim);
    source = "hmax " + cli::number(k.opt.hmax);
  } else {
    m = metric_rows(metric, "metric", loaded, flat.flat ? 3 : in.dim);
  }
  if (flat.flat) m = cli::planar_block(m);
  k.opt.on_phase = phase_hook(k.progress);
  AdaptToMetricResult res;
  {
    pyb::gil_scoped_release nogil;
    res = adapt_to_metric(in, std::move(m), source, k.opt);
  }
  nlohmann::json j = cli::adapt_report_json(cli::adapt_run(res), res.times, total.seconds());
  j["metric"] = {{"source", source}, {"expected_elements", res.expected_elements}};
  if (res.boundary_deviation >= 0) j["boundary_deviation"] = res.boundary_deviation;
  cap.emit();
  pyb::object report = to_python(j);
  if (flat.flat) {
    Mesh out = cli::unflatten(flat, res.mesh);
    return pyb::make_tuple(std::move(out), metric_array(cli::with_normal_size(res.metric), 3), report);
  }
  const int d = res.mesh.dim;
  return pyb::make_tuple(std::move(res.mesh), metric_array(std::move(res.metric), d), report);
}

/// The function of hde(): an expression (exact derivatives), vertex values (a P1 field) or a
/// callable f(x, y[, z]) on numpy arrays, sampled at the vertices (then a P1 field too).
std::vector<double> sampled(const Mesh& mesh, pyb::handle f) {
  // one contiguous array per coordinate, as numpy code expects f(x, y) to be called
  pyb::tuple args(mesh.dim);
  for (int i = 0; i < mesh.dim; ++i) {
    std::vector<double> column(static_cast<size_t>(mesh.n_vertices()));
    for (Index v = 0; v < mesh.n_vertices(); ++v) column[v] = mesh.point(v)[i];
    args[i] = give1(std::move(column));
  }
  pyb::object values = pyb::reinterpret_borrow<pyb::object>(f)(*args);
  return vertex_values(values, "f(points)", mesh);
}

pyb::tuple hde(const Mesh& in, pyb::handle f, const pyb::kwargs& kw) {
  Stopwatch total;
  HdeOptions opt;
  Options o(kw, "hde");
  int verbose = 0;
  o.number("target", &opt.target);
  o.number("length", &opt.length);
  o.number("scale", &opt.scale);
  if (o.has("strength")) opt.area_ratio = 0;  // as the CLI: a strength replaces the area rule
  o.number("strength", &opt.strength);
  o.number("area_ratio", &opt.area_ratio);
  o.integer("cycles", &opt.cycles);
  o.number("hmin", &opt.hmin);
  o.number("hausd", &opt.hausd);
  o.number("angle", &opt.angle_deg);
  o.flag("detect_angles", &opt.detect_angles);
  o.flag("check", &opt.check_each_phase);
  o.integer("verbose", &verbose);
  o.finish();
  CapturedLog cap(verbose);
  opt.log = cap.log;
  const bool volume = in.dim == 3 && in.n_tetrahedra() > 0;
  if (!volume && (in.dim != 2 || in.n_triangles() == 0))
    throw InputError("mesh", 0, "hde adapts planar triangle meshes and tetrahedral meshes here (surfaces: the CLI's aniso hde)");
  std::unique_ptr<LiftSource2> source;
  std::unique_ptr<LiftSource<3>> source3;
  if (pyb::isinstance<pyb::str>(f)) {
    Expression e = cli::parse_function_option(f.cast<std::string>(), "f");
    if (volume) source3 = std::make_unique<ExpressionLift3>(std::move(e));
    else source = std::make_unique<ExpressionLift>(std::move(e));
  } else {
    const std::vector<double> values = PyCallable_Check(f.ptr()) ? sampled(in, f) : vertex_values(f, "f", in);
    if (volume) source3 = std::make_unique<FieldLift3>(in, values);
    else source = std::make_unique<FieldLift>(in, values);
  }
  HdeResult r;
  {
    pyb::gil_scoped_release nogil;
    r = volume ? adapt_hde_volume(in, *source3, opt) : adapt_hde(in, *source, opt);
  }
  nlohmann::json j = cli::hde_report_json(r);
  cli::put_outcome(j, r.unmet, total.seconds());
  cap.emit();
  pyb::object report = to_python(j);
  return pyb::make_tuple(std::move(r.mesh), report);
}

}  // namespace

void bind_adapt(pyb::module_& m) {
  m.def("adapt", &adapt, pyb::arg("mesh"), pyb::arg("metric") = pyb::none(), R"(Adapts a mesh to a metric field.

adapt(mesh, metric=None, **options) -> (Mesh, metric, report)

mesh: a planar, volume or surface Mesh. metric: one size, sizes per vertex (n,), packed tensors
(n, 3) / (n, 6) in Medit order (m11 m12 m22 [m13 m23 m33]) or full matrices (n, d, d); None:
hmax everywhere (a surface: its curvature metric). Options, as `aniso adapt`: hmin, hmax, hgrad
(1.3; -1 off), hgrad_space ('mixed', 'metric'), hausd (0.01), hausd_rel (surfaces, 1e-3), angle
(45), detect_angles, lmax (sqrt 2), aspect_max, interp ('log', 'size'), insert, swap, move,
nosurf, max_elements (5e7), max_memory (MB), iso (surfaces), surface (an implicit F(x, y, z)),
check, verbose (0), progress (called as progress(phase, cells, vertices) after every phase).
Returns the adapted mesh, its metric at the vertices (n, 3|6) and the report (the keys of
`aniso adapt --json`). The GIL is released while the mesh is adapted.)");
  m.def("hde", &hde, pyb::arg("mesh"), pyb::arg("f"), R"(Adapts a mesh by higher-dimensional embedding (no metric).

hde(mesh, f, **options) -> (Mesh, report)

f: an expression of x, y (z) (exact derivatives), values at the vertices (n,) or a callable
f(x, y[, z]) on numpy arrays, sampled at the vertices (both then a P1 field). Options, as
`aniso hde`: target (element count) or length, scale, strength, area_ratio (4), cycles (4),
hmin, hausd, angle, detect_angles, check, verbose.)");
}

}  // namespace aniso::py
