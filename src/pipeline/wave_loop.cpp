#include "pipeline/wave_loop.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "adapt/adapt_to_metric.hpp"
#include "core/error.hpp"
#include "core/timer.hpp"
#include "fem/norms.hpp"
#include "fem/transfer.hpp"
#include "mesh/measure.hpp"
#include "metric/eigen.hpp"
#include "metric/hessian_metric.hpp"
#include "metric/intersect.hpp"
#include "metric/recovery.hpp"

namespace aniso {

namespace {

void check_specs(const Mesh& mesh, const WaveSpec& w, const WaveAdaptSpec& a) {
  if (mesh.dim != 2 || mesh.n_triangles() == 0 || mesh.n_tetrahedra() > 0)
    throw InputError("wave: works on planar triangle meshes");
  if (!(w.t_end > 0) || !std::isfinite(w.t_end)) throw InputError("wave.t_end: must be a positive time");
  if (!(w.solver.dt > 0) || !std::isfinite(w.solver.dt)) throw InputError("wave.dt: must be a positive time step");
  if (w.t_end / w.solver.dt > 1e6) throw InputError("wave.dt: more than a million steps to t_end");
  if (a.every < 0) throw InputError("adapt.every: must be 0 (fixed mesh) or a number of steps");
  if (a.every > 0 && !(a.target >= 3)) throw InputError("adapt.target: must be at least 3 triangles");
  if (!(a.norm > 0)) throw InputError("adapt.norm: must be positive");
  if (a.hmin < 0 || a.hmax < 0 || (a.hmax > 0 && a.hmin >= a.hmax)) throw InputError("adapt.hmin: must be in [0, hmax)");
  if (a.predict_every < 1) throw InputError("adapt.predict_every: must be at least 1");
}

/// |H| of u at every vertex (stride 3).
std::vector<double> absolute_hessians(const Mesh& mesh, const std::vector<double>& u) {
  const RecoveredDerivatives d = recover_derivatives(mesh, u);
  std::vector<double> h(d.hessian.size());
  for (Index i = 0; i < mesh.n_vertices(); ++i)
    sym_apply(Sym2::load(&d.hessian[3 * static_cast<size_t>(i)]), [](double l) { return std::fabs(l); })
        .store(&h[3 * static_cast<size_t>(i)]);
  return h;
}

double largest_entry(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::fabs(x));
  return m;
}

/// The window's metric on `solver`'s mesh: `steps` steps predicted from `state`.
std::vector<double> window_metric(const WaveSolver& solver, WaveState state, int steps, const WaveAdaptSpec& spec) {
  const Mesh& mesh = solver.mesh();
  // the current state too: the new mesh must hold it without loss before the window starts (the
  // transfer's energy loss is the interpolation error of u and v on the new mesh)
  std::vector<std::vector<double>> fields = {state.u};
  for (int k = 1; k <= steps; ++k) {
    solver.step(state);
    if (k % spec.predict_every == 0 || k == steps) fields.push_back(state.u);
  }
  // a floor relative to the largest second derivative the window will see: a quiet region keeps
  // the hmax size, not a numerically zero tensor
  double scale = 0;
  std::vector<std::vector<double>> hessians;
  for (const std::vector<double>& u : fields) {
    hessians.push_back(absolute_hessians(mesh, u));
    scale = std::max(scale, largest_entry(hessians.back()));
  }
  const double floor = scale > 0 ? 1e-12 * scale : 1e-300;
  std::vector<double> combined;
  for (std::vector<double>& h : hessians) {
    for (Index i = 0; i < mesh.n_vertices(); ++i)
      sym_apply(Sym2::load(&h[3 * static_cast<size_t>(i)]), [&](double l) { return std::max(l, floor); })
          .store(&h[3 * static_cast<size_t>(i)]);
    combined = combined.empty() ? h : intersect_metric_fields(2, combined, h);
  }
  HessianMetricOptions mo;
  mo.norm = spec.norm;
  mo.target_elements = spec.target;
  mo.hgrad = spec.hgrad;
  mo.clip.hmin = spec.hmin;
  if (spec.hmax > 0) mo.clip.hmax = spec.hmax;
  return hessian_metric_field(mesh, combined, mo).metric;
}

/// (u, v, a) of `from` at the vertices of `to`, zero on `to`'s boundary edges (the Dirichlet
/// condition: interpolation along a straight wall gives it anyway, up to round-off).
///
/// kLinear: P1 interpolation (transfer_p1). kQuadratic: each field read at a new vertex p in the
/// old triangle T as Σ λ_i (f_i + ∇f_i·(p − x_i) + ½ (p − x_i)ᵀ ∇²f_i (p − x_i)), the vertex
/// derivatives recovered by least squares, clamped to the range of T's vertex values (no new
/// extrema): exact for quadratics, where P1 interpolation flattens every crest by h²|∇²f|/8 and
/// each remeshing takes that much of the wave's energy. The acceleration is then set from the
/// equation on the new mesh either way (WaveSolver::equilibrate).
WaveState transfer_state(const Mesh& from, const WaveState& s, const Mesh& to, WaveTransfer kind) {
  if (kind == WaveTransfer::kLinear) {
    const Index n = from.n_vertices();
    std::vector<double> packed(2 * static_cast<size_t>(n));
    for (Index i = 0; i < n; ++i) {
      packed[2 * i] = s.u[i];
      packed[2 * i + 1] = s.v[i];
    }
    const std::vector<double> moved = transfer_p1(from, packed, 2, to);
    WaveState r;
    r.t = s.t;
    const Index m = to.n_vertices();
    r.u.resize(m);
    r.v.resize(m);
    r.a.assign(m, 0.0);
    for (Index i = 0; i < m; ++i) {
      r.u[i] = moved[2 * i];
      r.v[i] = moved[2 * i + 1];
    }
    for (Index v : to.edges) r.u[v] = r.v[v] = 0;
    return r;
  }
  const std::vector<double>* fields[2] = {&s.u, &s.v};
  RecoveredDerivatives d[2];
  for (int f = 0; f < 2; ++f) d[f] = recover_derivatives(from, *fields[f]);
  const P1Interpolator locator(from);
  WaveState r;
  r.t = s.t;
  const Index m = to.n_vertices();
  std::vector<double>* out[2] = {&r.u, &r.v};
  for (int f = 0; f < 2; ++f) out[f]->assign(m, 0.0);
  r.a.assign(m, 0.0);
  Index hint = kNone;
  for (Index i : hilbert_order(to.xyz)) {
    const double* p = to.point(i);
    const Location loc = locator.locate(p, hint);
    hint = loc.triangle;
    const Index* tv = &from.triangles[3 * static_cast<size_t>(loc.triangle)];
    for (int f = 0; f < 2; ++f) {
      double value = 0, lo = 1e300, hi = -1e300;
      for (int k = 0; k < 3; ++k) {
        const Index j = tv[k];
        const double dx = p[0] - from.point(j)[0], dy = p[1] - from.point(j)[1];
        const double* g = &d[f].gradient[2 * static_cast<size_t>(j)];
        const double* h = &d[f].hessian[3 * static_cast<size_t>(j)];
        const double fj = (*fields[f])[j];
        value += loc.bary[k] * (fj + g[0] * dx + g[1] * dy + 0.5 * (h[0] * dx * dx + 2 * h[1] * dx * dy + h[2] * dy * dy));
        lo = std::min(lo, fj);
        hi = std::max(hi, fj);
      }
      (*out[f])[i] = std::clamp(value, lo, hi);
    }
  }
  for (Index v : to.edges) r.u[v] = r.v[v] = 0;
  return r;
}

}  // namespace

