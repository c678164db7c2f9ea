#include "pipeline/function_hessian.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "mesh/edges.hpp"
#include "metric/hessian_metric.hpp"
#include "metric/intersect.hpp"
#include "metric/spd.hpp"
#include "core/vec.hpp"

namespace aniso {

namespace {

/// Round-off of a value of magnitude U, in units of ε·U: what differences of vertex values can
/// still resolve (a recovered Hessian amplifies it by 1/h² and the fit's conditioning).
constexpr double kRoundoffUnits = 1e3;

template <int D>
void clear_roundoff(const Mesh& mesh, const std::vector<double>& u, std::vector<double>& hessians) {
  constexpr int S = Sym<D>::N;
  double u_max = 0;
  for (double x : u) u_max = std::max(u_max, std::fabs(x));
  std::vector<double> shortest_sq(mesh.n_vertices(), HUGE_VAL);  // squared length of the shortest edge
  const std::vector<Index> edges = unique_edges(mesh);
  for (std::size_t e = 0; e < edges.size(); e += 2) {
    double l2 = 0;
    for (int a = 0; a < D; ++a) l2 += std::pow(mesh.point(edges[e])[a] - mesh.point(edges[e + 1])[a], 2);
    for (int k = 0; k < 2; ++k) shortest_sq[edges[e + k]] = std::min(shortest_sq[edges[e + k]], l2);
  }
  for (Index v = 0; v < mesh.n_vertices(); ++v) {
    const double floor = kRoundoffUnits * std::numeric_limits<double>::epsilon() * u_max / shortest_sq[v];
    double* at = &hessians[static_cast<std::size_t>(v) * S];
    SymEigen<D> e = sym_eigen(Sym<D>::load(at));
    bool changed = false;
    for (double& l : e.values)
      if (std::fabs(l) < floor && l != 0) l = 0, changed = true;
    if (changed) sym_from_eigen(e).store(at);
  }
}

/// The three coefficients of (Hxx, Hxy, Hyy) in −½ Σ_i λ_i (x_i − x)ᵀ H (x_i − x) at barycentric l.
void error_coefficients(const double* const* p, const double* l, double* c) {
  const double x = l[0] * p[0][0] + l[1] * p[1][0] + l[2] * p[2][0];
  const double y = l[0] * p[0][1] + l[1] * p[1][1] + l[2] * p[2][1];
  c[0] = c[1] = c[2] = 0;
  for (int i = 0; i < 3; ++i) {
    const double dx = p[i][0] - x, dy = p[i][1] - y;
    c[0] -= 0.5 * l[i] * dx * dx;
    c[1] -= l[i] * dx * dy;
    c[2] -= 0.5 * l[i] * dy * dy;
  }
}

/// The smallest PSD tensor above both a and b (metric intersection), for tensors that may be
/// singular: a relative δI keeps the simultaneous reduction defined, and a zero tensor is
/// the neutral element.
template <int D>
Sym<D> psd_union(const Sym<D>& a, const Sym<D>& b) {
  double sa = 0, sb = 0;
  for (int k = 0; k < D; ++k) sa += std::fabs(a(k, k)), sb += std::fabs(b(k, k));
  if (!(sb > 0)) return a;
  if (!(sa > 0)) return b;
  const Sym<D> reg = Sym<D>::identity(1e-9 * std::max(sa, sb));
  return intersect_metrics(a + reg, b + reg) - reg;
}

/// The tetrahedral form of the check (the header's, with the lattice on tetrahedra): the predicted
/// error of the mean vertex Hessian against the observed one; a flagged element's tensor is the
/// union of |H| over its lattice points with the exact source, and with the recovered source the
/// isotropic tensor c I whose error, max ½ Σ λ_i |x_i − x|² c, is the observed one (the 2D
/// least-squares fit of an anisotropic H_K is not written for tetrahedra).
FunctionHessian function_hessians_3d(const Mesh& mesh, const PlanarFunction& f, const Expression* exact,
                                     const FunctionHessianOptions& o) {
  FunctionHessian fh;
  fh.vertex_values = sample_at_vertices(mesh, f);
  std::vector<double> signed_h;
  if (o.source == HessianSource::kRecovered) {
    RecoveredDerivatives r = recover_derivatives(mesh, fh.vertex_values, o.recovery);
    fh.n_recovery_fallback = r.n_fallback;
    signed_h = std::move(r.hessian);
    clear_roundoff<3>(mesh, fh.vertex_values, signed_h);
  } else {
    ANISO_CHECK(exact != nullptr, "the exact Hessian source needs the expression");
    signed_h.resize(6 * static_cast<std::size_t>(mesh.n_vertices()));
    for (Index v = 0; v < mesh.n_vertices(); ++v) exact->eval(mesh.point(v), 3).hess3().store(&signed_h[6 * static_cast<std::size_t>(v)]);
  }
  double u_max = 0;
  for (double x : fh.vertex_values) u_max = std::max(u_max, std::fabs(x));
  const double roundoff = kRoundoffUnits * std::numeric_limits<double>::epsilon() * u_max;
  fh.hessians.resize(signed_h.size());
  for (std::size_t k = 0; k < signed_h.size(); k += 6) abs_sym(Sym3::load(&signed_h[k])).store(&fh.hessians[k]);
  if (!o.check_elements) return fh;
  const int m = o.sample_order;
  std::vector<double> bary;  // the tetrahedron's lattice of order m without its vertices
  for (int i = 0; i <= m; ++i)
    for (int j = 0; i + j <= m; ++j)
      for (int k = 0; i + j + k <= m; ++k) {
        const int l = m - i - j - k;
        if (i == m || j == m || k == m || l == m) continue;
        bary.insert(bary.end(), {double(i) / m, double(j) / m, double(k) / m, double(l) / m});
      }
  const double* u = fh.vertex_values.data();
  for (Index t = 0; t < mesh.n_tetrahedra(); ++t) {
    const Index* v = &mesh.tetrahedra[4 * static_cast<std::size_t>(t)];
    const Vec3 p[4] = {Vec3::load(mesh.point(v[0])), Vec3::load(mesh.point(v[1])), Vec3::load(mesh.point(v[2])),
                       Vec3::load(mesh.point(v[3]))};
    Sym3 mean;
    for (int i = 0; i < 4; ++i) mean = mean + 0.25 * Sym3::load(&signed_h[6 * static_cast<std::size_t>(v[i])]);
    double observed = 0, predicted = 0, spread = 0;
    Vec3 worst_at = p[0];  // the lattice point of the largest observed error
    for (std::size_t q = 0; q < bary.size(); q += 4) {
      const double* l = &bary[q];
      const Vec3 x = l[0] * p[0] + l[1] * p[1] + l[2] * p[2] + l[3] * p[3];
      const double fx = f.value(x.v.data());
      if (!std::isfinite(fx))
        throw InputError("function " + f.description + " is not finite at a sample point of tetrahedron " + std::to_string(t + 1));
      double pred = 0, iso = 0;
      for (int i = 0; i < 4; ++i) {
        const Vec3 dx = p[i] - x;
        pred -= 0.5 * l[i] * quad_form(mean, dx);
        iso += 0.5 * l[i] * dot(dx, dx);
      }
      const double err = std::fabs(fx - (l[0] * u[v[0]] + l[1] * u[v[1]] + l[2] * u[v[2]] + l[3] * u[v[3]]));
      if (err > observed) observed = err, worst_at = x;
      predicted = std::max(predicted, std::fabs(pred));
      spread = std::max(spread, iso);
    }
    const bool flagged = observed > o.flag_ratio * predicted && observed > roundoff;
    fh.n_flagged += flagged;
    const bool exact_envelope = o.source == HessianSource::kExact && o.envelope;
    if (!flagged && !exact_envelope) continue;
    Sym3 tk;
    if (o.source == HessianSource::kExact) {
      for (std::size_t q = 0; q < bary.size(); q += 4) {
        const double* l = &bary[q];
        const Vec3 x = l[0] * p[0] + l[1] * p[1] + l[2] * p[2] + l[3] * p[3];
        tk = psd_union(tk, abs_sym(exact->eval(x.v.data(), 3).hess3()));
      }
      // A layer thinner than the lattice spacing can leave every sample on its plateaus, where
      // |H| is exponentially small (the talk's f crosses the cube's corners, where H = 0:
      // tetrahedra 0.5 long there kept errors of 0.8, 90% of the L2 error without gradation).
      // The layer is then across ∇f at the worst sample: a rank-one tensor c n nᵀ whose
      // predicted error max ½ Σ λ_i c (n·(x_i − x))² is the observed one.
      if (flagged) {
        const Vec3 g = exact->eval(worst_at.v.data(), 3).grad3();
        const double gn = norm(g);
        const Vec3 n = gn > 0 ? (1.0 / gn) * g : Vec3{{1.0, 0.0, 0.0}};
        double explained = 0, along = 0;
        for (std::size_t q = 0; q < bary.size(); q += 4) {
          const double* l = &bary[q];
          const Vec3 x = l[0] * p[0] + l[1] * p[1] + l[2] * p[2] + l[3] * p[3];
          double e_tk = 0, e_n = 0;
          for (int i = 0; i < 4; ++i) {
            const Vec3 dx = p[i] - x;
            e_tk += 0.5 * l[i] * quad_form(tk, dx);
            e_n += 0.5 * l[i] * dot(n, dx) * dot(n, dx);
          }
          explained = std::max(explained, e_tk);
          along = std::max(along, e_n);
        }
        if (explained < 0.5 * observed && along > 0) {
          Sym3 layer;
          for (int a = 0; a < 3; ++a)
            for (int b = a; b < 3; ++b) layer(a, b) = observed / along * n[a] * n[b];
          tk = psd_union(tk, layer);
        }
      }
    } else if (spread > 0) {
      tk = Sym3::identity(observed / spread);
    }
    for (int i = 0; i < 4; ++i) {
      double* at = &fh.hessians[6 * static_cast<std::size_t>(v[i])];
      psd_union(Sym3::load(at), tk).store(at);
    }
  }
  return fh;
}

std::vector<double> vertex_hessians(const Mesh& mesh, const std::vector<double>& u, const Expression* exact,
                                    const FunctionHessianOptions& o, Index* n_fallback) {
  if (o.source == HessianSource::kRecovered) {
    RecoveredDerivatives r = recover_derivatives(mesh, u, o.recovery);
    *n_fallback = r.n_fallback;
    return std::move(r.hessian);
  }
  ANISO_CHECK(exact != nullptr, "the exact Hessian source needs the expression");
  std::vector<double> h(3 * static_cast<std::size_t>(mesh.n_vertices()));
  for (Index v = 0; v < mesh.n_vertices(); ++v) {
    const Dual2 d = exact->eval(mesh.point(v), 2);
    d.hess2().store(&h[3 * static_cast<std::size_t>(v)]);
  }
  return h;
}

/// The under-resolution check of one element (see the header); returns true and H_K (PSD) when
/// the element is flagged.
bool check_element(const Mesh& mesh, Index t, const FunctionHessian& fh, const std::vector<double>& signed_h,
                   const PlanarFunction& f, const Expression* exact, const FunctionHessianOptions& o,
                   const std::vector<double>& bary, double roundoff, std::vector<double>& errors, Sym2& tensor) {
  const Index* v = &mesh.triangles[3 * static_cast<std::size_t>(t)];
  const double* p[3] = {mesh.point(v[0]), mesh.point(v[1]), mesh.point(v[2])};
  Sym2 mean;
  for (int i = 0; i < 3; ++i) mean = mean + (1.0 / 3.0) * Sym2::load(&signed_h[3 * static_cast<std::size_t>(v[i])]);
  double observed = 0, predicted = 0;
  errors.resize(bary.size() / 3);
  for (std::size_t q = 0; q < errors.size(); ++q) {
    const double* l = &bary[3 * q];
    const double x[2] = {l[0] * p[0][0] + l[1] * p[1][0] + l[2] * p[2][0],
                         l[0] * p[0][1] + l[1] * p[1][1] + l[2] * p[2][1]};
    const double fx = f.value(x);
    if (!std::isfinite(fx))
      throw InputError("function " + f.description + " is not finite at a sample point of triangle " +
                       std::to_string(t + 1));
    const double* u = fh.vertex_values.data();
    errors[q] = fx - (l[0] * u[v[0]] + l[1] * u[v[1]] + l[2] * u[v[2]]);
    double c[3];
    error_coefficients(p, l, c);
    observed = std::max(observed, std::fabs(errors[q]));
    predicted = std::max(predicted, std::fabs(c[0] * mean.m[0] + c[1] * mean.m[1] + c[2] * mean.m[2]));
  }
  // Errors at the round-off level of the values are no feature (a linear f must stay at H = 0).
  if (!(observed > o.flag_ratio * predicted) || !(observed > roundoff)) return false;
  if (o.source == HessianSource::kExact) {
    tensor = Sym2{};
    for (std::size_t q = 0; q < errors.size(); ++q) {
      const double* l = &bary[3 * q];
      const double x[2] = {l[0] * p[0][0] + l[1] * p[1][0] + l[2] * p[2][0],
                           l[0] * p[0][1] + l[1] * p[1][1] + l[2] * p[2][1]};
      tensor = psd_union<2>(tensor, abs_sym(exact->eval(x, 2).hess2()));
    }
  } else {
    tensor = abs_sym(fit_element_hessian(p[0], p[1], p[2], bary, errors));
  }
  return true;
}

}  // namespace

void clear_roundoff_curvature(const Mesh& mesh, const std::vector<double>& values, std::vector<double>& hessians) {
  const int d = mesh.dim == 3 && mesh.n_tetrahedra() > 0 ? 3 : 2;
  ANISO_CHECK(values.size() == static_cast<std::size_t>(mesh.n_vertices()) &&
                  hessians.size() == values.size() * sym_size(d),
              "one value and one Hessian per vertex");
  if (d == 2)
    clear_roundoff<2>(mesh, values, hessians);
  else
    clear_roundoff<3>(mesh, values, hessians);
}

Sym2 fit_element_hessian(const double* p0, const double* p1, const double* p2, const std::vector<double>& bary,
                         const std::vector<double>& errors) {
  ANISO_CHECK(bary.size() == 3 * errors.size(), "one error per lattice point");
  // Fit in the reference triangle ξ ∈ {(0,0), (1,0), (0,1)}: the errors at barycentric points do
  // not depend on the frame, and there the 3x3 normal equations are well conditioned whatever
  // the element's size and stretching. Then H = J⁻ᵀ Ĥ J⁻¹, J = [p1 − p0, p2 − p0].
  static const double r0[2] = {0, 0}, r1[2] = {1, 0}, r2[2] = {0, 1};
  const double* ref[3] = {r0, r1, r2};
  Sym3 ata;
  double atb[3] = {0, 0, 0};
  for (std::size_t q = 0; q < errors.size(); ++q) {
    double c[3];
    error_coefficients(ref, &bary[3 * q], c);
    for (int r = 0; r < 3; ++r) {
      atb[r] += c[r] * errors[q];
      for (int k = 0; k <= r; ++k) ata(r, k) += c[r] * c[k];
    }
  }
  if (!(spd_det(ata) > 0)) return Sym2{};
  const Sym3 inv = sym_inverse(ata);
  Sym2 href;
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) href.m[r] += inv(r, k) * atb[k];
  const double j00 = p1[0] - p0[0], j01 = p2[0] - p0[0], j10 = p1[1] - p0[1], j11 = p2[1] - p0[1];
  const double det = j00 * j11 - j01 * j10;
  if (!(std::fabs(det) > 0)) return Sym2{};
  // Rows of J⁻¹: ∇ξ1 and ∇ξ2 as functions of x; H_ab = Σ_ij Ĥ_ij (J⁻¹)_ia (J⁻¹)_jb.
  const double g[2][2] = {{j11 / det, -j01 / det}, {-j10 / det, j00 / det}};
  Sym2 h;
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b <= a; ++b) {
      double s = 0;
      for (int i = 0; i < 2; ++i)
        for (int k = 0; k < 2; ++k) s += href(i, k) * g[i][a] * g[k][b];
      h(a, b) = s;
    }
  return h;
}

