#include "metric/hessian_metric.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdio>
#include <string>

#include "core/error.hpp"
#include "mesh/edges.hpp"
#include "metric/complexity.hpp"
#include "metric/gradation.hpp"
#include "metric/spd.hpp"

namespace aniso {

namespace {
/// A number as a message shows it: 0.5, 1e-06, -2 (not 0.500000).
std::string num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}
}  // namespace

double max_norm_constant(int dim) {
  ANISO_CHECK(dim == 2 || dim == 3, "Hessian metrics are 2D or 3D");
  return dim == 2 ? 2.0 / 9.0 : 9.0 / 32.0;
}

double gradient_max_norm_constant(int dim) {
  ANISO_CHECK(dim == 2 || dim == 3, "Hessian metrics are 2D or 3D");
  // R² of the regular simplex with unit edges: 1/3 (triangle), 3/8 (tetrahedron).
  return dim == 2 ? 1.0 / 3.0 : 3.0 / 8.0;
}

namespace {

enum class Bound : signed char { kLow = -1, kFree = 0, kHigh = 1 };

/// The common ratio ρ = ln(λ_i/μ_i) of the free eigenvalues, root of the stationarity condition
///   G(ρ) = (q − 1) ln(s_fix + n_free e^ρ) + (1 + n_free/2) ρ − rhs = 0,
/// strictly increasing with slope in [min(1, q), max(1, q)] + n_free/2, so one evaluation at ρ0
/// brackets the root; safeguarded Newton inside the bracket.
double solve_free_ratio(double q, double s_fix, int n_free, double rhs, double rho0) {
  auto g = [&](double rho, double* slope) {
    const double s = s_fix + n_free * std::exp(rho);
    *slope = (q - 1.0) * n_free * std::exp(rho) / s + 1.0 + 0.5 * n_free;
    return (q - 1.0) * std::log(s) + (1.0 + 0.5 * n_free) * rho - rhs;
  };
  const double m_lo = std::min(1.0, q) + 0.5 * n_free, m_hi = std::max(1.0, q) + 0.5 * n_free;
  double slope;
  const double g0 = g(rho0, &slope);
  if (g0 == 0.0) return rho0;
  double a = g0 > 0 ? rho0 - g0 / m_lo : rho0 - g0 / m_hi;  // G(a) ≤ 0
  double b = g0 > 0 ? rho0 - g0 / m_hi : rho0 - g0 / m_lo;  // G(b) ≥ 0
  double rho = rho0 - g0 / slope;
  for (int it = 0; it < 60; ++it) {
    if (!(rho > a && rho < b)) rho = 0.5 * (a + b);
    const double gr = g(rho, &slope);
    if (gr == 0.0) return rho;
    (gr < 0 ? a : b) = rho;
    const double next = rho - gr / slope;
    if (std::fabs(next - rho) < 1e-13 * (1.0 + std::fabs(rho)) || b - a < 1e-13 * (1.0 + std::fabs(rho)))
      return next > a && next < b ? next : rho;
    rho = next;
  }
  return rho;
}

}  // namespace

