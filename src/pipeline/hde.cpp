#include "pipeline/hde.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "adapt/run.hpp"
#include "core/error.hpp"
#include "fem/norms.hpp"
#include "mesh/check.hpp"
#include "mesh/measure.hpp"
#include "pipeline/count_feedback.hpp"
#include "model/lift_metric.hpp"

namespace aniso {

double triangle_anisotropy(const double* a, const double* b, const double* c) {
  // J maps the equilateral triangle (0,0), (1,0), (1/2, √3/2) onto abc: J = [b−a, c−a] R⁻¹.
  const double e1x = b[0] - a[0], e1y = b[1] - a[1], e2x = c[0] - a[0], e2y = c[1] - a[1];
  const double s3 = std::sqrt(3.0);
  // R⁻¹ = [[1, −1/√3], [0, 2/√3]]
  const double j11 = e1x, j12 = (2 * e2x - e1x) / s3;
  const double j21 = e1y, j22 = (2 * e2y - e1y) / s3;
  // singular values of a 2x2 matrix: from its Frobenius norm and determinant
  const double f2 = j11 * j11 + j12 * j12 + j21 * j21 + j22 * j22;
  const double det = std::fabs(j11 * j22 - j12 * j21);
  const double disc = std::sqrt(std::max(0.0, f2 * f2 - 4 * det * det));
  const double s_max = std::sqrt(0.5 * (f2 + disc)), s_min2 = 0.5 * (f2 - disc);
  if (!(s_min2 > 0)) return std::numeric_limits<double>::infinity();
  return s_max / std::sqrt(s_min2);
}

namespace {

/// √det G of the lift with scales (s_f, s_g) at one sample.
double area_density(const LiftSample& s, double s_f, double s_g) {
  const Sym2 p = lift_metric_part(s.grad, s.hess, s_f, s_g);
  // det(I + P) = 1 + tr P + det P
  return std::sqrt(std::max(0.0, 1 + p.m[0] + p.m[2] + p.m[0] * p.m[2] - p.m[1] * p.m[1]));
}

/// Adaptive quadrature of the lifted area: every triangle is cut 2 × 2, and each piece is
/// integrated by its edge midpoints (weight a third of its area each: exact for quadratics),
/// unless the densities √det G (at the scales s_f, s_g) at its corners and midpoints differ by
/// more than a factor 2: then it is cut in 4 again (the midpoints become corners), down to 8 more
/// levels (a 512th of the triangle's side) or to a piece inside one cell of a P1 source. Calls
/// visit(weight, sample) at the quadrature points. A start mesh whose triangles are much wider
/// than a layer sees the layer this way, not only its tail: an area measured on the tail asks for
/// a lift many times too strong, and the first cycle then floods the layer with elements.
template <class Visit>
class LiftQuadrature {
 public:
  LiftQuadrature(const LiftSource2& source, double s_f, double s_g, Visit& visit)
      : source_(source), s_f_(s_f), s_g_(s_g), visit_(visit) {}

  void triangle(const Vec2& a, const Vec2& b, const Vec2& c) {
    const Node na = node(a), nb = node(b), nc = node(c);
    const Node ab = node(0.5 * (a + b)), bc = node(0.5 * (b + c)), ca = node(0.5 * (c + a));
    piece(na, ab, ca, kDepth);
    piece(ab, nb, bc, kDepth);
    piece(ca, bc, nc, kDepth);
    piece(ab, bc, ca, kDepth);
  }

 private:
  static constexpr int kDepth = 8;

  struct Node {
    Vec2 x;
    LiftSample s;
    double density = 1;
  };

  Node node(const Vec2& x) {
    Node n;
    n.x = x;
    n.s = source_.eval(x, hint_);
    hint_ = n.s.hint;
    n.density = area_density(n.s, s_f_, s_g_);
    return n;
  }

