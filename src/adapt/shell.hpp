#pragma once
/// The shell of an edge: the cells that contain it.
///
/// 3D: tetrahedra in order around the edge (a, b): cells[k] has vertices {a, b, ring[k],
/// ring[k+1]} and (a, b, ring[k], ring[k+1]) is positively oriented. A closed shell (interior
/// edge) has as many ring vertices as tetrahedra, ring[n] meaning ring[0]; an open shell (the
/// edge is on the domain boundary) has one more, and its end faces (a, b, ring[0]) and
/// (a, b, ring[n]) are boundary faces.
/// 2D: the one or two triangles on the edge, cells[k] = {a, b, ring[k]}; closed when there are
/// two (an interior edge).
#include <vector>

#include "adapt/simplex_mesh.hpp"

namespace aniso {

struct Shell {
  Index a = kNone, b = kNone;
  std::vector<Index> cells;
  std::vector<Index> ring;
  bool closed = true;
  int boundary_facets = 0;  ///< facets containing ab that carry a ref (interfaces included)
  void clear() {
    cells.clear();
    ring.clear();
    closed = true;
    boundary_facets = 0;
  }
  int size() const { return static_cast<int>(cells.size()); }
  Index ring_at(int k) const { return ring[closed ? k % static_cast<int>(ring.size()) : k]; }
};

/// Fills `shell` with the cells around edge (a, b). False when (a, b) is not an edge, or (never
/// on a valid mesh) when the walk finds the adjacency inconsistent. `hint`, when it is a live
/// cell holding the edge, spares the search for one around a.
template <int D, int A>
bool gather_shell(const SimplexMesh<D, A>& mesh, Index a, Index b, Shell& shell, Index hint = kNone);

/// A cell holding edge (a, b): `hint` when it does, else one found around a (kNone: no edge).
template <int D, int A>
Index cell_of_edge(const SimplexMesh<D, A>& mesh, Index a, Index b, Index hint) {
  if (hint != kNone && mesh.alive_cell(hint) && mesh.local_index(hint, a) >= 0 && mesh.local_index(hint, b) >= 0) return hint;
  return mesh.find_edge(a, b);
}

}  // namespace aniso
