#include "metric/analytic_metric.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include "core/error.hpp"
#include "metric/eigen.hpp"
#include "metric/ellipse.hpp"

namespace aniso {

template <int D>
bool axes_from_directions(const Vec<D>& d0, const Vec<D>& d1, std::array<Vec<D>, D>* axes) {
  for (int i = 0; i < D; ++i)
    if (!std::isfinite(d0[i]) || !std::isfinite(d1[i])) return false;
  const double n0 = norm(d0);
  if (!(n0 > 0)) return false;
  std::array<Vec<D>, D> u;
  u[0] = (1.0 / n0) * d0;
  if constexpr (D == 2) {
    u[1] = Vec2{{-u[0][1], u[0][0]}};
  } else {
    const Vec3 normal = d1 - dot(d1, u[0]) * u[0];
    const double n1 = norm(normal);
    if (!(n1 > 1e-12 * norm(d1))) return false;
    u[1] = (1.0 / n1) * normal;
    u[2] = cross(u[0], u[1]);
  }
  *axes = u;
  return true;
}

template <int D>
std::array<Vec<D>, D> axes_from_angle(double theta) {
  const double c = std::cos(theta), s = std::sin(theta);
  std::array<Vec<D>, D> u{};
  u[0][0] = c, u[0][1] = s;
  u[1][0] = -s, u[1][1] = c;
  if constexpr (D == 3) u[2][2] = 1.0;
  return u;
}

template bool axes_from_directions<2>(const Vec2&, const Vec2&, std::array<Vec2, 2>*);
template bool axes_from_directions<3>(const Vec3&, const Vec3&, std::array<Vec3, 3>*);
template std::array<Vec2, 2> axes_from_angle<2>(double);
template std::array<Vec3, 3> axes_from_angle<3>(double);

namespace {

std::string num(double x) {
  if (std::isnan(x)) return "nan";  // not "-nan": a NaN's sign means nothing
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

/// "vertex 17 (0.25, 0.5)": the 1-based vertex and its coordinates, for messages.
std::string vertex_name(const Mesh& mesh, Index v) {
  std::string s = "vertex " + std::to_string(v + 1) + " (";
  for (int i = 0; i < mesh.dim; ++i) s += (i ? ", " : "") + num(mesh.point(v)[i]);
  return s + ")";
}

/// The names of the components in messages: H1.., m11.., the direction's entries.
std::string size_name(int k) { return "H" + std::to_string(k + 1); }
std::string tensor_name(int dim, int k) {
  static const char* const names2[] = {"m11", "m12", "m22"};
  static const char* const names3[] = {"m11", "m12", "m22", "m13", "m23", "m33"};
  return dim == 2 ? names2[k] : names3[k];
}
std::string direction_name(int dim, int k) {
  const char* axis[] = {"x", "y", "z"};
  return "U" + std::to_string(k / dim + 1) + axis[k % dim];
}

void check_spec(int dim, const AnalyticMetric& s) {
  const int n = sym_size(dim);
  const std::string planar = dim == 2 ? "a planar mesh" : "a volume mesh";
  if (s.sizes.empty() == s.tensor.empty())
    throw InputError("aniso metric", 0, "give the metric as --sizes or as --tensor (one of them)");
  if (!s.tensor.empty()) {
    if (static_cast<int>(s.tensor.size()) != n)
      throw InputError("--tensor", 0, planar + " takes " + std::to_string(n) + " components (" +
                                          (dim == 2 ? "m11 m12 m22" : "m11 m12 m22 m13 m23 m33") + "), got " +
                                          std::to_string(s.tensor.size()));
    if (!s.angle.empty() || !s.directions.empty())
      throw InputError("--tensor", 0, "a tensor has its own axes: --angle and --axes go with --sizes");
  }
  if (!s.sizes.empty() && static_cast<int>(s.sizes.size()) != dim)
    throw InputError("--sizes", 0, planar + " takes " + std::to_string(dim) + " sizes, got " + std::to_string(s.sizes.size()));
  if (s.angle.size() > 1) throw InputError("--angle", 0, "takes one expression");
  const std::size_t want_dirs = dim == 2 ? 2 : 6;
  if (!s.directions.empty() && s.directions.size() != want_dirs)
    throw InputError("--axes", 0, planar + " takes " + std::to_string(want_dirs) +
                                      (dim == 2 ? " components (U1x U1y)" : " components (U1x U1y U1z U2x U2y U2z)") +
                                      ", got " + std::to_string(s.directions.size()));
  if (!s.angle.empty() && !s.directions.empty())
    throw InputError("--angle", 0, "give the axes by --angle or by --axes, not both");
  if (dim == 2) {
    auto planar_only = [](const std::vector<Expression>& es, const char* option) {
      for (const Expression& e : es)
        if (e.depends_on(2)) throw InputError(option, 0, "'" + e.text() + "' reads z, but the mesh is planar");
    };
    planar_only(s.sizes, "--sizes");
    planar_only(s.angle, "--angle");
    planar_only(s.directions, "--axes");
    planar_only(s.tensor, "--tensor");
  }
}

/// Value of expression `e` at vertex v, finite, or InputError "OPTION: NAME 'text' is nan at vertex ...".
double finite_value(const Mesh& mesh, Index v, const Expression& e, const char* option, const std::string& name) {
  const double x = e.value(mesh.point(v), mesh.dim);
  if (!std::isfinite(x))
    throw InputError(option, 0, name + " '" + e.text() + "' is " + num(x) + " at " + vertex_name(mesh, v) + ": not finite");
  return x;
}

template <int D>
Sym<D> sizes_metric(const Mesh& mesh, Index v, const AnalyticMetric& s) {
  MetricAxes<D> a;
  for (int k = 0; k < D; ++k) {
    const double h = finite_value(mesh, v, s.sizes[k], "--sizes", size_name(k));
    if (!(h > 0))
      throw InputError("--sizes", 0, size_name(k) + " '" + s.sizes[k].text() + "' is " + num(h) + " at " +
                                         vertex_name(mesh, v) + ": a size must be > 0");
    a.sizes[k] = h;
  }
  for (int i = 0; i < D; ++i) a.axes[i][i] = 1.0;
  if (!s.angle.empty()) {
    a.axes = axes_from_angle<D>(finite_value(mesh, v, s.angle[0], "--angle", "the angle"));
  } else if (!s.directions.empty()) {
    Vec<D> d[2];
    for (std::size_t k = 0; k < s.directions.size(); ++k)
      d[k / D][static_cast<int>(k % D)] = finite_value(mesh, v, s.directions[k], "--axes", direction_name(D, static_cast<int>(k)));
    if (!axes_from_directions<D>(d[0], d[1], &a.axes))
      throw InputError("--axes", 0, std::string(D == 2 ? "U1 is zero" : "U1 is zero or U2 is parallel to it") + " at " +
                                        vertex_name(mesh, v));
  }
  return metric_from_axes(a);
}

template <int D>
Sym<D> tensor_metric(const Mesh& mesh, Index v, const AnalyticMetric& s) {
  Sym<D> m;
  for (int k = 0; k < Sym<D>::N; ++k) m.m[k] = finite_value(mesh, v, s.tensor[k], "--tensor", tensor_name(D, k));
  const SymEigen<D> e = sym_eigen(m);
  if (!(e.values[0] > 0)) {
    std::string values;
    for (int k = 0; k < D; ++k) values += (k ? ", " : "") + num(e.values[k]);
    throw InputError("--tensor", 0, "the tensor at " + vertex_name(mesh, v) + " is not positive definite (eigenvalues " +
                                        values + ")");
  }
  return m;
}

template <int D>
std::vector<double> field(const Mesh& mesh, const AnalyticMetric& s) {
  constexpr int n = Sym<D>::N;
  std::vector<double> out(static_cast<std::size_t>(mesh.n_vertices()) * n);
  for (Index v = 0; v < mesh.n_vertices(); ++v) {
    const Sym<D> m = s.tensor.empty() ? sizes_metric<D>(mesh, v, s) : tensor_metric<D>(mesh, v, s);
    m.store(&out[static_cast<std::size_t>(v) * n]);
  }
  return out;
}

}  // namespace

std::vector<double> analytic_metric_field(const Mesh& mesh, const AnalyticMetric& spec) {
  if (mesh.dim != 2 && mesh.dim != 3)
    throw InputError("aniso metric", 0, "an analytic metric needs a planar or a volume mesh (got dimension " +
                                            std::to_string(mesh.dim) + ")");
  check_spec(mesh.dim, spec);
  return mesh.dim == 2 ? field<2>(mesh, spec) : field<3>(mesh, spec);
}

}  // namespace aniso