template <int D>
std::array<double, D> bounded_lp_eigenvalues(const std::array<double, D>& lambda, double log_k, double q,
                                             double lo, double hi) {
  std::array<double, D> mu{};
  if (std::isinf(q)) {
    for (int i = 0; i < D; ++i) mu[i] = std::clamp(std::exp(log_k) * lambda[i], lo, hi);
    return mu;
  }
  // Objective Σ_x (Σ λ_i/μ_i)^q + ν √Π μ_i per point, ν from K: ln β = ln(ν/2q)
  // = (q − 1) ln d − (q + d/2) ln K (so that no active bound gives μ = K det^(−1/(2q+d)) λ).
  const double log_beta = (q - 1.0) * std::log(static_cast<double>(D)) - (q + 0.5 * D) * log_k;
  std::array<Bound, D> state;
  for (int i = 0; i < D; ++i) {
    state[i] = lambda[i] > 0 ? Bound::kFree : Bound::kLow;
    mu[i] = lo;
  }
  double rho = 0;
  bool have_rho = false;
  for (int round = 0; round < 4 * D + 4; ++round) {
    int n_free = 0;
    double s_fix = 0, rhs = log_beta, lambda_mean_log = 0;
    for (int i = 0; i < D; ++i) {
      if (state[i] == Bound::kFree) {
        ++n_free;
        rhs += 0.5 * std::log(lambda[i]);
        lambda_mean_log += std::log(lambda[i]);
      } else {
        mu[i] = state[i] == Bound::kLow ? lo : hi;
        s_fix += lambda[i] / mu[i];
        rhs += 0.5 * std::log(mu[i]);
      }
    }
    if (n_free > 0) {
      // Start from the unbounded ratio when nothing is bound, else from the last one.
      const double rho0 = have_rho ? rho : lambda_mean_log / n_free - log_k;
      rho = solve_free_ratio(q, s_fix, n_free, rhs, rho0);
      have_rho = true;
      for (int i = 0; i < D; ++i)
        if (state[i] == Bound::kFree) mu[i] = lambda[i] * std::exp(-rho);
    }
    // Free eigenvalues outside the bounds get bound; then a bound one whose multiplier has the
    // wrong sign (the objective would drop by moving it inside) is freed, one per round.
    bool changed = false;
    for (int i = 0; i < D; ++i)
      if (state[i] == Bound::kFree && (mu[i] < lo || mu[i] > hi)) {
        state[i] = mu[i] < lo ? Bound::kLow : Bound::kHigh;
        changed = true;
      }
    if (changed) continue;
    double s = 0, half_log_det = 0;
    for (int i = 0; i < D; ++i) {
      s += lambda[i] / mu[i];
      half_log_det += 0.5 * std::log(mu[i]);
    }
    // ∂/∂ln μ_j of the objective ∝ β √det M − s^(q−1) λ_j/μ_j: ≥ 0 at the low bound, ≤ 0 at the high.
    const double right = log_beta + half_log_det;
    int worst = -1;
    double worst_gap = 0;
    for (int i = 0; i < D; ++i) {
      if (state[i] == Bound::kFree || !(lambda[i] > 0)) continue;
      const double left = (q - 1.0) * std::log(s) + std::log(lambda[i] / mu[i]);
      const double gap = state[i] == Bound::kLow ? left - right : right - left;
      if (gap > 1e-12 * (1.0 + std::fabs(right)) && gap > worst_gap) {
        worst = i;
        worst_gap = gap;
      }
    }
    if (worst < 0) break;
    state[worst] = Bound::kFree;
  }
  for (double& m : mu) m = std::clamp(m, lo, hi);
  return mu;
}

template std::array<double, 2> bounded_lp_eigenvalues<2>(const std::array<double, 2>&, double, double, double,
                                                         double);
template std::array<double, 3> bounded_lp_eigenvalues<3>(const std::array<double, 3>&, double, double, double,
                                                         double);

void check_hessian_metric_options(const HessianMetricOptions& o) {
  if (!(o.norm > 0)) throw InputError("--norm", 0, "the norm exponent p must be > 0 (got " + num(o.norm) + ")");
  if (o.target_elements != 0 && !(o.target_elements > 0))
    throw InputError("--target", 0, "the element count N must be > 0 (got " + num(o.target_elements) + ")");
  if (o.error != 0 && !(o.error > 0))
    throw InputError("--err", 0, "the error ε must be > 0 (got " + num(o.error) + ")");
  if (o.target_elements > 0 && o.error > 0)
    throw InputError("--target", 0, "give either an element count (--target N) or an error (--err ε), not both");
  if (!(o.target_elements > 0) && !(o.error > 0))
    throw InputError("--target", 0, "give an element count (--target N) or a max-norm error (--err ε)");
  if (o.error > 0 && !std::isinf(o.norm))
    throw InputError("--err", 0, "an error ε sets a max-norm metric; an L^p norm needs --target N");
  if (std::isinf(o.target_elements)) throw InputError("--target", 0, "the element count N must be finite");
  check_clip_options(o.clip);
  if (o.hgrad > 0 && o.hgrad < 1)
    throw InputError("--hgrad", 0, "the gradation must be >= 1, or <= 0 to turn it off (got " + num(o.hgrad) + ")");
  if (!(o.complexity_tolerance > 0) || o.max_rounds < 1)
    throw InputError("Hessian metric: the complexity tolerance must be > 0 and the round budget >= 1");
}

