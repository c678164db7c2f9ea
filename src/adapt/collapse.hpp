#pragma once
/// Edge collapse: vertex `remove` (v) merges into its neighbour `keep` (w). The cells on the edge
/// disappear; every other cell of the ball of v gets w instead of v.
///
/// For a deleted cell, the facets opposite v and opposite w become one: their outer neighbours
/// are glued together, and a boundary facet among the two passes its ref on.
///
/// Validity: every renamed cell must stay valid (positive, exact predicates). In the interior
/// that is also sufficient: the renamed cells are the cones from w over the facets of the ball's
/// boundary that do not contain w, and cones that are all positive tile the ball exactly (their
/// signed covering number is the winding number of the ball's boundary, 1 inside and 0
/// outside), so nothing overlaps and no facet is shared thrice. On the boundary the ball's
/// region changes (v leaves it), hence the link condition there.
///
/// The rules, in the order the evaluation runs them (each a member of Engine, tested alone):
/// boundary_allows, link_condition_holds, renamed_cells_positive, new_edges_short_enough,
/// quality_acceptable, stays_within_hausd.
///
/// Merge: the collapse of v into w with w moved to the model midpoint of the edge, for short
/// edges whose plain collapse would make a neighbour's edge too long. Both ends must be free to
/// move there: both interior, or on one boundary piece that stays exactly flat (a straight side,
/// a plane, a straight ridge).
#include <algorithm>

#include "adapt/engine.hpp"
#include "core/error.hpp"