  void piece(const Node& a, const Node& b, const Node& c, int depth) {
    const double area = std::fabs(0.5 * cross(b.x - a.x, c.x - a.x));
    const Node ab = node(0.5 * (a.x + b.x)), bc = node(0.5 * (b.x + c.x)), ca = node(0.5 * (c.x + a.x));
    const double lo = std::min({a.density, b.density, c.density, ab.density, bc.density, ca.density});
    const double hi = std::max({a.density, b.density, c.density, ab.density, bc.density, ca.density});
    // a P1 source is linear inside each of its cells: a piece whose corners lie in one cell
    // (a convex one) is integrated well by its midpoints
    const bool one_cell = a.s.hint >= 0 && a.s.hint == b.s.hint && a.s.hint == c.s.hint;
    const bool resolved = !(hi > 2 * lo) || one_cell;
    if (depth == 0 || resolved) {
      visit_(area / 3, ab.s);
      visit_(area / 3, bc.s);
      visit_(area / 3, ca.s);
      return;
    }
    piece(a, ab, ca, depth - 1);
    piece(ab, b, bc, depth - 1);
    piece(ca, bc, c, depth - 1);
    piece(ab, bc, ca, depth - 1);
  }

  const LiftSource2& source_;
  double s_f_, s_g_;
  Visit& visit_;
  Index hint_ = kNone;
};

/// Calls visit(weight, sample) over `mesh` by LiftQuadrature at the scales (s_f, s_g).
template <class Visit>
void for_each_lift_sample(const Mesh& mesh, const LiftSource2& source, double s_f, double s_g, Visit&& visit) {
  LiftQuadrature<std::remove_reference_t<Visit>> q(source, s_f, s_g, visit);
  for (Index t = 0; t < mesh.n_triangles(); ++t)
    q.triangle(Vec2::load(mesh.point(mesh.triangles[3 * t])), Vec2::load(mesh.point(mesh.triangles[3 * t + 1])),
               Vec2::load(mesh.point(mesh.triangles[3 * t + 2])));
}

/// The lifted area as a function of s0: planar area + Σ w (√(1 + tr s0² + dt s0⁴) − 1).
struct AreaTerms {
  std::vector<double> w, tr, dt;
  double planar = 0;
  void add(double weight, double c1, double c2) {
    planar += weight;
    if (!(c1 > 0) || !std::isfinite(c1) || !std::isfinite(c2)) return;
    w.push_back(weight);
    tr.push_back(c1);
    dt.push_back(std::max(0.0, c2));
  }
};

/// The lifted triangle of a cell of a piecewise-linear lift with scales (s_f, s_g) = s0 (a, b):
/// with u, v its lifted edge vectors, det Gram(u, v) = c0 + c1 s0² + c2 s0⁴ (c0 from the planar
/// parts, c2 from the lifted ones). Returns c0 and sets c1, c2.
double cell_gram(const LiftedCorner* k, double a, double b, double* c1, double* c2) {
  double pu[2], pv[2], lu[3], lv[3];
  for (int d = 0; d < 2; ++d) {
    pu[d] = k[1].x[d] - k[0].x[d];
    pv[d] = k[2].x[d] - k[0].x[d];
  }
  lu[0] = a * (k[1].f - k[0].f);
  lv[0] = a * (k[2].f - k[0].f);
  for (int d = 0; d < 2; ++d) {
    lu[1 + d] = b * (k[1].g[d] - k[0].g[d]);
    lv[1 + d] = b * (k[2].g[d] - k[0].g[d]);
  }
  const double Puu = pu[0] * pu[0] + pu[1] * pu[1], Pvv = pv[0] * pv[0] + pv[1] * pv[1], Puv = pu[0] * pv[0] + pu[1] * pv[1];
  double Luu = 0, Lvv = 0, Luv = 0;
  for (int d = 0; d < 3; ++d) {
    Luu += lu[d] * lu[d];
    Lvv += lv[d] * lv[d];
    Luv += lu[d] * lv[d];
  }
  *c1 = Puu * Lvv + Luu * Pvv - 2 * Puv * Luv;
  *c2 = Luu * Lvv - Luv * Luv;
  return Puu * Pvv - Puv * Puv;
}

/// The area terms of a piecewise-linear source: its lifted surface is exactly the union of its
/// lifted cells, so their Gram areas are its area (no quadrature; and consistent with the
/// chords the model measures, which a quadrature of the interpolated recovered Hessian is not).
AreaTerms linear_cell_terms(const LiftSource2& source, double a, double b) {
  AreaTerms t;
  LiftedCorner k[3];
  for (Index c = 0; c < source.n_linear_cells(); ++c) {
    source.linear_cell(c, k);
    double c1, c2;
    const double c0 = cell_gram(k, a, b, &c1, &c2);
    if (!(c0 > 0)) continue;
    t.add(0.5 * std::sqrt(c0), c1 / c0, c2 / c0);  // ½√(c0 + c1 s² + c2 s⁴) = ½√c0 √(1 + ...)
  }
  return t;
}

/// s0 with A(s0) = κ |Ω| on samples refined for the lift at s_ref (see strength_for_area_ratio).
double solve_area_ratio(const Mesh& mesh, const LiftSource2& source, double D, double R, double kappa, double s_ref) {
  AreaTerms terms;
  if (source.n_linear_cells() > 0) {
    terms = linear_cell_terms(source, D / R, D * D / R);
  } else {
    // s_ref < 0: no refinement (scales 0 make every density 1)
    const double rf = s_ref > 0 ? s_ref * D / R : 0, rg = s_ref > 0 ? s_ref * D * D / R : 0;
    for_each_lift_sample(mesh, source, rf, rg, [&](double wt, const LiftSample& s) {
      const Sym2 p = lift_metric_part(s.grad, s.hess, D / R, D * D / R);
      terms.add(wt, p.m[0] + p.m[2], p.m[0] * p.m[2] - p.m[1] * p.m[1]);
    });
  }
  const std::vector<double>&w = terms.w, &tr = terms.tr, &dt = terms.dt;
  const double planar = terms.planar;
  if (w.empty() || !(planar > 0)) return 0;
  const double want = kappa * planar;
  // A(s) and dA/ds in one sweep
  auto area = [&](double s0, double* slope) {
    const double s2 = s0 * s0;
    double a = planar, da = 0;
    for (size_t i = 0; i < w.size(); ++i) {
      const double root = std::sqrt(1 + s2 * tr[i] + s2 * s2 * dt[i]);
      a += w[i] * (root - 1);
      da += w[i] * (s0 * tr[i] + 2 * s2 * s0 * dt[i]) / root;
    }
    *slope = da;
    return a;
  };
  // Newton on log A(e^t) = log want (log A is increasing in t), kept inside a bisection bracket
  double lo = std::log(1e-12), hi = std::log(1e12), t = 0;
  for (int it = 0; it < 100; ++it) {
    double slope = 0;
    const double a = area(std::exp(t), &slope);
    const double g = std::log(a / want);
    if (std::fabs(g) < 1e-6) break;
    (g < 0 ? lo : hi) = t;
    const double dg = slope * std::exp(t) / a;  // d log A / dt
    double next = dg > 0 ? t - g / dg : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    t = next;
    if (hi - lo < 1e-9) break;
  }
  return std::exp(t);
}

}  // namespace

double lifted_area(const Mesh& mesh, const LiftSource2& source, double s_f, double s_g) {
  if (source.n_linear_cells() > 0) {
    const AreaTerms t = linear_cell_terms(source, s_f, s_g);  // at s0 = 1
    double area = t.planar;
    for (size_t i = 0; i < t.w.size(); ++i) area += t.w[i] * (std::sqrt(1 + t.tr[i] + t.dt[i]) - 1);
    return area;
  }
  double area = 0;
  for_each_lift_sample(mesh, source, s_f, s_g, [&](double w, const LiftSample& s) { area += w * area_density(s, s_f, s_g); });
  return area;
}

double strength_for_area_ratio(const Mesh& mesh, const LiftSource2& source, double D, double R, double kappa) {
  // With s_f = s0 D/R and s_g = s0 D²/R, P(s0) = s0² P(1), so det G = 1 + s0² tr P1 + s0⁴ det P1:
  // one pass over the samples, then A(s0) is a sum over three numbers per sample. The samples
  // are refined where the lift at the current guess s0 varies (LiftQuadrature): twice, from a
  // guess on the unrefined samples, which overestimates s0 when they miss a layer's core.
  double s0 = solve_area_ratio(mesh, source, D, R, kappa, -1);
  if (source.n_linear_cells() > 0) return s0;  // exact already
  for (int round = 0; round < 2 && s0 > 0; ++round) {
    const double next = solve_area_ratio(mesh, source, D, R, kappa, s0);
    const bool settled = std::fabs(std::log(next / s0)) < 0.1;
    s0 = next;
    if (settled) break;
  }
  return s0;
}

EmbeddingScales hde_scales(const Mesh& mesh, const LiftSource2& source, const HdeOptions& opt) {
  EmbeddingScales sc;
  if (opt.scale > 0) {
    sc.s_f = sc.s_g = opt.scale;
    return sc;
  }
  double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300}, fmin = 1e300, fmax = -1e300;
  Index hint = kNone;
  for (Index v = 0; v < mesh.n_vertices(); ++v) {
    const Vec2 p = Vec2::load(mesh.point(v));
    for (int d = 0; d < 2; ++d) {
      lo[d] = std::min(lo[d], p[d]);
      hi[d] = std::max(hi[d], p[d]);
    }
    const LiftSample s = source.eval(p, hint);
    hint = s.hint;
    fmin = std::min(fmin, s.f);
    fmax = std::max(fmax, s.f);
  }
  const double D = std::max(hi[0] - lo[0], hi[1] - lo[1]);
  const double R = fmax - fmin;
  if (!(R > 0) || !(D > 0)) {
    sc.s_f = sc.s_g = 0;  // a constant f lifts to the plane itself
    return sc;
  }
  const double s0 = opt.area_ratio > 0 ? strength_for_area_ratio(mesh, source, D, R, opt.area_ratio) : opt.strength;
  sc.s_f = s0 * D / R;
  sc.s_g = s0 * D * D / R;
  return sc;
}

