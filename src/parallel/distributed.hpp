#pragma once
/// Distributed metric adaptation (issue 17), after ParMmg's scheme: the mesh cut into parts of
/// equal expected work (METIS), every part adapted on its own with its cuts frozen, the parts
/// merged, and again where the cuts froze the mesh — each round's cuts placed away from the
/// previous round's (partition_cells' `avoid`), so that what a cut froze in one round is inside a
/// part in the next and gets adapted.
///
///   1. the mesh checked and its metric prepared once on the whole (Hausdorff sizes, clip,
///      gradation: what adapt_to_metric does first), so that the parts see the field the serial
///      run would, not Hausdorff sizes on their cuts;
///   2. partition (cell work |K| √det M̄), split (cut facets required), adapt the parts
///      (`adapt_parts`: in turn here, on MPI ranks in the command line), merge;
///   3. `rounds − 1` times, the same on the zone of the last cuts only (round_rings rings of cells
///      around them, their border frozen), cut across them;
///   4. the zone of the last cuts adapted once more (readapt_zone), in this process.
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
  /// Rounds of (partition, adapt the parts, merge); 0: 3 in the plane, 2 in space. Two leave the
  /// last cuts in cells the first round adapted (the zone below adapts them again); a third
  /// adapts where the first two rounds' cuts crossed: on tetrahedra the same figures (the UGAWG
  /// cubes by 2 and 4 parts: linear-3d 82.38-82.39% in band, polar-1 82.29-82.58%) for a fifth
  /// more time, on small planar meshes 0.3-0.7 points more in band (linear-2d from 20x20 and
  /// 40x40 by 2 parts: 81.5 / 93.3% against 81.2 / 92.7%), cheaply (measured with whole rounds).
  int rounds = 0;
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
  /// Rounds after the first adapt only the cells within this many rings of the last cuts, by
  /// parts cut across them (0: the whole mesh every round, as ParMmg does). The rest was adapted
  /// once, and adapting a converged mesh again costs as much as 0.7 of a fresh run in the plane
  /// (its polish): 1M triangles by 2 ranks took 13.4 s this way against 32.2 s with whole rounds
  /// (serial 19.3 s), 97.39% in band against 97.43% (serial 96.98%); 970k tetrahedra (8 rings)
  /// 28.6 s against 34.1 s (serial 39.2 s), 91.37% against 91.40%. 16 rings, not 8: on the
  /// smallest meshes by parts (linear-2d from 20x20, 1.5k triangles by 2) 8 kept 81.2% in band, 16
  /// 81.55%, whole rounds 81.5%; at 10^6 the same mesh quality, 13.4 s against 12.8 s.
  int round_rings = 16;
  /// A part is expected to make at least this many elements: a smaller mesh gets fewer parts
  /// (the ranks beyond them idle), one part being the serial run. Frozen cuts cost a small mesh
  /// more than parts gain it: linear-2d from 40x40 to 1.2k triangles lost 2.3 points in band by 2
  /// parts, 5.1 by 4, and 1.8 / 2.6 at 5k triangles; at 20k the parts were as good as serial
  /// (95.6 / 95.7% by 2 / 4 parts against 94.9%), as the UGAWG cubes' 45k-77k tetrahedra by 4 are.
  double min_part_cells = 1e4;
};

/// Adapts every part in place (mesh and metric replaced by the adapted ones), adding its
/// operator counts to `counts`; a part with no cell stays empty. `options` are the parts' (the
/// metric prepared).
using PartAdapter = std::function<void(std::vector<MeshPart>& parts, const AdaptToMetricOptions& options, AdaptResult& counts)>;

/// The parts one after the other, in this process.
void adapt_parts_in_turn(std::vector<MeshPart>& parts, const AdaptToMetricOptions& options, AdaptResult& counts);

/// The parts at once, one thread each (part 0 on the calling thread): the same meshes as in
/// turn. An error in a part is rethrown once all have ended.
void adapt_parts_on_threads(std::vector<MeshPart>& parts, const AdaptToMetricOptions& options, AdaptResult& counts);

/// The operator counts of `r` added to `counts` (passes: the most; converged: all).
void add_counts(AdaptResult& counts, const AdaptResult& r);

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
