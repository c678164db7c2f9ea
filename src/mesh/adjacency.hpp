#pragma once
/// Cell-to-cell adjacency across facets, derived from a flat cell array.
///
/// For cells of `k` vertices (3: triangles, 4: tetrahedra), facet `i` of cell `c` is the one
/// opposite its local vertex `i`. neighbor[k*c + i] packs the neighbouring cell and its mirror
/// facet as `k*c2 + i2`, or kNone on the boundary. The packing lets a walk cross a facet and
/// know at once which facet it came through.
#include <string>
#include <vector>

#include "core/types.hpp"

namespace aniso {

struct CellAdjacency {
  int k = 3;                   ///< vertices per cell
  std::vector<Index> neighbor;  ///< n_cells * k, packed k*cell + mirror, or kNone
  std::vector<Index> vertex_cell;  ///< one cell containing each vertex, or kNone
  Index nonmanifold_facets = 0;    ///< facets shared by more than two cells (left unlinked)
  Index first_nonmanifold_cell = kNone;
};

/// Builds the adjacency of `cells` (stride k, entries < n_vertices; a cell whose first entry is
/// negative is dead and skipped). O(n): facets filed under their smallest vertex.
CellAdjacency build_adjacency(const std::vector<Index>& cells, int k, Index n_vertices);

/// Sorted vertices of facet `i` (opposite local vertex i) of a cell given by its k vertices.
/// Writes k-1 values.
void sorted_facet(const Index* cell, int k, int i, Index* out);

}  // namespace aniso
