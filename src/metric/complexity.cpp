#include "metric/complexity.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "core/error.hpp"
#include "core/vec.hpp"
#include "mesh/edges.hpp"
#include "metric/spd.hpp"

namespace aniso {
namespace {

/// ½ ln det M of every vertex metric: the log of the density √det M.
template <int D>
std::vector<double> log_densities(const std::vector<double>& metrics) {
  constexpr int n = Sym<D>::N;
  std::vector<double> a(metrics.size() / n);
  for (std::size_t v = 0; v < a.size(); ++v) a[v] = 0.5 * std::log(spd_det(Sym<D>::load(&metrics[v * n])));
  return a;
}

/// |cell| for a triangle (D = 2) or tetrahedron (D = 3) given by its vertex pointers.
inline double cell_volume(const double* const* p, Vec2*) {
  const double ux = p[1][0] - p[0][0], uy = p[1][1] - p[0][1];
  const double vx = p[2][0] - p[0][0], vy = p[2][1] - p[0][1];
  return 0.5 * std::fabs(ux * vy - uy * vx);
}
inline double cell_volume(const double* const* p, Vec3*) {
  const Vec3 o = Vec3::load(p[0]);
  const Vec3 u = Vec3::load(p[1]) - o, v = Vec3::load(p[2]) - o, w = Vec3::load(p[3]) - o;
  return std::fabs(dot(cross(u, v), w)) / 6.0;
}

/// Mean over the symmetric degree-2 rule of exp(Σ φ_i a_i), φ the barycentric coordinates:
/// points with one coordinate `big` and the others `small`, equal weights.
template <int D>
double mean_density(const double* a) {
  // Triangle: (2/3, 1/6, 1/6). Tetrahedron: (0.585..., 0.138..., ...), a = (5 + 3√5)/20.
  const double big = D == 2 ? 2.0 / 3.0 : 0.5854101966249685;
  const double small = D == 2 ? 1.0 / 6.0 : 0.1381966011250105;
  double sum_a = 0;
  for (int i = 0; i <= D; ++i) sum_a += a[i];
  double s = 0;
  for (int q = 0; q <= D; ++q) s += std::exp(small * sum_a + (big - small) * a[q]);
  return s / (D + 1);
}

template <int D>
double complexity_impl(const std::vector<double>& xyz, const std::vector<Index>& cells,
                       const std::vector<double>& metrics) {
  const std::vector<double> log_density = log_densities<D>(metrics);
  const std::size_t n_cells = cells.size() / (D + 1);
  double c = 0;
  for (std::size_t k = 0; k < n_cells; ++k) {
    const Index* cell = &cells[k * (D + 1)];
    if (cell[0] < 0) continue;
    const double* p[D + 1];
    double a[D + 1];
    for (int i = 0; i <= D; ++i) {
      ANISO_CHECK(cell[i] < static_cast<Index>(log_density.size()), "cell vertex without a metric");
      p[i] = &xyz[static_cast<std::size_t>(cell[i]) * D];
      a[i] = log_density[cell[i]];
    }
    c += cell_volume(p, static_cast<Vec<D>*>(nullptr)) * mean_density<D>(a);
  }
  return c;
}

}  // namespace

double unit_elements_per_complexity(int dim) {
  ANISO_CHECK(dim == 2 || dim == 3, "complexity is defined in 2D and 3D");
  // 1 / volume of the regular simplex with unit edges: 4/√3 (triangle), 12/√2 (tetrahedron).
  return dim == 2 ? 4.0 / std::sqrt(3.0) : 12.0 / std::sqrt(2.0);
}

double metric_complexity(int dim, const std::vector<double>& xyz, const std::vector<Index>& cells,
                         const std::vector<double>& metrics) {
  ANISO_CHECK(dim == 2 || dim == 3, "complexity is defined in 2D and 3D");
  ANISO_CHECK(metrics.size() % sym_size(dim) == 0, "metric field size is not a multiple of the stride");
  return dim == 2 ? complexity_impl<2>(xyz, cells, metrics) : complexity_impl<3>(xyz, cells, metrics);
}

double median_edge_log_ratio(const Mesh& mesh, const std::vector<double>& metrics) {
  ANISO_CHECK(mesh.dim == 2 || mesh.dim == 3, "metric fields are 2D or 3D");
  const std::vector<Index> edges = unique_edges(mesh);
  const std::size_t n = sym_size(mesh.dim);
  ANISO_CHECK(metrics.size() == n * static_cast<std::size_t>(mesh.n_vertices()), "one metric per vertex");
  std::vector<double> r;
  r.reserve(edges.size() / 2);
  for (std::size_t e = 0; e + 1 < edges.size(); e += 2) {
    const double* a = &metrics[n * static_cast<std::size_t>(edges[e])];
    const double* b = &metrics[n * static_cast<std::size_t>(edges[e + 1])];
    r.push_back(mesh.dim == 2 ? metric_log_ratio(Sym2::load(a), Sym2::load(b)) : metric_log_ratio(Sym3::load(a), Sym3::load(b)));
  }
  if (r.empty()) return 0;
  std::nth_element(r.begin(), r.begin() + static_cast<std::ptrdiff_t>(r.size() / 2), r.end());
  return r[r.size() / 2];
}

double metric_complexity(const Mesh& mesh, const std::vector<double>& metrics) {
  ANISO_CHECK(mesh.cell_dim() == mesh.dim, "complexity needs a planar or a volume mesh");
  return metric_complexity(mesh.dim, mesh.xyz, mesh.dim == 2 ? mesh.triangles : mesh.tetrahedra, metrics);
}

double complexity_scale_factor(int dim, double complexity, double target_elements) {
  ANISO_CHECK(complexity > 0 && target_elements > 0, "complexity and target element count must be > 0");
  return std::pow(target_elements / expected_element_count(dim, complexity), 2.0 / dim);
}

void scale_to_elements(std::vector<double>& metrics, int dim, double complexity, double target_elements) {
  const double s = complexity_scale_factor(dim, complexity, target_elements);
  for (double& x : metrics) x *= s;
}

}  // namespace aniso
