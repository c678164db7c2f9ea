#pragma once
/// The boundary of a planar mesh: curves made of boundary facets (edges of the domain's
/// boundary and of interfaces), and where vertices on them may go.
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
#include "adapt/boundary.hpp"
#include "adapt/shell.hpp"
#include "core/vec.hpp"

namespace aniso {

template <>
class BoundaryRules<2, 2> {
 public:
  BoundaryRules(PlanarMesh& mesh, const BoundaryOptions& options) : m_(mesh), opt_(options) {}
  const BoundaryOptions& options() const { return opt_; }

  /// Tags corners (kTagCorner) as described above; endpoints of required edges get kTagRequired.
  void classify();

  /// The distinct boundary neighbours of v (at most `cap`) and the refs of the edges to them.
  /// Returns their count.
  int boundary_neighbours(Index v, Index* out, int* refs, int cap) const;
  /// For a non-corner boundary vertex v: its two neighbours along the curve; false otherwise.
  bool curve_neighbours(Index v, Index& u, Index& w) const;
  /// Unit tangent of the boundary curve at v, oriented towards `toward` (one of v's boundary
  /// neighbours); at a corner, the chord direction (v -> toward).
  Vec2 tangent(Index v, Index toward) const;
  /// The point at parameter s ∈ [0, 1] from a to b on the reconstructed curve of boundary edge
  /// ab; `straight` (optional) tells whether the chord was used.
  Vec2 curve_point(Index a, Index b, double s, bool* straight = nullptr) const;

  Vec2 split_point(const Shell& shell, const Vec2&, const Vec2&, double s) const {
    return curve_point(shell.a, shell.b, s);
  }
  bool feature_allows_collapse(Index, Index, const Ball&, Index& other) const {
    other = kNone;
    return true;
  }
  bool feature_allows_merge(Index, Index) const { return true; }
  /// A boundary vertex slides along its curve by the tangential part of d, towards the
  /// neighbour on that side (at most 0.45 of the way: it never reaches it).
  bool place(Index v, const Ball& ball, const Vec2& d, Vec2& x) const;
  /// The curve's tangent at v.
  int move_directions(Index v, const Sym2& metric, Vec2* dirs) const;
  void refresh(Index) {}

 private:
  PlanarMesh& m_;
  BoundaryOptions opt_;
  mutable Ball ball_;  // scratch of boundary_neighbours
};

/// Distance from point p to the segment [a, b].
double distance_to_segment(const Vec2& p, const Vec2& a, const Vec2& b);

}  // namespace aniso
