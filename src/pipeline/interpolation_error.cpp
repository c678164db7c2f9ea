#include "pipeline/interpolation_error.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "core/error.hpp"
#include "fem/norms.hpp"

namespace aniso {

PlanarFunction PlanarFunction::from_expression(const Expression& e, int dim) {
  PlanarFunction f;
  f.value = [e, dim](const double* x) { return e.value(x, dim); };
  f.gradient = [e, dim](const double* x, double* g) {
    const Dual2 d = e.eval(x, dim);
    for (int k = 0; k < dim; ++k) g[k] = d.gradient[k];
  };
  f.description = "'" + e.text() + "'";
  return f;
}

namespace {

/// The simplex dimension of the mesh: 2 (planar triangles) or 3 (tetrahedra).
int simplex_dim(const Mesh& mesh) {
  if (mesh.dim == 2 && mesh.n_triangles() > 0 && mesh.n_tetrahedra() == 0) return 2;
  if (mesh.dim == 3 && mesh.n_tetrahedra() > 0) return 3;
  throw InputError("interpolation error: needs a planar triangle mesh or a tetrahedral mesh");
}

[[noreturn]] void not_finite(const PlanarFunction& f, const double* x, int dim, const char* where) {
  char buf[200];
  if (dim == 3) std::snprintf(buf, sizeof buf, " is not finite at %s (%.17g, %.17g, %.17g)", where, x[0], x[1], x[2]);
  else std::snprintf(buf, sizeof buf, " is not finite at %s (%.17g, %.17g)", where, x[0], x[1]);
  throw InputError("function " + f.description + buf);
}

/// max |f − Πf| over the lattice points `bary` (stride d + 1) of element t (a triangle or a
/// tetrahedron); writes the argmax (d coordinates).
double element_lattice_max(const Mesh& mesh, int d, Index t, const std::vector<double>& u, const PlanarFunction& f,
                           const std::vector<double>& bary, double* where) {
  const Index* v = d == 2 ? &mesh.triangles[3 * static_cast<std::size_t>(t)] : &mesh.tetrahedra[4 * static_cast<std::size_t>(t)];
  const double* p[4];
  for (int i = 0; i <= d; ++i) p[i] = mesh.point(v[i]);
  double worst = -1;
  if (where)
    for (int k = 0; k < d; ++k) {
      where[k] = 0;
      for (int i = 0; i <= d; ++i) where[k] += p[i][k] / (d + 1);
    }
  for (std::size_t q = 0; q < bary.size(); q += d + 1) {
    const double* l = &bary[q];
    double x[3] = {0, 0, 0}, pi = 0;
    for (int i = 0; i <= d; ++i) {
      for (int k = 0; k < d; ++k) x[k] += l[i] * p[i][k];
      pi += l[i] * u[v[i]];
    }
    const double fx = f.value(x);
    if (!std::isfinite(fx)) not_finite(f, x, d, "the sample point");
    const double e = std::fabs(fx - pi);
    if (e > worst) {
      worst = e;
      if (where) std::copy(x, x + d, where);
    }
  }
  return std::max(worst, 0.0);
}

/// The lattice of order m on a simplex of dimension d (barycentric, stride d + 1), its vertices
/// dropped when asked.
std::vector<double> simplex_lattice(int d, int m, bool interior_and_edges_only) {
  if (d == 2) return barycentric_lattice(m, interior_and_edges_only);
  ANISO_CHECK(m >= 1, "lattice order must be >= 1");
  std::vector<double> b;
  for (int i = 0; i <= m; ++i)
    for (int j = 0; i + j <= m; ++j)
      for (int k = 0; i + j + k <= m; ++k) {
        const int l = m - i - j - k;
        if (interior_and_edges_only && (i == m || j == m || k == m || l == m)) continue;
        b.insert(b.end(), {double(i) / m, double(j) / m, double(k) / m, double(l) / m});
      }
  return b;
}

}  // namespace

std::vector<double> barycentric_lattice(int m, bool interior_and_edges_only) {
  ANISO_CHECK(m >= 1, "lattice order must be >= 1");
  std::vector<double> b;
  for (int i = 0; i <= m; ++i)
    for (int j = 0; i + j <= m; ++j) {
      const int k = m - i - j;
      if (interior_and_edges_only && (i == m || j == m || k == m)) continue;
      b.insert(b.end(), {double(i) / m, double(j) / m, double(k) / m});
    }
  return b;
}

std::vector<double> sample_at_vertices(const Mesh& mesh, const PlanarFunction& f) {
  std::vector<double> u(mesh.n_vertices());
  for (Index v = 0; v < mesh.n_vertices(); ++v) {
    u[v] = f.value(mesh.point(v));
    if (!std::isfinite(u[v])) not_finite(f, mesh.point(v), mesh.dim, ("vertex " + std::to_string(v + 1)).c_str());
  }
  return u;
}

std::vector<double> element_max_errors(const Mesh& mesh, const std::vector<double>& vertex_values,
                                       const PlanarFunction& f, int m) {
  const int d = simplex_dim(mesh);
  ANISO_CHECK(vertex_values.size() == static_cast<std::size_t>(mesh.n_vertices()), "one value per vertex");
  const std::vector<double> bary = simplex_lattice(d, m, true);
  std::vector<double> e(d == 2 ? mesh.n_triangles() : mesh.n_tetrahedra());
  for (Index t = 0; t < static_cast<Index>(e.size()); ++t) e[t] = element_lattice_max(mesh, d, t, vertex_values, f, bary, nullptr);
  return e;
}

InterpolationError interpolation_error(const Mesh& mesh, const PlanarFunction& f,
                                       const InterpolationErrorOptions& o) {
  const int d = simplex_dim(mesh);
  if (o.lattice_order < 1 || o.refine_order < 1 || o.refine_worst < 0)
    throw InputError("interpolation error: lattice orders must be >= 1 and refine_worst >= 0");
  if (!f.value) throw InputError("interpolation error: no function");
  InterpolationError r;
  const std::vector<double> u = sample_at_vertices(mesh, f);
  const std::vector<double> per_element = element_max_errors(mesh, u, f, d == 2 ? o.lattice_order : std::min(o.lattice_order, 6));
  // In 3D the orders are capped (6 and 16: 84 and 969 points per tetrahedron instead of 165 and
  // 20825): the cost grows as m³, the sup's estimate only as 1/m².
  const int coarse_order = d == 2 ? o.lattice_order : std::min(o.lattice_order, 6);
  const int fine_order = d == 2 ? o.refine_order : std::min(o.refine_order, 16);
  const std::vector<double> fine = simplex_lattice(d, fine_order, true);
  const std::vector<double> coarse = simplex_lattice(d, coarse_order, true);
  r.samples = static_cast<long>(per_element.size() * coarse.size() / (d + 1));

  // Re-sample the worst elements finely: the lattice max is within O(h²/m²) of each element's sup,
  // and the sup of the mesh sits in one of the elements whose lattice max is near the top.
  std::vector<Index> order(per_element.size());
  std::iota(order.begin(), order.end(), 0);
  const std::size_t n_refine = std::min<std::size_t>(o.refine_worst, order.size());
  std::partial_sort(order.begin(), order.begin() + n_refine, order.end(),
                    [&](Index a, Index b) { return per_element[a] > per_element[b]; });
  const Index first = static_cast<Index>(std::max_element(per_element.begin(), per_element.end()) - per_element.begin());
  r.worst_element = first;
  r.max = element_lattice_max(mesh, d, first, u, f, coarse, r.max_point);
  for (std::size_t k = 0; k < n_refine; ++k) {
    double where[3];
    const double e = element_lattice_max(mesh, d, order[k], u, f, fine, where);
    r.samples += static_cast<long>(fine.size() / (d + 1));
    if (e > r.max) {
      r.max = e;
      r.worst_element = order[k];
      std::copy(where, where + d, r.max_point);
    }
  }
  if (o.norms) {
    ErrorOptions eo;
    eo.degree = o.quadrature_degree;
    eo.subdivisions = d == 2 ? o.subdivisions : 1;  // (the tetrahedral rule has no subdivision)
    const ErrorNorms n = f.gradient ? p1_error(mesh, u, f.value, f.gradient, eo)
                                    : p1_error(mesh, u, f.value, PointGradient{}, eo);
    r.l2 = n.l2;
    r.h1_semi = n.h1_semi;
    r.max = std::max(r.max, n.max_point_error);
  } else {
    r.l2 = r.h1_semi = std::nan("");
  }
  return r;
}

}  // namespace aniso
