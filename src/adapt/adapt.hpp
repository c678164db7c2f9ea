#pragma once
/// The adaptation driver: named phases over the whole mesh until the edges are unit, for every
/// instantiation of the engine (driver.hpp has the phases).
///
///   classify the boundary
///   refine: split → collapse → swap → smooth, until (almost) nothing is left to split or
///           collapse
///   polish: swap → smooth (lengths, then quality) → length optimisation → worst elements,
///           until nothing changes
///   finish: compass-search optimisation of the worst elements, and the swaps it unlocks
/// Every phase looks only at the cells changed since it last ran (stamps).
#include <functional>
#include <string>

#include "adapt/engine.hpp"
#include "adapt/simplex_mesh.hpp"
#include "core/log.hpp"
#include "core/timer.hpp"

namespace aniso {

/// The driver's options. Defaults that differ by dimension were tuned per dimension on the
/// reference protocol (bench/RESULTS.md); every phase exists in both. A is the ambient
/// dimension of the mesh (3 for a surface).
template <int D, int A = D>
struct AdaptOptions {
  EngineOptions<D> engine;
  int max_passes = D == 2 ? 60 : 40;  ///< refine passes before giving up
  /// The refine passes also stop when the mesh holds more cells than this (0: no limit): a field
  /// whose directions turn within one of its long sizes has no unit mesh, and the splits it asks
  /// for grow the mesh pass after pass (seen in the randomized stress: 33x to 40x the metric's
  /// estimate at anisotropy 10^4 after 60 passes). The polish still runs on what was made.
  double max_cells = 0;
  /// Edges up to this length are split in round(L) pieces at once: repeated halving would leave
  /// lengths L/2^k, which for L = 5 means four pieces of 1.27 where five of 1.01 fit. Longer
  /// edges are halved first, so that no vertex collects the fan of a hundred splits of its
  /// opposite edge. In 3D only halving (2): the n new vertices of a k-piece split are all joined
  /// to the shell's ring, and those fans of long edges split again and again (a 10x10x10 cube
  /// went through 5 million tetrahedra to reach 90 thousand).
  double max_pieces_length = D == 2 ? 6.0 : 2.0;
  /// A split round cuts only the edges longer than this fraction of its longest one (and than
  /// split_length): the mesh is refined level by level, and the collapses and swaps of each level
  /// see a mesh close to the next one. Splitting every long edge at once went through twice the
  /// final element count on the UGAWG cube (2.7x the time). 0: every long edge at once.
  /// In 2D it lowered rotated-2d's count to 0.93 of the target and raised the solve loop's
  /// error by 10% (measured), so every long edge is split at once there.
  double progressive_split = D == 2 ? 0.0 : 0.7;
  /// A short edge that neither collapses nor merges is swapped away when its shell's new edges
  /// are all in the band and the worst quality keeps this fraction of the old (and the floor).
  /// 0: no such swap.
  /// (In 2D the flip of a short diagonal almost never keeps both new edges in the band: no effect
  /// measured, so it is off there.)
  double short_swap_keep = D == 2 ? 0.0 : 0.8;
  /// A short edge whose collapse would make a long edge is merged at its midpoint. Not in 2D: there
  /// it changed the counts of the function loop by −7% to +22% and lowered linear-2d's share in
  /// band (99.89% → 99.76%).
  bool merge = D == 3;
  int refine_swap_rounds = D == 2 ? 3 : 2;
  double refine_swap_below = D == 2 ? 2.0 : 0.6;  ///< cells worse than this are tried for swaps (2: all)
  /// The settle rule: the passes stop when, settle_passes times in a row, at most
  /// settle_fraction of the elements were split or collapsed (a few edges trading places).
  double settle_fraction = D == 2 ? 1e-4 : 5e-4;
  int settle_passes = D == 2 ? 1 : 3;
  /// The smallest smoothing move while refining (moves there are soon undone), then smooth_min_move.
  double refine_min_move = D == 2 ? 0.06 : 0.02;

  int polish_passes = D == 2 ? 4 : 3;
  double polish_swap_below = D == 2 ? 2.0 : 0.6;
  double quality_smooth_below = D == 2 ? 2.0 : 0.6;  ///< quality smoothing of the vertices of cells worse than this
  /// Compass search for the ends of edges still out of the band. In 2D too since the engines
  /// were one: on the reference protocol it took linear-2d from 99.89% to 99.95% of the edges
  /// in band and rotated-2d from 99.85% to 99.99%, the function and solve loops unchanged within
  /// their noise (measured when the engines became one).
  bool length_optimization = true;
  /// The polish attacks cells worse than this one by one (swaps of their edges and faces,
  /// optimisation of their vertices, the collapse of their shortest edge). 0: off. In 2D at 0.6:
  /// without it a one-pass run (linear-2d-x10, --interp size) kept a triangle of quality 0.14
  /// squeezed against a side inside the layer (0.71 with it); in 3D at 0.5 and above it lowered
  /// polar-1's share in band (94.5% → 94.1–94.2%).
  double sliver_below = D == 2 ? 0.6 : 0.45;
  /// Rounds of compass search on the vertices of cells below finish_below. In 3D only the cells
  /// below 0.55, with the band margin (EngineOptions::optimize_band_margin): over the whole
  /// finish at 0.85 it raised linear-3d's q_min (0.51 → 0.60) but cost polar-1 0.2–0.5 points in
  /// band (the model's quality and the checker's part ways where polar-1's axes turn); below
  /// 0.55 with the margin, over the 3D protocol from 9³, 10³, 11³: linear-3d q_min 0.50 → 0.55
  /// (worst 0.486 → 0.545), polar-1 in band 94.57% → 94.62%, its q_min 0.399 → 0.393.
  int finish_passes = D == 2 ? 3 : 2;
  double finish_below = D == 2 ? 0.85 : 0.55;

  /// Which operators may run (MMG's -noinsert, -noswap, -nomove): without insertion no split,
  /// collapse or merge; the sliver round, which uses all three, runs only when all are on.
  bool insert = true, swap = true, move = true;

  /// Called after every phase with its name (tests pass check_mesh here).
  std::function<void(const SimplexMesh<D, A>&, const char* phase)> after_phase;
  Log log;
};

struct AdaptResult {
  OpCounts split, collapse, swap, smooth;
  int passes = 0;
  bool converged = false;  ///< no edge left to split or collapse that could be
  bool hit_max_cells = false;  ///< the refine passes stopped at AdaptOptions::max_cells
  PhaseTimes times;
};

/// Driver options from the user-facing ones; with `check`, check_mesh runs after every phase and
/// a broken mesh is an internal error naming the phase.
template <int D, int A = D>
AdaptOptions<D, A> driver_options(const BoundaryOptions& boundary, const Log& log, bool check);

/// Adapts `mesh` to `model` in place (boundary classified first). Instantiated for
/// MetricModel<2>, EmbeddingModel<2>, MetricModel<3> and MetricModel<2, 3> (surfaces).
template <int D, class Model>
AdaptResult adapt(SimplexMesh<D, Model::kAmbient>& mesh, Model& model, const AdaptOptions<D, Model::kAmbient>& options);

}  // namespace aniso
