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
/// and, for the vertices off the boundary (the interior of a planar or volume mesh: straight
/// lines; the whole of a surface: its geometry),
///   interior_point(a, b, s)      the point at s ∈ [0, 1] between a and b
///   place_interior(v, d, &x)     where v goes when moved by d
///   interior_directions(v, m, dirs)  the directions of the compass search at v (metric m)
#include <algorithm>

#include "adapt/simplex_mesh.hpp"
#include "core/types.hpp"
#include "core/vec.hpp"
#include "metric/curvature_metric.hpp"

namespace aniso {

/// The geometry of a surface mesh: its exact one when the user gives it (an implicit F = 0,
/// surface_geometry.hpp), else the smooth reconstruction of the input (discrete_surface.hpp).
class SurfaceGeometry {
 public:
  virtual ~SurfaceGeometry() = default;
  /// The point of the surface nearest x, for an x near it (a split point, a moved vertex); with
  /// a patch (≥ 0: a triangle ref of the working mesh, see DiscreteSurface), on that patch only.
  virtual Vec3 project(const Vec3& x, int patch = -1) const = 0;
  /// The unit normal at a point x of the surface (of `patch` when ≥ 0).
  virtual Vec3 normal(const Vec3& x, int patch = -1) const = 0;
  /// Principal curvatures and directions at a point x of the surface.
  virtual SurfaceCurvature curvature(const Vec3& x) const = 0;
  /// |x − project(x)|, signed: positive on the side the normal points to.
  double signed_distance(const Vec3& x, int patch = -1) const {
    const Vec3 p = project(x, patch);
    const double d = norm(x - p);
    return dot(x - p, normal(p, patch)) < 0 ? -d : d;
  }
  double distance(const Vec3& x, int patch = -1) const { return norm(x - project(x, patch)); }
  /// Whether ridge and border points go onto it too: an exact surface holds its curves; a
  /// reconstruction's two patches along a ridge disagree, and the ridge's own curve (the
  /// boundary rules' Hermite curve) is the better there.
  virtual bool holds_curves() const { return true; }
};

struct BoundaryOptions {
  double angle_deg = 45.0;    ///< ridge angle: a turn (or fold) larger than this makes a corner (ridge)
  bool detect_angles = true;  ///< false: only ref changes and the file's corners and features count
  double hausd = 0.01;        ///< max distance a curved boundary may move (mesh units)
  /// A surface mesh's exact geometry (not owned), or null: new and moved vertices are projected
  /// onto it.
  const SurfaceGeometry* surface = nullptr;
};

/// Distance from point p to the segment [a, b].
template <int A>
double distance_to_segment(const Vec<A>& p, const Vec<A>& a, const Vec<A>& b) {
  const Vec<A> ab = b - a;
  const double l2 = dot(ab, ab);
  double s = l2 > 0 ? dot(p - a, ab) / l2 : 0.0;
  s = std::clamp(s, 0.0, 1.0);
  return norm(p - (a + s * ab));
}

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