namespace {

/// The error tensors of every vertex as eigen-decompositions (eigenvalues clamped to ≥ 0).
template <int D>
std::vector<SymEigen<D>> error_tensors(const std::vector<double>& hessians, const HessianMetricOptions& o) {
  constexpr int S = Sym<D>::N;
  const std::size_t n = hessians.size() / S;
  std::vector<SymEigen<D>> t(n);
  for (std::size_t v = 0; v < n; ++v) {
    const Sym<D> h = Sym<D>::load(&hessians[v * S]);
    for (double x : h.m)
      if (!std::isfinite(x))
        throw InputError("Hessian metric: the Hessian at vertex " + std::to_string(v + 1) + " is not finite");
    SymEigen<D> e = sym_eigen(abs_sym(h));
    for (double& l : e.values) l = std::max(l, 0.0);
    if (o.isotropic)
      for (double& l : e.values) l = e.values[D - 1];
    t[v] = e;
  }
  return t;
}

/// Largest extent of the bounding box of the vertices: the default hmax.
double bounding_box_extent(const Mesh& mesh) {
  double extent = 0;
  for (int a = 0; a < mesh.dim; ++a) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (Index v = 0; v < mesh.n_vertices(); ++v) {
      lo = std::min(lo, mesh.point(v)[a]);
      hi = std::max(hi, mesh.point(v)[a]);
    }
    extent = std::max(extent, hi - lo);
  }
  return extent;
}

/// ln of the unbounded scale K that gives the complexity `target`, from vertex-lumped volumes:
/// K = (C / ∫ det T^(q/(2q+d)))^(2/d), det T floored so that rank-deficient tensors count. Only
/// a starting point for the search.
template <int D>
double initial_log_scale(const Mesh& mesh, const std::vector<SymEigen<D>>& t, double q,
                         const std::vector<double>& log_shift, double target) {
  const std::vector<Index>& cells = D == 2 ? mesh.triangles : mesh.tetrahedra;
  std::vector<double> lumped(t.size(), 0.0);
  for (std::size_t c = 0; c + D < cells.size(); c += D + 1) {
    if (cells[c] < 0) continue;
    double vol;
    const double* p0 = mesh.point(cells[c]);
    if (D == 2) {
      const double* p1 = mesh.point(cells[c + 1]);
      const double* p2 = mesh.point(cells[c + 2]);
      vol = 0.5 * std::fabs((p1[0] - p0[0]) * (p2[1] - p0[1]) - (p1[1] - p0[1]) * (p2[0] - p0[0]));
    } else {
      const Vec3 o = Vec3::load(p0);
      vol = std::fabs(dot(cross(Vec3::load(mesh.point(cells[c + 1])) - o, Vec3::load(mesh.point(cells[c + 2])) - o),
                          Vec3::load(mesh.point(cells[c + 3])) - o)) / 6.0;
    }
    for (int i = 0; i <= D; ++i) lumped[cells[c + i]] += vol / (D + 1);
  }
  double lmax = 0;
  for (const auto& e : t) lmax = std::max(lmax, e.values[D - 1]);
  const double exponent = std::isinf(q) ? 0.5 : q / (2.0 * q + D);
  double integral = 0;
  for (std::size_t v = 0; v < t.size(); ++v) {
    double det = 1;
    for (double l : t[v].values) det *= std::max(l, 1e-6 * lmax);
    integral += lumped[v] * std::pow(det, exponent) * (log_shift.empty() ? 1.0 : std::exp(0.5 * D * log_shift[v]));
  }
  return (2.0 / D) * std::log(target / integral);
}

/// q of the per-point problem: p for the value error, p/2 for the gradient (|∇e|^p = (|∇e|²)^(p/2)).
double problem_exponent(const HessianMetricOptions& o) {
  return o.quantity == ErrorQuantity::kValue ? o.norm : 0.5 * o.norm;
}

