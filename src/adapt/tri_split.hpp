#pragma once
/// Edge split: a new vertex on edge ab, the triangles on both sides cut in two (2 → 4, or
/// 1 → 2 on the boundary).
///
///   before: triangles (c, a, b) and (d, b, a) share edge ab;
///   after:  (c, a, m), (c, m, b), (d, b, m), (d, m, a) around the new vertex m.
///
/// The vertex goes where the metric length from a is `fraction` of the edge's (the metric
/// midpoint by default; the model says where); on a boundary edge it
/// goes on the reconstructed boundary curve instead, and the boundary edge is split with it,
/// both halves keeping its ref and tags.
#include "adapt/engine_2d.hpp"
#include "core/predicates.hpp"

namespace aniso {

template <class Model>
OpResult Engine2<Model>::split_edge(Index t, int i, double fraction, Index* new_vertex) {
  TriMesh& m = mesh_;
  // gather
  const Index c = m.tv[3 * t + i], a = m.tv[3 * t + (i + 1) % 3], b = m.tv[3 * t + (i + 2) % 3];
  const Index nb = m.tn[3 * t + i];
  const Index t2 = nb == kNone ? kNone : nb / 3;
  const int i2 = nb == kNone ? -1 : nb % 3;
  const Index d = nb == kNone ? kNone : m.tv[3 * t2 + i2];
  const Index edge = m.tb[3 * t + i];
  if (edge != kNone && (m.betag[edge] & kTagRequiredEntity)) return OpResult::kRejectedBoundary;
  if (m.required_triangle(t) || (t2 != kNone && m.required_triangle(t2))) return OpResult::kRejectedBoundary;

  const Point pa = point(a), pb = point(b);
  double s = model_.split_parameter(pa, pb, fraction);
  Vec2 x;
  if (edge != kNone) {
    // boundary_point runs from be[2e] to be[2e+1]
    const bool forward = m.be[2 * edge] == a;
    x = boundary_point(m, edge, forward ? s : 1.0 - s);
  } else {
    x = pa.x + s * (pb.x - pa.x);
  }
  const Point pm = model_.make(x, s < 0.5 ? pa : pb);

  // evaluate: all new triangles positively oriented
  const double* xc = m.coords(c);
  if (orient2d(xc, m.coords(a), x.v.data()) <= 0 || orient2d(xc, x.v.data(), m.coords(b)) <= 0)
    return OpResult::kRejectedInverted;
  if (d != kNone) {
    const double* xd = m.coords(d);
    if (orient2d(xd, m.coords(b), x.v.data()) <= 0 || orient2d(xd, x.v.data(), m.coords(a)) <= 0)
      return OpResult::kRejectedInverted;
  }
  // A split never makes much worse elements than it cuts: a new triangle 20 times worse than the
  // one it comes from means a near-degenerate one (a split point almost collinear with the
  // opposite vertex in the model), which no later operation would repair.
  {
    const Point pc = point(c);
    double old_q = model_.quality(pc, pa, pb);
    double new_q = std::min(model_.quality(pc, pa, pm), model_.quality(pc, pm, pb));
    if (d != kNone) {
      const Point pd = point(d);
      old_q = std::min(old_q, model_.quality(pd, pb, pa));
      new_q = std::min(new_q, std::min(model_.quality(pd, pb, pm), model_.quality(pd, pm, pa)));
    }
    if (new_q < opt_.split_quality_ratio * old_q) return OpResult::kRejectedQuality;
    // Far below the floor a split may at most halve the worst quality: otherwise splits of the
    // long edges of a bad triangle cascade, each child up to 20 times worse than its parent, down
    // to slivers of height 1e-20 that no solver can use (seen with lifts from recovered
    // derivatives near a singularity). Refining a coarse start in a strongly anisotropic metric
    // keeps its children's quality within this (they have the parent's shape); at the floor
    // itself the rule cost the boundary-layer solve loop 22% of its accuracy.
    if (new_q < 0.1 * opt_.quality_floor && new_q < 0.5 * old_q) return OpResult::kRejectedQuality;
  }
  // A curved boundary point can push across other triangles of a's or b's ball; those keep
  // their vertices, so only the two (or four) triangles above change: checked.

  // commit
  const std::uint8_t tag = edge != kNone ? kTagBoundary : 0;
  const int vref = edge != kNone ? m.beref[edge] : 0;
  const Index v = m.new_vertex(x, vref, tag);
  model_.store(v, pm);
  if (new_vertex) *new_vertex = v;

  // t = (c, a, b) becomes (c, a, v); t1 = (c, v, b) is new.
  const Index out_bc = m.tn[3 * t + (i + 1) % 3];
  const Index mark_bc = m.tb[3 * t + (i + 1) % 3];
  m.tv[3 * t + (i + 2) % 3] = v;
  m.touch(t);
  const Index t1 = m.new_triangle(c, v, b, m.tref[t]);
  m.link(3 * t1 + 1, out_bc);
  m.tb[3 * t1 + 1] = mark_bc;
  m.link(3 * t1 + 2, 3 * t + (i + 1) % 3);
  m.tb[3 * t + (i + 1) % 3] = kNone;
  m.vt[c] = t;
  m.vt[a] = t;
  m.vt[v] = t;
  m.vt[b] = t1;

  Index edge2 = kNone;
  if (edge != kNone) {
    // edge (a, b) keeps its a-half; the b-half is a new edge with the same orientation
    const bool forward = m.be[2 * edge] == a;
    if (forward) {
      m.be[2 * edge + 1] = v;
      edge2 = m.new_edge(v, b, m.beref[edge], m.betag[edge]);
    } else {
      m.be[2 * edge] = v;
      edge2 = m.new_edge(b, v, m.beref[edge], m.betag[edge]);
    }
    m.tb[3 * t + i] = edge;
    m.tb[3 * t1 + 0] = edge2;
  }

  if (t2 == kNone) {
    m.tn[3 * t + i] = kNone;
    m.tn[3 * t1 + 0] = kNone;
    return OpResult::kApplied;
  }
  // t2 = (d, b, a) becomes (d, b, v); t3 = (d, v, a) is new.
  const Index out_ad = m.tn[3 * t2 + (i2 + 1) % 3];
  const Index mark_ad = m.tb[3 * t2 + (i2 + 1) % 3];
  m.tv[3 * t2 + (i2 + 2) % 3] = v;
  m.touch(t2);
  const Index t3 = m.new_triangle(d, v, a, m.tref[t2]);
  m.link(3 * t3 + 1, out_ad);
  m.tb[3 * t3 + 1] = mark_ad;
  m.link(3 * t3 + 2, 3 * t2 + (i2 + 1) % 3);
  m.tb[3 * t2 + (i2 + 1) % 3] = kNone;
  m.vt[d] = t2;
  m.vt[a] = t;
  // across the split edge: t (c,a,v) faces t3 (d,v,a); t1 (c,v,b) faces t2 (d,b,v)
  m.link(3 * t + i, 3 * t3 + 0);
  m.link(3 * t1 + 0, 3 * t2 + i2);
  if (edge != kNone) {
    m.tb[3 * t3 + 0] = edge;
    m.tb[3 * t2 + i2] = edge2;
  }
  return OpResult::kApplied;
}

}  // namespace aniso
