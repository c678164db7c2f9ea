#pragma once
/// SimplexMesh<D, A>: the engine's working mesh of simplices of dimension D (triangles, D = 2;
/// tetrahedra, D = 3) whose vertices live in R^A (A = D: the plane or space; A = 3, D = 2: a
/// surface). One structure for every instantiation of the engine.
///
/// Flat arrays, with the adjacency kept up to date by every committed operation:
///   - cell c has vertices c2v[(D+1)c .. (D+1)c + D], positively oriented when A = D
///     (orient2d / orient3d > 0); facet i is the one opposite local vertex i, its vertices
///     listed by Simplex<D>::kFacet[i] (simplex.hpp);
///   - c2c[(D+1)c + i] packs the neighbour across facet i as (D+1)·c2 + i2 (its mirror facet),
///     or kNone on the boundary of the domain;
///   - fref[(D+1)c + i] is the ref of the boundary facet on facet i (an edge of a planar mesh, a
///     triangle of a volume mesh), or kNoFacet for an interior facet; ftag its EntityTag bits.
///     Every facet without a neighbour has a ref, and so do interface facets between two cells
///     (listed in the input): those carry the same ref on both sides. Boundary facets are thus
///     "side arrays" of the cells: a split or a swap moves them with the facets they lie on;
///   - v2c[v] is one cell containing v (its "seed"), kNone for a dead vertex;
///   - tagged edges of codimension two and more — ridges and required edges of a volume mesh —
///     live in `edges`, a hash table by vertex pair (edge_table.hpp); empty in 2D, where the
///     boundary lines are the facets themselves;
///   - vertex tags (kTagBoundary, kTagCorner, kTagRidge, kTagRequired, and the engine's private
///     kTagPlanar) and, for smooth boundary vertices of a volume, a unit direction vdir[A v ..]
///     (the surface normal, or the ridge tangent), zero elsewhere;
///   - cell refs and tags (kTagRequiredEntity: the cell is frozen).
/// Dead cells have c2v[(D+1)c] == kNone and are reused through free lists, as are vertices.
/// cstamp[c] is the value of `stamp` when c was last created or changed (vertices, or the
/// position of one of them): phases revisit only what changed since they last ran. cquality[c]
/// caches the cell's quality under the engine's model, NaN when unknown (reset with the stamp).
/// Invariants after each commit: neighbours are mutual (c2c[c2c[s]] == s), a facet and its
/// mirror carry the same vertices and the same ref, seeds are alive and contain their vertex,
/// every cell of a mesh in R^D is positively oriented (exact predicates).
#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

#include "adapt/edge_table.hpp"
#include "adapt/simplex.hpp"
#include "core/types.hpp"
#include "core/vec.hpp"
#include "mesh/adjacency.hpp"
#include "mesh/mesh.hpp"

namespace aniso {

/// fref of an interior facet.
inline constexpr int kNoFacet = std::numeric_limits<int>::min();

/// Private vertex tag: the boundary surface around the vertex is planar. Not written out.
inline constexpr std::uint8_t kTagPlanar = 64;

/// The cells around a vertex and the vertex's local index in each. In a triangle mesh they go
/// counter-clockwise around the vertex (from the boundary side at the clockwise end when the
/// fan is open); in a tetrahedral mesh in no particular order.
struct Ball {
  std::vector<Index> cells;
  std::vector<std::int8_t> local;
  bool closed = true;  ///< triangles: the fan goes all the way round (an interior vertex)
  void clear() {
    cells.clear();
    local.clear();
    closed = true;
  }
  int size() const { return static_cast<int>(cells.size()); }
};

template <int D, int A = D>
class SimplexMesh {
 public:
  static constexpr int kDim = D, kAmbient = A, kNv = D + 1;
  using Point = Vec<A>;

  std::vector<double> xyz;  ///< stride A
  std::vector<int> vref;
  std::vector<std::uint8_t> vtag;
  std::vector<Index> v2c;
  std::vector<double> vdir;  ///< stride A: boundary normal or ridge tangent (zero elsewhere)

  std::vector<Index> c2v, c2c;  ///< stride D + 1
  std::vector<int> fref;        ///< stride D + 1
  std::vector<std::uint8_t> ftag;
  std::vector<int> cref;
  std::vector<std::uint8_t> ctag;
  std::vector<std::uint32_t> cstamp;
  std::vector<double> cquality;
  std::uint32_t stamp = 1;

  EdgeTable edges;

  /// Builds from a Mesh whose cells are simplices of dimension D in dimension A (triangles of a
  /// planar or surface mesh, tetrahedra). Boundary facets that the input does not list get
  /// ref 0; listed facets between two cells become interfaces; in 3D, listed edges become
  /// ridges (required when tagged so). Throws InputError on a non-manifold input.
  static SimplexMesh from_mesh(const Mesh& mesh);
  /// The same with the cell adjacency already built.
  static SimplexMesh from_mesh(const Mesh& mesh, CellAdjacency adjacency);
  /// Compacts into a Mesh (public vertex tags, refs, boundary facets once, tagged edges).
  /// Vertices of a mesh in space go in Hilbert-curve order and cells grouped by their smallest vertex
  /// (locality for the next run: a tetrahedral mesh's walks and cavities stay in cache); a
  /// planar mesh keeps the engine's order (renumbering it gained nothing, measured).
  /// `old_to_new` maps this mesh's vertices (kNone for dead ones).
  Mesh to_mesh(std::vector<Index>* old_to_new = nullptr) const;