WaveResult run_wave(const Mesh& start, const WaveSpec& wave, const WaveAdaptSpec& adapt, const WaveCallbacks& callbacks) {
  check_specs(start, wave, adapt);
  Stopwatch clock;
  WaveResult res;
  const int n_steps = std::max(1, static_cast<int>(std::ceil(wave.t_end / wave.solver.dt - 1e-9)));
  WaveOptions options = wave.solver;
  options.dt = wave.t_end / n_steps;
  res.dt = options.dt;
  Mesh mesh = start;
  auto solver = std::make_unique<WaveSolver>(mesh, wave.f, options);
  WaveState state = solver->rest(0.0);
  double vertex_sum = 0;
  auto record = [&](int step, bool remeshed, double lost) {
    WaveStepStats s;
    s.step = step;
    s.t = state.t;
    s.vertices = mesh.n_vertices();
    s.elements = mesh.n_triangles();
    s.energy = solver->energy(state);
    s.energy_lost = lost;
    s.remeshed = remeshed;
    s.seconds = clock.seconds();
    res.history.push_back(s);
    if (callbacks.on_step) callbacks.on_step(s);
    if (callbacks.on_state) callbacks.on_state(s, mesh, state);
  };
  record(0, false, 0.0);
  for (int n = 0; n < n_steps; ++n) {
    bool remeshed = false;
    double lost = 0;
    if (adapt.every > 0 && n % adapt.every == 0) {
      const int steps = std::min(adapt.every, n_steps - n);
      AdaptToMetricOptions ao;
      ao.hgrad = -1;  // graded in the metric already
      ao.hmin = adapt.hmin;
      if (adapt.hmax > 0) ao.hmax = adapt.hmax;
      ao.log.verbosity = 0;
      Mesh next = std::move(adapt_to_metric<2>(mesh, window_metric(*solver, state, steps, adapt), "wave window metric", ao).mesh);
      const double before = solver->energy(state);
      WaveState moved = transfer_state(mesh, state, next, adapt.transfer);
      mesh = std::move(next);
      solver = std::make_unique<WaveSolver>(mesh, wave.f, options);
      state = std::move(moved);
      solver->equilibrate(state);
      const double after = solver->energy(state);
      lost = before > 0 ? (before - after) / before : 0.0;
      res.energy_lost_max = std::max(res.energy_lost_max, lost);
      res.energy_lost_total += lost;
      remeshed = true;
      ++res.remeshes;
    }
    solver->step(state);
    record(n + 1, remeshed, lost);
    vertex_sum += mesh.n_vertices();
    res.vertices_max = std::max(res.vertices_max, mesh.n_vertices());
  }
  res.steps = n_steps;
  res.vertices_mean = vertex_sum / n_steps;
  res.energy_end = solver->energy(state);
  res.mesh = std::move(mesh);
  res.state = std::move(state);
  res.seconds = clock.seconds();
  return res;
}

double relative_l2_difference(const Mesh& mesh, const std::vector<double>& u, const Mesh& reference,
                              const std::vector<double>& u_reference) {
  // the same integration as `aniso compare --reference` (fem/norms.hpp), so that the report and
  // the benchmark's figures agree
  const double diff = p1_error_vs_p1(mesh, u, reference, u_reference).l2;
  const double norm = p1_error(reference, u_reference, [](const double*) { return 0.0; }, PointGradient{}).l2;
  return norm > 0 ? diff / norm : diff;
}

}  // namespace aniso