namespace {

void check_options(const HdeOptions& o) {
  if (o.scale < 0 || !std::isfinite(o.scale)) throw InputError("--scale", 0, "must be positive");
  if (!(o.strength > 0) || !std::isfinite(o.strength)) throw InputError("--strength", 0, "must be positive");
  if (o.area_ratio != 0 && !(o.area_ratio > 1 && std::isfinite(o.area_ratio)))
    throw InputError("--area-ratio", 0, "must be larger than 1 (the lifted area is never smaller than the planar one)");
  if (o.length < 0 || !std::isfinite(o.length)) throw InputError("--length", 0, "must be positive");
  if (o.length == 0 && !(o.target > 0)) throw InputError("hde", 0, "give --length L or --target N (N > 0)");
  if (o.target < 0) throw InputError("--target", 0, "must be positive");
  if (o.cycles < 1) throw InputError("--cycles", 0, "must be at least 1");
  if (o.hmin < 0 || !std::isfinite(o.hmin)) throw InputError("--hmin", 0, "must be positive");
  if (!(o.hausd > 0)) throw InputError("--hausd", 0, "must be positive");
}

}  // namespace

void finish_hde_cycle(HdeResult& res, HdeCycle cy, const EngineRun& r, bool volume, int cycle, bool last, const Log& log) {
  for (const auto& p : r.engine.times.phases()) res.times.add(p.first, p.second);
  res.after = r.after;
  cy.elements = volume ? r.mesh.n_tetrahedra() : r.mesh.n_triangles();
  cy.vertices = r.mesh.n_vertices();
  cy.in_band = res.after.in_band;
  cy.quality_min = res.after.quality_min;
  cy.quality_mean = res.after.quality_mean;
  res.cycles.push_back(cy);
  const char* space = volume ? "R7" : "R5";
  if (log.verbosity >= 1) {
    char line[240];
    std::snprintf(line, sizeof line,
                  "cycle %d: s_f %.4g, L %.4g (lifted %s %.4g), %lld %s, %.2f%% of %s edges in [0.71, 1.41], "
                  "quality worst %.3f mean %.3f, %.2f s",
                  cycle, cy.s_f, cy.length, volume ? "volume" : "area", cy.lifted_area, static_cast<long long>(cy.elements),
                  volume ? "tetrahedra" : "triangles", 100 * cy.in_band, space, cy.quality_min, cy.quality_mean, cy.seconds);
    log.info(1, line);
  }
  if (!last) return;
  if (!r.engine.converged) res.unmet = "the operators did not settle within " + std::to_string(r.engine.passes) + " passes";
  else if (res.after.in_band < 0.95) res.unmet = std::string("fewer than 95% of the edges have an ") + space + " length in [0.71, 1.41]";
}

