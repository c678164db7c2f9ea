#pragma once
/// Hessian → metric: the metrics that minimise the P1 interpolation error of a function whose
/// Hessian H is known (exact, or recovered, recovery.hpp) at the vertices. Pure functions.
///
/// Error model (the continuous mesh of Loseille–Alauzet). A mesh that is unit for M interpolates u
/// with a local error density, in terms of the eigenvalues x_i = λ_i/μ_i of M^(−1/2)|H|M^(−1/2)
/// (λ_i those of |H|, μ_i those of M, in a common frame):
///   value error     e(x)   ≈ c  · Σ_i x_i
///   gradient error  e₁(x)² ≈ c₁ · Σ_i λ_i x_i        (= tr(M^(−1/2) H² M^(−1/2)) where x_i are equal)
/// The L^p norm of the value error is ∫ e^p, that of the gradient error ∫ (e₁²)^(p/2): both are
/// min ∫ w (Σ_i x_i)^q with q = p and w = 1 (value), q = p/2 and w = (tr|H|/d)^q (gradient).
/// The H1 semi-norm is the gradient error with p = 2, hence q = 1.
/// Why |H| and not H² for the gradient (D'Azevedo–Simpson's form): on an element with edge vectors
/// a_k, ∇(u − Πu) ≈ H a only where the element is isotropic in M^(−1/2)|H|M^(−1/2) (x_i equal).
/// Otherwise the interpolant of the quadratic aliases: on the unit element of M, ½ξᵀH̃ξ sampled
/// at three vertices 120° apart has a linear part of size |H̃ − tr(H̃)/d I| in ξ, which M^(1/2)
/// stretches by the element's aspect ratio. A triangle h_t long and h_n thin along a curvature
/// H_tt gets a gradient error H_tt h_t²/h_n across it, which tr(H² M⁻¹) = Σ λ_i² h_i² misses: the
/// H² metric (aspect λ₂/λ₁) measured 0.82 in H1 on tanh(50(r − 0.25)) at N = 4000, worse than the
/// L2 metric's mesh (0.60); the optimum keeps |H|'s shape, aspect √(λ₂/λ₁), like the value error,
/// and only the density differs (Mirebeau's optimal shapes are the same for both; H1 0.60 there).
/// Metrics (d the dimension, eigen-decomposition T = R diag(λ) Rᵀ, M = R diag(μ) Rᵀ):
///   - max norm, error ε:  M = c/ε |H| (value; c = 2/9 in 2D, 9/32 in 3D, the constants of the
///     bound ‖u − Πu‖∞,K ≤ c max_edges eᵀ|H|e) or M = c₁/(d ε²) tr|H| |H| (gradient; c₁ = 1/3 in
///     2D, 3/8 in 3D: the squared circumradius of the unit regular simplex, exact for an isotropic
///     H, where ∇(u − Πu) = λ(x − circumcentre)).
///   - L^q optimal for a complexity C (Loseille–Alauzet), T = |H|:
///       M = K w^(2/(2q+d)) det(T)^(−1/(2q+d)) T,    K set so that ∫ √det M = C;
///     q → ∞ gives M = K w^(1/q) T, the max-norm shape.
///   - size bounds: with μ_i ∈ [1/hmax², 1/hmin²] the optimum is not the clipped formula where a
///     bound is active. The field functions solve the bounded problem per point exactly (the
///     Karush–Kuhn–Tucker conditions of min ∫ (Σ λ_i/μ_i)^q subject to ∫ √Πμ_i = C and the bounds,
///     convex in ln μ for q ≥ 1): free eigenvalues keep λ_i/μ_i equal, the bound ones sit on the
///     bound. Why it matters: a layer u(x) = tanh(60x) has a rank-one Hessian; the formula gives
///     det T = 0 (so infinite sizes along the layer and an infinite weight across it), and after
///     clipping the weight is set by the round-off λ₁ of the recovered Hessian. With μ₁ = 1/hmax²
///     imposed, the optimum across the layer is the 1D L^q formula μ₂ ∝ λ₂^(2q/(2q+1)).
///
/// Elements ↔ complexity. `target_elements` N counts simplices (triangles in 2D, tetrahedra in
/// 3D). A unit mesh of M has N ≈ C / |K_unit| elements (complexity.hpp): N = (4/√3) C in 2D,
/// N = (12/√2) C in 3D. The complexity is integrated with metric_complexity (log-Euclidean P1
/// interpolation of the vertex metrics), the same quadrature that measures the result.
///
/// Pipeline of hessian_metric_field: T = |H| per vertex (isotropic on request) and the weight → per-point
/// optimum for a scale K → maximal aspect ratio (clip.hpp) → gradation (gradation.hpp) →
/// complexity; K is found by a safeguarded secant on ln C(ln K) (C grows with K: each step only
/// raises eigenvalues) until C is within `complexity_tolerance` of the target, so the count still
/// meets N after gradation. A T that is zero everywhere gives the hmax metric (no division by 0).
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "core/vec.hpp"
#include "mesh/mesh.hpp"
#include "metric/clip.hpp"
#include "metric/gradation.hpp"
#include "metric/eigen.hpp"