  Index vertex_capacity() const { return static_cast<Index>(v2c.size()); }
  Index cell_capacity() const { return static_cast<Index>(cref.size()); }
  bool alive_cell(Index c) const { return c2v[kNv * static_cast<size_t>(c)] != kNone; }
  bool alive_vertex(Index v) const { return v2c[v] != kNone; }
  bool required_cell(Index c) const { return (ctag[c] & kTagRequiredEntity) != 0; }
  Index n_cells() const { return n_cells_; }
  Index n_vertices() const { return n_vertices_; }

  Point point(Index v) const { return Point::load(&xyz[A * static_cast<size_t>(v)]); }
  const double* coords(Index v) const { return &xyz[A * static_cast<size_t>(v)]; }
  void set_point(Index v, const Point& p) { p.store(&xyz[A * static_cast<size_t>(v)]); }
  Point direction(Index v) const { return Point::load(&vdir[A * static_cast<size_t>(v)]); }
  const Index* cell(Index c) const { return &c2v[kNv * static_cast<size_t>(c)]; }
  /// Local index of vertex v in cell c, or -1.
  int local_index(Index c, Index v) const {
    const Index* p = cell(c);
    for (int i = 0; i <= D; ++i)
      if (p[i] == v) return i;
    return -1;
  }
  bool is_boundary_facet(Index slot) const { return fref[slot] != kNoFacet; }
  /// The vertex of facet slot s at position k of its kFacet order.
  Index facet_vertex(Index slot, int k) const {
    return c2v[kNv * static_cast<size_t>(slot_cell<D>(slot)) + Simplex<D>::kFacet[slot_facet<D>(slot)][k]];
  }

  /// Fills `ball` with the cells around v.
  void gather_ball(Index v, Ball& ball) const;
  /// A cell holding edge (a, b), found in the ball of a, or kNone.
  Index find_edge(Index a, Index b) const;

  // Allocation (reuses dead slots).
  Index new_vertex(const Point& p, int ref, std::uint8_t tag);
  /// A cell with vertices v[0..D], no neighbours, interior facets; seeds its vertices.
  Index new_cell(const Index* v, int ref);
  void kill_cell(Index c);
  void kill_vertex(Index v);
  /// Room for `n_vertices` and `n_cells` without reallocation.
  void reserve(Index n_vertices, Index n_cells);

  /// Marks c as changed now.
  void touch(Index c) { touch(c, std::numeric_limits<double>::quiet_NaN()); }
  /// The same when c's quality after the change is known (an operator scored it, or only c's
  /// facet data changed): the cache keeps it.
  void touch(Index c, double quality) {
    cstamp[c] = stamp;
    cquality[c] = quality;
  }
  /// Starts a new period of changes and returns its stamp.
  std::uint32_t next_stamp() { return ++stamp; }
  bool changed_since(Index c, std::uint32_t since) const { return cstamp[c] >= since; }

  /// Links two facet slots (either may be kNone: a boundary facet).
  void link(Index slot_a, Index slot_b) {
    if (slot_a != kNone) c2c[slot_a] = slot_b;
    if (slot_b != kNone) c2c[slot_b] = slot_a;
  }
  /// Sets the boundary data of a facet slot.
  void set_facet(Index slot, int ref, std::uint8_t tag) {
    fref[slot] = ref;
    ftag[slot] = tag;
  }

 private:
  Index n_cells_ = 0, n_vertices_ = 0;
  std::vector<Index> free_cell_, free_vertex_;
  // Visit marks of the ball walks (scratch, hence mutable): a cell is visited when its mark
  // equals the current generation.
  mutable std::vector<std::uint32_t> mark_;
  mutable std::uint32_t mark_gen_ = 0;
  mutable std::vector<Index> queue_;
  std::uint32_t next_mark() const;
};

using PlanarMesh = SimplexMesh<2, 2>;   ///< triangles in the plane
using VolumeMesh = SimplexMesh<3, 3>;   ///< tetrahedra
using SurfaceMesh = SimplexMesh<2, 3>;  ///< triangles in space

/// Calls visit(a, b, c, e) once for every edge of the cells changed since `since` that pass
/// `take(c)`, with c a cell holding it and e its local edge. In 2D an edge is a facet, shared by
/// two cells at most: it is taken from its lower slot when both qualify (no sort). In 3D an
/// edge lies in any number of cells: the edges are collected, sorted and made unique (`keys`).
template <class Mesh, class Take, class Visit>
void for_each_changed_edge(const Mesh& m, std::uint32_t since, Take take, Visit visit, std::vector<std::uint64_t>& keys) {
  constexpr int D = Mesh::kDim;
  if constexpr (D == 2) {
    for (Index c = 0; c < m.cell_capacity(); ++c) {
      if (!m.alive_cell(c) || !m.changed_since(c, since) || !take(c)) continue;
      for (int e = 0; e < 3; ++e) {
        const Index s = 3 * c + e, nb = m.c2c[s];
        if (nb != kNone && nb < s && m.changed_since(slot_cell<2>(nb), since) && take(slot_cell<2>(nb))) continue;
        visit(m.cell(c)[Simplex<2>::kEdge[e][0]], m.cell(c)[Simplex<2>::kEdge[e][1]], c, e);
      }
    }
  } else {
    keys.clear();
    for (Index c = 0; c < m.cell_capacity(); ++c) {
      if (!m.alive_cell(c) || !m.changed_since(c, since) || !take(c)) continue;
      const Index* p = m.cell(c);
      for (const auto& e : Simplex<D>::kEdge) keys.push_back(edge_key(p[e[0]], p[e[1]]));
    }
    std::sort(keys.begin(), keys.end());
    keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
    for (std::uint64_t k : keys) visit(key_first(k), key_second(k), kNone, -1);
  }
}

}  // namespace aniso
