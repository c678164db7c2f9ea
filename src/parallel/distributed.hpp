#pragma once
/// Distributed metric adaptation (issue 17), after ParMmg's scheme: the mesh cut into parts of
/// equal expected work (METIS), every part adapted on its own with its cuts frozen, the parts
/// merged, and again — each round's cuts placed away from the previous round's (partition_cells'
/// `avoid`), so that what a cut froze in one round is inside a part in the next and gets adapted.
///
///   1. the mesh checked and its metric prepared once on the whole (Hausdorff sizes, clip,
///      gradation: what adapt_to_metric does first), so that the parts see the field the serial
///      run would, not Hausdorff sizes on their cuts;
///   2. `rounds` times: partition (cell work |K| √det M̄), split (cut facets required), adapt
///      the parts (`adapt_parts`: in turn here, on MPI ranks in the command line), merge;
///   3. the zone of the last cuts adapted once more (readapt_zone), in this process.
///
/// The parts are adapted by a callback so that the same driver runs them in one process
/// (adapt_parts_in_turn) or on other processes (apps/aniso/mpi.cpp). One part is the serial
/// adapt_to_metric, bit for bit.
#include <functional>
#include <string>
#include <vector>

#include "adapt/adapt_to_metric.hpp"
#include "parallel/parts.hpp"

namespace aniso {

struct DistributedOptions {
  int parts = 1;  ///< 1: the serial adapt_to_metric
  /// Rounds of (partition, adapt the parts, merge). Two leave the last cuts in cells the first
  /// round adapted; the third adapts where the first two rounds' cuts crossed.
  int rounds = 3;
  /// Before the first partition, the whole mesh adapted in this process to the field with every
  /// size this many times larger (1/coarse^D of the work; 1: none), so that the first cuts are
  /// frozen at about the field's sizes, not the start's: from the start's cuts (tens of times the
  /// field's sizes in a layer) the parts' cells along them cannot refine and the parts stall
  /// (linear-3d from 10³: 31k tetrahedra against 77k serial, one round). In the plane only when
  /// the stage makes more cells than the start has (distributed.cpp says why).
  double coarse = 2.0;
  /// After the rounds, the cells within this many rings of the last round's cuts adapted once
  /// more in this process with their border frozen, so that the last cuts leave no trace (0: no).
  int zone_rings = 2;
};

/// Adapts every part in place (mesh and metric replaced by the adapted ones), adding its
/// operator counts to `counts`; a part with no cell stays empty. `options` are the parts' (the
/// metric prepared).
using PartAdapter = std::function<void(std::vector<MeshPart>& parts, const AdaptToMetricOptions& options, AdaptResult& counts)>;

/// The parts one after the other, in this process.
void adapt_parts_in_turn(std::vector<MeshPart>& parts, const AdaptToMetricOptions& options, AdaptResult& counts);

/// One part: adapt_to_metric on it, counts added (what every rank runs on its part).
void adapt_one_part(MeshPart& part, const AdaptToMetricOptions& options, AdaptResult& counts);

/// The options every part is adapted with: `options` with the metric prepared, quieter, no
/// progress hook (the driver reports rounds). What a rank that adapts parts must use too.
AdaptToMetricOptions part_options(const AdaptToMetricOptions& options);

/// adapt_to_metric by parts. Same errors; the result's times are its phases (prepare,
/// partition, parts, merge), its unmet the serial rules' on the merged mesh.
AdaptToMetricResult adapt_distributed(const Mesh& mesh, std::vector<double> metric, const std::string& metric_source,
                                      const AdaptToMetricOptions& options, const DistributedOptions& distributed,
                                      const PartAdapter& adapt_parts);

}  // namespace aniso
