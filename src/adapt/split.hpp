#pragma once
/// Edge split: a new vertex m on edge ab; each cell of the shell is cut in two (n → 2n):
///
///   (a, b, c[, d])  →  (a, m, c[, d]) and (m, b, c[, d])
///
/// Each cell keeps its slot as the a-half (b replaced by m, same local order, so its orientation
/// and its links to the other a-halves are unchanged); the b-half is new, linked to the other
/// b-halves and to the old outer neighbour across the facet opposite a. Halves of boundary
/// facets keep the ref and tag of the facet they split; a ridge or tagged edge becomes two with
/// its data.
///
/// The vertex goes where the model length from a is `fraction` of the edge's (the model says
/// where); on a boundary edge the boundary policy puts it on the reconstructed boundary (the
/// chord when straight or flat). Every new cell must be valid (exact predicates): on a curved
/// boundary the new point is off the chord, and even on the chord a rounded point could fall on
/// the wrong side of a near-flat cell. A split whose new worst quality is below
/// split_quality_ratio × its cells' (when that rule is on), or far below the floor and less than
/// half of theirs, is refused.
#include <algorithm>

#include "adapt/engine.hpp"

namespace aniso {

template <int D, class Model>
typename Engine<D, Model>::CavityT& Engine<D, Model>::evaluate_split(Index a, Index b, double fraction, CavityT& cav,
                                                                     Index hint) {
  Mesh& m = mesh_;
  cav.reset(CavityKind::kSplit);
  cav.v = a;
  cav.w = b;
  Shell& sh = cav.shell;
  if (!gather_shell(m, a, b, sh, hint)) return cav.conclude(OpResult::kRejectedTopology);
  const EdgeInfo* tagged = m.edges.find(a, b);
  if (tagged && (tagged->tag & kTagRequiredEntity)) return cav.conclude(OpResult::kRejectedBoundary);
  // gather: the boundary data of the facets on the edge (those opposite neither a nor b)
  int facet_ref = 0;
  for (Index c : sh.cells) {
    if (m.required_cell(c)) return cav.conclude(OpResult::kRejectedBoundary);
    const int la = m.local_index(c, a), lb = m.local_index(c, b);
    for (int i = 0; i <= D; ++i) {
      const Index s = (D + 1) * c + i;
      if (i == la || i == lb || !m.is_boundary_facet(s)) continue;
      if (m.ftag[s] & kTagRequiredEntity) return cav.conclude(OpResult::kRejectedBoundary);
      facet_ref = m.fref[s];
    }
  }
  const bool ridge = tagged && (tagged->tag & kTagRidgeEntity);
  const bool boundary = ridge || sh.boundary_facets > 0;

  const Point pa = point(a), pb = point(b);
  const double s = model_.split_parameter(pa, pb, fraction);
  const Position x = boundary ? rules_.split_point(sh, pa.x, pb.x, s) : rules_.interior_point(sh, pa.x, pb.x, s);

  // evaluate: both halves of every cell valid
  for (Index c : sh.cells)
    if (!valid_with(c, m.local_index(c, a), x.v.data()) || !valid_with(c, m.local_index(c, b), x.v.data()))
      return cav.conclude(OpResult::kRejectedInverted);
  cav.point = model_.make(x, s < 0.5 ? pa : pb);
  if (opt_.split_quality_ratio > 0) {
    double old_q = 1e300, new_q = 1e300;
    cav.cell_quality.clear();  // per cell of the shell: its a-half, its b-half (for the cache)
    for (Index c : sh.cells) {
      old_q = std::min(old_q, quality(c));
      cav.cell_quality.push_back(quality_with(c, m.local_index(c, b), cav.point));
      cav.cell_quality.push_back(quality_with(c, m.local_index(c, a), cav.point));
      new_q = std::min({new_q, cav.cell_quality[cav.cell_quality.size() - 2], cav.cell_quality.back()});
    }
    cav.quality = new_q;
    if (new_q < opt_.split_quality_ratio * old_q) return cav.conclude(OpResult::kRejectedQuality);
    // Far below the floor a split may at most halve the worst quality: otherwise splits of the
    // long edges of a bad cell cascade, each child up to 20 times worse than its parent, down to
    // slivers of height 1e-20 that no solver can use (seen with lifts from recovered derivatives
    // near a singularity). Refining a coarse start in a strongly anisotropic metric keeps its
    // children's quality within this (they have the parent's shape); at the floor itself the
    // rule cost the boundary-layer solve loop 22% of its accuracy.
    if (new_q < 0.1 * opt_.quality_floor && new_q < 0.5 * old_q) return cav.conclude(OpResult::kRejectedQuality);
  }
  cav.vertex_tag = boundary ? static_cast<std::uint8_t>(kTagBoundary | (ridge ? kTagRidge : 0)) : 0;
  cav.vertex_ref = ridge ? tagged->ref : boundary ? facet_ref : 0;
  return cav.conclude(OpResult::kApplied);
}

template <int D, class Model>
void Engine<D, Model>::commit_split(CavityT& cav) {
  Mesh& m = mesh_;
  const Shell& sh = cav.shell;
  const Index a = cav.v, b = cav.w;
  const Index v = m.new_vertex(cav.point.x, cav.vertex_ref, cav.vertex_tag);
  model_.store(v, cav.point);
  cav.created = v;
  set_drift(v, (cav.vertex_tag & kTagBoundary) ? std::max(boundary_drift(a), boundary_drift(b)) : 0.0);
  const int n = sh.size();
  verts_.clear();  // the b-halves, by shell position
  for (int k = 0; k < n; ++k) {
    const Index c = sh.cells[k];
    const int la = m.local_index(c, a), lb = m.local_index(c, b);
    Index q[D + 1];
    for (int i = 0; i <= D; ++i) q[i] = m.cell(c)[i];
    q[la] = v;
    const Index c2 = m.new_cell(q, m.cref[c]);
    verts_.push_back(c2);
    // the b-half takes the old outer facet opposite a with its neighbour and boundary data
    const Index out = (D + 1) * c + la;
    m.link((D + 1) * c2 + la, m.c2c[out]);
    m.set_facet((D + 1) * c2 + la, m.fref[out], m.ftag[out]);
    m.set_facet(out, kNoFacet, 0);
    m.link(out, (D + 1) * c2 + lb);
    // the halves of the facets on the edge keep their boundary data
    for (int i = 0; i <= D; ++i)
      if (i != la && i != lb) m.set_facet((D + 1) * c2 + i, m.fref[(D + 1) * c + i], m.ftag[(D + 1) * c + i]);
    m.c2v[(D + 1) * static_cast<size_t>(c) + lb] = v;
    if (cav.cell_quality.size() == 2 * static_cast<size_t>(n)) {  // scored by the evaluation
      m.touch(c, cav.cell_quality[2 * k]);
      m.touch(c2, cav.cell_quality[2 * k + 1]);
    } else {
      m.touch(c);
    }
  }
  // The b-halves are linked around the edge as their a-halves (the shell's own slots, whose
  // links did not change) are.
  for (int k = 0; k < n; ++k) {
    const Index c = sh.cells[k], c2 = verts_[k];
    const int la = m.local_index(c, a), lv = m.local_index(c, v);
    for (int i = 0; i <= D; ++i) {
      if (i == la || i == lv) continue;
      const Index nb = m.c2c[(D + 1) * c + i];
      if (nb == kNone) continue;  // the end of an open shell: a boundary facet
      const Index u = slot_cell<D>(nb);
      const int kn = (k + 1 < n && sh.cells[k + 1] == u) ? k + 1
                     : (k > 0 && sh.cells[k - 1] == u)   ? k - 1
                     : (sh.cells[0] == u)                ? 0
                                                         : n - 1;
      m.link((D + 1) * c2 + i, (D + 1) * verts_[kn] + slot_facet<D>(nb));
    }
    m.v2c[a] = c;
  }
  m.v2c[v] = verts_[0];  // a b-half: it holds the edge (v, b), the next piece of a multi-piece split
  if (const EdgeInfo* tagged = m.edges.find(a, b)) {
    const EdgeInfo info = *tagged;
    m.edges.erase(a, b);
    m.edges.insert(a, v, info);
    m.edges.insert(v, b, info);
  }
  if (cav.vertex_tag & kTagBoundary) rules_.refresh(v);
}

template <int D, class Model>
OpResult Engine<D, Model>::split_edge(Index a, Index b, double fraction, Index* new_vertex, Index hint) {
  CavityT& cav = evaluate_split(a, b, fraction, cav_, hint);
  if (!cav.applicable()) return cav.outcome;
  const OpResult r = commit(cav);
  if (new_vertex) *new_vertex = cav.created;
  return r;
}

}  // namespace aniso
