#pragma once
/// The input metric as a field: P1 interpolation of the vertex metrics on the input
/// (background) mesh, log-Euclidean by default.
///
/// log-Euclidean: M(p) = exp(Σ w_i log M_i), w the barycentric weights of p in the background
/// cell holding it (Arsigny et al.): the result stays SPD, determinants are interpolated
/// geometrically and the rule commutes with rotations. The logarithms are computed once per
/// background vertex, so a sample costs one walk and one exponential; where the cell's metrics
/// are all equal (a constant region) the stored metric is returned as it is, bit for bit.
/// size: M(p) = (Σ w_i M_i^{-1/2})^{-2}, linear in the sizes: when the sizes vary linearly
/// between samples (boundary layers, gradation) it reproduces them exactly, where the
/// log-Euclidean mean underestimates them (by 22% mid-way between sizes 1 and 4.3).
/// Sampling the *background* rather than the current edge's endpoints makes every new vertex see
/// the field as given, however many splits and moves it took to get there.
#include <type_traits>
#include <vector>

#include "mesh/adjacency.hpp"
#include "mesh/locate.hpp"
#include "mesh/locate_3d.hpp"
#include "mesh/mesh.hpp"
#include "model/metric_field.hpp"

namespace aniso {

/// How the metric between background vertices is interpolated.
enum class MetricInterpolation {
  kLogEuclidean,  ///< exp(Σ w_i log M_i): geometric in sizes (the default)
  kSize,          ///< (Σ w_i M_i^{-1/2})^{-2}: linear in sizes, exact for linearly graded sizes
};

/// The point locator of a mesh of dimension D.
template <int D>
using CellLocator = std::conditional_t<D == 2, TriangleLocator, TetLocator>;

template <int D>
class BackgroundMetric final : public MetricField<D> {
 public:
  /// `metric`: stride sym_size(D) per vertex of `mesh` (dim D, cells of D + 1 vertices), SPD
  /// (validated by the caller). The mesh is copied; `adjacency` (optional) is its cell
  /// adjacency when the caller has built it already.
  BackgroundMetric(const Mesh& mesh, const std::vector<double>& metric,
                   MetricInterpolation scheme = MetricInterpolation::kLogEuclidean,
                   const CellAdjacency* adjacency = nullptr);
  MetricSample<D> eval(const Vec<D>& p, Index hint) const override;
  /// For a model that never reads a sample's logarithm (the plain mean of the 2D default): the
  /// size rule's samples are then made without it (left zero), saving a logarithm per sample.
  void skip_logarithms() { logs_ = false; }
  /// A background cell containing vertex v of the background mesh (a hint for it).
  Index vertex_hint(Index v) const { return locator_.adjacency().vertex_cell[v]; }

 private:
  static constexpr int kN = sym_size(D);
  std::vector<double> xyz_;
  std::vector<Index> cells_;
  MetricInterpolation scheme_;
  bool logs_ = true;
  std::vector<double> metric_;       ///< M_i, stride kN
  std::vector<double> transformed_;  ///< log M_i or M_i^{-1/2}, stride kN
  CellLocator<D> locator_;
};

}  // namespace aniso
