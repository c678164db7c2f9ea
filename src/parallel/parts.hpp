#pragma once
/// A mesh cut into parts and put back together (distributed adaptation, issue 17).
///
/// split_mesh makes each part a mesh of its own: its cells and their vertices (with their
/// metrics), the mesh's facets and ridge edges among them, and the cut facets — those between
/// cells of two parts — as required facets (never split, swapped or collapsed) whose vertices are
/// required (never moved). An adapted part therefore keeps its cut facets and their vertices bit
/// for bit, and merge_parts matches the parts' cut vertices by their exact coordinates, drops the
/// cut facets (interior again) and keeps the mesh's own facets there once.
#include <functional>
#include <vector>

#include "mesh/mesh.hpp"

namespace aniso {

struct MeshPart {
  Mesh mesh;
  std::vector<double> metric;  ///< at its vertices, sym_size(dim) each
};

/// The parts 0 … n_parts − 1 of a planar triangle or tetrahedral mesh, `part` giving each cell's;
/// `on_cut` marks the vertices of `mesh` on a cut. A part with no cell is an empty mesh.
std::vector<MeshPart> split_mesh(const Mesh& mesh, const std::vector<double>& metric, const std::vector<int>& part,
                                 int n_parts, std::vector<char>& on_cut);

/// The parts (adapted or not) as one mesh; `was_cut` (optional) marks its vertices that were on a
/// cut. `mesh`, `metric` and `on_cut` are split_mesh's.
MeshPart merge_parts(const Mesh& mesh, const std::vector<double>& metric, const std::vector<char>& on_cut,
                     const std::vector<MeshPart>& parts, std::vector<char>* was_cut = nullptr);

/// Adapts a zone in place. `marks` flags its vertices that readapt_zone's `near` flags on the way
/// in; on the way out, one flag per vertex of the adapted zone (another size reads as none).
using ZoneAdapter = std::function<void(MeshPart& zone, std::vector<char>& marks)>;

/// The cells within `rings` rings of the vertices flagged in `near` (the last cuts), cut out with
/// their border to the other cells frozen, adapted by `adapt`, and put back in place;
/// `marks_out` (optional) flags the result's vertices the adapter's marks flagged.
MeshPart readapt_zone(const MeshPart& whole, const std::vector<char>& near, int rings, const ZoneAdapter& adapt,
                      std::vector<char>* marks_out = nullptr);

/// The expected output of each cell, |K| √det M̄ (M̄ the mean of its vertex metrics): the work of
/// adapting it, by which parts are balanced.
std::vector<double> cell_work(const Mesh& mesh, const std::vector<double>& metric);

}  // namespace aniso
