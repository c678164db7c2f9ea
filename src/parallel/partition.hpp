#pragma once
/// Cells into parts of equal work with short cuts: METIS's k-way partition of the dual graph
/// (cells joined across their facets), for distributed adaptation (issue 17).
#include <vector>

#include "mesh/mesh.hpp"

namespace aniso {

/// A part in [0, parts) for every cell of a planar triangle or tetrahedral mesh: balanced in
/// `work` (one weight ≥ 0 per cell), the cut facets few. With `avoid` (a flag per vertex), the
/// dual edges between cells within one ring of a flagged vertex weigh kAvoidWeight times more, so
/// that the cuts move away from there: how the interfaces of one round of a distributed run fall
/// inside the parts of the next. Deterministic (METIS's fixed seed).
std::vector<int> partition_cells(const Mesh& mesh, const std::vector<double>& work, int parts,
                                 const std::vector<char>* avoid = nullptr);

/// How much more a dual edge near an avoided vertex costs to cut.
constexpr int kAvoidWeight = 100;

}  // namespace aniso
