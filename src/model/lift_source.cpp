#include "model/lift_source.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.hpp"
#include "metric/recovery.hpp"

namespace aniso {

namespace {
bool finite(const Dual2& d) {
  if (!std::isfinite(d.value)) return false;
  for (int k = 0; k < 2; ++k)
    if (!std::isfinite(d.gradient[k])) return false;
  for (int k = 0; k < 3; ++k)
    if (!std::isfinite(d.hessian[k])) return false;
  return true;
}
}  // namespace

LiftSample ExpressionLift::eval(const Vec2& p, Index) const {
  const double xy[2] = {p[0], p[1]};
  Dual2 d = expr_.eval(xy, 2);
  if (!finite(d)) {
    // An isolated singular point of the derivatives (sqrt(x² + y²) at the origin): take them a
    // hair away, where they are finite; a function that is not finite there is an input error.
    const double h = 1e-9 * (1.0 + std::fabs(p[0]) + std::fabs(p[1]));
    const double q[2] = {p[0] + h, p[1] + 0.5 * h};
    const Dual2 e = expr_.eval(q, 2);
    if (!finite(e) || !std::isfinite(d.value))
      throw InputError("--function", 0,
                       "'" + expr_.text() + "' or its derivatives are not finite at (" + std::to_string(p[0]) +
                           ", " + std::to_string(p[1]) + ")");
    const double value = d.value;
    d = e;
    d.value = value;
  }
  return {d.value, d.grad2(), d.hess2(), kNone};
}

LiftSampleT<3> ExpressionLift3::eval(const Vec3& p, Index) const {
  Dual2 d = expr_.eval(p.v.data(), 3);
  bool ok = std::isfinite(d.value);
  for (double g : d.gradient) ok = ok && std::isfinite(g);
  for (double h : d.hessian) ok = ok && std::isfinite(h);
  if (!ok) {
    // as in the plane: an isolated singular point of the derivatives is stepped around
    const double h = 1e-9 * (1.0 + std::fabs(p[0]) + std::fabs(p[1]) + std::fabs(p[2]));
    const double q[3] = {p[0] + h, p[1] + 0.5 * h, p[2] + 0.25 * h};
    const Dual2 e = expr_.eval(q, 3);
    bool fine = std::isfinite(e.value) && std::isfinite(d.value);
    for (double g : e.gradient) fine = fine && std::isfinite(g);
    for (double x : e.hessian) fine = fine && std::isfinite(x);
    if (!fine)
      throw InputError("--function", 0, "'" + expr_.text() + "' or its derivatives are not finite at (" + std::to_string(p[0]) +
                                            ", " + std::to_string(p[1]) + ", " + std::to_string(p[2]) + ")");
    const double value = d.value;
    d = e;
    d.value = value;
  }
  return {d.value, d.grad3(), d.hess3(), kNone};
}

FieldLift::FieldLift(const Mesh& mesh, std::vector<double> values, std::vector<double> gradient,
                     std::vector<double> hessian)
    : xyz_(mesh.xyz),
      tri_(mesh.triangles),
      f_(std::move(values)),
      g_(std::move(gradient)),
      h_(std::move(hessian)),
      locator_(xyz_, tri_) {
  const size_t n = static_cast<size_t>(mesh.n_vertices());
  ANISO_CHECK(mesh.dim == 2 && f_.size() == n && g_.size() == 2 * n && h_.size() == 3 * n,
              "FieldLift: one value, gradient and Hessian per vertex of a planar mesh");
  shortest_edge_.resize(mesh.n_triangles());
  for (Index t = 0; t < mesh.n_triangles(); ++t) {
    double shortest = 1e300;
    for (int k = 0; k < 3; ++k) {
      const double* a = mesh.point(tri_[3 * t + k]);
      const double* b = mesh.point(tri_[3 * t + (k + 1) % 3]);
      shortest = std::min(shortest, std::hypot(b[0] - a[0], b[1] - a[1]));
    }
    shortest_edge_[t] = shortest;
  }
}

void FieldLift::linear_cell(Index cell, LiftedCorner* corners) const {
  for (int k = 0; k < 3; ++k) {
    const size_t v = static_cast<size_t>(tri_[3 * static_cast<size_t>(cell) + k]);
    corners[k].x = Vec2{{xyz_[2 * v], xyz_[2 * v + 1]}};
    corners[k].f = f_[v];
    corners[k].g = Vec2{{g_[2 * v], g_[2 * v + 1]}};
  }
}

LiftSample FieldLift::eval(const Vec2& p, Index hint) const {
  const Location loc = locator_.locate(p.v.data(), hint);
  ANISO_CHECK(loc.triangle != kNone, "point location failed on the field's mesh");
  LiftSample s;
  s.hint = loc.triangle;
  for (int k = 0; k < 3; ++k) {
    const size_t v = static_cast<size_t>(tri_[3 * loc.triangle + k]);
    const double w = loc.bary[k];
    s.f += w * f_[v];
    s.grad = s.grad + w * Vec2{{g_[2 * v], g_[2 * v + 1]}};
    for (int c = 0; c < 3; ++c) s.hess.m[c] += w * h_[3 * v + c];
  }
  return s;
}

FieldLift::FieldLift(const Mesh& mesh, const std::vector<double>& values)
    : FieldLift(mesh, values, recover_derivatives(mesh, values)) {}

FieldLift::FieldLift(const Mesh& mesh, const std::vector<double>& values, RecoveredDerivatives d)
    : FieldLift(mesh, values, std::move(d.gradient), std::move(d.hessian)) {}

FieldLift3::FieldLift3(const Mesh& mesh, const std::vector<double>& values)
    : FieldLift3(mesh, values, {}, {}) {}

FieldLift3::FieldLift3(const Mesh& mesh, std::vector<double> values, std::vector<double> gradient,
                       std::vector<double> hessian)
    : xyz_(mesh.xyz), tet_(mesh.tetrahedra), f_(std::move(values)), g_(std::move(gradient)), h_(std::move(hessian)),
      locator_(xyz_, tet_) {
  const size_t n = static_cast<size_t>(mesh.n_vertices());
  ANISO_CHECK(mesh.dim == 3 && mesh.n_tetrahedra() > 0 && f_.size() == n,
              "FieldLift3: one value per vertex of a tetrahedral mesh");
  if (g_.empty() && h_.empty()) {
    RecoveredDerivatives d = recover_derivatives(mesh, f_);
    g_ = std::move(d.gradient);
    h_ = std::move(d.hessian);
  }
  ANISO_CHECK(g_.size() == 3 * n && h_.size() == 6 * n, "FieldLift3: 3 gradient and 6 Hessian values per vertex");
  shortest_edge_.resize(mesh.n_tetrahedra());
  for (Index t = 0; t < mesh.n_tetrahedra(); ++t) {
    double shortest = 1e300;
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) {
        const Vec3 a = Vec3::load(mesh.point(tet_[4 * t + i])), b = Vec3::load(mesh.point(tet_[4 * t + j]));
        shortest = std::min(shortest, norm(b - a));
      }
    shortest_edge_[t] = shortest;
  }
}

LiftSampleT<3> FieldLift3::eval(const Vec3& p, Index hint) const {
  const TetLocation loc = locator_.locate(p.v.data(), hint);
  ANISO_CHECK(loc.tet != kNone, "point location failed on the field's mesh");
  LiftSampleT<3> s;
  s.hint = loc.tet;
  for (int k = 0; k < 4; ++k) {
    const size_t v = static_cast<size_t>(tet_[4 * static_cast<size_t>(loc.tet) + k]);
    const double w = loc.bary[k];
    s.f += w * f_[v];
    s.grad = s.grad + w * Vec3{{g_[3 * v], g_[3 * v + 1], g_[3 * v + 2]}};
    for (int c = 0; c < 6; ++c) s.hess.m[c] += w * h_[6 * v + c];
  }
  return s;
}

}  // namespace aniso