FunctionHessian function_hessians(const Mesh& mesh, const PlanarFunction& f, const Expression* exact,
                                  const FunctionHessianOptions& o) {
  if (o.sample_order < 2 || !(o.flag_ratio > 1))
    throw InputError("function Hessians: the sample order must be >= 2 and the flag ratio > 1");
  if (mesh.dim == 3 && mesh.n_tetrahedra() > 0) return function_hessians_3d(mesh, f, exact, o);
  if (mesh.dim != 2 || mesh.n_triangles() == 0 || mesh.n_tetrahedra() > 0)
    throw InputError("function Hessians: needs a planar triangle mesh or a tetrahedral mesh");
  FunctionHessian fh;
  fh.vertex_values = sample_at_vertices(mesh, f);
  std::vector<double> signed_h = vertex_hessians(mesh, fh.vertex_values, exact, o, &fh.n_recovery_fallback);
  if (o.source == HessianSource::kRecovered) clear_roundoff_curvature(mesh, fh.vertex_values, signed_h);
  double u_max = 0;
  for (double x : fh.vertex_values) u_max = std::max(u_max, std::fabs(x));
  const double roundoff = kRoundoffUnits * std::numeric_limits<double>::epsilon() * u_max;
  fh.hessians.resize(signed_h.size());
  for (std::size_t k = 0; k < signed_h.size(); k += 3) abs_sym(Sym2::load(&signed_h[k])).store(&fh.hessians[k]);
  if (!o.check_elements) return fh;
  const std::vector<double> bary = barycentric_lattice(o.sample_order, true);
  std::vector<double> errors;
  for (Index t = 0; t < mesh.n_triangles(); ++t) {
    Sym2 tk;
    if (!check_element(mesh, t, fh, signed_h, f, exact, o, bary, roundoff, errors, tk)) continue;
    ++fh.n_flagged;
    for (int i = 0; i < 3; ++i) {
      double* at = &fh.hessians[3 * static_cast<std::size_t>(mesh.triangles[3 * static_cast<std::size_t>(t) + i])];
      psd_union<2>(Sym2::load(at), tk).store(at);
    }
  }
  return fh;
}

}  // namespace aniso
