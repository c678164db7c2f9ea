#include "mesh/adjacency.hpp"

#include <algorithm>

#include "core/error.hpp"

namespace aniso {

void sorted_facet(const Index* cell, int k, int i, Index* out) {
  int n = 0;
  for (int j = 0; j < k; ++j)
    if (j != i) out[n++] = cell[j];
  // insertion sort of at most 3 values (std::sort on a tiny array trips g++ 12 -Warray-bounds)
  for (int a = 1; a < n; ++a)
    for (int b = a; b > 0 && out[b - 1] > out[b]; --b) std::swap(out[b - 1], out[b]);
}

namespace {

/// The facets of cells of K vertices filed under their smallest vertex (a CSR table), matched
/// within each vertex's short list: O(n), where a global sort of the facet keys was a sixth of a
/// distributed planar run (it is built for every part, every round, and for the partition).
template <int K>
CellAdjacency build(const std::vector<Index>& cells, Index n_vertices) {
  constexpr int kF = K - 1;  // vertices of a facet
  const Index n_cells = static_cast<Index>(cells.size() / K);
  CellAdjacency adj;
  adj.k = K;
  adj.neighbor.assign(cells.size(), kNone);
  adj.vertex_cell.assign(static_cast<size_t>(n_vertices), kNone);
  struct FacetRef {
    Index rest[kF - 1];  ///< its vertices after the smallest, sorted
    Index slot;          ///< K*cell + local facet; -1 once matched or left unlinked
  };
  auto facet = [&](Index c, int i, Index* f) { sorted_facet(&cells[static_cast<size_t>(K) * c], K, i, f); };
  std::vector<Index> start(static_cast<size_t>(n_vertices) + 1, 0);
  for (Index c = 0; c < n_cells; ++c) {
    if (cells[static_cast<size_t>(K) * c] < 0) continue;  // dead
    for (int i = 0; i < K; ++i) {
      Index f[kF];
      facet(c, i, f);
      ++start[f[0] + 1];
      adj.vertex_cell[cells[static_cast<size_t>(K) * c + i]] = c;
    }
  }
  for (Index v = 0; v < n_vertices; ++v) start[v + 1] += start[v];
  std::vector<FacetRef> facets(static_cast<size_t>(start[n_vertices]));
  std::vector<Index> fill(start.begin(), start.end() - 1);
  for (Index c = 0; c < n_cells; ++c) {
    if (cells[static_cast<size_t>(K) * c] < 0) continue;
    for (int i = 0; i < K; ++i) {
      Index f[kF];
      facet(c, i, f);
      FacetRef& r = facets[fill[f[0]]++];
      std::copy(f + 1, f + kF, r.rest);
      r.slot = K * c + i;
    }
  }
  auto same = [](const FacetRef& a, const FacetRef& b) { return std::equal(a.rest, a.rest + kF - 1, b.rest); };
  for (Index v = 0; v < n_vertices; ++v) {
    for (Index i = start[v]; i < start[v + 1]; ++i) {
      if (facets[i].slot < 0) continue;
      Index match = kNone, extra = 0;
      for (Index j = i + 1; j < start[v + 1]; ++j) {
        if (facets[j].slot < 0 || !same(facets[i], facets[j])) continue;
        if (match == kNone) match = j;
        else ++extra;
      }
      if (match == kNone) continue;  // a boundary facet
      if (extra > 0) {  // three or more cells: all of them left unlinked
        ++adj.nonmanifold_facets;
        if (adj.first_nonmanifold_cell == kNone) adj.first_nonmanifold_cell = facets[i].slot / K;
        for (Index j = i + 1; j < start[v + 1]; ++j)
          if (facets[j].slot >= 0 && same(facets[i], facets[j])) facets[j].slot = -1;
        continue;
      }
      adj.neighbor[facets[i].slot] = facets[match].slot;
      adj.neighbor[facets[match].slot] = facets[i].slot;
      facets[match].slot = -1;
    }
  }
  return adj;
}

}  // namespace

CellAdjacency build_adjacency(const std::vector<Index>& cells, int k, Index n_vertices) {
  ANISO_CHECK(k == 3 || k == 4, "adjacency is built for triangles or tetrahedra");
  return k == 3 ? build<3>(cells, n_vertices) : build<4>(cells, n_vertices);
}

}  // namespace aniso
