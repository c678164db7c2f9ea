#include "adapt/cavity.hpp"

#include <algorithm>

#include "core/error.hpp"

namespace aniso {

template <int D, int A>
void replace_cavity(SimplexMesh<D, A>& m, const std::vector<Index>& old_cells, const std::vector<NewCell<D>>& fresh,
                    const std::vector<NewFacet<D>>& new_facets, ReplaceScratch<D>& sc) {
  // gather the cavity's outer facets: those whose neighbour is not in the cavity
  sc.outer.clear();
  sc.pending.clear();
  auto in_cavity = [&](Index c) { return std::find(old_cells.begin(), old_cells.end(), c) != old_cells.end(); };
  for (Index c : old_cells)
    for (int i = 0; i <= D; ++i) {
      const Index s = (D + 1) * c + i, nb = m.c2c[s];
      if (nb != kNone && in_cavity(slot_cell<D>(nb))) continue;
      sc.outer.push_back({sorted_facet<D>(m.cell(c), Simplex<D>::kFacet[i]), nb, m.fref[s], m.ftag[s], false});
    }
  for (Index c : old_cells) m.kill_cell(c);
  for (const NewCell<D>& nc : fresh) {
    const Index c = m.new_cell(nc.v.data(), nc.ref);
    for (int i = 0; i <= D; ++i) {
      const Index s = (D + 1) * c + i;
      const auto key = sorted_facet<D>(nc.v.data(), Simplex<D>::kFacet[i]);
      bool done = false;
      for (auto& f : sc.outer)
        if (!f.used && f.key == key) {
          f.used = done = true;
          m.link(s, f.slot);
          m.set_facet(s, f.ref, f.tag);
          break;
        }
      for (auto& f : sc.pending)
        if (!done && !f.used && f.key == key) {
          f.used = done = true;
          m.link(s, f.slot);
        }
      if (!done) sc.pending.push_back({key, s, kNoFacet, 0, false});
    }
  }
  for (auto& f : sc.pending) {
    if (f.used) continue;
    bool found = false;
    for (const NewFacet<D>& b : new_facets) {
      std::array<Index, D> k = b.v;
      std::sort(k.begin(), k.end());
      if (k != f.key) continue;
      m.set_facet(f.slot, b.ref, b.tag);
      m.c2c[f.slot] = kNone;
      found = true;
      break;
    }
    ANISO_CHECK(found, "cavity: a new facet matches neither the old boundary nor another new facet");
  }
  // Every inner facet of the old cavity's boundary must be covered; boundary facets may go only
  // when the caller makes new ones (a swap of the surface).
  for (const auto& f : sc.outer)
    ANISO_CHECK(f.used || (f.slot == kNone && !new_facets.empty()), "cavity: an outer facet of the old cavity was not covered");
}

template void replace_cavity(SimplexMesh<2, 2>&, const std::vector<Index>&, const std::vector<NewCell<2>>&,
                             const std::vector<NewFacet<2>>&, ReplaceScratch<2>&);
template void replace_cavity(SimplexMesh<2, 3>&, const std::vector<Index>&, const std::vector<NewCell<2>>&,
                             const std::vector<NewFacet<2>>&, ReplaceScratch<2>&);
template void replace_cavity(SimplexMesh<3, 3>&, const std::vector<Index>&, const std::vector<NewCell<3>>&,
                             const std::vector<NewFacet<3>>&, ReplaceScratch<3>&);

}  // namespace aniso
