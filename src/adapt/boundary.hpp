#pragma once
/// The boundary rules every instantiation of the engine shares, and the policy it asks for the
/// rest: BoundaryRules<D, A>, one per kind of boundary (curves of a planar mesh:
/// boundary_curve.hpp; the surface of a volume: boundary_surface.hpp).
///
/// A policy answers, for its kind of boundary and never for the interior (the engine keeps
/// interior vertices to itself):
///   classify()                   tags corners (and ridges), sets the vertex directions
///   split_point(shell, a, b, s)  where the vertex splitting a boundary edge goes
///   feature_allows_collapse      rules beyond the shared ones (a ridge vertex only along its
///   (v, w, ball, &other)         ridge; `other` its other ridge neighbour)
///   feature_allows_merge(v, w)   whether both ends of vw may move to a point on it
///   place(v, ball, d, &x)        where boundary vertex v goes when asked to move by d (on its
///                                curve, plane, patch or ridge), false when it cannot
///   move_directions(v, m, dirs)  unit directions a boundary vertex may be searched along
///   refresh(v)                   recomputes v's stored direction after it moved or appeared
#include "adapt/simplex_mesh.hpp"
#include "core/types.hpp"
#include "core/vec.hpp"

namespace aniso {

struct BoundaryOptions {
  double angle_deg = 45.0;    ///< ridge angle: a turn (or fold) larger than this makes a corner (ridge)
  bool detect_angles = true;  ///< false: only ref changes and the file's corners and features count
  double hausd = 0.01;        ///< max distance a curved boundary may move (mesh units)
};

/// True when v may never move nor disappear.
template <int D, int A>
inline bool is_fixed(const SimplexMesh<D, A>& mesh, Index v) {
  return (mesh.vtag[v] & (kTagCorner | kTagRequired)) != 0;
}

/// The unit tangent at p0, towards p1, of the parabola through p0, p1, p2 (chord-length
/// parameters): the end tangent of a boundary curve at a corner, from its next two vertices.
/// Exact on a parabola; reflecting the tangent at p1 about the chord p0p1 instead (a symmetric
/// arc) was 1e-2 off on z = 1 + 0.3 x (1 − x) from a cube's corner at a third of its side.
template <int D>
inline Vec<D> end_tangent(const Vec<D>& p0, const Vec<D>& p1, const Vec<D>& p2) {
  const Vec<D> d1 = p1 - p0, d2 = p2 - p1;
  const double l1 = norm(d1), l2 = norm(d2);
  const Vec<D> t = ((2 * l1 + l2) / (l1 * (l1 + l2))) * d1 - (l1 / (l2 * (l1 + l2))) * d2;
  return (1.0 / norm(t)) * t;
}

template <int D, int A>
class BoundaryRules;

}  // namespace aniso
