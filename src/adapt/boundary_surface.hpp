#pragma once
/// Boundary rules of the 3D engine: which vertices are fixed, which slide along a ridge, which
/// slide on a surface, and where a new boundary vertex goes.
///
/// The boundary surface is the set of faces with a ref (domain boundary and interfaces). Its
/// edges are classified once, before adaptation:
///   - a *ridge* when its two surface faces have different refs, when the surface folds there
///     by more than the ridge angle (detect_angles), when it has other than two surface faces
///     (interfaces meeting), or when the input lists it (Edges / Ridges). Ridges are kept in
///     the mesh's EdgeTable and follow every split and collapse;
///   - every other surface edge is *smooth*.
/// Vertices: a *corner* (never moved or removed) when the file says so, when it is required
/// (RequiredVertices, or on a required edge or triangle), or when it has one ridge edge or more
/// than two, or when its two ridge edges turn by more than the ridge angle. A *ridge vertex*
/// (two ridge edges) moves only along its ridge curve; a *surface vertex* moves only on its
/// surface. Each boundary vertex stores in VolumeMesh::vdir its unit surface normal (surface
/// vertex) or its unit ridge tangent (ridge vertex).
///
/// Geometry. A surface whose faces around a vertex are coplanar (to 1e-12) is *planar* there
/// (the private tag kTagPlanar): the vertex moves in that plane, and when the plane is normal to
/// an axis the moved coordinate is left bit for bit as it was, so a vertex on x = 0 stays
/// exactly on x = 0. New points on straight ridges and planar faces are convex combinations of
/// the edge ends, so they are exact on axis-aligned faces too. Elsewhere the surface is the PN
/// triangle patch (Vlachos et al. 2001) of the vertex normals: a cubic Bézier per face that
/// interpolates the vertices and their normals, continuous across faces along the PN edge
/// curves; ridges are cubic Hermite curves with Bessel tangents. Operations that remove or move
/// a vertex of a curved surface check that the removed geometry stays within `hausd` of the new
/// faces.
#include <cstdint>

#include "adapt/boundary.hpp"
#include "adapt/shell.hpp"
#include "core/predicates.hpp"
#include "core/vec.hpp"

namespace aniso {

/// Tags ridges, corners, ridge and surface vertices, and sets normals and tangents (see above).
void classify_boundary(VolumeMesh& mesh, const BoundaryOptions& options);

inline bool is_ridge_vertex(const VolumeMesh& mesh, Index v) { return (mesh.vtag[v] & kTagRidge) != 0 && !is_fixed(mesh, v); }
inline bool is_surface_vertex(const VolumeMesh& mesh, Index v) {
  return (mesh.vtag[v] & kTagBoundary) != 0 && !(mesh.vtag[v] & kTagRidge) && !is_fixed(mesh, v);
}
inline bool is_ridge_edge(const VolumeMesh& mesh, Index a, Index b) {
  const EdgeInfo* e = mesh.edges.find(a, b);
  return e && (e->tag & kTagRidgeEntity);
}
/// Exactly coplanar points: the cheap test of a shared coordinate (axis-aligned planes, the
/// common case on boxes, where orient3d would take its slow exact path to prove 0), then
/// orient3d.
inline bool coplanar(const double* a, const double* b, const double* c, const double* d) {
  for (int k = 0; k < 3; ++k)
    if (a[k] == b[k] && a[k] == c[k] && a[k] == d[k]) return true;
  return orient3d(a, b, c, d) == 0;
}

/// Distance from p to the triangle (a, b, c).
double point_triangle_distance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

/// The largest distance between a boundary face and the surface the engine reconstructs over it
/// (its PN patch, at the centroid and the edge midpoints): how far the discrete surface is from
/// the smooth one, what --hausd bounds. Needs the vertex normals of classify_boundary.
double surface_deviation(const VolumeMesh& mesh);

template <>
class BoundaryRules<3, 3> {
 public:
  BoundaryRules(VolumeMesh& mesh, const BoundaryOptions& options) : m_(mesh), opt_(options) {}
  const BoundaryOptions& options() const { return opt_; }
  void classify() { classify_boundary(m_, opt_); }

  /// On a ridge the ridge curve, on a smooth surface edge the PN curve of the surface (both the
  /// chord when straight or planar); only across a fold (ends turning by more than the ridge
  /// angle: under --no-angle, or at a corner's edge) is the bow clamped to hausd.
  Vec3 split_point(const Shell& shell, const Vec3& pa, const Vec3& pb, double s) const;
  /// A ridge vertex collapses only along its ridge, onto a ridge neighbour; `other` is then its
  /// other ridge neighbour (the ridge edge to it is renamed).
  bool feature_allows_collapse(Index v, Index w, const Ball& ball, Index& other) const;
  /// Both ends ridge vertices on one ridge edge, or both on planar surfaces (a merged point on
  /// a curved surface would leave it).
  bool feature_allows_merge(Index v, Index w) const;
  /// A surface vertex moves by the tangential part of d (exactly within its plane when planar,
  /// see tangential_part), lifted onto the PN patch of its old faces when the surface is
  /// curved; a ridge vertex moves along its ridge curve by d's component along the tangent.
  bool place(Index v, const Ball& ball, const Vec3& d, Vec3& x) const;
  /// A ridge vertex: its tangent; a surface vertex: the metric's principal axes (in `metric`)
  /// projected onto the tangent plane.
  int move_directions(Index v, const Sym3& metric, Vec3* dirs) const;
  /// Recomputes the normal (surface vertex), tangent (ridge vertex) and planar tag of boundary
  /// vertex v from the faces and ridge edges around it.
  void refresh(Index v);

  /// Inside the volume: straight lines, the metric's principal axes.
  Vec3 interior_point(const Shell&, const Vec3& a, const Vec3& b, double s) const { return a + s * (b - a); }
  bool place_interior(Index v, const Vec3& d, Vec3& x) const {
    x = m_.point(v) + d;
    return true;
  }
  int interior_directions(Index v, const Sym3& metric, Vec3* dirs) const;

 private:
  VolumeMesh& m_;
  BoundaryOptions opt_;
  mutable Ball ball_;  // scratch of refresh, split_point and place (no allocation per call)
};

}  // namespace aniso
