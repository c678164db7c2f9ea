#include <algorithm>
#include <cmath>
#include <cstdio>

#include "adapt/run.hpp"
#include "core/error.hpp"
#include "core/timer.hpp"
#include "mesh/measure.hpp"
#include "model/lift_metric.hpp"
#include "pipeline/hde.hpp"

namespace aniso {

namespace {

/// ∫ √det(I + P) over the tetrahedra of `mesh` (P the lift's part of the induced metric, without
/// the 1/L²), by the 4-point rule of degree 2 on each.
double lifted_volume(const Mesh& mesh, const LiftSource<3>& source, double s_f, double s_g) {
  constexpr double a = 0.5854101966249685, b = 0.1381966011250105;
  double total = 0;
  Index hint = kNone;  // the previous sample's: consecutive tetrahedra are near (a P1 source's walk starts there)
  for (Index t = 0; t < mesh.n_tetrahedra(); ++t) {
    Vec3 p[4];
    for (int k = 0; k < 4; ++k) p[k] = Vec3::load(mesh.point(mesh.tetrahedra[4 * t + k]));
    const double vol = std::fabs(dot(p[1] - p[0], cross(p[2] - p[0], p[3] - p[0]))) / 6.0;
    double sum = 0;
    for (int q = 0; q < 4; ++q) {
      Vec3 x{};
      for (int k = 0; k < 4; ++k) x = x + (k == q ? a : b) * p[k];
      const LiftSampleT<3> s = source.eval(x, hint);
      hint = s.hint;
      Sym3 g = lift_metric_part(s.grad, s.hess, s_f, s_g);
      for (int i = 0; i < 3; ++i) g(i, i) += 1.0;
      sum += std::sqrt(std::max(0.0, spd_det(g)));
    }
    total += 0.25 * vol * sum;
  }
  return total;
}

}  // namespace

HdeResult adapt_hde_volume(const Mesh& start, const LiftSource<3>& source, const HdeOptions& opt) {
  if (start.dim != 3 || start.n_tetrahedra() == 0) throw InputError("hde", 0, "needs a tetrahedral mesh");
  if (opt.length == 0 && !(opt.target > 0)) throw InputError("hde", 0, "give --length L or --target N (N > 0)");
  if (opt.area_ratio != 0 && !(opt.area_ratio > 1)) throw InputError("--area-ratio", 0, "must be larger than 1");
  HdeResult res;
  Mesh mesh = start;
  // the normalised scales: D the box's largest side, R the range of f at the vertices
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300}, fmin = 1e300, fmax = -1e300;
  for (Index v = 0; v < mesh.n_vertices(); ++v) {
    const Vec3 p = Vec3::load(mesh.point(v));
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
    const double f = source.eval(p, kNone).f;  // (once per vertex: no hint needed)
    fmin = std::min(fmin, f), fmax = std::max(fmax, f);
  }
  const double D = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]}), R = fmax - fmin;
  const double domain = tetrahedra_volume(mesh);
  EmbeddingScales sc;
  double length = opt.length;
  for (int c = 0; c < opt.cycles; ++c) {
    Stopwatch sw;
    HdeCycle cy;
    if (opt.scale > 0) {
      sc.s_f = sc.s_g = opt.scale;
    } else if (!(R > 0)) {
      sc.s_f = sc.s_g = 0;
    } else if (opt.area_ratio > 0) {
      // s0 by bisection on log s0: the lifted volume grows with s0
      double s_lo = 1e-8, s_hi = 1e4;
      for (int it = 0; it < 60; ++it) {
        const double s0 = std::sqrt(s_lo * s_hi);
        (lifted_volume(mesh, source, s0 * D / R, s0 * D * D / R) > opt.area_ratio * domain ? s_hi : s_lo) = s0;
        if (s_hi / s_lo < 1.01) break;
      }
      const double s0 = std::sqrt(s_lo * s_hi);
      sc.s_f = s0 * D / R;
      sc.s_g = s0 * D * D / R;
    } else {
      sc.s_f = opt.strength * D / R;
      sc.s_g = opt.strength * D * D / R;
    }
    cy.s_f = sc.s_f;
    cy.lifted_area = lifted_volume(mesh, source, sc.s_f, sc.s_g);
    if (opt.length == 0) {
      const double asked = std::cbrt(6.0 * std::sqrt(2.0) * cy.lifted_area / opt.target);
      // the first cycle from the volume; then corrected by the count the previous L gave
      length = c == 0 ? asked
                      : std::clamp(length * std::cbrt(static_cast<double>(res.cycles.back().elements) / opt.target),
                                   0.8 * length, 1.25 * length);
    }
    sc.length = length;
    sc.min_size = opt.hmin;
    EmbeddingModel<3> model(source, sc);
    VolumeMesh work = VolumeMesh::from_mesh(mesh);
    EmbeddedPoint<3> previous;
    AdaptOptions<3> ao =
        driver_options<3>(BoundaryOptions{opt.angle_deg, opt.detect_angles, opt.hausd}, opt.log, opt.check_each_phase);
    ao.engine.optimize_min_step = 0.125;  // as in the plane: two step sizes of compass search
    EngineRun r = run_engine(
        work, model, [&](Index, const Vec3& x) { return previous = model.make(x, previous); }, ao, false);
    cy.length = sc.length;
    cy.seconds = sw.seconds();
    finish_hde_cycle(res, cy, r, true, c + 1, c + 1 == opt.cycles, opt.log);
    mesh = std::move(r.mesh);
  }
  res.scales = sc;
  res.mesh = std::move(mesh);
  res.mesh.ref_names = start.ref_names;
  return res;
}

}  // namespace aniso
