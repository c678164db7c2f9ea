#include "fem/norms.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "core/error.hpp"
#include "fem/element.hpp"
#include "fem/mesh_view.hpp"
#include "fem/quadrature.hpp"
#include "fem/transfer.hpp"
#include "mesh/locate_3d.hpp"

namespace aniso {
namespace {

using fem_detail::MeshView;

constexpr const char* kWho = "P1 error";

QuadratureRule error_rule(int dim, const ErrorOptions& o) {
  if (o.subdivisions < 1)
    throw InputError(std::string(kWho) + ": subdivisions = " + std::to_string(o.subdivisions) + " must be >= 1");
  if (dim == 3 && o.subdivisions > 1)
    throw InputError(std::string(kWho) + ": subdivisions are for triangle meshes only");
  const QuadratureRule base = simplex_rule(dim, o.degree);
  return dim == 2 ? subdivided_triangle_rule(base, o.subdivisions) : base;
}

void check_values(const Mesh& mesh, const std::vector<double>& u, const char* what) {
  if (u.size() != static_cast<size_t>(mesh.n_vertices()))
    throw InputError(std::string(kWho) + ": " + std::to_string(u.size()) + " values of " + what + " for " +
                     std::to_string(mesh.n_vertices()) + " vertices");
}

/// Σ_K Σ_q of the squared value and gradient errors. `reference(x, cell, value, grad)` fills the
/// reference value and (when with_gradient) its gradient at the point x of cell `cell`.
template <int D, class Reference>
ErrorNorms integrate_errors(const MeshView<D>& m, const std::vector<double>& uh, const QuadratureRule& rule,
                            bool with_gradient, Reference&& reference) {
  ErrorNorms r;
  for (Index c = 0; c < m.n_cells; ++c) {
    P1Element<D> e;
    if (!make_p1_element<D>(m.xyz, m.cell(c), e)) continue;  // zero measure: nothing to integrate
    double u[D + 1];
    Vec<D> grad_h;
    for (int i = 0; i <= D; ++i) {
      u[i] = uh[m.cell(c)[i]];
      grad_h = grad_h + u[i] * e.grad[i];
    }
    r.measure += e.measure;
    for (int q = 0; q < rule.size(); ++q) {
      const double* phi = rule.point(q);
      const Vec<D> x = e.map(phi);
      double value = 0;
      Vec<D> grad;
      reference(x.v.data(), c, value, grad.v.data());
      double uq = 0;
      for (int i = 0; i <= D; ++i) uq += phi[i] * u[i];
      const double w = e.measure * rule.weight[q];
      const double d = uq - value;
      r.l2_squared += w * d * d;
      r.max_point_error = std::max(r.max_point_error, std::abs(d));
      if (with_gradient) {
        const Vec<D> g = grad_h - grad;
        r.h1_semi_squared += w * dot(g, g);
      }
    }
  }
  r.l2 = std::sqrt(r.l2_squared);
  if (!with_gradient) r.h1_semi_squared = std::numeric_limits<double>::quiet_NaN();
  r.h1_semi = std::sqrt(r.h1_semi_squared);
  return r;
}

template <int D, class Reference>
ErrorNorms analytic_errors(const Mesh& mesh, const std::vector<double>& uh, bool with_gradient,
                           const ErrorOptions& o, Reference&& reference) {
  const MeshView<D> m = fem_detail::checked_view<D>(mesh, kWho);
  check_values(mesh, uh, "u_h");
  return integrate_errors<D>(m, uh, error_rule(D, o), with_gradient, reference);
}

}  // namespace

ErrorNorms p1_error(const Mesh& mesh, const std::vector<double>& uh, const PointFunction& exact,
                    const PointGradient& gradient, const ErrorOptions& options) {
  if (!exact) throw InputError(std::string(kWho) + ": empty reference function");
  const bool with_gradient = static_cast<bool>(gradient);
  auto reference = [&](const double* x, Index, double& value, double* grad) {
    value = exact(x);
    if (with_gradient) gradient(x, grad);
  };
  return fem_detail::fem_dimension(mesh, kWho) == 2
             ? analytic_errors<2>(mesh, uh, with_gradient, options, reference)
             : analytic_errors<3>(mesh, uh, with_gradient, options, reference);
}

ErrorNorms p1_error(const Mesh& mesh, const std::vector<double>& uh, const Expression& exact,
                    const ErrorOptions& options) {
  const int d = fem_detail::fem_dimension(mesh, kWho);
  // One eval() gives the value and the exact gradient together.
  auto reference = [&](const double* x, Index, double& value, double* grad) {
    const Dual2 v = exact.eval(x, d);
    value = v.value;
    for (int a = 0; a < d; ++a) grad[a] = v.gradient[a];
  };
  return d == 2 ? analytic_errors<2>(mesh, uh, true, options, reference)
                : analytic_errors<3>(mesh, uh, true, options, reference);
}

namespace {

/// The P1 reference on tetrahedra: each quadrature point located by the 3D walk.
ErrorNorms p1_error_vs_p1_tets(const Mesh& mesh, const std::vector<double>& uh, const Mesh& reference_mesh,
                               const std::vector<double>& reference, const ErrorOptions& options) {
  const MeshView<3> m = fem_detail::checked_view<3>(mesh, kWho);
  if (fem_detail::fem_dimension(reference_mesh, kWho) != 3)
    throw InputError(std::string(kWho) + ": the reference of a tetrahedral mesh must be a tetrahedral mesh");
  const std::vector<Index> tets = positively_oriented_tetrahedra(reference_mesh, kWho);
  const TetLocator locator(reference_mesh.xyz, tets);
  const QuadratureRule rule = error_rule(3, options);
  Index hint = kNone;
  return integrate_errors<3>(m, uh, rule, true, [&](const double* x, Index, double& value, double* grad) {
    const TetLocation loc = locator.locate(x, hint);
    hint = loc.tet;
    const Index* t = &tets[4 * static_cast<size_t>(loc.tet)];
    value = 0;
    for (int i = 0; i < 4; ++i) value += loc.bary[i] * reference[t[i]];
    P1Element<3> e;
    grad[0] = grad[1] = grad[2] = 0;
    if (make_p1_element<3>(reference_mesh.xyz.data(), t, e))
      for (int i = 0; i < 4; ++i)
        for (int a = 0; a < 3; ++a) grad[a] += reference[t[i]] * e.grad[i][a];
  });
}

}  // namespace

ErrorNorms p1_error_vs_p1(const Mesh& mesh, const std::vector<double>& uh, const Mesh& reference_mesh,
                          const std::vector<double>& reference, const ErrorOptions& options) {
  const int d = fem_detail::fem_dimension(mesh, kWho);
  check_values(mesh, uh, "u_h");
  check_values(reference_mesh, reference, "the reference");
  if (d == 3) return p1_error_vs_p1_tets(mesh, uh, reference_mesh, reference, options);
  if (fem_detail::fem_dimension(reference_mesh, kWho) != 2)
    throw InputError(std::string(kWho) + ": the reference of a planar mesh must be a planar triangle mesh");
  const MeshView<2> m = fem_detail::checked_view<2>(mesh, kWho);
  const P1Interpolator interp(reference_mesh);
  const QuadratureRule rule = error_rule(2, options);
  Index hint = kNone;
  // Gradients of the reference triangles are computed when a point first lands in them.
  return integrate_errors<2>(m, uh, rule, true, [&](const double* x, Index, double& value, double* grad) {
    const Location loc = interp.locate(x, hint);
    hint = loc.triangle;
    const Index* t = &reference_mesh.triangles[3 * static_cast<size_t>(loc.triangle)];
    value = 0;
    for (int i = 0; i < 3; ++i) value += loc.bary[i] * reference[t[i]];
    P1Element<2> e;
    grad[0] = grad[1] = 0;
    if (make_p1_element<2>(reference_mesh.xyz.data(), t, e))
      for (int i = 0; i < 3; ++i)
        for (int a = 0; a < 2; ++a) grad[a] += reference[t[i]] * e.grad[i][a];
  });
}

std::vector<double> triangle_stretching(const Mesh& mesh) {
  const int d = mesh.dim;
  if (d != 2 && d != 3) throw InputError("stretching: mesh dimension " + std::to_string(d) + " (2 or 3 expected)");
  if (mesh.xyz.size() != static_cast<size_t>(mesh.n_vertices()) * d ||
      mesh.triangles.size() != static_cast<size_t>(mesh.n_triangles()) * 3)
    throw InputError("stretching: inconsistent mesh array sizes");
  std::vector<double> s(mesh.n_triangles());
  for (Index t = 0; t < mesh.n_triangles(); ++t) {
    const Index* v = &mesh.triangles[3 * static_cast<size_t>(t)];
    Vec3 x[3];
    for (int i = 0; i < 3; ++i) {
      if (v[i] < 0 || v[i] >= mesh.n_vertices())
        throw InputError("stretching: triangle " + std::to_string(t + 1) + " has a vertex index out of range");
      for (int a = 0; a < d; ++a) x[i][a] = mesh.point(v[i])[a];
    }
    double longest2 = 0;
    for (int i = 0; i < 3; ++i) {
      const Vec3 e = x[(i + 1) % 3] - x[i];
      longest2 = std::max(longest2, dot(e, e));
    }
    const double area = 0.5 * norm(cross(x[1] - x[0], x[2] - x[0]));
    s[t] = area > 0 ? longest2 / (2.0 * area) : std::numeric_limits<double>::infinity();
  }
  return s;
}

StretchingStats stretching_stats(const Mesh& mesh) {
  const std::vector<double> s = triangle_stretching(mesh);
  StretchingStats r;
  r.n_triangles = static_cast<Index>(s.size());
  double sum = 0;
  for (Index t = 0; t < r.n_triangles; ++t) {
    sum += s[t];
    if (r.worst == kNone || s[t] > r.max) {
      r.max = s[t];
      r.worst = t;
    }
  }
  r.mean = r.n_triangles > 0 ? sum / r.n_triangles : 0.0;
  return r;
}

}  // namespace aniso