HdeResult adapt_hde(const Mesh& start, const LiftSource2& source, const HdeOptions& opt) {
  check_options(opt);
  if (start.dim != 2 || start.n_triangles() == 0) throw InputError("hde", 0, "needs a planar triangle mesh");
  HdeResult res;
  Mesh mesh = start;
  EmbeddingScales sc;
  // Count feedback: a unit mesh's triangles are on average smaller than equilateral ones of side
  // L (edges anywhere in [0.71, 1.41] are accepted, and a start's edges already in the band are
  // kept), so the next cycle asks for fewer; counts go as 1/L², and L moves by at most 25% a cycle.
  CountFeedback counts(opt.target, {1.0, 0.0, std::numeric_limits<double>::infinity(), 1.5625, false});
  const bool area_rule = opt.scale == 0 && opt.area_ratio > 0;  // s0 from the area ratio (hde_scales)
  for (int c = 0; c < opt.cycles; ++c) {
    Stopwatch sw;
    HdeCycle cy;
    // the scales again on each cycle's mesh: an area ratio measured on a start that misses a
    // layer is corrected once the layer is resolved
    if (c == 0 || area_rule) sc = hde_scales(mesh, source, opt);
    cy.s_f = sc.s_f;
    // with the area rule the lifted area is κ |Ω| by construction
    cy.lifted_area = area_rule && sc.s_f > 0 ? opt.area_ratio * planar_area(mesh)
                                             : lifted_area(mesh, source, sc.s_f, sc.s_g);
    sc.length = opt.length > 0 ? opt.length
                               : std::sqrt(4.0 * cy.lifted_area / (std::sqrt(3.0) * counts.request()));
    sc.min_size = opt.hmin;
    EmbeddingModel<2> model(source, sc);
    PlanarMesh work = PlanarMesh::from_mesh(mesh);
    EmbeddedPoint<2> previous;  // its hint starts the next vertex's point location
    AdaptOptions<2> ao =
        driver_options<2>(BoundaryOptions{opt.angle_deg, opt.detect_angles, opt.hausd}, opt.log, opt.check_each_phase);
    // The compass searches (length optimisation, finish) in two step sizes only, and no sliver
    // round: in the lift each search step samples the source and its lifted edges, and the
    // phases the planar engine gained with the unification made the HDE solve loop 3.6 times
    // slower (boundary layers: 41.6 s against 11.6 s) for no gain in error. Now 8.0 s, e_tot
    // 6.0e-6 (1.2e-5 before); the function runs within 3% (f2 at 16000 3% better). Without the
    // length optimisation at all, a P1 source's passes stopped settling (hde --field, 60x60).
    ao.engine.optimize_min_step = 0.125;
    ao.sliver_below = 0;
    EngineRun r = run_engine(
        work, model, [&](Index, const Vec2& x) { return previous = model.make(x, previous); }, ao, false);
    cy.length = sc.length;
    cy.seconds = sw.seconds();
    finish_hde_cycle(res, cy, r, false, c + 1, c + 1 == opt.cycles, opt.log);
    mesh = std::move(r.mesh);
    if (opt.length == 0) counts.observe(counts.request(), res.cycles.back().elements);
  }
  res.scales = sc;
  res.mesh = std::move(mesh);
  res.mesh.ref_names = start.ref_names;
  double amax = 0, asum = 0;
  for (Index t = 0; t < res.mesh.n_triangles(); ++t) {
    const double an = triangle_anisotropy(res.mesh.point(res.mesh.triangles[3 * t]),
                                          res.mesh.point(res.mesh.triangles[3 * t + 1]),
                                          res.mesh.point(res.mesh.triangles[3 * t + 2]));
    amax = std::max(amax, an);
    asum += an;
  }
  res.anisotropy_max = amax;
  res.anisotropy_mean = res.mesh.n_triangles() ? asum / res.mesh.n_triangles() : 0;
  const StretchingStats st = stretching_stats(res.mesh);
  res.sigma_max = st.max;
  res.sigma_mean = st.mean;
  return res;
}

}  // namespace aniso
