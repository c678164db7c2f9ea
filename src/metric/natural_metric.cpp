#include "metric/natural_metric.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.hpp"
#include "core/vec.hpp"
#include "mesh/adjacency.hpp"
#include "metric/recovery.hpp"
#include "metric/spd.hpp"

namespace aniso {

namespace {

/// The boundary facets of the cells (edges in 2D, triangles in 3D) with their centroids and
/// outward unit normals, and the facets at each vertex in compressed rows. The outward side of a
/// facet is the side away from the opposite vertex of its cell, which needs no orientation
/// convention.
template <int D>
struct BoundaryFacets {
  std::vector<Vec<D>> centroid, normal;
  std::vector<Index> offsets;  ///< n_vertices + 1
  std::vector<Index> facets;   ///< facets of vertex v: facets[offsets[v] .. offsets[v+1])
};

template <int D>
BoundaryFacets<D> boundary_facets(const Mesh& mesh, const std::vector<Index>& cells) {
  constexpr int K = D + 1;
  const CellAdjacency adj = build_adjacency(cells, K, mesh.n_vertices());
  BoundaryFacets<D> bf;
  std::vector<Index> fv;  // D vertices per facet
  for (std::size_t s = 0; s < adj.neighbor.size(); ++s) {
    const Index* cell = &cells[(s / K) * K];
    if (adj.neighbor[s] != kNone || cell[0] < 0) continue;
    const int opposite = static_cast<int>(s % K);
    Index f[D];
    for (int j = 0, k = 0; j < K; ++j)
      if (j != opposite) f[k++] = cell[j];
    const Vec<D> a = Vec<D>::load(mesh.point(f[0]));
    Vec<D> n, c = a;
    if constexpr (D == 2) {
      const Vec2 e = Vec2::load(mesh.point(f[1])) - a;
      n = Vec2{{e[1], -e[0]}};
    } else {
      n = cross(Vec3::load(mesh.point(f[1])) - a, Vec3::load(mesh.point(f[2])) - a);
    }
    for (int k = 1; k < D; ++k) c = c + Vec<D>::load(mesh.point(f[k]));
    if (dot(n, Vec<D>::load(mesh.point(cell[opposite])) - a) > 0) n = -1.0 * n;
    bf.centroid.push_back((1.0 / D) * c);
    bf.normal.push_back((1.0 / norm(n)) * n);
    fv.insert(fv.end(), f, f + D);
  }
  bf.offsets.assign(mesh.n_vertices() + 1, 0);
  for (Index v : fv) ++bf.offsets[v + 1];
  for (Index v = 0; v < mesh.n_vertices(); ++v) bf.offsets[v + 1] += bf.offsets[v];
  bf.facets.resize(fv.size());
  std::vector<Index> fill(bf.offsets.begin(), bf.offsets.end() - 1);
  for (std::size_t k = 0; k < fv.size(); ++k) bf.facets[fill[fv[k]]++] = static_cast<Index>(k / D);
  return bf;
}

/// Coupez's tensor at one vertex; throws for a vertex in no cell or with degenerate edges.
template <int D>
Sym<D> natural_at(const Mesh& mesh, const VertexGraph& graph, Index i) {
  const Vec<D> xi = Vec<D>::load(mesh.point(i));
  Sym<D> moment;
  double len2 = 0;
  for (const Index* p = graph.begin(i); p != graph.end(i); ++p) {
    const Vec<D> x = Vec<D>::load(mesh.point(*p)) - xi;
    for (int r = 0; r < D; ++r)
      for (int c = 0; c <= r; ++c) moment(r, c) += x[r] * x[c];
    len2 += dot(x, x);
  }
  const Index count = graph.degree(i);
  if (count == 0) throw InputError("natural metric: vertex " + std::to_string(i + 1) + " is in no cell");
  // det(moment) against (trace/D)^D: the edges at i must span the space (not all collinear or
  // coplanar), which any non-degenerate cell guarantees.
  if (!(det(moment) > 1e-12 * std::pow(len2 / D, D)))
    throw InputError("natural metric: the edges at vertex " + std::to_string(i + 1) +
                     " do not span the space (degenerate cells)");
  return (static_cast<double>(count) / D) * sym_inverse(moment);
}

/// Raises m so that N layers span every thin part seen from the patch of vertex i (see the
/// header): one rank-one update per pair of opposite boundary facets with material between them
/// and i between them. The updates only increase m, so each requirement met when applied stays
/// met. `found` and `stamp` are reused buffers (stamp: one entry per facet). Returns whether m
/// changed.
template <int D>
bool enforce_thin_parts(const Mesh& mesh, const BoundaryFacets<D>& bf, Index i,
                        const std::vector<Index>& patch, const NaturalMetricOptions& opt,
                        std::vector<Index>& found, std::vector<Index>& stamp, Sym<D>& m) {
  found.clear();
  auto collect = [&](Index v) {
    for (Index k = bf.offsets[v]; k < bf.offsets[v + 1]; ++k)
      if (stamp[bf.facets[k]] != i) {
        stamp[bf.facets[k]] = i;
        found.push_back(bf.facets[k]);
      }
  };
  collect(i);
  for (Index j : patch) collect(j);
  const Vec<D> xi = Vec<D>::load(mesh.point(i));
  const double across = 1.25 * opt.layers;  // see the header: 1.25 N, so that N layers come out
  const double wanted = across * across;
  bool changed = false;
  for (std::size_t p = 0; p < found.size(); ++p) {
    const Vec<D>& na = bf.normal[found[p]];
    const Vec<D>& ca = bf.centroid[found[p]];
    for (std::size_t q = p + 1; q < found.size(); ++q) {
      const Vec<D>& nb = bf.normal[found[q]];
      if (dot(na, nb) > opt.opposite_cos) continue;
      const Vec<D> ab = bf.centroid[found[q]] - ca;
      if (!(dot(ab, na) < 0 && dot(ab, nb) > 0)) continue;  // no material between a and b
      const Vec<D> d = na - nb;
      const Vec<D> t = (1.0 / norm(d)) * d;
      const double sb = dot(ab, t), si = dot(xi - ca, t);
      if (si * (sb - si) < -1e-9 * sb * sb) continue;  // i is not between the two walls
      const double add = wanted / (sb * sb) - quad_form(m, t);
      if (!(add > 0)) continue;
      for (int r = 0; r < D; ++r)
        for (int c = 0; c <= r; ++c) m(r, c) += add * t[r] * t[c];
      changed = true;
    }
  }
  return changed;
}

template <int D>
std::vector<double> natural_metric_d(const Mesh& mesh, const NaturalMetricOptions& opt) {
  constexpr int S = sym_size(D);
  const Index n = mesh.n_vertices();
  const VertexGraph graph = build_vertex_graph(mesh);
  std::vector<double> metric(static_cast<std::size_t>(n) * S);
  for (Index i = 0; i < n; ++i) natural_at<D>(mesh, graph, i).store(&metric[static_cast<std::size_t>(i) * S]);
  if (!(opt.layers > 0)) return metric;

  const std::vector<Index>& cells = D == 2 ? mesh.triangles : mesh.tetrahedra;
  const BoundaryFacets<D> bf = boundary_facets<D>(mesh, cells);
  VertexPatch walker(graph, n);
  std::vector<Index> found, stamp(bf.normal.size(), kNone);
  for (Index i = 0; i < n; ++i) {
    walker.start(i);
    while (walker.rings < opt.thin_rings && walker.grow()) continue;
    double* mi = &metric[static_cast<std::size_t>(i) * S];
    Sym<D> m = Sym<D>::load(mi);
    if (enforce_thin_parts<D>(mesh, bf, i, walker.patch, opt, found, stamp, m)) m.store(mi);
  }
  return metric;
}

}  // namespace

std::vector<double> natural_metric(const Mesh& mesh, const NaturalMetricOptions& options) {
  if (mesh.dim == 2 && mesh.n_tetrahedra() == 0 && mesh.n_triangles() > 0)
    return natural_metric_d<2>(mesh, options);
  if (mesh.dim == 3 && mesh.n_tetrahedra() > 0) return natural_metric_d<3>(mesh, options);
  throw InputError("natural metric needs a planar triangle mesh or a tetrahedral mesh (got dim " +
                   std::to_string(mesh.dim) + ", " + std::to_string(mesh.n_triangles()) + " triangles, " +
                   std::to_string(mesh.n_tetrahedra()) + " tetrahedra)");
}

}  // namespace aniso