/// The gradient error's weight as a shift of ln K per vertex (empty for the value error): the
/// problem min ∫ w (Σ λ_i/μ_i)^q with w = (tr|H|/d)^q is the value problem with ν/w for the
/// multiplier ν, i.e. with K·w^(2/(2q+d)) for K; q = +inf gives K tr|H|/d.
template <int D>
std::vector<double> gradient_log_shift(const std::vector<SymEigen<D>>& t, const HessianMetricOptions& o) {
  std::vector<double> shift;
  if (o.quantity != ErrorQuantity::kGradient) return shift;
  const double q = problem_exponent(o);
  const double power = std::isinf(q) ? 1.0 : 2.0 * q / (2.0 * q + D);
  shift.resize(t.size());
  for (std::size_t v = 0; v < t.size(); ++v) {
    double tr = 0;
    for (double l : t[v].values) tr += l;
    shift[v] = tr > 0 ? power * std::log(tr / D) : 0.0;
  }
  return shift;
}

/// Evaluates the metric field for one scale ln K: bounded optimum, aspect limit, gradation.
template <int D>
struct FieldBuilder {
  const Mesh& mesh;
  const std::vector<SymEigen<D>>& tensors;
  const HessianMetricOptions& opt;
  std::vector<Index> edges;
  double lo, hi;
  double q = 2;                   ///< exponent of the per-point problem (p, or p/2 for the gradient)
  std::vector<double> log_shift;  ///< per vertex, added to ln K (the gradient's weight); empty: none

  /// Fills `out`, returns its complexity.
  double build(double log_k, std::vector<double>& out) const {
    constexpr int S = Sym<D>::N;
    out.resize(tensors.size() * S);
    for (std::size_t v = 0; v < tensors.size(); ++v) {
      SymEigen<D> e = tensors[v];
      e.values = bounded_lp_eigenvalues<D>(e.values, log_k + (log_shift.empty() ? 0.0 : log_shift[v]), q, lo, hi);
      Sym<D> m = sym_from_eigen(e);
      if (std::isfinite(opt.clip.max_aspect)) m = limit_aspect_ratio(m, opt.clip.max_aspect);
      m.store(&out[v * S]);
    }
    if (opt.hgrad > 0) {
      GradationOptions g;
      g.beta = opt.hgrad;
      g.space = opt.hgrad_space;
      gradate_metric_field(D, mesh.xyz, edges, out, g);
    }
    return metric_complexity(mesh, out);
  }
};

/// Finds ln K with complexity(ln K) = target by a safeguarded secant on ln C(ln K), which is
/// non-decreasing (each stage only raises eigenvalues as K grows), slope ≤ d/2.
template <int D>
void search_scale(const FieldBuilder<D>& fb, double target, double log_k0, HessianMetricResult& res) {
  const double y_target = std::log(target), tol = std::log1p(fb.opt.complexity_tolerance);
  double x_lo = -HUGE_VAL, y_lo = 0, x_hi = HUGE_VAL, y_hi = 0;  // bracket: y_lo < target < y_hi
  double x = log_k0, best_gap = HUGE_VAL, best_x = x;
  double x_prev = 0, y_prev = 0;
  std::vector<double> field;
  for (res.rounds = 1; res.rounds <= fb.opt.max_rounds; ++res.rounds) {
    const double c = fb.build(x, field);
    const double y = std::log(c);
    if (std::fabs(y - y_target) < best_gap) {
      best_gap = std::fabs(y - y_target);
      best_x = x;
      res.metric = field;
      res.complexity = c;
    }
    if (best_gap <= tol) break;
    if (y < y_target) {
      x_lo = x;
      y_lo = y;
    } else {
      x_hi = x;
      y_hi = y;
    }
    double next;
    if (std::isfinite(x_lo) && std::isfinite(x_hi)) {
      next = x_lo + (y_target - y_lo) * (x_hi - x_lo) / (y_hi - y_lo);
      // Stay well inside the bracket, or bisect: a flat stretch (all sizes at a bound) stalls secants.
      const double w = x_hi - x_lo;
      if (!(next > x_lo + 0.05 * w && next < x_hi - 0.05 * w)) next = 0.5 * (x_lo + x_hi);
    } else {
      double slope = 0.5 * D;
      if (res.rounds > 1 && x != x_prev) slope = std::clamp((y - y_prev) / (x - x_prev), 0.02, 0.5 * D);
      next = x + std::clamp((y_target - y) / slope, -40.0, 40.0);
    }
    x_prev = x;
    y_prev = y;
    x = next;
  }
  res.rounds = std::min(res.rounds, fb.opt.max_rounds);
  res.log_scale = best_x;
}

