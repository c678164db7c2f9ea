#pragma once
/// The error tensors of a known function on a planar mesh, for the Hessian metric: the Hessian at
/// the vertices (recovered from the vertex values, or exact from an Expression), made reliable
/// where the mesh is too coarse for vertex values to show the function.
///
/// Why vertex Hessians are not enough. A feature narrower than the elements can be invisible at
/// the vertices: on a 20×20 grid, f = tanh(60x) has f'' = 0 at x = 0 and its curvature peaks at
/// x ≈ 0.011, between the first two grid lines; the exact Hessian at the vertices is 0 and −71
/// (the peak is 2771), and a recovered one sees a blurred −400. A metric built from those asks for
/// little refinement there, and the next mesh samples the layer no better: the a priori loop
/// never finds it.
///
/// The check (every element, every cycle). f is evaluated on the barycentric lattice of order m
/// (default 6: 25 points on the edges and inside; the vertices carry no error). At each point the
/// observed P1 error e_q = f(x_q) − Πf(x_q) is compared with the error the vertex Hessians
/// predict: for u with a constant Hessian H on the element,
///   u − Πu = −½ Σ_i λ_i(x) (x_i − x)ᵀ H (x_i − x)          (exact for quadratics),
/// evaluated with H̄, the mean of the element's vertex Hessians. When max_q |e_q| exceeds
/// `flag_ratio` × max_q |ê_q| (default 2) the element is *under-resolved*: its own Hessian H_K is
/// fitted to the observed errors by least squares in that formula (3 unknowns, 25 equations),
/// i.e. the quadratic whose interpolation error on this element looks like f's; with the exact
/// Hessian source, H_K is instead the largest |H(x_q)| over the lattice points (metric
/// intersection). Each vertex of the element then takes T_i ← T_i ∩ |H_K| (the smallest PSD
/// tensor above both, by simultaneous reduction): the tensor only grows, the vertex Hessians
/// are kept where they already explain the error, and no threshold in units of f is needed (a
/// tiny H_K changes nothing once the sizes are bounded by hmax).
///
/// On tetrahedra (function_hessians_3d) the same check on the order-m lattice of the tetrahedron,
/// and with the exact source the element envelope (FunctionHessianOptions::envelope).
///
/// The tensors returned are positive semi-definite "Hessians": |H| where nothing was flagged, which
/// is all the Hessian metric takes of a signed Hessian (hessian_metric.hpp).
#include <vector>

#include "core/types.hpp"
#include "expr/expr.hpp"
#include "mesh/mesh.hpp"
#include "metric/recovery.hpp"
#include "pipeline/interpolation_error.hpp"

namespace aniso {

enum class HessianSource {
  kRecovered,  ///< least-squares (or double L2) recovery from the vertex values (default)
  kExact,      ///< the exact Hessian of the expression
};

struct FunctionHessianOptions {
  HessianSource source = HessianSource::kRecovered;
  RecoveryOptions recovery;
  bool check_elements = true;  ///< run the under-resolution check above
  int sample_order = 6;        ///< lattice order m of the check (≥ 2)
  double flag_ratio = 2.0;     ///< observed / predicted error that flags an element (> 1)
  /// Tetrahedra with the exact source: every element (flagged or not) gives its vertices the
  /// union of |H| over its lattice, the element's largest Hessian, which is what bounds its P1
  /// error (a vertex value is one sample of it); flagged elements whose union still does not
  /// explain the observed error add the rank-one tensor across ∇f (function_hessian.cpp). With
  /// the mixed-space gradation of kFunctionGradation3d, the talk's f at 44k went from L2 0.058
  /// (vertex Hessians, metric-space 1.5) to 0.019, a spherical layer at 20k from 0.0135 to
  /// 0.0087, a smooth f within 4% (bench/RESULTS.md "function-3d").
  bool envelope = false;
};

struct FunctionHessian {
  std::vector<double> vertex_values;  ///< f at the vertices
  std::vector<double> hessians;       ///< n_vertices * 3 (xx xy yy), PSD (see above), u/length²
  Index n_flagged = 0;                ///< under-resolved elements found by the check
  Index n_recovery_fallback = 0;      ///< vertices without a well-posed recovery fit
};

/// The tensors for f on a planar triangle mesh. `exact` must be given (non-null) for
/// HessianSource::kExact; f is evaluated through `f` otherwise. Throws InputError for a
/// non-planar mesh or a value that is not finite (naming the point).
FunctionHessian function_hessians(const Mesh& mesh, const PlanarFunction& f, const Expression* exact,
                                  const FunctionHessianOptions& options = {});

/// Zeroes the eigenvalues of recovered Hessians that are below the round-off of the values:
/// |λ| < 1e3 ε max|u| / h_v², h_v the shortest edge at vertex v (a Hessian differences values
/// over distances h). Why: recovering a linear field gives 1e-12-sized curvature, and a metric
/// normalised to N elements would refine that noise instead of giving the hmax mesh.
/// Planar triangle or tetrahedral meshes; `hessians` stride sym_size(dim).
void clear_roundoff_curvature(const Mesh& mesh, const std::vector<double>& values, std::vector<double>& hessians);

/// The Hessian H_K (xx xy yy) whose interpolation error −½ Σ_i λ_i (x_i − x)ᵀ H (x_i − x) best
/// fits, in least squares, the errors `errors` observed at the points `bary` (stride 3,
/// barycentric in triangle p0 p1 p2). Exact when the errors come from a quadratic.
Sym2 fit_element_hessian(const double* p0, const double* p1, const double* p2, const std::vector<double>& bary,
                         const std::vector<double>& errors);

}  // namespace aniso
