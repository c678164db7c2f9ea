#pragma once
/// Point location in a tetrahedral mesh by walking the adjacency (the 3D counterpart of
/// locate.hpp).
///
/// The walk starts from a hint tetrahedron (the caller keeps one per query stream, e.g. the
/// tetrahedron that held a neighbouring point) and crosses, at each step, a face that has the
/// query point strictly on its outer side (exact orient3d). The faces are tried in an order that
/// rotates with the step count, which breaks the cycles a fixed order can fall into on
/// non-Delaunay meshes. When the walk reaches the domain boundary with the point still outside,
/// or exceeds its step budget, a bucket grid of tetrahedra finds the containing one, or failing
/// that the one whose clamped point is nearest. Points a round-off outside the domain get the
/// tetrahedron closest to them, with barycentric weights clamped to it.
#include <array>
#include <vector>

#include "core/types.hpp"
#include "mesh/adjacency.hpp"

namespace aniso {

struct TetLocation {
  Index tet = kNone;
  std::array<double, 4> bary{};  ///< barycentric weights, each in [0, 1], summing to 1
  bool inside = false;           ///< false: the point is outside and was projected
};

class TetLocator {
 public:
  /// Copies nothing: `xyz` (stride 3) and `tets` (stride 4, positively oriented) must outlive
  /// the locator.
  TetLocator(const std::vector<double>& xyz, const std::vector<Index>& tets);
  /// The same with the adjacency of `tets` already built (build_adjacency(tets, 4, n)).
  TetLocator(const std::vector<double>& xyz, const std::vector<Index>& tets, CellAdjacency adjacency);

  /// Locates p starting from `hint` (any tetrahedron index, or kNone).
  TetLocation locate(const double* p, Index hint) const;

  const CellAdjacency& adjacency() const { return adj_; }

 private:
  TetLocation nearest(const double* p) const;
  /// Barycentric weights of p in t; clamped (negative weights dropped) when outside.
  TetLocation weights_in(Index t, const double* p) const;
  void bucket_range(Index t, int lo[3], int hi[3]) const;
  int bucket_of(double x, int axis) const;

  const std::vector<double>& xyz_;
  const std::vector<Index>& tet_;
  CellAdjacency adj_;
  double lo_[3]{}, cell_[3]{};
  int n_[3] = {1, 1, 1};
  std::vector<Index> bucket_start_, bucket_items_;
};

}  // namespace aniso
