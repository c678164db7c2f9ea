#include "pipeline/solve_loop.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>

#include "adapt/adapt_to_metric.hpp"
#include "core/error.hpp"
#include "core/timer.hpp"
#include "expr/expr.hpp"
#include "fem/norms.hpp"
#include "fem/solve.hpp"
#include "fem/transfer.hpp"
#include "mesh/measure.hpp"
#include "metric/hessian_metric.hpp"
#include "metric/recovery.hpp"
#include "model/lift_source.hpp"
#include "pipeline/count_feedback.hpp"
#include "pipeline/hde.hpp"

namespace aniso {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Whether the loop runs on tetrahedra (else planar triangles): read_problem_file checked it.
bool on_tets(const Mesh& mesh) { return mesh.dim == 3; }

const Index* cell(const Mesh& mesh, Index c) {
  return on_tets(mesh) ? &mesh.tetrahedra[4 * static_cast<size_t>(c)] : &mesh.triangles[3 * static_cast<size_t>(c)];
}
double cell_measure(const Mesh& mesh, Index c) {
  return on_tets(mesh) ? tetrahedron_volume(mesh, c) : triangle_area(mesh, c);
}

double l2_difference(const Mesh& mesh, const std::vector<double>& a, const std::vector<double>& b) {
  // ∫ (a − b)² with the P1 mass matrix of each cell, ∫ φ_i φ_j = |K| (1 + δ_ij) / ((d+1)(d+2)):
  // exact for the P1 difference
  const int k = on_tets(mesh) ? 4 : 3;
  const double denominator = k * (k + 1);
  double s = 0;
  for (Index c = 0; c < mesh.n_cells(); ++c) {
    const Index* v = cell(mesh, c);
    double sum = 0, sq = 0;
    for (int i = 0; i < k; ++i) {
      const double d = a[v[i]] - b[v[i]];
      sum += d;
      sq += d * d;
    }
    s += cell_measure(mesh, c) / denominator * (sq + sum * sum);
  }
  return std::sqrt(s);
}

/// The next mesh by the Hessian metric of u.
Mesh next_by_metric(const Mesh& mesh, const RecoveredDerivatives& d, const LoopSpec& loop, double requested,
                    SolveCycle& cy) {
  Stopwatch sw;
  HessianMetricOptions mo;
  mo.norm = loop.norm;
  mo.target_elements = requested;
  mo.hgrad = loop.hgrad;
  mo.clip.hmin = loop.hmin;
  if (loop.hmax > 0) mo.clip.hmax = loop.hmax;
  const HessianMetricResult hm = hessian_metric_field(mesh, d.hessian, mo);
  cy.metric_s = sw.seconds();
  sw.restart();
  AdaptToMetricOptions ao;
  ao.hgrad = -1;  // the metric is graded already, as the a priori loop does
  ao.hmin = loop.hmin;
  if (loop.hmax > 0) ao.hmax = loop.hmax;
  ao.log.verbosity = 0;
  AdaptToMetricResult r = adapt_to_metric(mesh, hm.metric, "recovered Hessian metric", ao);
  cy.adapt_s = sw.seconds();
  return std::move(r.mesh);
}

/// Scales down the vectors of `v` (stride k) whose norm passes the value exceeded on a fraction
/// `share` of the domain's area (each vertex standing for a third of its ball) to that value. A
/// singularity of the solution (a corner where the Dirichlet data jump) makes recovered
/// derivatives grow without bound as the mesh refines there, and the lift would spend every
/// element on it; weighting by area rather than counting vertices keeps the cap from rising
/// with the number of vertices the singularity has already attracted.
void clip_to_area_quantile(const Mesh& mesh, std::vector<double>& v, int k, double share) {
  const size_t n = v.size() / k;
  if (n == 0) return;
  std::vector<double> weight(n, 0.0);
  double total = 0;
  const int corners = on_tets(mesh) ? 4 : 3;
  for (Index c = 0; c < mesh.n_cells(); ++c) {
    const Index* cv = cell(mesh, c);
    const double measure = cell_measure(mesh, c);
    for (int i = 0; i < corners; ++i) weight[cv[i]] += measure / corners;
    total += measure;
  }
  std::vector<std::pair<double, double>> by_norm(n);  // (norm, area)
  std::vector<double> norms(n);
  for (size_t i = 0; i < n; ++i) {
    double s = 0;
    for (int c = 0; c < k; ++c) s += v[k * i + c] * v[k * i + c];
    norms[i] = std::sqrt(s);
    by_norm[i] = {norms[i], weight[i]};
  }
  std::sort(by_norm.begin(), by_norm.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  double above = 0, cap = by_norm.front().first;
  for (const auto& [value, area] : by_norm) {
    cap = value;
    above += area;
    if (above >= share * total) break;
  }
  for (size_t i = 0; i < n; ++i)
    if (norms[i] > cap && norms[i] > 0)
      for (int c = 0; c < k; ++c) v[k * i + c] *= cap / norms[i];
}

/// The next mesh by the embedding of u with its recovered derivatives.
Mesh next_by_hde(const Mesh& mesh, const std::vector<double>& u, RecoveredDerivatives& d, const LoopSpec& loop,
                 double requested, SolveCycle& cy) {
  Stopwatch sw;
  const int dim = on_tets(mesh) ? 3 : 2;
  clip_to_area_quantile(mesh, d.gradient, dim, 1e-3);
  clip_to_area_quantile(mesh, d.hessian, dim == 3 ? 6 : 3, 1e-3);
  HdeOptions ho;
  ho.target = requested;
  ho.strength = loop.strength;
  ho.area_ratio = loop.area_ratio;
  ho.scale = loop.scale;
  ho.cycles = 3;  // the later ones correct the count for this lift (see adapt_hde)
  // recovered derivatives are noisy where the mesh does not resolve u yet: keep the sizes above
  // the problem's hmin, or 1e-5 of the domain, so that noise cannot ask for slivers
  ho.hmin = loop.hmin > 0 ? loop.hmin : 1e-5;
  ho.log.verbosity = 0;
  HdeResult r;
  if (dim == 3) {
    const FieldLift3 lift(mesh, u, std::move(d.gradient), std::move(d.hessian));
    r = adapt_hde_volume(mesh, lift, ho);
  } else {
    const FieldLift lift(mesh, u, std::move(d.gradient), std::move(d.hessian));
    r = adapt_hde(mesh, lift, ho);
  }
  cy.adapt_s = sw.seconds();
  return std::move(r.mesh);
}

}  // namespace

SolveLoopResult solve_adapt_loop(const ProblemFile& pf, const std::function<void(const SolveCycle&)>& on_cycle) {
  Stopwatch total;
  SolveLoopResult res;
  std::optional<Expression> exact;
  if (pf.exact) exact = Expression::parse(*pf.exact);
  Mesh mesh = pf.mesh, last_good;
  std::vector<double> previous;  // the last cycle's u, transferred onto `mesh`
  // Count feedback: ask for target × (asked / obtained) next time, within [0.6, 1.6] × target.
  // HDE takes half that step: its own cycles already correct the count for each lift, and the
  // full step corrected it twice, so counts swung from cycle to cycle (convection–diffusion at
  // target 1500: 1.87x at the end, up to 1.87x on the way; with the half step 1.01x, 1.27x;
  // docs/hde.md).
  CountFeedback counts(pf.loop.target,
                       {pf.loop.method == AdaptMethod::kHde ? 0.5 : 1.0, 0.6, 1.6, std::numeric_limits<double>::infinity(), false});
  for (int c = 1; c <= pf.loop.cycles + 1; ++c) {
    SolveCycle cy;
    cy.cycle = c;
    Stopwatch sw;
    Solution sol;
    try {
      sol = solve_p1(mesh, pf.problem);
    } catch (const InputError& e) {
      if (c == 1) throw;  // the problem itself is bad
      // An adapted mesh the solver cannot use: stop with the last mesh that solved.
      res.unmet = "cycle " + std::to_string(c) + ": " + e.what() + "; kept the mesh of cycle " + std::to_string(c - 1);
      res.failed_mesh = std::move(mesh);
      mesh = std::move(last_good);
      break;
    }
    res.u = sol.u;
    cy.solve_s = sw.seconds();
    cy.elements = mesh.n_cells();
    cy.vertices = mesh.n_vertices();
    cy.requested = counts.request();
    cy.change = previous.empty() ? kNaN : l2_difference(mesh, sol.u, previous);
    cy.error = exact ? p1_error(mesh, sol.u, *exact).l2_squared : kNaN;
    cy.sigma_max = stretching_stats(mesh).max;
    if (c == pf.loop.cycles + 1) {  // the final solve on the final mesh
      if (on_cycle) on_cycle(cy);
      res.cycles.push_back(cy);
      break;
    }
    sw.restart();
    RecoveredDerivatives d = recover_derivatives(mesh, sol.u);
    cy.recover_s = sw.seconds();
    Mesh next = pf.loop.method == AdaptMethod::kMetric ? next_by_metric(mesh, d, pf.loop, counts.request(), cy)
                                                       : next_by_hde(mesh, sol.u, d, pf.loop, counts.request(), cy);
    sw.restart();
    previous = transfer_p1(mesh, sol.u, 1, next);
    cy.transfer_s = sw.seconds();
    counts.observe(counts.request(), std::max<double>(1, next.n_cells()));
    if (on_cycle) on_cycle(cy);
    res.cycles.push_back(cy);
    last_good = std::move(mesh);
    mesh = std::move(next);
  }
  res.mesh = std::move(mesh);
  res.e_tot = res.cycles.back().error;
  const StretchingStats st = stretching_stats(res.mesh);
  res.sigma_max = st.max;
  res.sigma_mean = st.mean;
  res.seconds = total.seconds();
  return res;
}

namespace {
/// "%-9.3g", or "-" for a figure that does not exist (no change at cycle 1, no e_tot without an
/// exact solution): a user reads "nan" as a failure.
std::string figure(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%-9.3g", v);
  return std::isfinite(v) ? std::string(buf) : std::string("-        ");
}
}  // namespace

std::string solve_cycle_line(const SolveCycle& c) {
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "cycle %2d: %7lld elements %7lld vertices  change %s e_tot %s sigma_max %-7.3g | solve %.2fs "
                "recover %.2fs metric %.2fs adapt %.2fs transfer %.2fs",
                c.cycle, static_cast<long long>(c.elements), static_cast<long long>(c.vertices), figure(c.change).c_str(), figure(c.error).c_str(), c.sigma_max,
                c.solve_s, c.recover_s, c.metric_s, c.adapt_s, c.transfer_s);
  return buf;
}

}  // namespace aniso
