#pragma once
/// The tables of the simplices the engine works on: triangles (D = 2) and tetrahedra (D = 3).
///
/// A cell has D + 1 vertices, local indices 0..D. Facet i is the one opposite local vertex i;
/// a cell's facet slots are numbered (D + 1) · cell + i, and a neighbour is stored as the slot
/// of its mirror facet, so that a walk across facet i of c knows at once which facet of the
/// neighbour it came through (slot_cell / slot_facet unpack it).
///   kFacet[i]      the local vertices of facet i, ordered with the outward normal: for a
///                  counter-clockwise triangle, side i runs (i+1, i+2) counter-clockwise; for a
///                  positive tetrahedron, the right-hand normal of kFacet[i] points away from i;
///   kApexFacet[i]  the same vertices ordered so that (kApexFacet[i], i) has the cell's own
///                  orientation (the facet "seen from" vertex i);
///   kEdge[e]       the local vertex pairs of the D(D+1)/2 edges (in 2D, edge e is side e).
#include <algorithm>
#include <array>

#include "core/types.hpp"

namespace aniso {

template <int D>
struct Simplex;

template <>
struct Simplex<2> {
  static constexpr int kVertices = 3, kEdges = 3;
  static constexpr int kFacet[3][2] = {{1, 2}, {2, 0}, {0, 1}};
  static constexpr int kApexFacet[3][2] = {{1, 2}, {2, 0}, {0, 1}};
  static constexpr int kEdge[3][2] = {{1, 2}, {2, 0}, {0, 1}};
};

template <>
struct Simplex<3> {
  static constexpr int kVertices = 4, kEdges = 6;
  static constexpr int kFacet[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
  static constexpr int kApexFacet[4][3] = {{1, 3, 2}, {0, 2, 3}, {0, 3, 1}, {0, 1, 2}};
  static constexpr int kEdge[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
};

/// The cell of a packed facet slot, and the facet's local index.
template <int D>
constexpr Index slot_cell(Index slot) {
  if constexpr (D == 3) return slot >> 2;
  else return slot / (D + 1);
}
template <int D>
constexpr int slot_facet(Index slot) {
  if constexpr (D == 3) return static_cast<int>(slot & 3);
  else return static_cast<int>(slot % (D + 1));
}

/// Orientation parity: true when the local order (p[0], …, p[D]), a permutation of 0..D, is
/// even, i.e. the vertices in that order have the orientation of the cell itself.
template <int D>
constexpr bool even_permutation(const int* p) {
  int inv = 0;
  for (int i = 0; i <= D; ++i)
    for (int j = i + 1; j <= D; ++j) inv += p[i] > p[j];
  return (inv & 1) == 0;
}

/// The vertices v[local[0..D-1]] sorted: a facet's key, whatever its orientation.
template <int D>
std::array<Index, D> sorted_facet(const Index* v, const int* local) {
  std::array<Index, D> k;
  for (int i = 0; i < D; ++i) k[i] = v[local[i]];
  std::sort(k.begin(), k.end());
  return k;
}

}  // namespace aniso