namespace aniso {

/// Which error a Hessian metric controls: the function's value or its gradient.
enum class ErrorQuantity { kValue, kGradient };

/// |H| = R |Λ| Rᵀ (units of H: u/length²).
template <int D>
Sym<D> abs_sym(const Sym<D>& h) {
  return sym_apply(h, [](double x) { return std::fabs(x); });
}

/// c of the max-norm value metric: 2/9 (dim 2), 9/32 (dim 3).
double max_norm_constant(int dim);
/// c₁ of the max-norm gradient metric: 1/3 (dim 2), 3/8 (dim 3).
double gradient_max_norm_constant(int dim);

/// c/ε |H|: the max-norm metric for the value error ε > 0 (units of u). No bounds applied.
template <int D>
Sym<D> max_norm_metric(const Sym<D>& h, double eps) {
  return (max_norm_constant(D) / eps) * abs_sym(h);
}

/// c₁/(d ε²) tr|H| |H|: the max-norm metric for the gradient error ε > 0 (u/length). No bounds.
template <int D>
Sym<D> gradient_max_norm_metric(const Sym<D>& h, double eps) {
  const Sym<D> a = abs_sym(h);
  double tr = 0;
  for (int k = 0; k < D; ++k) tr += a(k, k);
  return (gradient_max_norm_constant(D) * tr / (D * eps * eps)) * a;
}

/// K det(T)^(−1/(2q+d)) T: the unbounded L^q formula at one point for a PSD error tensor T with
/// det T > 0 (else the result is not finite) and q > 0 (q = +inf gives K T).
template <int D>
Sym<D> lp_metric(const Sym<D>& t, double q, double k) {
  if (std::isinf(q)) return k * t;
  const SymEigen<D> e = sym_eigen(t);
  double det = 1;
  for (double l : e.values) det *= l;
  return (k * std::pow(det, -1.0 / (2.0 * q + D))) * t;
}

/// Eigenvalues μ (1/length²) of the bounded L^q optimum at one point: T has eigenvalues λ ≥ 0,
/// the scale is ln K (K as in lp_metric: where no bound is active μ_i = K det(T)^(−1/(2q+d)) λ_i),
/// and every μ_i must lie in [lo, hi] (0 < lo ≤ hi ≤ inf). q = +inf: μ_i = clamp(K λ_i, lo, hi).
template <int D>
std::array<double, D> bounded_lp_eigenvalues(const std::array<double, D>& lambda, double log_k, double q,
                                             double lo, double hi);

/// Options of hessian_metric_field. Sizes are in mesh units.
struct HessianMetricOptions {
  ErrorQuantity quantity = ErrorQuantity::kValue;
  /// p > 0 of the L^p norm minimised (+inf: the max norm). For the gradient, the L^p norm of |∇e|.
  double norm = 2.0;
  /// N > 0: scale to a unit mesh of about N elements (simplices). 0: use `error`.
  double target_elements = 0.0;
  /// ε > 0, used when target_elements is 0: the max-norm error (value: units of u; gradient:
  /// u/length). Only with norm = +inf (an L^p error target has no closed-form scale).
  double error = 0.0;
  /// BAMG's -iso: T replaced by λmax(T)·I (isotropic sizes from the largest curvature).
  bool isotropic = false;
  /// hmin, hmax, maximal aspect ratio. An infinite hmax is replaced by the largest extent of the
  /// mesh's bounding box: a bound is needed where T is rank-deficient (see above).
  ClipOptions clip;
  double hgrad = 1.3;                ///< gradation β (≥ 1; ≤ 0 turns it off)
  /// Metric space by default here: a Hessian metric's anisotropy near features that meet the
  /// boundary obliquely (f2's layer) is tempered by it, and the count then matches the estimate
  /// (mixed space: f2 at N = 4000 came out with 1.5 N elements and a 2.5x larger L2 error).
  GradationSpace hgrad_space = GradationSpace::kMetric;
  double complexity_tolerance = 0.005;  ///< relative; the scale search stops within it
  int max_rounds = 16;               ///< scale evaluations (each: optimum, aspect, gradation)
};

struct HessianMetricResult {
  std::vector<double> metric;  ///< n_vertices * sym_size(dim), 1/length²
  double complexity = 0;       ///< ∫ √det M of the result
  double expected_elements = 0;  ///< unit_elements_per_complexity(dim) · complexity
  double log_scale = 0;        ///< ln K of the result
  double hmax = 0;             ///< the hmax used (the bounding-box extent when none was given)
  int rounds = 0;              ///< scale evaluations done
  bool zero_tensor = false;    ///< T vanished at every vertex: the result is the hmax metric
  /// Empty when the target was met (or no target was asked); else why not, e.g. the hmax
  /// sizes alone already need more elements than N.
  std::string unmet;
};

/// Throws InputError naming the option (--target, --err, --norm, --hmin, ...) when an option is
/// out of range: N ≤ 0 with no ε, ε ≤ 0 with no N, p ≤ 0 or NaN, ε with a finite p, bad bounds.
void check_hessian_metric_options(const HessianMetricOptions& options);

/// The metric at every vertex of a planar triangle mesh (dim 2) or a tetrahedral mesh (dim 3)
/// from the Hessians `hessians` (n_vertices * sym_size(dim), Sym order, units u/length²).
/// Throws InputError for bad options, a Hessian count that does not match, or a non-finite
/// Hessian (naming the vertex 1-based).
HessianMetricResult hessian_metric_field(const Mesh& mesh, const std::vector<double>& hessians,
                                         const HessianMetricOptions& options);

}  // namespace aniso
