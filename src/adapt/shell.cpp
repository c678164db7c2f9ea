#include "adapt/shell.hpp"

#include <utility>

namespace aniso {

namespace {

/// The shell of (a, b) in a triangle mesh: the triangle found around a, and its neighbour across
/// the edge.
template <int A>
bool triangle_shell(const SimplexMesh<2, A>& m, Index a, Index b, Shell& s, Index hint) {
  s.clear();
  s.a = a;
  s.b = b;
  const Index t = cell_of_edge(m, a, b, hint);
  if (t == kNone) return false;
  const int lc = 3 - m.local_index(t, a) - m.local_index(t, b);
  const Index slot = 3 * t + lc;
  s.cells.push_back(t);
  s.ring.push_back(m.cell(t)[lc]);
  s.boundary_facets += m.is_boundary_facet(slot);
  const Index nb = m.c2c[slot];
  s.closed = nb != kNone;
  if (nb != kNone) {
    s.cells.push_back(slot_cell<2>(nb));
    s.ring.push_back(m.cell(slot_cell<2>(nb))[slot_facet<2>(nb)]);
    s.boundary_facets += m.is_boundary_facet(nb);
  }
  return true;
}

/// The shell of (a, b) in a tetrahedral mesh, by the walk around the edge from the tetrahedron
/// found around a.
bool tetrahedron_shell(const SimplexMesh<3, 3>& m, Index a, Index b, Shell& s, Index hint) {
  s.clear();
  s.a = a;
  s.b = b;
  const Index t = cell_of_edge(m, a, b, hint);
  if (t == kNone) return false;
  const int la = m.local_index(t, a), lb = m.local_index(t, b);
  int lc = -1, ld = -1;
  for (int i = 0; i < 4; ++i)
    if (i != la && i != lb) (lc < 0 ? lc : ld) = i;
  const int order[4] = {la, lb, lc, ld};
  if (!even_permutation<3>(order)) std::swap(lc, ld);
  Index c = m.cell(t)[lc], d = m.cell(t)[ld];
  auto other = [&](Index u, Index x, Index y, Index z) {
    const Index* p = m.cell(u);
    for (int i = 0; i < 4; ++i)
      if (p[i] != x && p[i] != y && p[i] != z) return p[i];
    return kNone;
  };
  constexpr int kMaxShell = 4096;  // no valid mesh comes near; guards a corrupt adjacency
  // Backwards (across the face opposite d, i.e. (a, b, c)) to the first tetrahedron of an open
  // shell, or all the way round.
  Index cur = t;
  bool closed = false;
  for (int step = 0;; ++step) {
    if (step > kMaxShell) return false;
    const Index nb = m.c2c[4 * cur + m.local_index(cur, d)];
    if (nb == kNone) break;
    const Index prev = slot_cell<3>(nb);
    if (prev == t) {
      closed = true;
      break;
    }
    const Index x = other(prev, a, b, c);
    d = c;
    c = x;
    cur = prev;
  }
  if (closed) {  // restart from t itself, with its own (c, d)
    cur = t;
    c = m.cell(t)[lc];
    d = m.cell(t)[ld];
  }
  const Index first = cur;
  s.closed = closed;
  s.ring.push_back(c);
  if (!closed && m.is_boundary_facet(4 * cur + m.local_index(cur, d))) ++s.boundary_facets;
  for (int step = 0;; ++step) {
    if (step > kMaxShell) return false;
    s.cells.push_back(cur);
    s.ring.push_back(d);
    const Index slot = 4 * cur + m.local_index(cur, c);  // face (a, b, d)
    if (m.is_boundary_facet(slot)) ++s.boundary_facets;
    const Index nb = m.c2c[slot];
    if (nb == kNone) {
      if (closed) return false;
      break;
    }
    const Index next = slot_cell<3>(nb);
    if (next == first) {
      if (!closed) return false;
      s.ring.pop_back();
      break;
    }
    const Index x = other(next, a, b, d);
    c = d;
    d = x;
    cur = next;
  }
  return true;
}

}  // namespace

template <>
bool gather_shell(const SimplexMesh<2, 2>& m, Index a, Index b, Shell& s, Index hint) { return triangle_shell(m, a, b, s, hint); }
template <>
bool gather_shell(const SimplexMesh<2, 3>& m, Index a, Index b, Shell& s, Index hint) { return triangle_shell(m, a, b, s, hint); }
template <>
bool gather_shell(const SimplexMesh<3, 3>& m, Index a, Index b, Shell& s, Index hint) { return tetrahedron_shell(m, a, b, s, hint); }

}  // namespace aniso
