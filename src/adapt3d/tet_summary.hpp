#pragma once
/// The summary of a tetrahedral mesh under a 3D length model: the same MeshSummary (edge-length
/// and quality histograms, share of edges in [1/√2, √2]) that `aniso adapt` and `aniso stats`
/// print for planar meshes.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "adapt/summary.hpp"
#include "adapt3d/tet_mesh.hpp"

namespace aniso {

/// Summary of a tetrahedral mesh under a 3D length model (point/length/quality); every edge
/// counted once.
template <class Model>
MeshSummary summarize(const TetMesh& m, const Model& model) {
  SummaryBuilder b(m.n_vertices(), m.n_tets());
  auto pt = [&](Index v) { return model.point(v, m.point(v)); };
  std::vector<std::uint64_t> keys;
  keys.reserve(6 * static_cast<size_t>(m.n_tets()));
  for (Index t = 0; t < m.tet_capacity(); ++t) {
    if (!m.alive_tet(t)) continue;
    const Index* v = &m.tv[4 * static_cast<size_t>(t)];
    b.add_quality(model.quality(pt(v[0]), pt(v[1]), pt(v[2]), pt(v[3])));
    for (const auto& e : kTetEdge) {
      const Index lo = std::min(v[e[0]], v[e[1]]), hi = std::max(v[e[0]], v[e[1]]);
      keys.push_back(static_cast<std::uint64_t>(static_cast<std::uint32_t>(lo)) << 32 | static_cast<std::uint32_t>(hi));
    }
  }
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  for (std::uint64_t k : keys)
    b.add_length(model.length(pt(static_cast<Index>(k >> 32)), pt(static_cast<Index>(k & 0xffffffffu))));
  return b.finish();
}

}  // namespace aniso
