#pragma once
/// Metric complexity C = ∫_Ω √det M(x) dx: the continuous counterpart of the number of
/// elements. A mesh that is unit for M has about N = C / |K_unit| elements, |K_unit| the
/// volume of the regular simplex of unit edges (√3/4 in 2D, √2/12 in 3D).
///
/// Quadrature: inside each cell M(x) is the log-Euclidean interpolation of the vertex metrics,
/// whose determinant is exactly the geometric interpolation of the vertex determinants:
///   √det M(x) = exp(Σ_i φ_i(x) · ½ ln det M_i),  φ_i the barycentric coordinates,
/// so no matrix logarithm is needed. That exponential of a linear function is integrated with
/// the symmetric degree-2 rule (3 interior points on triangles, 4 on tetrahedra): exact for a
/// constant metric, relative error O(Δ³) for a density ratio e^Δ across a cell.
#include <vector>

#include "core/types.hpp"
#include "mesh/mesh.hpp"

namespace aniso {

/// Elements of a unit mesh per unit of complexity: 4/√3 in 2D, 12/√2 in 3D.
double unit_elements_per_complexity(int dim);

/// N ≈ unit_elements_per_complexity(dim) · C: the expected element count of a unit mesh.
inline double expected_element_count(int dim, double complexity) {
  return unit_elements_per_complexity(dim) * complexity;
}

/// C over the cells (stride dim + 1: triangles in 2D, tetrahedra in 3D; a cell whose first
/// index is negative is dead and skipped) of a mesh with coordinates `xyz` (stride dim) and
/// vertex metrics `metrics` (stride sym_size(dim), 1/length²). Dimensionless. Cell volumes
/// are taken unsigned.
double metric_complexity(int dim, const std::vector<double>& xyz, const std::vector<Index>& cells,
                         const std::vector<double>& metrics);

/// The same over a planar (dim 2, triangles) or volume (dim 3, tetrahedra) mesh.
double metric_complexity(const Mesh& mesh, const std::vector<double>& metrics);

/// The median over the edges of a planar or volume mesh of metric_log_ratio between each edge's
/// two end metrics (stride sym_size(mesh.dim)); 0 without edges. Of order 1 or below where the
/// field is nearly constant across the elements; on the randomized stress (1000 cases) every
/// run that ended outside [0.3, 3] × the metric's element count had at least 2.69: there the
/// field changes within one element. A sign, not a separator: the runs that met their targets
/// had 0.48 as their typical median (graded 2D), up to 1.65 graded and 2.58 ungraded.
double median_edge_log_ratio(const Mesh& mesh, const std::vector<double>& metrics);

/// The factor s such that s·M has an expected element count `target_elements`:
/// s = (N / N(C))^(2/dim), since √det(sM) = s^(dim/2) √det M. complexity, target > 0.
double complexity_scale_factor(int dim, double complexity, double target_elements);

/// Multiplies every metric of the field (stride sym_size(dim)) by complexity_scale_factor, so
/// that a unit mesh of the result has about `target_elements` elements. `complexity` is the
/// current C of the field (from metric_complexity).
void scale_to_elements(std::vector<double>& metrics, int dim, double complexity, double target_elements);

}  // namespace aniso
