#pragma once
/// The geometry of a surface mesh given without its exact surface: the input mesh, made smooth.
/// The input is the only truth; every new or moved vertex goes onto its reconstruction:
///   - ridges of the input (dihedral angle over the ridge angle, a ref change, listed Ridges or
///     required edges) cut each vertex's fan into sides; each triangle corner takes the normal
///     of its own side (Max's weights over the side's triangles), so a flat cap next to a
///     curved side stays exactly flat;
///   - the surface over an input triangle is its PN patch (pn_patch.hpp) with those corner
///     normals: continuous across smooth edges, flat where the normals are the face's;
///   - project(x): the nearest point of the input's flat triangles, then the PN patch at its
///     barycentric coordinates (a flat patch: the plane, past its edges too). The nearest triangle is found by a walk from the last one found
///     (the engine's queries come in runs along the mesh: a few steps each), across the edge or
///     around the vertex the nearest point lies on while that gets nearer; a uniform grid of the
///     triangles' boxes starts the walk, and answers when the walk ends far from the surface
///     (the grid alone was 84% of a run, measured);
///   - curvature(x): the shape operator of each input triangle from its corner normals
///     (Rusinkiewicz 2004: dn = S dx along its edges, least squares), averaged per vertex side,
///     interpolated over the triangle and read in the tangent plane; on a ridge, the more curved
///     of its two sides (a flat cap's zero curvature would size the rim of a cylinder as flat).
#include <cstdint>
#include <vector>

#include "adapt/boundary.hpp"
#include "mesh/mesh.hpp"

namespace aniso {

class DiscreteSurface final : public SurfaceGeometry {
 public:
  /// `angle_deg` as BoundaryOptions::angle_deg (a fold beyond it is a ridge); `detect_angles`
  /// false: only refs and listed edges make ridges.
  DiscreteSurface(const Mesh& mesh, double angle_deg, bool detect_angles);
  Vec3 project(const Vec3& x, int patch = -1) const override;
  Vec3 normal(const Vec3& x, int patch = -1) const override;
  SurfaceCurvature curvature(const Vec3& x) const override;
  bool holds_curves() const override { return false; }
  /// The input triangle nearest x (within `patch` when ≥ 0) and the barycentric coordinates
  /// of the nearest point on it: what a field given at the input's vertices is read with.
  Index locate(const Vec3& x, double w[3], int patch = -1) const {
    const Hit h = nearest(x, patch);
    for (int k = 0; k < 3; ++k) w[k] = h.w[k];
    return h.tri;
  }
  Index vertex_of(Index t, int k) const { return tri_[3 * t + k]; }
  Index n_triangles() const { return static_cast<Index>(tri_.size() / 3); }
  /// The patch of input triangle t: the triangles reachable from it across smooth edges (a
  /// ridge bounds a patch). The working mesh carries patches as its triangle refs, so that a
  /// point is projected onto its own side of a ridge (both sides are equally near along it).
  int patch(Index t) const { return patch_[t]; }
  int n_patches() const { return static_cast<int>(patch_ref_.size()); }
  /// The input ref of patch p.
  int patch_ref(int p) const { return patch_ref_[p]; }

 private:
  struct Hit {
    Index tri = kNone;
    double w[3] = {1, 0, 0};
  };
  /// The input triangle nearest x and the barycentric coordinates of the nearest point on it.
  Hit nearest(const Vec3& x, int patch) const;
  Hit nearest_by_grid(const Vec3& x, int patch) const;
  /// The walk from triangle t (within `patch` when ≥ 0); false when it ends farther than `far` from x.
  bool walk(const Vec3& x, Index t, int patch, double far, Hit& hit) const;
  SurfaceCurvature curvature_on(Index t, const double w[3]) const;
  Vec3 corner(Index t, int k) const { return Vec3::load(&xyz_[3 * static_cast<size_t>(tri_[3 * t + k])]); }

  std::vector<double> xyz_;
  std::vector<Index> tri_;
  std::vector<double> corner_normal_;  ///< 3 per corner (3 corners per triangle)
  std::vector<double> corner_shape_;   ///< the side's shape operator (Sym3, 6) per corner
  std::vector<Index> neighbour_;       ///< per triangle edge k (corner k to k + 1): the triangle across, or kNone
  std::vector<Index> v2t_start_, v2t_;  ///< the triangles around each vertex
  mutable Index last_ = kNone;          ///< where the last walk ended
  std::vector<int> patch_, patch_ref_;
  // the grid of triangles by bounding box
  Vec3 lo_;
  double cell_ = 1;
  int n_[3] = {1, 1, 1};
  std::vector<Index> cell_start_, cell_tris_;
  mutable std::vector<std::uint32_t> seen_;
  mutable std::uint32_t gen_ = 0;
};

}  // namespace aniso
