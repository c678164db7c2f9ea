#include "pipeline/adapt_to_function.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/error.hpp"
#include "core/timer.hpp"
#include "pipeline/count_feedback.hpp"

namespace aniso {

namespace {

void check_options(const FunctionAdaptOptions& o) {
  if (o.cycles < 1) throw InputError("--cycles", 0, "the number of cycles must be >= 1 (got " + std::to_string(o.cycles) + ")");
  check_hessian_metric_options(o.metric);
}

/// The engine options: the caller's, with the metric's bounds and gradation.
AdaptToMetricOptions engine_options(const FunctionAdaptOptions& o) {
  AdaptToMetricOptions a = o.adapt;
  a.hmin = o.metric.clip.hmin;
  a.hmax = o.metric.clip.hmax;
  a.max_aspect = o.metric.clip.max_aspect;
  a.hgrad = o.metric.hgrad;
  a.hgrad_space = o.metric.hgrad_space;  // the same rule: grading the graded metric again is a no-op
  return a;
}

std::string count_unmet(const CycleStats& s, double target) {
  if (!(target > 0)) return "";
  const double ratio = s.elements / target;
  if (ratio >= 0.85 && ratio <= 1.15) return "";
  char buf[160];
  std::snprintf(buf, sizeof buf, "%ld elements for a target of %.0f (%.0f%%)", static_cast<long>(s.elements), target,
                100.0 * ratio);
  return buf;
}

}  // namespace

FunctionAdaptResult adapt_to_function(const Mesh& mesh, const PlanarFunction& f, const Expression* exact,
                                      const FunctionAdaptOptions& o) {
  check_options(o);
  if (o.hessian.source == HessianSource::kExact && exact == nullptr)
    throw InputError("--hessian", 0, "the exact Hessian needs the function as an expression");
  const AdaptToMetricOptions engine = engine_options(o);
  const double target = o.metric.target_elements;
  FunctionAdaptResult res;
  Mesh current = mesh;
  // the engine's ratio of elements made to the metric's estimate, corrected once it repeats
  CountFeedback counts(target, {1.0, 0.5, 2.0, std::numeric_limits<double>::infinity(), true});
  for (int cycle = 1; cycle <= o.cycles; ++cycle) {
    Stopwatch sw;
    CycleStats s;
    s.cycle = cycle;
    const FunctionHessian fh = function_hessians(current, f, exact, o.hessian);
    s.flagged = fh.n_flagged;
    HessianMetricOptions mo = o.metric;
    if (target > 0) mo.target_elements = counts.request();
    HessianMetricResult hm;
    for (int attempt = 0;; ++attempt) {
      s.requested_elements = mo.target_elements;
      hm = hessian_metric_field(current, fh.hessians, mo);
      s.metric_elements = hm.expected_elements;
      res.last = adapt_to_metric(current, hm.metric, "the metric of " + f.description, engine);
      const double made = res.last.after.elements;
      const bool redo = cycle == o.cycles && attempt == 0 && target > 0 && o.count_feedback &&
                        std::fabs(made / target - 1.0) > o.last_cycle_count_tolerance;
      if (!redo) break;
      mo.target_elements *= target / made;
      s.remade = true;
    }
    current = std::move(res.last.mesh);
    res.metric = std::move(res.last.metric);
    s.elements = res.last.after.elements;
    s.vertices = res.last.after.vertices;
    s.in_band = res.last.after.in_band;
    s.q_min = res.last.after.quality_min;
    s.q_mean = res.last.after.quality_mean;
    if (o.count_feedback) counts.observe(hm.expected_elements, s.elements);
    const InterpolationError err = interpolation_error(current, f, o.cycle_error);
    s.error_max = err.max;
    s.error_l2 = err.l2;
    s.unmet = !hm.unmet.empty() ? hm.unmet : res.last.unmet;
    if (cycle == o.cycles) {
      const std::string c = count_unmet(s, target);
      if (!c.empty()) s.unmet = s.unmet.empty() ? c : s.unmet + "; " + c;
    }
    s.seconds = sw.seconds();
    res.cycles.push_back(s);
    if (o.on_cycle) o.on_cycle(s);
  }
  res.mesh = std::move(current);
  res.unmet = res.cycles.back().unmet;
  return res;
}

FunctionAdaptResult adapt_to_function(const Mesh& mesh, const Expression& f, const FunctionAdaptOptions& options) {
  const int dim = mesh.dim == 3 && mesh.n_tetrahedra() > 0 ? 3 : 2;
  return adapt_to_function(mesh, PlanarFunction::from_expression(f, dim), &f, options);
}

std::string cycle_line(const CycleStats& s) {
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "cycle %d: %ld elements, %ld vertices (metric %.0f for %.0f asked, %ld flagged), in band %.1f%%, "
                "q min %.2f mean %.2f, error max %.3g L2 %.3g, %.2fs%s",
                s.cycle, static_cast<long>(s.elements), static_cast<long>(s.vertices), s.metric_elements,
                s.requested_elements, static_cast<long>(s.flagged), 100.0 * s.in_band, s.q_min, s.q_mean,
                s.error_max, s.error_l2, s.seconds, s.remade ? " (made twice for the count)" : "");
  return buf;
}

}  // namespace aniso
