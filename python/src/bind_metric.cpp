// aniso.metric.*: the metric fields of `aniso metric` on arrays: from a solution's Hessian, the
// mesh itself (natural), a level set (interface), or two metrics (intersection).
#include <cmath>
#include <limits>

#include "aniso/metric_options.hpp"
#include "bind.hpp"
#include "convert.hpp"
#include "core/error.hpp"
#include "metric/clip.hpp"
#include "metric/complexity.hpp"
#include "metric/interface_metric.hpp"
#include "metric/intersect.hpp"
#include "metric/natural_metric.hpp"
#include "metric/recovery.hpp"
#include "metric/spd.hpp"
#include "pipeline/function_hessian.hpp"
#include "pipeline/interpolation_error.hpp"

namespace aniso::py {

namespace {

/// The mesh's dimension for metrics: 2 (planar triangles) or 3 (tetrahedra), as `aniso metric`.
int metric_dim(const Mesh& mesh) {
  if (mesh.dim == 2 && mesh.n_triangles() > 0 && mesh.n_tetrahedra() == 0) return 2;
  if (mesh.dim == 3 && mesh.n_tetrahedra() > 0) return 3;
  throw InputError("mesh", 0, "metrics need a planar triangle mesh or a tetrahedral mesh");
}

/// hmin, hmax and aspect_max as `aniso metric` applies them to the modes but the Hessian's.
ClipOptions read_clip(Options& o) {
  ClipOptions c;
  o.number("hmin", &c.hmin);
  o.number("hmax", &c.hmax);
  o.number("aspect_max", &c.max_aspect);
  check_clip_options(c);
  return c;
}

pyb::array_t<double> finished(std::vector<double>&& m, int d, const ClipOptions* clip) {
  if (clip) clip_metric_field(d, m, *clip);
  validate_metric_field(d, m, "the computed metric");
  return metric_array(std::move(m), d);
}

pyb::array_t<double> hessian(const Mesh& mesh, pyb::handle u, const pyb::kwargs& kw) {
  const int d = metric_dim(mesh);
  cli::HessianCliArgs a;
  Options o(kw, "metric.hessian");
  const bool has_target = o.has("target"), has_err = o.has("err"), has_norm = o.has("norm");
  o.number("target", &a.target);
  o.number("err", &a.err);
  o.number("norm", &a.norm);
  o.text("error_norm", &a.error_norm, {"linf", "l2", "h1"});
  o.flag("iso", &a.iso);
  o.text("recovery", &a.recovery, {"lsq", "l2"});
  o.text("hessian", &a.hessian, {"recovered", "exact"});
  bool check = true;
  o.flag("check", &check);
  a.no_check = !check;
  o.number("hmin", &a.hmin);
  o.number("hmax", &a.hmax);
  o.number("hgrad", &a.hgrad);
  o.number("aspect_max", &a.anisomax);
  o.finish();
  const HessianMetricOptions mo = cli::hessian_metric_options(a, has_target, has_err, has_norm);
  std::vector<double> hessians;
  if (pyb::isinstance<pyb::str>(u)) {
    const Expression e = cli::parse_function_option(u.cast<std::string>(), "u");
    if (d == 2 && e.depends_on(2)) throw InputError("u", 0, "'" + e.text() + "' uses z on a planar mesh");
    hessians = function_hessians(mesh, PlanarFunction::from_expression(e, d), &e, cli::function_hessian_options(a, d)).hessians;
  } else {
    const std::vector<double> values = vertex_values(u, "u", mesh);
    hessians = recover_derivatives(mesh, values, cli::recovery_options(a)).hessian;
    clear_roundoff_curvature(mesh, values, hessians);
  }
  HessianMetricResult r = hessian_metric_field(mesh, hessians, mo);
  if (!r.unmet.empty())
    pyb::module_::import("warnings").attr("warn")("targets not fully met: " + r.unmet,
                                                  pyb::module_::import("aniso._aniso").attr("AnisoWarning"), 2);
  return finished(std::move(r.metric), d, nullptr);
}

pyb::array_t<double> natural(const Mesh& mesh, const pyb::kwargs& kw) {
  const int d = metric_dim(mesh);
  Options o(kw, "metric.natural");
  NaturalMetricOptions no;
  const bool layered = o.has("layers");
  o.number("layers", &no.layers);
  if (layered && !(no.layers > 0)) throw InputError("layers", 0, "must be > 0");
  const ClipOptions clip = read_clip(o);
  o.finish();
  return finished(natural_metric(mesh, no), d, &clip);
}

pyb::array_t<double> interface(const Mesh& mesh, pyb::handle phi, const pyb::kwargs& kw) {
  const int d = metric_dim(mesh);
  Options o(kw, "metric.interface");
  InterfaceMetricOptions io;
  io.layers = 0;
  o.number("width", &io.width);
  o.number("layers", &io.layers);
  const pyb::handle background = o.raw("background");  // absent, None or 'natural': natural; a size; a metric
  const ClipOptions clip = read_clip(o);
  o.finish();
  if (!(io.layers > 0)) throw InputError("layers", 0, "the interface needs layers P > 0");
  if (!(io.width > 0)) throw InputError("width", 0, "the interface needs width eps > 0 (the half width, a length)");
  const bool natural_background = !background || background.is_none() ||
                                  (pyb::isinstance<pyb::str>(background) && background.cast<std::string>() == "natural");
  if (!natural_background && pyb::isinstance<pyb::str>(background))
    throw InputError("background", 0, "'natural', a size or a metric (got '" + background.cast<std::string>() + "')");
  const std::vector<double> m0 = natural_background ? natural_metric(mesh) : metric_rows(background, "background", mesh, d);
  if (pyb::isinstance<pyb::str>(phi)) {
    const Expression e = cli::parse_function_option(phi.cast<std::string>(), "phi");
    return finished(interface_metric(mesh, e, m0, io), d, &clip);
  }
  return finished(interface_metric(mesh, vertex_values(phi, "phi", mesh), m0, io), d, &clip);
}

pyb::array_t<double> intersect(pyb::handle a, pyb::handle b) {
  int ca = 0, cb = 0;
  std::vector<double> ma = finite_rows(a, "a", -1, {3, 6}, &ca);
  std::vector<double> mb = finite_rows(b, "b", static_cast<long>(ma.size() / ca), {ca}, &cb);
  const int d = ca == 3 ? 2 : 3;
  validate_metric_field(d, ma, "a");
  validate_metric_field(d, mb, "b");
  return metric_array(intersect_metric_fields(d, ma, mb), d);
}

double complexity(const Mesh& mesh, pyb::handle metric) {
  return metric_complexity(mesh, metric_rows(metric, "metric", mesh, metric_dim(mesh)));
}

double expected_elements(const Mesh& mesh, pyb::handle metric) {
  const int d = metric_dim(mesh);
  return expected_element_count(d, metric_complexity(mesh, metric_rows(metric, "metric", mesh, d)));
}

}  // namespace

void bind_metric(pyb::module_& m) {
  m.def("hessian_metric", &hessian, pyb::arg("mesh"), pyb::arg("u"),
        "metric.hessian(mesh, u, target=N | err=eps, norm=2, error_norm='l2'|'linf'|'h1', iso, hmin, hmax, hgrad, "
        "aspect_max, recovery='lsq'|'l2', hessian='recovered'|'exact', check): the metric of a solution's Hessian "
        "(u: values at the vertices, or an expression), as `aniso metric --field/--function`");
  m.def("natural_metric", &natural, pyb::arg("mesh"),
        "metric.natural(mesh, layers=None, hmin, hmax, aspect_max): the mesh's own sizes (Coupez), with `layers` "
        "elements at least across thin parts");
  m.def("interface_metric", &interface, pyb::arg("mesh"), pyb::arg("phi"),
        "metric.interface(mesh, phi, width=eps, layers=P, background='natural' | size | metric, hmin, hmax, "
        "aspect_max): refined across the level set phi = 0 (values or an expression)");
  m.def("intersect_metrics", &intersect, pyb::arg("a"), pyb::arg("b"),
        "metric.intersect(a, b): the largest metric inside both, per vertex ((n, 3) or (n, 6) each)");
  m.def("metric_complexity", &complexity, pyb::arg("mesh"), pyb::arg("metric"),
        "the metric's complexity C, the integral of sqrt(det M) over the mesh");
  m.def("expected_elements", &expected_elements, pyb::arg("mesh"), pyb::arg("metric"),
        "the element count of the metric's unit mesh its complexity predicts (what `aniso adapt` prints before a run)");
}

}  // namespace aniso::py
