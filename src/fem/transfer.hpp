#pragma once
/// Transfer of P1 vertex fields from one planar triangle mesh to another (or to any points), or
/// from one tetrahedral mesh to another, by point location in the source mesh and linear
/// interpolation in the containing cell.
///
/// Location (mesh/locate.hpp TriangleLocator): a visibility walk across the source adjacency,
/// started from the triangle of the previously located point; the points are visited in Hilbert
/// order of their coordinates (or in their given order), so consecutive points are close and the
/// walk usually takes a step or two. Points outside the source mesh (new boundary vertices of a
/// curved or refined boundary, round-off) get the value at their closest point of the mesh, via
/// the locator's bucket fallback. Exact (to round-off) for fields linear over the source mesh's
/// convex hull at every point inside it.
#include <cstdint>
#include <string>
#include <vector>

#include "core/types.hpp"
#include "mesh/locate.hpp"
#include "mesh/locate_3d.hpp"
#include "mesh/mesh.hpp"

namespace aniso {

enum class PointOrder {
  kHilbert,  ///< sort the points along a Hilbert curve first (robust to any numbering)
  kGiven,    ///< visit them in the given order (when it is already spatially coherent)
};

struct TransferOptions {
  PointOrder order = PointOrder::kHilbert;
};

struct TransferStats {
  Index n_points = 0;
  Index n_outside = 0;            ///< points outside the source mesh, given their projection's value
  double max_outside_distance = 0;  ///< largest distance from such a point to the mesh (length)
};

/// Position of the cell (x, y) (each < 2^bits, bits in [1, 32]) along the Hilbert curve of order
/// `bits` over the 2^bits × 2^bits grid, starting at (0, 0) and ending at (2^bits − 1, 0);
/// consecutive positions are edge-adjacent cells.
std::uint64_t hilbert_index(std::uint32_t x, std::uint32_t y, int bits);

/// The permutation that visits planar points (stride 2) along a Hilbert curve over their bounding
/// box, on a 2^16 × 2^16 grid (points in one grid cell keep their input order). O(n log n).
std::vector<Index> hilbert_order(const std::vector<double>& xy);

/// Interpolates P1 fields of a planar triangle mesh at arbitrary points; reusable across calls
/// (builds the locator once). `mesh` must outlive the interpolator.
class P1Interpolator {
 public:
  /// Throws InputError unless `mesh` is a valid planar triangle mesh (sizes, indices, no
  /// degenerate triangle needed for location).
  explicit P1Interpolator(const Mesh& mesh);

  /// Location of p (2 coordinates), walking from `hint` (a triangle, or kNone).
  Location locate(const double* p, Index hint) const { return locator_.locate(p, hint); }

  /// values (n_vertices * ncomp) at `points` (stride 2) → n_points * ncomp, per `options`.
  std::vector<double> interpolate(const std::vector<double>& values, int ncomp, const std::vector<double>& points,
                                  const TransferOptions& options = {}, TransferStats* stats = nullptr) const;

  const Mesh& mesh() const { return mesh_; }

 private:
  const Mesh& mesh_;
  TriangleLocator locator_;
};

/// The 3D counterpart of P1Interpolator: P1 fields of a tetrahedral mesh at arbitrary points
/// (stride 3), located by TetLocator (its own positively oriented copy of the tetrahedra, so a
/// mesh of either orientation will do). `mesh` must outlive the interpolator.
class TetInterpolator {
 public:
  /// Throws InputError unless `mesh` is a valid tetrahedral mesh without degenerate cells.
  explicit TetInterpolator(const Mesh& mesh);
  TetInterpolator(const TetInterpolator&) = delete;  // the locator refers to tets_
  TetInterpolator& operator=(const TetInterpolator&) = delete;

  /// values (n_vertices * ncomp) at `points` (stride 3) → n_points * ncomp, per `options`.
  std::vector<double> interpolate(const std::vector<double>& values, int ncomp, const std::vector<double>& points,
                                  const TransferOptions& options = {}, TransferStats* stats = nullptr) const;

  const Mesh& mesh() const { return mesh_; }

 private:
  const Mesh& mesh_;
  std::vector<Index> tets_;
  TetLocator locator_;
};

/// The tetrahedra of `mesh` (checked as the fem layer checks, InputError naming `who`), each
/// listed with positive orientation (two vertices swapped where it was negative), as TetLocator
/// needs them: a mesh read from a file may have either.
std::vector<Index> positively_oriented_tetrahedra(const Mesh& mesh, const std::string& who);

/// The P1 field `values` (from.n_vertices * ncomp, vertex-major: the ncomp values of vertex 0,
/// then vertex 1, ...) of the mesh `from` at the vertices of `to` (to.n_vertices * ncomp, same
/// layout): planar triangle meshes, or tetrahedral meshes (located by TetLocator in 3D Hilbert
/// order, either orientation accepted). Throws InputError for other meshes, a target of the
/// other dimension, a wrong values size, ncomp < 1.
std::vector<double> transfer_p1(const Mesh& from, const std::vector<double>& values, int ncomp, const Mesh& to,
                                const TransferOptions& options = {}, TransferStats* stats = nullptr);

}  // namespace aniso