template <int D>
HessianMetricResult field_impl(const Mesh& mesh, const std::vector<double>& hessians, const HessianMetricOptions& o) {
  HessianMetricResult res;
  const std::vector<SymEigen<D>> t = error_tensors<D>(hessians, o);
  res.hmax = std::isinf(o.clip.hmax) ? bounding_box_extent(mesh) : o.clip.hmax;
  FieldBuilder<D> fb{mesh, t, o, {}, 1.0 / (res.hmax * res.hmax), o.clip.hmin > 0 ? 1.0 / (o.clip.hmin * o.clip.hmin) : HUGE_VAL,
                     problem_exponent(o), gradient_log_shift<D>(t, o)};
  if (o.hgrad > 0) fb.edges = unique_edges(mesh);

  double lmax = 0;
  for (const auto& e : t) lmax = std::max(lmax, e.values[D - 1]);
  res.zero_tensor = !(lmax > 0);
  if (res.zero_tensor || o.target_elements <= 0) {
    // The max-norm metric for ε, or (T ≡ 0) any scale: every size at hmax, nothing to divide.
    res.log_scale = res.zero_tensor ? 0.0
                                    : std::log((o.quantity == ErrorQuantity::kValue ? max_norm_constant(D) / o.error
                                                                                    : gradient_max_norm_constant(D) / (o.error * o.error)));
    res.complexity = fb.build(res.log_scale, res.metric);
    res.rounds = 1;
  } else {
    const double target = o.target_elements / unit_elements_per_complexity(D);
    search_scale(fb, target, initial_log_scale(mesh, t, fb.q, fb.log_shift, target), res);
  }
  res.expected_elements = expected_element_count(D, res.complexity);
  if (o.target_elements > 0) {
    const double ratio = res.expected_elements / o.target_elements;
    if (std::fabs(ratio - 1.0) > 2 * o.complexity_tolerance) {
      char buf[200];
      std::snprintf(buf, sizeof buf, "the metric asks for %.0f elements instead of %.0f (%s)", res.expected_elements,
                    o.target_elements,
                    res.zero_tensor ? "the Hessian is zero everywhere: hmax sizes"
                    : ratio > 1     ? "the hmax bound alone needs more"
                                    : "the hmin bound caps the count");
      res.unmet = buf;
    }
  }
  return res;
}

}  // namespace

HessianMetricResult hessian_metric_field(const Mesh& mesh, const std::vector<double>& hessians,
                                         const HessianMetricOptions& options) {
  check_hessian_metric_options(options);
  int d = 0;
  if (mesh.dim == 2 && mesh.n_tetrahedra() == 0 && mesh.n_triangles() > 0) d = 2;
  if (mesh.dim == 3 && mesh.n_tetrahedra() > 0) d = 3;
  if (d == 0) throw InputError("Hessian metric: needs a planar triangle mesh or a tetrahedral mesh");
  const std::size_t want = static_cast<std::size_t>(mesh.n_vertices()) * sym_size(d);
  if (hessians.size() != want)
    throw InputError("Hessian metric: " + std::to_string(hessians.size()) + " Hessian values for " +
                     std::to_string(mesh.n_vertices()) + " vertices (want " + std::to_string(want) + ")");
  return d == 2 ? field_impl<2>(mesh, hessians, options) : field_impl<3>(mesh, hessians, options);
}

}  // namespace aniso
