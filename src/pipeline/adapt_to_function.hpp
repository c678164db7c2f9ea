#pragma once
/// The a priori loop: adapt a planar mesh to a known function f so that its P1 interpolant is
/// (near-)optimal for a target element count or error.
///
/// k cycles (default 5) of
///   1. f at the current vertices, and the error tensors (function_hessian.hpp): the Hessian
///      recovered from the vertex values (default) or the exact one, strengthened where the
///      element samples show an error the vertex Hessians do not explain (coarse-start features);
///   2. the Hessian metric (hessian_metric.hpp): bounded L^p optimum (or max norm) scaled to the
///      requested count after aspect limit and gradation;
///   3. adapt_to_metric (the engine) to that metric, on the current mesh;
///   4. stats of the new mesh: elements, vertices, edges in band, quality, the interpolation error
///      sampled on it (interpolation_error.hpp, a light rule), seconds.
/// Count feedback: the engine makes 1.0–1.15 elements per element of the metric's estimate
/// (N = (4/√3) ∫√det M). When the ratio r_k = elements / estimate of cycle k is within 5% of
/// r_(k−1), it is the engine's stationary behaviour for this function and cycle k+1 asks for
/// N / r_k, so the final mesh has N elements rather than N·r; otherwise (the mesh still moving
/// towards the function's metric, extra elements left behind) the next cycle asks for N.
#include <functional>
#include <string>
#include <vector>

#include "adapt/adapt_to_metric.hpp"
#include "expr/expr.hpp"
#include "mesh/mesh.hpp"
#include "metric/hessian_metric.hpp"
#include "pipeline/function_hessian.hpp"
#include "pipeline/interpolation_error.hpp"

namespace aniso {

struct CycleStats {
  int cycle = 0;                       ///< 1-based
  Index elements = 0, vertices = 0;
  double requested_elements = 0;       ///< the N the metric was scaled to this cycle
  double metric_elements = 0;          ///< (4/√3) ∫√det M of that metric
  Index flagged = 0;                   ///< under-resolved elements found before this cycle's metric
  double in_band = 0, q_min = 0, q_mean = 0;
  double error_max = 0, error_l2 = 0;  ///< interpolation error of f on the new mesh
  double seconds = 0;
  bool remade = false;                 ///< made twice for the count (last_cycle_count_tolerance)
  std::string unmet;                   ///< the metric's or the engine's unmet targets, if any
};

/// The gradation of the a priori loop (and `aniso adapt --function`) unless told otherwise: 1.5, not the 1.3 of metric
/// adaptation (MMG's default). Graded at 1.3, a thin layer's halo takes much of a small budget:
/// from 20x20, the circular front tanh(50(r − 0.25)) had L2 errors 1.4e-2, 5.6e-3, 1.7e-3, 2.6e-4
/// at N = 1000, 2000, 4000, 16000, and 9.9e-3, 2.8e-3, 1.1e-3, 2.4e-4 at 1.5; a layer of width
/// 1/200 5.8e-4 → 3.6e-4 at 4000; f2 within ±10% (and 2.0e-5 → 1.1e-5 at 1000); three smooth or
/// singular functions within 4%. Counts stayed within 12% of N over f2 and the front from 20², 40²
/// and 100² starts, N = 1000–64000 (at 1.3: 18%; at 1.8, BAMG adaptmesh's ratio: 19%, with lower
/// errors still on the front). The solve loop keeps 1.3: at 1.8 its e_tot was no better on
/// either benchmark.
constexpr double kFunctionGradation = 1.5;
/// On tetrahedra: 2.5 in the mixed space (sizes grow with distance). Why: a Hessian metric's halo
/// graded in the metric space filled the volume between the talk's layers (f =
/// tanh(10(sin 2πx cos 2πy + …))): 76% of the tetrahedra where |f| > 0.95, holding 12% of the
/// error. Measured at 44k on it (L2, with the element envelope): metric space 1.5 0.061; mixed
/// 1.3 0.051, 1.5 0.027, 2.5 0.019, none 0.017; a spherical layer at 20k 0.0142, 0.0114,
/// 0.0097, 0.0087, 0.0086; a smooth f at 10k 0.0035, 0.0037, 0.0033, 0.0032, 0.0031; an
/// oblique plane layer the same for all. 2.5 keeps most of the gain and a bound on size jumps.
constexpr double kFunctionGradation3d = 2.5;

struct FunctionAdaptOptions {
  /// The metric: target N or ε, norm p, value/gradient, iso, hmin/hmax/aspect, hgrad (here
  /// kFunctionGradation by default). The same bounds and gradation are passed to the engine.
  HessianMetricOptions metric = [] {
    HessianMetricOptions m;
    m.hgrad = kFunctionGradation;
    return m;
  }();
  /// Engine options; its hmin, hmax, max_aspect and hgrad are overwritten from `metric`.
  AdaptToMetricOptions adapt;
  FunctionHessianOptions hessian;
  int cycles = 5;                 ///< ≥ 1
  bool count_feedback = true;     ///< ask for N / r (see above)
  /// The last cycle is made once more, from the same mesh and Hessians, when its count misses
  /// the target by more than this fraction, asking for target × (asked / made) of that cycle
  /// (0: never). The feedback's ratio comes from the refining cycles (made/asked 1.2 on f2 from
  /// 20x20), the last one mostly coarsens (1.1): it landed 9% under N from 20x20, 7–10% over
  /// from 100x100. Made again with its own ratio it lands within about 3%.
  double last_cycle_count_tolerance = 0.05;
  /// How each cycle's error is measured (a light rule: the loop only reports it).
  InterpolationErrorOptions cycle_error{6, 16, 24, 5, 1, true};
  /// Called after every cycle (the CLI prints one line each).
  std::function<void(const CycleStats&)> on_cycle;
};


struct FunctionAdaptResult {
  Mesh mesh;                        ///< the last mesh
  std::vector<double> metric;       ///< the last metric at its vertices (stride 3)
  std::vector<CycleStats> cycles;
  AdaptToMetricResult last;             ///< the last engine run (summaries, times); its mesh moved out
  /// Empty when the last cycle met its targets (count within 15% of N, engine converged).
  std::string unmet;
};

/// Runs the loop on a planar triangle mesh for the function `f` (value from `f`; `exact` is the
/// expression, needed for HessianSource::kExact and may be null otherwise). Throws InputError for
/// bad options or input (see hessian_metric_field, adapt_to_metric).
FunctionAdaptResult adapt_to_function(const Mesh& mesh, const PlanarFunction& f, const Expression* exact,
                                      const FunctionAdaptOptions& options);

/// The same for an Expression of (x, y).
FunctionAdaptResult adapt_to_function(const Mesh& mesh, const Expression& f, const FunctionAdaptOptions& options);

/// One human-readable line of cycle stats.
std::string cycle_line(const CycleStats& s);

}  // namespace aniso
