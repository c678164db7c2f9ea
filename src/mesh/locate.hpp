#pragma once
/// Point location in a planar triangle mesh by walking the adjacency.
///
/// The walk starts from a hint triangle (the caller keeps one per query stream, e.g. the
/// triangle that contained a neighbouring point) and crosses, at each step, an edge that has
/// the query point strictly on its outer side (exact orientation tests). On a convex or
/// non-convex domain the walk may reach the boundary with the point still outside the current
/// triangle: the point is then outside the mesh (or in a concave pocket), and the locator falls
/// back to a bucket grid search for the nearest triangle. Points a round-off outside the domain
/// get the triangle that contains their projection, with barycentric weights clamped to it.
#include <array>
#include <vector>

#include "core/types.hpp"
#include "mesh/adjacency.hpp"

namespace aniso {

struct Location {
  Index triangle = kNone;
  std::array<double, 3> bary{};  ///< barycentric weights, each in [0, 1], summing to 1
  bool inside = false;           ///< false: the point is outside and was projected
};

class TriangleLocator {
 public:
  /// Copies nothing: `xyz` (stride 2) and `triangles` (stride 3) must outlive the locator.
  TriangleLocator(const std::vector<double>& xyz, const std::vector<Index>& triangles);
  /// The same with the adjacency of `triangles` already built (build_adjacency).
  TriangleLocator(const std::vector<double>& xyz, const std::vector<Index>& triangles, CellAdjacency adjacency);

  /// Locates p starting from `hint` (any valid triangle index, or kNone).
  Location locate(const double* p, Index hint) const;

  const CellAdjacency& adjacency() const { return adj_; }

 private:
  Location nearest(const double* p) const;
  /// Squared distance from p to the outside of the block of buckets within `ring` of (bi, bj)
  /// (+inf on sides at the grid's border).
  double block_clearance2(const double* p, int bi, int bj, int ring) const;
  Location clamp_to(Index t, const double* p) const;

  const std::vector<double>& xyz_;
  const std::vector<Index>& tri_;
  CellAdjacency adj_;
  // bucket grid of triangle ids by bounding box, for the fallback search
  double lo_[2]{}, cell_[2]{};
  int nx_ = 1, ny_ = 1;
  std::vector<Index> bucket_start_, bucket_items_;
};

}  // namespace aniso
