#include "model/background_metric.hpp"

#include <cmath>

#include "core/error.hpp"
#include "mesh/adjacency.hpp"
#include "metric/eigen.hpp"

namespace aniso {

namespace {

CellAdjacency adjacency_of(const Mesh& mesh, int dim, const CellAdjacency* given) {
  if (given) return *given;
  return dim == 2 ? build_adjacency(mesh.triangles, 3, mesh.n_vertices())
                  : build_adjacency(mesh.tetrahedra, 4, mesh.n_vertices());
}

Index located_cell(const Location& loc) { return loc.triangle; }
Index located_cell(const TetLocation& loc) { return loc.tet; }

/// (Σ w_i M_i^{-1/2})^{-2} from the interpolated size tensor s, and its logarithm when `logs`.
MetricSample<2> from_size_tensor(const Sym2& s, Index hint, bool logs) {
  const Sym2 m = inv_square_sym2(s);
  return {m, logs ? log_sym2(m) : Sym2{}, hint};
}
MetricSample<3> from_size_tensor(const Sym3& s, Index hint, bool) {
  // both from one eigen-decomposition
  SymEigen<3> e = sym_eigen(s);
  SymEigen<3> l = e;
  for (int k = 0; k < 3; ++k) {
    e.values[k] = 1.0 / (e.values[k] * e.values[k]);
    l.values[k] = std::log(e.values[k]);
  }
  return {sym_from_eigen(e), sym_from_eigen(l), hint};
}

Sym2 size_tensor(const Sym2& m) { return inv_sqrt_sym2(m); }
Sym3 size_tensor(const Sym3& m) { return sym_inv_sqrt(m); }

}  // namespace

template <int D>
BackgroundMetric<D>::BackgroundMetric(const Mesh& mesh, const std::vector<double>& metric, MetricInterpolation scheme,
                                      const CellAdjacency* adjacency)
    : xyz_(mesh.xyz),
      cells_(D == 2 ? mesh.triangles : mesh.tetrahedra),
      scheme_(scheme),
      metric_(metric),
      transformed_(metric.size()),
      locator_(xyz_, cells_, adjacency_of(mesh, D, adjacency)) {
  ANISO_CHECK(mesh.dim == D && !cells_.empty(), "BackgroundMetric: the mesh's dimension");
  ANISO_CHECK(metric.size() == kN * static_cast<size_t>(mesh.n_vertices()), "BackgroundMetric: metric size");
  for (size_t v = 0; v < metric.size() / kN; ++v) {
    const Sym<D> m = Sym<D>::load(&metric[kN * v]);
    const Sym<D> t = scheme_ == MetricInterpolation::kLogEuclidean ? metric_log(m) : size_tensor(m);
    t.store(&transformed_[kN * v]);
  }
}

template <int D>
MetricSample<D> BackgroundMetric<D>::eval(const Vec<D>& p, Index hint) const {
  const auto loc = locator_.locate(p.v.data(), hint);
  const Index c = located_cell(loc);
  ANISO_CHECK(c != kNone, "point location failed on the background mesh");
  const Index* v = &cells_[(D + 1) * static_cast<size_t>(c)];
  const double* m0 = &metric_[kN * static_cast<size_t>(v[0])];
  bool constant = true;
  for (int k = 1; k <= D && constant; ++k) {
    const double* mk = &metric_[kN * static_cast<size_t>(v[k])];
    for (int i = 0; i < kN; ++i) constant = constant && mk[i] == m0[i];
  }
  if (constant) {
    const Sym<D> m = Sym<D>::load(m0);
    const double* t0 = &transformed_[kN * static_cast<size_t>(v[0])];
    if (scheme_ == MetricInterpolation::kLogEuclidean) return {m, Sym<D>::load(t0), c};
    return {m, logs_ ? metric_log(m) : Sym<D>{}, c};
  }
  Sym<D> s;
  for (int k = 0; k <= D; ++k) {
    const double* t = &transformed_[kN * static_cast<size_t>(v[k])];
    for (int i = 0; i < kN; ++i) s.m[i] += loc.bary[k] * t[i];
  }
  if (scheme_ == MetricInterpolation::kLogEuclidean) return {metric_exp(s), s, c};
  return from_size_tensor(s, c, logs_);
}

template class BackgroundMetric<2>;
template class BackgroundMetric<3>;

}  // namespace aniso
