#include "adapt/simplex_mesh.hpp"

#include <algorithm>
#include <array>
#include <string>
#include <utility>

#include "core/error.hpp"
#include "mesh/adjacency.hpp"
#include "mesh/hilbert_3d.hpp"

namespace aniso {

namespace {

template <int D>
using FacetKey = std::array<Index, D>;

/// Attaches the input's listed facets to the cell facets they lie on (both sides of an
/// interface); unlisted boundary facets get ref 0. The same facet listed twice: the first wins.
template <int D, int A>
void attach_facets(const Mesh& mesh, SimplexMesh<D, A>& m) {
  // the input's facets: edges of a triangle mesh, triangles of a tetrahedral one
  const std::vector<Index>& facets = D == 2 ? mesh.edges : mesh.triangles;
  const std::vector<int>& refs = D == 2 ? mesh.edge_ref : mesh.triangle_ref;
  const std::vector<std::uint8_t>& tags = D == 2 ? mesh.edge_tags : mesh.triangle_tags;
  static constexpr int kIdentity[3] = {0, 1, 2};
  std::vector<std::pair<FacetKey<D>, Index>> listed;
  listed.reserve(refs.size());
  for (size_t f = 0; f < refs.size(); ++f) listed.push_back({sorted_facet<D>(&facets[D * f], kIdentity), static_cast<Index>(f)});
  std::stable_sort(listed.begin(), listed.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  for (Index c = 0; c < m.cell_capacity(); ++c)
    for (int i = 0; i <= D; ++i) {
      const Index s = (D + 1) * c + i;
      const FacetKey<D> key = sorted_facet<D>(m.cell(c), Simplex<D>::kFacet[i]);
      auto it = std::lower_bound(listed.begin(), listed.end(), key,
                                 [](const auto& x, const FacetKey<D>& k) { return x.first < k; });
      if (it != listed.end() && it->first == key)
        m.set_facet(s, refs[it->second], tags[it->second]);
      else if (m.c2c[s] == kNone)
        m.set_facet(s, 0, 0);
    }
}

}  // namespace

template <int D, int A>
SimplexMesh<D, A> SimplexMesh<D, A>::from_mesh(const Mesh& mesh) {
  ANISO_CHECK(mesh.dim == A && mesh.cell_dim() == D, "SimplexMesh: the mesh's dimensions");
  if constexpr (D == 3) return from_mesh(mesh, build_adjacency(mesh.tetrahedra, 4, mesh.n_vertices()));
  else return from_mesh(mesh, build_adjacency(mesh.triangles, 3, mesh.n_vertices()));
}

template <int D, int A>
SimplexMesh<D, A> SimplexMesh<D, A>::from_mesh(const Mesh& mesh, CellAdjacency adj) {
  ANISO_CHECK(mesh.dim == A && mesh.cell_dim() == D, "SimplexMesh: the mesh's dimensions");
  SimplexMesh m;
  const Index nv = mesh.n_vertices();
  m.xyz = mesh.xyz;
  m.vref = mesh.vertex_ref;
  m.vtag.resize(nv);
  // Corners and required vertices come from the file; the rest is derived again.
  for (Index v = 0; v < nv; ++v) m.vtag[v] = mesh.vertex_tags[v] & (kTagCorner | kTagRequired);
  m.vdir.assign(A * static_cast<size_t>(nv), 0.0);
  m.c2v = D == 2 ? mesh.triangles : mesh.tetrahedra;
  m.cref = D == 2 ? mesh.triangle_ref : mesh.tetrahedron_ref;
  m.ctag = D == 2 ? mesh.triangle_tags : mesh.tetrahedron_tags;
  const Index nc = static_cast<Index>(m.cref.size());
  if (adj.nonmanifold_facets > 0)
    throw InputError("", 0,
                     "non-manifold mesh: " + std::to_string(adj.nonmanifold_facets) + (D == 2 ? " edge(s)" : " face(s)") +
                         " shared by more than two " + (D == 2 ? "triangles" : "tetrahedra") + ", first at " +
                         (D == 2 ? "triangle " : "tetrahedron ") + std::to_string(adj.first_nonmanifold_cell + 1));
  m.c2c = std::move(adj.neighbor);
  m.v2c = std::move(adj.vertex_cell);
  m.fref.assign(m.c2v.size(), kNoFacet);
  m.ftag.assign(m.c2v.size(), 0);
  m.cstamp.assign(static_cast<size_t>(nc), m.stamp);
  m.cquality.assign(static_cast<size_t>(nc), std::numeric_limits<double>::quiet_NaN());
  m.mark_.assign(static_cast<size_t>(nc), 0);
  m.n_cells_ = nc;
  m.n_vertices_ = 0;
  for (Index v = 0; v < nv; ++v)
    if (m.v2c[v] != kNone) ++m.n_vertices_;
  // A required cell is frozen: its vertices may not move or go, and the operators refuse it.
  for (Index c = 0; c < nc; ++c)
    if (m.ctag[c] & kTagRequiredEntity)
      for (int i = 0; i <= D; ++i) m.vtag[m.cell(c)[i]] |= kTagRequired;
  attach_facets(mesh, m);
  for (Index s = 0; s < static_cast<Index>(m.fref.size()); ++s)
    if (m.fref[s] != kNoFacet)
      for (int k = 0; k < D; ++k) m.vtag[m.facet_vertex(s, k)] |= kTagBoundary;
  if constexpr (D == 3) {
    // Listed edges of the surface are feature lines: ridges (and required when tagged so).
    for (Index e = 0; e < mesh.n_edges(); ++e) {
      const Index a = mesh.edges[2 * static_cast<size_t>(e)], b = mesh.edges[2 * static_cast<size_t>(e) + 1];
      if (a == b || a < 0 || b < 0 || a >= nv || b >= nv) continue;
      if (!(m.vtag[a] & kTagBoundary) || !(m.vtag[b] & kTagBoundary) || m.find_edge(a, b) == kNone) continue;
      m.edges.insert(a, b, {mesh.edge_ref[e], static_cast<std::uint8_t>(mesh.edge_tags[e] | kTagRidgeEntity)});
    }
  }
  return m;
}

template <int D, int A>
Mesh SimplexMesh<D, A>::to_mesh(std::vector<Index>* old_to_new) const {
  Mesh out;
  out.dim = A;
  std::vector<Index> alive;
  alive.reserve(static_cast<size_t>(n_vertices_));
  for (Index v = 0; v < vertex_capacity(); ++v)
    if (alive_vertex(v)) alive.push_back(v);
  std::vector<Index> order(alive.size());
  for (size_t k = 0; k < order.size(); ++k) order[k] = static_cast<Index>(k);
  if constexpr (A == 3) {
    std::vector<double> pts;
    pts.reserve(3 * alive.size());
    for (Index v : alive) pts.insert(pts.end(), coords(v), coords(v) + 3);
    order = hilbert_order_3d(pts.data(), static_cast<Index>(alive.size()));
  }
  std::vector<Index> map(v2c.size(), kNone);
  out.xyz.reserve(A * alive.size());
  constexpr std::uint8_t kPublic = kTagBoundary | kTagCorner | kTagRidge | kTagRequired;
  for (Index k : order) {
    const Index v = alive[k];
    map[v] = out.add_vertex(coords(v), vref[v], static_cast<std::uint8_t>(vtag[v] & kPublic));
  }
  std::vector<Index> sorted;
  sorted.reserve(static_cast<size_t>(n_cells_));
  if constexpr (A == 3) {
    // cells grouped by their smallest new vertex (a counting sort), so that they follow the
    // vertex order too
    const Index nv = out.n_vertices();
    std::vector<Index> first(static_cast<size_t>(nv) + 1, 0);
    auto min_vertex = [&](Index c) {
      Index lo = map[cell(c)[0]];
      for (int i = 1; i <= D; ++i) lo = std::min(lo, map[cell(c)[i]]);
      return lo;
    };
    for (Index c = 0; c < cell_capacity(); ++c)
      if (alive_cell(c)) ++first[min_vertex(c) + 1];
    for (Index v = 0; v < nv; ++v) first[v + 1] += first[v];
    sorted.resize(static_cast<size_t>(n_cells_));
    for (Index c = 0; c < cell_capacity(); ++c)
      if (alive_cell(c)) sorted[first[min_vertex(c)]++] = c;
  } else {
    for (Index c = 0; c < cell_capacity(); ++c)
      if (alive_cell(c)) sorted.push_back(c);
  }
  for (Index c : sorted) {
    const Index* p = cell(c);
    if constexpr (D == 2) out.add_triangle(map[p[0]], map[p[1]], map[p[2]], cref[c], ctag[c]);
    else out.add_tetrahedron(map[p[0]], map[p[1]], map[p[2]], map[p[3]], cref[c], ctag[c]);
  }
  for (Index c : sorted)
    for (int i = 0; i <= D; ++i) {
      const Index s = (D + 1) * c + i;
      if (fref[s] == kNoFacet || (c2c[s] != kNone && c2c[s] < s)) continue;  // interfaces once
      if constexpr (D == 2) out.add_edge(map[facet_vertex(s, 0)], map[facet_vertex(s, 1)], fref[s], ftag[s]);
      else out.add_triangle(map[facet_vertex(s, 0)], map[facet_vertex(s, 1)], map[facet_vertex(s, 2)], fref[s], ftag[s]);
    }
  std::vector<std::pair<std::pair<Index, Index>, EdgeInfo>> tagged;
  edges.for_each([&](Index a, Index b, const EdgeInfo& info) {
    if (map[a] != kNone && map[b] != kNone) tagged.push_back({{std::min(map[a], map[b]), std::max(map[a], map[b])}, info});
  });
  std::sort(tagged.begin(), tagged.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  for (const auto& e : tagged) out.add_edge(e.first.first, e.first.second, e.second.ref, e.second.tag);
  if (old_to_new) *old_to_new = std::move(map);
  return out;
}

template <int D, int A>
std::uint32_t SimplexMesh<D, A>::next_mark() const {
  if (mark_.size() < cref.size()) mark_.resize(cref.size(), 0);
  if (++mark_gen_ == 0) {
    std::fill(mark_.begin(), mark_.end(), 0);
    mark_gen_ = 1;
  }
  return mark_gen_;
}

template <int D, int A>
void SimplexMesh<D, A>::gather_ball(Index v, Ball& ball) const {
  ball.clear();
  const Index start = v2c[v];
  ANISO_ASSERT(start != kNone);
  if constexpr (D == 2) {
    // Around v through the neighbours, counter-clockwise from the seed: an interior vertex
    // comes back to it in one turn (no visit marks needed, and the fan comes out in order).
    Index c = start;
    int l = local_index(c, v);
    for (;;) {
      ball.cells.push_back(c);
      ball.local.push_back(static_cast<std::int8_t>(l));
      const Index nb = c2c[3 * c + (l + 1) % 3];  // the counter-clockwise neighbour
      if (nb == kNone) break;
      c = slot_cell<2>(nb);
      if (c == start) return;
      l = local_index(c, v);
    }
    // An open fan: the part clockwise of the seed goes in front, so that the fan runs from the
    // boundary side at its clockwise end to the one at its counter-clockwise end.
    ball.closed = false;
    const size_t ccw = ball.cells.size();
    c = start;
    l = ball.local[0];
    for (;;) {
      const Index nb = c2c[3 * c + (l + 2) % 3];  // the clockwise neighbour
      if (nb == kNone) break;
      c = slot_cell<2>(nb);
      l = local_index(c, v);
      ball.cells.push_back(c);
      ball.local.push_back(static_cast<std::int8_t>(l));
    }
    std::rotate(ball.cells.begin(), ball.cells.begin() + ccw, ball.cells.end());
    std::rotate(ball.local.begin(), ball.local.begin() + ccw, ball.local.end());
    std::reverse(ball.cells.begin(), ball.cells.begin() + (ball.cells.size() - ccw));
    std::reverse(ball.local.begin(), ball.local.begin() + (ball.local.size() - ccw));
    return;
  }
  const std::uint32_t gen = next_mark();
  mark_[start] = gen;
  ball.cells.push_back(start);
  ball.local.push_back(static_cast<std::int8_t>(local_index(start, v)));
  // Breadth-first across the facets that contain v (all but the one opposite it).
  for (size_t k = 0; k < ball.cells.size(); ++k) {
    const Index c = ball.cells[k];
    const int l = ball.local[k];
    for (int j = 0; j <= D; ++j) {
      if (j == l) continue;
      const Index nb = c2c[(D + 1) * c + j];
      if (nb == kNone) continue;
      const Index c2 = slot_cell<D>(nb);
      if (mark_[c2] == gen) continue;
      mark_[c2] = gen;
      ball.cells.push_back(c2);
      ball.local.push_back(static_cast<std::int8_t>(local_index(c2, v)));
    }
  }
}

template <int D, int A>
Index SimplexMesh<D, A>::find_edge(Index a, Index b) const {
  const Index start = v2c[a];
  if (start == kNone) return kNone;
  if constexpr (D == 2) {
    // around a, counter-clockwise then clockwise (an open fan), as gather_ball walks
    for (int dir = 1; dir <= 2; ++dir) {
      Index c = start;
      for (;;) {
        const int l = local_index(c, a);
        if (c2v[3 * static_cast<size_t>(c) + (l + 1) % 3] == b || c2v[3 * static_cast<size_t>(c) + (l + 2) % 3] == b) return c;
        const Index nb = c2c[3 * c + (l + dir) % 3];
        if (nb == kNone) break;
        c = slot_cell<2>(nb);
        if (c == start) return kNone;
      }
    }
    return kNone;
  }
  const std::uint32_t gen = next_mark();
  std::vector<Index>& queue = queue_;  // scratch: no allocation once warm
  queue.clear();
  queue.push_back(start);
  mark_[start] = gen;
  for (size_t k = 0; k < queue.size(); ++k) {
    const Index c = queue[k];
    const int l = local_index(c, a);
    if (local_index(c, b) >= 0) return c;
    for (int j = 0; j <= D; ++j) {
      if (j == l) continue;
      const Index nb = c2c[(D + 1) * c + j];
      if (nb == kNone || mark_[slot_cell<D>(nb)] == gen) continue;
      mark_[slot_cell<D>(nb)] = gen;
      queue.push_back(slot_cell<D>(nb));
    }
  }
  return kNone;
}

template <int D, int A>
Index SimplexMesh<D, A>::new_vertex(const Point& p, int ref, std::uint8_t tag) {
  Index v;
  if (!free_vertex_.empty()) {
    v = free_vertex_.back();
    free_vertex_.pop_back();
    set_point(v, p);
    vref[v] = ref;
    vtag[v] = tag;
    for (int k = 0; k < A; ++k) vdir[A * static_cast<size_t>(v) + k] = 0.0;
  } else {
    v = vertex_capacity();
    xyz.insert(xyz.end(), p.v.begin(), p.v.end());
    vref.push_back(ref);
    vtag.push_back(tag);
    v2c.push_back(kNone);
    vdir.insert(vdir.end(), A, 0.0);
  }
  ++n_vertices_;
  return v;
}

template <int D, int A>
Index SimplexMesh<D, A>::new_cell(const Index* v, int ref) {
  Index c;
  if (!free_cell_.empty()) {
    c = free_cell_.back();
    free_cell_.pop_back();
  } else {
    c = cell_capacity();
    c2v.resize(c2v.size() + kNv);
    c2c.resize(c2c.size() + kNv);
    fref.resize(fref.size() + kNv);
    ftag.resize(ftag.size() + kNv);
    cref.push_back(0);
    ctag.push_back(0);
    cstamp.push_back(0);
    cquality.push_back(0);
  }
  for (int i = 0; i <= D; ++i) {
    const size_t s = kNv * static_cast<size_t>(c) + i;
    c2v[s] = v[i];
    c2c[s] = kNone;
    fref[s] = kNoFacet;
    ftag[s] = 0;
    v2c[v[i]] = c;
  }
  cref[c] = ref;
  ctag[c] = 0;
  touch(c);
  ++n_cells_;
  return c;
}

template <int D, int A>
void SimplexMesh<D, A>::kill_cell(Index c) {
  c2v[kNv * static_cast<size_t>(c)] = kNone;
  free_cell_.push_back(c);
  --n_cells_;
}

template <int D, int A>
void SimplexMesh<D, A>::kill_vertex(Index v) {
  v2c[v] = kNone;
  free_vertex_.push_back(v);
  --n_vertices_;
}

template <int D, int A>
void SimplexMesh<D, A>::reserve(Index n_vertices, Index n_cells) {
  const size_t nv = static_cast<size_t>(n_vertices), nc = static_cast<size_t>(n_cells);
  xyz.reserve(A * nv);
  vdir.reserve(A * nv);
  vref.reserve(nv);
  vtag.reserve(nv);
  v2c.reserve(nv);
  c2v.reserve(kNv * nc);
  c2c.reserve(kNv * nc);
  fref.reserve(kNv * nc);
  ftag.reserve(kNv * nc);
  cref.reserve(nc);
  ctag.reserve(nc);
  cstamp.reserve(nc);
  cquality.reserve(nc);
  mark_.reserve(nc);
}

template class SimplexMesh<2, 2>;
template class SimplexMesh<3, 3>;
template class SimplexMesh<2, 3>;

}  // namespace aniso
