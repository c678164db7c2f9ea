#pragma once
/// Simplicial mesh storage.
///
/// A Mesh is a set of flat arrays, as the files store it:
///   - vertices: `xyz` (stride `dim`), a ref and a tag byte each;
///   - edges (2 vertices), triangles (3), tetrahedra (4), each with a ref and a tag byte.
/// The top-dimensional entity is the cell: triangles in a planar mesh (dim 2) or a surface mesh
/// (dim 3 with no tetrahedra), tetrahedra in a volume mesh. The next one down are the boundary
/// facets kept with their refs: edges of a planar mesh, triangles of a volume mesh. Edges of a
/// volume or surface mesh are ridges / feature lines.
///
/// Invariants (checked by check_mesh): indices are 0-based and in range; a planar triangle and a
/// tetrahedron have positive orientation; every facet on the topological boundary of the cells is
/// listed in the facet arrays. Adjacency is derived data (adjacency.hpp), never stored here.
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "core/types.hpp"

namespace aniso {

/// Per-vertex tag bits.
enum VertexTag : std::uint8_t {
  kTagBoundary = 1,  ///< on a boundary facet (derived)
  kTagCorner = 2,    ///< geometric corner: never moved or removed
  kTagRidge = 4,     ///< on a ridge / feature curve (3D)
  kTagRequired = 8,  ///< required by the user: never moved or removed
};

/// Per-facet (edge, triangle) and per-cell tag bits.
enum EntityTag : std::uint8_t {
  kTagRequiredEntity = 1,  ///< never split, collapsed or swapped
  kTagRidgeEntity = 2,     ///< a ridge edge (angle detection or Ridges keyword)
};

struct Mesh {
  int dim = 2;  ///< ambient dimension: 2 or 3

  std::vector<double> xyz;  ///< n_vertices * dim
  std::vector<int> vertex_ref;
  std::vector<std::uint8_t> vertex_tags;

  std::vector<Index> edges;  ///< n_edges * 2
  std::vector<int> edge_ref;
  std::vector<std::uint8_t> edge_tags;

  std::vector<Index> triangles;  ///< n_triangles * 3
  std::vector<int> triangle_ref;
  std::vector<std::uint8_t> triangle_tags;

  std::vector<Index> tetrahedra;  ///< n_tetrahedra * 4
  std::vector<int> tetrahedron_ref;
  std::vector<std::uint8_t> tetrahedron_tags;

  /// Names of refs, by (dimension of the entity: 0 corners, 1 edges, 2 triangles, 3 tetrahedra,
  /// ref): Gmsh's physical names, kept through adaptation and written back.
  std::map<std::pair<int, int>, std::string> ref_names;

  Index n_vertices() const { return static_cast<Index>(vertex_ref.size()); }
  Index n_edges() const { return static_cast<Index>(edge_ref.size()); }
  Index n_triangles() const { return static_cast<Index>(triangle_ref.size()); }
  Index n_tetrahedra() const { return static_cast<Index>(tetrahedron_ref.size()); }

  /// Dimension of the cells: 3 with tetrahedra, 2 with triangles, 1 with only edges, 0 otherwise.
  int cell_dim() const {
    if (!tetrahedron_ref.empty()) return 3;
    if (!triangle_ref.empty()) return 2;
    if (!edge_ref.empty()) return 1;
    return 0;
  }
  Index n_cells() const {
    switch (cell_dim()) {
      case 3: return n_tetrahedra();
      case 2: return n_triangles();
      case 1: return n_edges();
      default: return 0;
    }
  }

  const double* point(Index v) const { return &xyz[static_cast<std::size_t>(v) * dim]; }
  double* point(Index v) { return &xyz[static_cast<std::size_t>(v) * dim]; }

  Index add_vertex(const double* p, int ref = 0, std::uint8_t tags = 0);
  Index add_edge(Index a, Index b, int ref = 0, std::uint8_t tags = 0);
  Index add_triangle(Index a, Index b, Index c, int ref = 0, std::uint8_t tags = 0);
  Index add_tetrahedron(Index a, Index b, Index c, Index d, int ref = 0, std::uint8_t tags = 0);

  void clear();
};

/// A field given at the vertices (SolAtVertices): `ncomp` values per vertex.
/// kind: 1 scalar, 2 vector (dim components), 3 symmetric tensor (dim(dim+1)/2 components,
/// lower triangle row by row: 2D m11 m12 m22; 3D m11 m12 m22 m13 m23 m33).
struct VertexField {
  enum Kind { kScalar = 1, kVector = 2, kTensor = 3 };
  Kind kind = kScalar;
  int ncomp = 1;
  std::vector<double> values;  ///< n_vertices * ncomp
  Index size() const { return ncomp > 0 ? static_cast<Index>(values.size() / ncomp) : 0; }
};

/// Number of components of a field kind in dimension dim.
int field_components(VertexField::Kind kind, int dim);

}  // namespace aniso
