#include "parallel/partition.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <metis.h>

#include "core/error.hpp"
#include "mesh/adjacency.hpp"

namespace aniso {

std::vector<int> partition_cells(const Mesh& mesh, const std::vector<double>& work, int parts,
                                 const std::vector<char>* avoid) {
  const bool volume = mesh.n_tetrahedra() > 0;
  const int k = volume ? 4 : 3;
  const std::vector<Index>& cells = volume ? mesh.tetrahedra : mesh.triangles;
  const Index n = static_cast<Index>(cells.size() / k);
  ANISO_CHECK(static_cast<Index>(work.size()) == n, "partition_cells: one weight per cell");
  ANISO_CHECK(parts >= 1, "partition_cells: at least one part");
  std::vector<int> part(static_cast<size_t>(n), 0);
  if (parts == 1 || n == 0) return part;
  if (n < parts) {  // fewer cells than parts: one each, the others empty
    for (Index c = 0; c < n; ++c) part[c] = static_cast<int>(c);
    return part;
  }
  const CellAdjacency adj = build_adjacency(cells, k, mesh.n_vertices());
  // cells near an avoided vertex: touching one, then one ring of cells more
  std::vector<char> near(static_cast<size_t>(n), 0);
  if (avoid) {
    for (Index c = 0; c < n; ++c)
      for (int i = 0; i < k && !near[c]; ++i) near[c] = (*avoid)[cells[k * static_cast<size_t>(c) + i]];
    std::vector<char> grown = near;
    for (Index c = 0; c < n; ++c)
      if (near[c])
        for (int i = 0; i < k; ++i) {
          const Index nb = adj.neighbor[k * static_cast<size_t>(c) + i];
          if (nb != kNone) grown[nb / k] = 1;
        }
    near.swap(grown);
  }
  // the dual graph in CSR, weights as integers: work scaled so that the total is ~1e8
  std::vector<idx_t> xadj(static_cast<size_t>(n) + 1, 0), adjncy, adjwgt, vwgt(static_cast<size_t>(n));
  adjncy.reserve(static_cast<size_t>(n) * k);
  adjwgt.reserve(static_cast<size_t>(n) * k);
  double total = 0;
  for (double w : work) total += std::max(w, 0.0);
  const double scale = total > 0 ? 1e8 / total : 1.0;
  for (Index c = 0; c < n; ++c) {
    vwgt[c] = static_cast<idx_t>(std::max(1.0, std::round(std::max(work[c], 0.0) * scale)));
    for (int i = 0; i < k; ++i) {
      const Index nb = adj.neighbor[k * static_cast<size_t>(c) + i];
      if (nb == kNone) continue;
      const Index d = nb / k;
      adjncy.push_back(static_cast<idx_t>(d));
      adjwgt.push_back(near[c] && near[d] ? kAvoidWeight : 1);
    }
    xadj[c + 1] = static_cast<idx_t>(adjncy.size());
  }
  idx_t nv = static_cast<idx_t>(n), ncon = 1, np = parts, cut = 0;
  idx_t options[METIS_NOPTIONS];
  METIS_SetDefaultOptions(options);
  options[METIS_OPTION_NUMBERING] = 0;
  options[METIS_OPTION_SEED] = 1;
  std::vector<idx_t> out(static_cast<size_t>(n));
  const int rc = METIS_PartGraphKway(&nv, &ncon, xadj.data(), adjncy.data(), vwgt.data(), nullptr, adjwgt.data(), &np,
                                     nullptr, nullptr, options, &cut, out.data());
  ANISO_CHECK(rc == METIS_OK, "METIS_PartGraphKway failed (code " + std::to_string(rc) + ")");
  for (Index c = 0; c < n; ++c) part[c] = static_cast<int>(out[c]);
  return part;
}

}  // namespace aniso
