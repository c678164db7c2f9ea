#pragma once
/// The boundary of a triangle mesh, in the plane (A = 2) or on a surface in space (A = 3):
/// curves made of boundary facets (edges of the domain's boundary and of interfaces; on a
/// surface also its ridges), and where vertices on them may go.
///
/// A vertex is a *corner* (never moved or removed) when the file says so, when it is required,
/// when it does not have exactly two boundary neighbours, when its two boundary edges have
/// different refs, or when the boundary turns there by more than the ridge angle. Every other
/// boundary vertex lies on a smooth curve through its two boundary neighbours.
///
/// A new vertex on boundary edge (a, b) goes on a cubic Hermite reconstruction of the curve
/// through a and b, with tangents from the neighbouring boundary vertices (Bessel tangents).
/// When both tangents are parallel to the chord the edge is straight and the point is taken on
/// the chord itself, so straight boundary segments stay exactly straight.
///
/// A surface (A = 3) is classified first: an edge between two triangles becomes a ridge — a
/// boundary facet on both sides, so that every rule above holds for it — when their refs differ
/// or when the surface folds there by more than the ridge angle. Off the curves, vertices lie
/// on the surface: on its exact geometry when the options give one (BoundaryOptions::surface:
/// every new or moved vertex projected onto it), else on the triangles they were on.
#include "adapt/boundary.hpp"
#include "adapt/shell.hpp"
#include "core/vec.hpp"

namespace aniso {

template <int A>
class BoundaryRules<2, A> {
 public:
  using Point = Vec<A>;
  BoundaryRules(SimplexMesh<2, A>& mesh, const BoundaryOptions& options) : m_(mesh), opt_(options) {}
  const BoundaryOptions& options() const { return opt_; }

  /// Tags corners (kTagCorner) as described above; endpoints of required edges get kTagRequired.
  /// On a surface, makes the ridges first.
  void classify();

  /// The distinct boundary neighbours of v (at most `cap`) and the refs of the edges to them.
  /// Returns their count.
  int boundary_neighbours(Index v, Index* out, int* refs, int cap) const;
  /// For a non-corner boundary vertex v: its two neighbours along the curve; false otherwise.
  bool curve_neighbours(Index v, Index& u, Index& w) const;
  /// Unit tangent of the boundary curve at v, oriented towards `toward` (one of v's boundary
  /// neighbours); at a corner, the chord direction (v -> toward).
  Point tangent(Index v, Index toward) const;
  /// The point at parameter s ∈ [0, 1] from a to b on the reconstructed curve of boundary edge
  /// ab; `straight` (optional) tells whether the chord was used.
  Point curve_point(Index a, Index b, double s, bool* straight = nullptr) const;

  /// The curve's point; on a surface with a geometry, projected onto it (an open surface's
  /// border and a ridge lie on the surface too).
  Point split_point(const Shell& shell, const Point&, const Point&, double s) const {
    return on_curve(curve_point(shell.a, shell.b, s));
  }
  bool feature_allows_collapse(Index, Index, const Ball&, Index& other) const {
    other = kNone;
    return true;
  }
  bool feature_allows_merge(Index, Index) const { return true; }
  /// A boundary vertex slides along its curve by the tangential part of d, towards the
  /// neighbour on that side (at most 0.45 of the way: it never reaches it).
  bool place(Index v, const Ball& ball, const Point& d, Point& x) const;
  /// The curve's tangent at v.
  int move_directions(Index v, const Sym<A>& metric, Point* dirs) const;
  void refresh(Index) {}

  /// In the plane the straight point; on a surface with a geometry, projected onto it (onto the
  /// patch of the shell's triangles).
  Point interior_point(const Shell& shell, const Point& a, const Point& b, double s) const {
    return on_surface(a + s * (b - a), m_.cref[shell.cells[0]]);
  }
  /// x itself, or on a surface with a geometry its projection (onto `patch`, see SurfaceGeometry).
  Point on_surface(const Point& x, int patch) const {
    if constexpr (A == 3) return opt_.surface ? opt_.surface->project(x, patch) : x;
    else return x;
  }
  /// A point of a boundary curve: projected when the geometry holds its curves.
  Point on_curve(const Point& x) const {
    if constexpr (A == 3) return opt_.surface && opt_.surface->holds_curves() ? opt_.surface->project(x) : x;
    else return x;
  }
  bool place_interior(Index v, const Point& d, Point& x) const {
    x = on_surface(m_.point(v) + d, m_.cref[m_.v2c[v]]);
    return true;
  }
  /// In the plane four directions 45° apart; on a surface the metric's principal axes in the
  /// tangent plane and their diagonals.
  int interior_directions(Index v, const Sym<A>& metric, Point* dirs) const;
  /// A surface's unit normal at v: the geometry's, else the area-weighted normal of v's triangles.
  Vec3 surface_normal(Index v) const;

 private:
  void make_ridges();

  SimplexMesh<2, A>& m_;
  BoundaryOptions opt_;
  mutable Ball ball_;  // scratch of boundary_neighbours
};

}  // namespace aniso
