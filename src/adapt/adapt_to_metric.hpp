#pragma once
/// Library entry point of metric-driven adaptation: what `aniso adapt` runs, for planar triangle
/// meshes and tetrahedral meshes alike.
///
/// Steps: validate the mesh and the metric (SPD, finite, one per vertex), clip the metric to
/// [hmin, hmax] and the aspect limit, limit its gradation on the input mesh, make the (clipped,
/// graded) input the background field, adapt, and return the new mesh with the field sampled
/// at its vertices.
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "adapt/adapt.hpp"
#include "adapt/summary.hpp"
#include "core/log.hpp"
#include "core/timer.hpp"
#include "mesh/mesh.hpp"
#include "metric/gradation.hpp"
#include "model/background_metric.hpp"

namespace aniso {

struct AdaptToMetricOptions {
  double hmin = 0.0;                                            ///< smallest size (0: none)
  double hmax = std::numeric_limits<double>::infinity();        ///< largest size (inf: none)
  double max_aspect = std::numeric_limits<double>::infinity();  ///< largest/smallest size
  double hgrad = 1.3;                                           ///< gradation β; ≤ 0 turns it off
  /// Mixed space by default: sizes grow with the distance per principal direction, which keeps
  /// turning stretched fields (polar-1) from collapsing their long sizes (metric/gradation.hpp).
  GradationSpace hgrad_space = GradationSpace::kMixed;
  double hausd = 0.01;            ///< boundary Hausdorff bound
  double angle_deg = 45.0;        ///< ridge angle
  bool detect_angles = true;      ///< --no-angle / -nr: false
  MetricInterpolation interpolation = MetricInterpolation::kLogEuclidean;
  bool check_each_phase = false;  ///< run check_mesh after every phase
  /// Edges longer than this (in the metric) are split, shorter than its inverse collapsed: √2
  /// makes unit meshes; a smaller value trades more elements for a narrower length spread.
  double split_length = 1.4142135623730951;
  /// A metric whose expected unit mesh has more elements than this is refused before any work
  /// (the vertex asking for the smallest size is named): a stray tensor or a tiny --hmax would
  /// otherwise refine for minutes into many gigabytes.
  double max_elements = 5e7;
  /// The same bound in megabytes of peak memory (MMG's -m), by kBytesPerElement; 0: none.
  double max_memory_mb = 0;
  bool insert = true, swap = true, move = true;  ///< the operators that may run (MMG's -noinsert, …)
  /// Every boundary facet and vertex kept as it is (MMG's -nosurf): treated as required during
  /// the run, not marked required in the output.
  bool freeze_boundary = false;
  /// The metric is prepared already (prepare_adaptation_input: Hausdorff sizes, clip, gradation
  /// done on the whole mesh): only its size is checked. The parts of a distributed run are so — on a
  /// part, the frozen cuts would count as boundary and get Hausdorff sizes of their own.
  bool metric_prepared = false;
  /// Refine passes before the engine gives up (0: its own limit, 60 in 2D, 40 in 3D).
  int max_passes = 0;
  /// The polish after the refine passes (swaps, smoothing for quality, slivers, the worst
  /// elements): off for a mesh that is only a step to another (a distributed run's coarse stage).
  bool polish = true;
  std::string mesh_source = "input mesh";  ///< names the mesh in error messages
  Log log;
  /// Progress of a long run (the Python module's callback): called after every engine phase
  /// with its name and the mesh's current cell and vertex counts. May throw to stop the run.
  std::function<void(const char* phase, Index cells, Index vertices)> on_phase;
};

struct AdaptToMetricResult {
  Mesh mesh;                   ///< the adapted mesh
  std::vector<double> metric;  ///< the field at its vertices (stride sym_size(dim))
  MeshSummary before, after;   ///< input (against the input metric) and output
  PhaseTimes times;            ///< seconds per phase, including preparation
  AdaptResult engine;          ///< operator counts, passes, convergence
  /// Empty when the targets were met; else why not (exit code 1 of the CLI).
  std::string unmet;
  double expected_elements = 0;  ///< the metric's estimate of the unit mesh's count (∫√det M)
  /// Largest distance of a boundary edge (3D: face) from the curved reconstruction through it.
  double boundary_deviation = -1;
};

/// Bytes of memory per output element at the peak of a run, measured (bench/RESULTS.md): what
/// the estimate printed before a run is made of.
constexpr double kBytesPerElement[4] = {0, 0, 220, 520};
/// Output elements per second of one adaptation pass from a coarse start, measured the same way
/// (a run from a mesh already close to the field is faster): the time printed before a run.
constexpr double kElementsPerSecond[4] = {0, 0, 70000, 20000};

/// Adapts a mesh of dimension D (2: planar triangles, 3: tetrahedra) to the vertex metric
/// `metric` (stride sym_size(D), the Medit order). `metric_source` names the metric in error
/// messages. Throws InputError on bad input.
template <int D>
AdaptToMetricResult adapt_to_metric(const Mesh& mesh, std::vector<double> metric, const std::string& metric_source,
                                    const AdaptToMetricOptions& options);
/// The same, by the mesh's dimension; InputError when it is neither a planar triangle mesh nor
/// a tetrahedral mesh.
AdaptToMetricResult adapt_to_metric(const Mesh& mesh, std::vector<double> metric, const std::string& metric_source,
                                    const AdaptToMetricOptions& options);

/// What adapt_to_metric<D> does to its input before the engine runs: checks the mesh (InputError
/// naming options.mesh_source), validates the metric and the options, adds the curved boundary's
/// Hausdorff sizes, clips the field to [hmin, hmax] and the aspect limit and grades it, in place;
/// refuses a field asking for more than max_elements (or max_memory_mb), as adapt_to_metric does.
void prepare_adaptation_input(const Mesh& mesh, int dim, std::vector<double>& metric, const std::string& metric_source,
                              const AdaptToMetricOptions& options);

/// The summary of a planar or tetrahedral mesh against vertex metrics, as `aniso stats` prints it.
MeshSummary summarize_with_metric(const Mesh& mesh, const std::vector<double>& metric);

/// Per-cell quality in the vertex metrics (the summary's model), for pictures and VTU.
std::vector<double> cell_qualities(const Mesh& mesh, const std::vector<double>& metric);

}  // namespace aniso