namespace aniso {

template <int D, class Model>
void Engine<D, Model>::collect_neighbours(const Ball& b, Index centre, std::vector<Index>& out) {
  out.clear();
  if (vmark_.size() < static_cast<size_t>(mesh_.vertex_capacity())) {
    vmark_.resize(mesh_.vertex_capacity() + 1024, 0);
    vpos_.resize(vmark_.size(), 0);
  }
  if (vmark_gen_ > 0xfffffff0u) {
    std::fill(vmark_.begin(), vmark_.end(), 0);
    vmark_gen_ = 0;
  }
  ++vmark_gen_;
  if constexpr (D == 2) {
    // the fan is in order: each triangle's counter-clockwise vertex, and the far end of an open fan
    for (int k = 0; k < b.size(); ++k) out.push_back(mesh_.cell(b.cells[k])[(b.local[k] + 1) % 3]);
    if (!b.closed) out.push_back(mesh_.cell(b.cells.back())[(b.local.back() + 2) % 3]);
    for (size_t k = 0; k < out.size(); ++k) {
      vmark_[out[k]] = vmark_gen_;
      vpos_[out[k]] = static_cast<int>(k);
    }
    return;
  }
  for (int k = 0; k < b.size(); ++k) {
    const Index* p = mesh_.cell(b.cells[k]);
    for (int i = 0; i <= D; ++i)
      if (p[i] != centre && vmark_[p[i]] != vmark_gen_) {
        vmark_[p[i]] = vmark_gen_;
        vpos_[p[i]] = static_cast<int>(out.size());
        out.push_back(p[i]);
      }
  }
}

template <int D, class Model>
OpResult Engine<D, Model>::boundary_allows(CavityT& cav) {
  const Mesh& m = mesh_;
  const Index v = cav.v, w = cav.w;
  if (is_fixed(m, v)) return OpResult::kRejectedBoundary;
  bool on_boundary_facet = false;  // vw lies in a boundary facet
  for (Index c : cav.deleted) {
    const int lv = m.local_index(c, v), lw = m.local_index(c, w);
    if (m.is_boundary_facet((D + 1) * c + lv) && m.is_boundary_facet((D + 1) * c + lw)) return OpResult::kRejectedTopology;
    for (int i = 0; i <= D; ++i)
      if (i != lv && i != lw && m.is_boundary_facet((D + 1) * c + i)) on_boundary_facet = true;
  }
  if (!on_boundary(v)) return on_boundary_facet ? OpResult::kRejectedBoundary : OpResult::kApplied;
  if (!on_boundary_facet || !rules_.feature_allows_collapse(v, w, cav.ball, cav.ridge_other)) return OpResult::kRejectedBoundary;
  return OpResult::kApplied;
}

template <int D, class Model>
bool Engine<D, Model>::renamed_cells_positive(const CavityT& cav) const {
  const Position pw = mesh_.point(cav.w);
  for (int k = 0; k < cav.ball.size(); ++k) {
    const Index c = cav.ball.cells[k];
    if (mesh_.local_index(c, cav.w) < 0 && !valid_with(c, cav.ball.local[k], pw.v.data())) return false;
  }
  return true;
}

template <int D, class Model>
bool Engine<D, Model>::link_condition_holds(CavityT& cav) {
  // the vertices that get a new edge to w: v's neighbours outside the cells on the edge (marked
  // vmark_gen by collect_neighbours; those of the deleted cells are set apart)
  collect_neighbours(cav.ball, cav.v, verts_);
  for (Index c : cav.deleted)
    for (int i = 0; i <= D; ++i) vmark_[mesh_.cell(c)[i]] = vmark_gen_ + 1;
  mesh_.gather_ball(cav.w, cav.ball2);
  bool holds = true;
  for (int k = 0; k < cav.ball2.size() && holds; ++k) {
    const Index* p = mesh_.cell(cav.ball2.cells[k]);
    for (int i = 0; i <= D; ++i) holds = holds && vmark_[p[i]] != vmark_gen_;
  }
  ++vmark_gen_;  // the marks above used vmark_gen_ + 1
  return holds;
}

template <int D, class Model>
bool Engine<D, Model>::new_edges_short_enough(const CavityT& cav) {
  collect_neighbours(cav.ball, cav.v, verts_);
  for (Index c : cav.deleted)
    for (int i = 0; i <= D; ++i) vmark_[mesh_.cell(c)[i]] = vmark_gen_ + 1;
  const Point pw = point(cav.w);
  bool ok = true;
  for (Index x : verts_)
    if (vmark_[x] == vmark_gen_ && model_.length(pw, point(x)) > opt_.collapse_max_new_length) {
      ok = false;
      break;
    }
  ++vmark_gen_;
  return ok;
}

template <int D, class Model>
bool Engine<D, Model>::quality_acceptable(CavityT& cav) const {
  const Point pw = point(cav.w);
  double old_min = 1e300, new_min = 1e300;
  cav.cell_quality.resize(cav.ball.cells.size());
  for (int k = 0; k < cav.ball.size(); ++k) {
    const Index c = cav.ball.cells[k];
    old_min = std::min(old_min, quality(c));
    if (mesh_.local_index(c, cav.w) >= 0) continue;  // goes
    cav.cell_quality[k] = quality_with(c, cav.ball.local[k], pw);
    new_min = std::min(new_min, cav.cell_quality[k]);
  }
  cav.quality = new_min;
  return !(new_min < opt_.quality_floor && new_min < old_min);
}

template <int D, class Model>
bool Engine<D, Model>::stays_within_hausd(CavityT& cav) const {
  // The boundary facets that contain v and not w become boundary facets through w: those of
  // the cells that stay are renamed, and in a cell on the edge the facet opposite w passes its
  // ref to the one opposite v (the same vertices but w for v).
  const Mesh& m = mesh_;
  const Position pv = m.point(cav.v), pw = m.point(cav.w);
  double d = 1e300, inherited = std::max(boundary_drift(cav.v), boundary_drift(cav.w));
  cav.curved = false;
  for (int k = 0; k < cav.ball.size(); ++k) {
    const Index c = cav.ball.cells[k];
    const int lw = m.local_index(c, cav.w);
    for (int i = 0; i <= D; ++i) {
      const Index s = (D + 1) * c + i;
      if (i == cav.ball.local[k] || (lw >= 0 && i != lw) || !m.is_boundary_facet(s)) continue;
      Position f[D];
      for (int j = 0; j < D; ++j) f[j] = m.point(m.facet_vertex(s, j));
      if (FacetGeometry<D, A>::contains(f, pw)) continue;  // w in the facet's own line or plane: nothing moves
      cav.curved = true;
      for (int j = 0; j < D; ++j) {
        inherited = std::max(inherited, boundary_drift(m.facet_vertex(s, j)));
        if (m.facet_vertex(s, j) == cav.v) f[j] = pw;
      }
      d = std::min(d, FacetGeometry<D, A>::distance(pv, f));
    }
  }
  cav.drift = cav.curved ? d + inherited : 0.0;
  return !cav.curved || cav.drift <= opt_.boundary.hausd;
}

template <int D, class Model>
OpResult Engine<D, Model>::gather_edge(CavityKind kind, Index v, Index w, CavityT& cav) {
  cav.reset(kind);
  cav.v = v;
  cav.w = w;
  if (is_fixed(mesh_, v) || (kind == CavityKind::kMerge && is_fixed(mesh_, w))) return OpResult::kRejectedBoundary;
  mesh_.gather_ball(v, cav.ball);
  for (Index c : cav.ball.cells)
    if (mesh_.local_index(c, w) >= 0) cav.deleted.push_back(c);
  if (cav.deleted.empty()) return OpResult::kRejectedTopology;  // not an edge
  return boundary_allows(cav);
}

template <int D, class Model>
typename Engine<D, Model>::CavityT& Engine<D, Model>::evaluate_collapse(Index v, Index w, CavityT& cav) {
  const OpResult b = gather_edge(CavityKind::kCollapse, v, w, cav);
  if (b != OpResult::kApplied) return cav.conclude(b);
  // cheap rejections first (topology, validity, the lengths of the new edges), the qualities last
  if (on_boundary(v) && !link_condition_holds(cav)) return cav.conclude(OpResult::kRejectedTopology);
  if (!renamed_cells_positive(cav)) return cav.conclude(OpResult::kRejectedInverted);
  if (!new_edges_short_enough(cav)) return cav.conclude(OpResult::kRejectedLength);
  if (!quality_acceptable(cav)) return cav.conclude(OpResult::kRejectedQuality);
  if (on_boundary(v) && !stays_within_hausd(cav)) return cav.conclude(OpResult::kRejectedBoundary);
  return cav.conclude(OpResult::kApplied);
}

template <int D, class Model>
typename Engine<D, Model>::CavityT& Engine<D, Model>::evaluate_merge(Index v, Index w, CavityT& cav) {
  Mesh& m = mesh_;
  const OpResult b = gather_edge(CavityKind::kMerge, v, w, cav);
  if (b != OpResult::kApplied) return cav.conclude(b);
  const bool vb = on_boundary(v);
  if (vb != on_boundary(w) || (vb && !rules_.feature_allows_merge(v, w))) return cav.conclude(OpResult::kRejectedBoundary);
  const Point pv = point(v), pw = point(w);
  const double s = model_.split_parameter(pv, pw, 0.5);
  const Position x = pv.x + s * (pw.x - pv.x);
  m.gather_ball(w, cav.ball2);
  // validity: the cells of both balls with v or w at x (those on the edge go); a boundary facet
  // around either end must keep its line or plane
  for (int pass = 0; pass < 2; ++pass) {
    const Ball& ball = pass == 0 ? cav.ball : cav.ball2;
    const Index other = pass == 0 ? w : v;
    for (int k = 0; k < ball.size(); ++k) {
      const Index c = ball.cells[k];
      if (m.local_index(c, other) >= 0) continue;
      if (!valid_with(c, ball.local[k], x.v.data())) return cav.conclude(OpResult::kRejectedInverted);
      for (int i = 0; i <= D && vb; ++i) {
        const Index slot = (D + 1) * c + i;
        if (i == ball.local[k] || !m.is_boundary_facet(slot)) continue;
        Position f[D];
        for (int j = 0; j < D; ++j) f[j] = m.point(m.facet_vertex(slot, j));
        if (!FacetGeometry<D, A>::contains(f, x)) return cav.conclude(OpResult::kRejectedBoundary);
      }
    }
  }
  cav.point = model_.make(x, s < 0.5 ? pv : pw);
  // every edge at the merged vertex is new
  for (int pass = 0; pass < 2; ++pass) {
    collect_neighbours(pass == 0 ? cav.ball : cav.ball2, pass == 0 ? v : w, verts_);
    for (Index y : verts_)
      if (y != v && y != w && model_.length(cav.point, point(y)) > opt_.collapse_max_new_length)
        return cav.conclude(OpResult::kRejectedLength);
  }
  double old_min = 1e300, new_min = 1e300;
  for (int pass = 0; pass < 2; ++pass) {
    const Ball& ball = pass == 0 ? cav.ball : cav.ball2;
    const Index other = pass == 0 ? w : v;
    for (int k = 0; k < ball.size(); ++k) {
      const Index c = ball.cells[k];
      old_min = std::min(old_min, quality(c));
      if (m.local_index(c, other) < 0) new_min = std::min(new_min, quality_with(c, ball.local[k], cav.point));
    }
  }
  cav.quality = new_min;
  if (new_min < opt_.quality_floor && new_min < old_min) return cav.conclude(OpResult::kRejectedQuality);
  return cav.conclude(OpResult::kApplied);
}

template <int D, class Model>
void Engine<D, Model>::commit_collapse(CavityT& cav) {
  Mesh& m = mesh_;
  const Index v = cav.v, w = cav.w;
  // glue the outer neighbours of each deleted cell across its two merged facets
  for (Index c : cav.deleted) {
    const Index* p = m.cell(c);
    const int lv = m.local_index(c, v), lw = m.local_index(c, w);
    const Index sv = (D + 1) * c + lv, sw = (D + 1) * c + lw;
    const Index nv = m.c2c[sv], nw = m.c2c[sw];
    const bool from_w = m.is_boundary_facet(sw);
    const int ref = from_w ? m.fref[sw] : m.fref[sv];
    const std::uint8_t tag = from_w ? m.ftag[sw] : m.ftag[sv];
    m.link(nv, nw);
    if (nv != kNone) m.set_facet(nv, ref, tag);
    if (nw != kNone) m.set_facet(nw, ref, tag);
    const Index keep = nv != kNone ? slot_cell<D>(nv) : slot_cell<D>(nw);
    for (int i = 0; i <= D; ++i)
      if (p[i] != v) m.v2c[p[i]] = keep;
    if (nv != kNone) m.touch(slot_cell<D>(nv), m.cquality[slot_cell<D>(nv)]);  // w's side: its shape stays
    if (nw != kNone) m.touch(slot_cell<D>(nw));
  }
  for (Index c : cav.deleted) m.kill_cell(c);
  for (int k = 0; k < cav.ball.size(); ++k) {
    const Index c = cav.ball.cells[k];
    if (!m.alive_cell(c)) continue;
    m.c2v[(D + 1) * static_cast<size_t>(c) + cav.ball.local[k]] = w;
    // a collapse knows its renamed cells' qualities (quality_acceptable scored them with the
    // points the cache would be recomputed from); a merge moves w as well
    if (cav.kind == CavityKind::kCollapse) m.touch(c, cav.cell_quality[k]);
    else m.touch(c);
    m.v2c[w] = c;
  }
  if (cav.ridge_other != kNone) {
    const EdgeInfo info = *m.edges.find(v, cav.ridge_other);
    m.edges.erase(v, w);
    m.edges.erase(v, cav.ridge_other);
    m.edges.insert(w, cav.ridge_other, info);
  }
  m.kill_vertex(v);
  if (cav.kind == CavityKind::kMerge) {
    // w goes to the midpoint; its own cells (in ball2) change too
    m.set_point(w, cav.point.x);
    model_.store(w, cav.point);
    for (Index c : cav.ball2.cells)
      if (m.alive_cell(c)) m.touch(c);
  }
  if (cav.curved) {
    raise_drift(w, cav.drift);
    rules_.refresh(w);
  }
}

}  // namespace aniso
