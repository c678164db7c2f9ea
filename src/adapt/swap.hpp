#pragma once
/// Swaps: retriangulations of a small cavity that keep its outer facets. The only kernels of the
/// engine that differ by dimension; all commit through replace_cavity.
///
/// 2D, edge swap: the diagonal ab of the quadrilateral c-a-d-b is replaced by cd,
///   (c, a, b), (d, b, a)  →  (c, a, d), (c, d, b),
/// when the quad is strictly convex at a and b. Criteria: the worst of the two new triangles
/// beats the worst old one by `gain`; or (delaunay_swap) d lies inside the metric circumcircle
/// of abc (Bossen–Heckbert, the metric averaged over the four vertices) without lowering the
/// worst quality below the floor.
///
/// 3D, face swap 2 → 3: tetrahedra (a, b, c, d) and (a, b, c, e) on either side of the interior
/// face abc become (a, b, d, e), (b, c, d, e), (c, a, d, e) around the new edge de (valid when de
/// crosses the triangle abc).
/// 3D, edge swap n → 2(n − 2): the shell of an interior edge ab, with ring x0 … x(n−1), is
/// replaced by the tetrahedra (xi, xk, xj, b) and (xi, xj, xk, a) over a triangulation of the
/// ring polygon; the triangulation is the one whose worst tetrahedron is best, found by dynamic
/// programming over the polygon's sub-chains (C(n, 3) triangles scored once each, 35 for
/// n = 7), as MMG's swapgen checks every configuration before it applies one. n = 3 is the
/// classical 3 → 2. On a boundary edge whose two surface faces are coplanar and share a ref,
/// the open shell x0 … xn is triangulated the same way with x0 xn as the polygon's closing side,
/// which becomes the new surface edge: the surface is swapped with the volume.
///
/// A swap never trades an edge for a longer one that the next split round would cut (with a
/// split and a collapse that would cycle forever); a swap for lengths (of a short edge) makes
/// only edges in the band.
#include <algorithm>
#include <cmath>

#include "adapt/engine.hpp"
#include "core/predicates.hpp"

namespace aniso {

/// Bossen–Heckbert anisotropic Delaunay test for adjacent triangles xyz and zwx under metric M:
/// true when edge xz should be swapped for yw, i.e. when
///   [(z−y)×(x−y)] (x−w)ᵀM(z−w) + (z−y)ᵀM(x−y) [(x−w)×(z−w)] < 0.
inline bool delaunay_prefers_swap(const Vec2& x, const Vec2& y, const Vec2& z, const Vec2& w, const Sym2& M) {
  const Vec2 zy = z - y, xy = x - y, xw = x - w, zw = z - w;
  return cross(zy, xy) * bilinear(M, xw, zw) + bilinear(M, zy, xy) * cross(xw, zw) < 0;
}

template <int D, class Model>
typename Engine<D, Model>::CavityT& Engine<D, Model>::evaluate_swap(Index a, Index b, double gain, bool for_length,
                                                                    CavityT& cav, Index hint) {
  cav.reset(CavityKind::kSwap);
  if (!gather_shell(mesh_, a, b, cav.shell, hint)) return cav.conclude(OpResult::kRejectedTopology);
  if constexpr (D == 2) return evaluate_swap_2d(a, b, gain, for_length, cav);
  else return evaluate_swap_3d(a, b, gain, for_length, cav);
}

template <int D, class Model>
typename Engine<D, Model>::CavityT& Engine<D, Model>::evaluate_swap_2d(Index a, Index b, double gain, bool for_length,
                                                                       CavityT& cav) {
  Mesh& m = mesh_;
  const Shell& sh = cav.shell;
  if (!sh.closed || sh.boundary_facets > 0) return cav.conclude(OpResult::kRejectedBoundary);
  const Index t = sh.cells[0], t2 = sh.cells[1];
  if (m.required_cell(t) || m.required_cell(t2) || m.cref[t] != m.cref[t2]) return cav.conclude(OpResult::kRejectedBoundary);
  const Index c = sh.ring[0], d = sh.ring[1];
  if (c == d) return cav.conclude(OpResult::kRejectedTopology);
  // name the ends so that t = (c, a, b) counter-clockwise
  const int lc = m.local_index(t, c);
  if (m.cell(t)[(lc + 1) % 3] != a) std::swap(a, b);
  // gather and evaluate: the quad c-a-d-b must be convex at a and b
  const Point pa = point(a), pb = point(b), pc = point(c), pd = point(d);
  // (in the plane: both new triangles positive; on a surface: neither folds against the old)
  {
    const double* cad_x[3] = {pc.x.v.data(), pa.x.v.data(), pd.x.v.data()};
    const double* cdb_x[3] = {pc.x.v.data(), pd.x.v.data(), pb.x.v.data()};
    const double* cab_x[3] = {pc.x.v.data(), pa.x.v.data(), pb.x.v.data()};
    const double* dba_x[3] = {pd.x.v.data(), pb.x.v.data(), pa.x.v.data()};
    if (!Validity::valid(cad_x, cab_x) || !Validity::valid(cdb_x, dba_x)) return cav.conclude(OpResult::kRejectedInverted);
  }
  // With the quad strictly convex, cd cannot already be an edge: it would cross ab.
  const Point* cab[3] = {&pc, &pa, &pb};
  const Point* dba[3] = {&pd, &pb, &pa};
  const Point* cad[3] = {&pc, &pa, &pd};
  const Point* cdb[3] = {&pc, &pd, &pb};
  const double q_old = std::min(model_.quality(cab), model_.quality(dba));  // from the points at hand
  const double q_new = std::min(model_.quality(cad), model_.quality(cdb));
  const double l_new = model_.length(pc, pd);
  if (for_length) {
    if (!(q_new >= std::max(opt_.quality_floor, gain * q_old))) return cav.conclude(OpResult::kRejectedQuality);
    if (l_new > opt_.split_length || l_new < opt_.collapse_length) return cav.conclude(OpResult::kRejectedLength);
  } else if (A == 2 && opt_.delaunay_swap) {  // (a planar criterion: surfaces swap by quality)
    if constexpr (A == 2) {
      const Sym2 M = 0.25 * (model_.local_metric(pa) + model_.local_metric(pb) + model_.local_metric(pc) + model_.local_metric(pd));
      // triangles (b, c, a) = xyz and (a, d, b) = zwx: the edge xz is ba
      if (!delaunay_prefers_swap(pb.x, pc.x, pa.x, pd.x, M)) return cav.conclude(OpResult::kRejectedLength);
    }
    if (q_new < opt_.quality_floor && q_new < q_old) return cav.conclude(OpResult::kRejectedQuality);
  } else if (!(q_new > gain * q_old)) {
    return cav.conclude(OpResult::kRejectedQuality);
  }
  if (!for_length && l_new > opt_.split_length && l_new > model_.length(pa, pb)) return cav.conclude(OpResult::kRejectedLength);
  cav.quality = q_new;
  cav.old_cells.assign({t, t2});
  cav.fresh.push_back({{c, a, d}, m.cref[t]});
  cav.fresh.push_back({{c, d, b}, m.cref[t]});
  return cav.conclude(OpResult::kApplied);
}

template <int D, class Model>
typename Engine<D, Model>::CavityT& Engine<D, Model>::evaluate_face_swap(Index t, int f, CavityT& cav) {
  Mesh& m = mesh_;
  cav.reset(CavityKind::kSwap);
  if constexpr (D == 3) {
    const Index s = 4 * t + f;
    const Index nb = m.c2c[s];
    if (nb == kNone || m.is_boundary_facet(s)) return cav.conclude(OpResult::kRejectedBoundary);
    const Index t2 = slot_cell<3>(nb);
    if (m.cref[t] != m.cref[t2] || m.required_cell(t) || m.required_cell(t2)) return cav.conclude(OpResult::kRejectedBoundary);
    const Index* p = m.cell(t);
    const Index a = p[Simplex<3>::kFacet[f][0]], b = p[Simplex<3>::kFacet[f][1]], c = p[Simplex<3>::kFacet[f][2]], d = p[f];
    const Index e = m.cell(t2)[slot_facet<3>(nb)];
    if (d == e) return cav.conclude(OpResult::kRejectedTopology);
    // (a, b, c) is the face seen from outside t, so (a, b, d, e), (b, c, d, e), (c, a, d, e) are
    // positively oriented when de crosses abc
    const Index tri[3][4] = {{a, b, d, e}, {b, c, d, e}, {c, a, d, e}};
    for (const auto& q : tri)
      if (orient3d(m.coords(q[0]), m.coords(q[1]), m.coords(q[2]), m.coords(q[3])) <= 0)
        return cav.conclude(OpResult::kRejectedInverted);
    // With the three positive, de crosses the triangle abc inside the cavity, so it cannot be an
    // edge elsewhere already (its tetrahedra would overlap the cavity's).
    const Point pa = point(a), pb = point(b), pc = point(c), pd = point(d), pe = point(e);
    const Point* q0[4] = {&pa, &pb, &pd, &pe};
    const Point* q1[4] = {&pb, &pc, &pd, &pe};
    const Point* q2[4] = {&pc, &pa, &pd, &pe};
    const double q_old = std::min(quality(t), quality(t2));
    const double q_new = std::min({model_.quality(q0), model_.quality(q1), model_.quality(q2)});
    if (!(q_new > opt_.swap_gain * q_old)) return cav.conclude(OpResult::kRejectedQuality);
    if (model_.length(pd, pe) > opt_.split_length) return cav.conclude(OpResult::kRejectedLength);
    cav.quality = q_new;
    cav.old_cells.assign({t, t2});
    for (const auto& q : tri) cav.fresh.push_back({{q[0], q[1], q[2], q[3]}, m.cref[t]});
    return cav.conclude(OpResult::kApplied);
  } else {
    (void)t;
    (void)f;
    (void)m;
    return cav.conclude(OpResult::kRejectedTopology);  // a face swap is a 3D operation
  }
}

template <int D, class Model>
typename Engine<D, Model>::CavityT& Engine<D, Model>::evaluate_swap_3d(Index a, Index b, double gain, bool for_length,
                                                                       CavityT& cav) {
  Mesh& m = mesh_;
  const Shell& sh = cav.shell;
  if (m.edges.find(a, b)) return cav.conclude(OpResult::kRejectedBoundary);  // ridge or required
  const int n = sh.size();
  const int np = static_cast<int>(sh.ring.size());  // polygon vertices
  if (np < 3 || np > RingTriangulation::kMaxRing) return cav.conclude(OpResult::kRejectedTopology);
  const int ref = m.cref[sh.cells[0]];
  for (Index t : sh.cells)
    if (m.cref[t] != ref || m.required_cell(t)) return cav.conclude(OpResult::kRejectedBoundary);
  int face_ref = 0;
  std::uint8_t face_tag = 0;
  if (sh.closed) {
    if (sh.boundary_facets > 0) return cav.conclude(OpResult::kRejectedBoundary);  // an interface
  } else {
    // the two surface faces must be coplanar with one ref: the swap then keeps the surface
    const Index s0 = 4 * sh.cells[0] + m.local_index(sh.cells[0], sh.ring[1]);
    const Index s1 = 4 * sh.cells[n - 1] + m.local_index(sh.cells[n - 1], sh.ring[n - 1]);
    if (sh.boundary_facets != 2 || m.fref[s0] != m.fref[s1] || ((m.ftag[s0] | m.ftag[s1]) & kTagRequiredEntity))
      return cav.conclude(OpResult::kRejectedBoundary);
    if (!coplanar(m.coords(a), m.coords(b), m.coords(sh.ring[0]), m.coords(sh.ring[n])))
      return cav.conclude(OpResult::kRejectedBoundary);
    face_ref = m.fref[s0];
    face_tag = m.ftag[s0];
  }
  const double q_old = min_quality(sh.cells);
  // what a new configuration has to beat
  const double q_need = for_length ? std::max(opt_.quality_floor, gain * q_old) : gain * q_old;

  // evaluate: the best triangulation of the ring polygon
  points_.clear();
  for (Index x : sh.ring) points_.push_back(point(x));
  const Point pa = point(a), pb = point(b);
  RingTriangulation tri;
  const double q_new = triangulate_ring(pa, pb, q_need, tri);
  if (!(q_new > 0) || !(q_new > q_need) || tri.n == 0) return cav.conclude(OpResult::kRejectedQuality);
  const double l_ab = model_.length(pa, pb);
  auto too_long = [&](int i, int j) {
    const double l = model_.length(points_[i], points_[j]);
    if (for_length) return l > opt_.split_length || l < opt_.collapse_length;  // every new edge in band
    return l > opt_.split_length && l > l_ab;
  };
  for (int t = 0; t < tri.n; ++t) {
    const int i = tri.ikj[t][0], k = tri.ikj[t][1], j = tri.ikj[t][2];
    if ((k - i >= 2 && too_long(i, k)) || (j - k >= 2 && too_long(k, j))) return cav.conclude(OpResult::kRejectedLength);
  }
  if (!sh.closed && too_long(0, np - 1)) return cav.conclude(OpResult::kRejectedLength);

  // two tetrahedra per triangle, the new surface faces of an open shell
  for (int t = 0; t < tri.n; ++t) {
    const Index xi = sh.ring[tri.ikj[t][0]], xk = sh.ring[tri.ikj[t][1]], xj = sh.ring[tri.ikj[t][2]];
    cav.fresh.push_back({{xi, xk, xj, b}, ref});
    cav.fresh.push_back({{xi, xj, xk, a}, ref});
  }
  if (!sh.closed) {
    cav.new_facets.push_back({{sh.ring[0], sh.ring[n], a}, face_ref, face_tag});
    cav.new_facets.push_back({{sh.ring[0], sh.ring[n], b}, face_ref, face_tag});
  }
  cav.quality = q_new;
  cav.old_cells.assign(sh.cells.begin(), sh.cells.end());
  return cav.conclude(OpResult::kApplied);
}

template <int D, class Model>
double Engine<D, Model>::triangulate_ring(const Point& pa, const Point& pb, double q_need, RingTriangulation& out) {
  // best[i][j]: the best worst quality over triangulations of the sub-chain i..j closed by the
  // chord ij (1e300 for a single side); arg[i][j] the apex k of its triangle on ij
  constexpr int N = RingTriangulation::kMaxRing;
  const int np = static_cast<int>(points_.size());
  double best[N][N];
  int arg[N][N];
  auto tri_quality = [&](int i, int k, int j) {
    const double* xi = points_[i].x.v.data();
    const double* xk = points_[k].x.v.data();
    const double* xj = points_[j].x.v.data();
    if (orient3d(xi, xk, xj, pb.x.v.data()) <= 0 || orient3d(xi, xj, xk, pa.x.v.data()) <= 0) return -1.0;
    const Point* up[4] = {&points_[i], &points_[k], &points_[j], &pb};
    const Point* down[4] = {&points_[i], &points_[j], &points_[k], &pa};
    return std::min(model_.quality(up), model_.quality(down));
  };
  for (int len = 1; len < np; ++len)
    for (int i = 0; i + len < np; ++i) {
      const int j = i + len;
      best[i][j] = len == 1 ? 1e300 : -1.0;
      arg[i][j] = -1;
      for (int k = i + 1; k < j; ++k) {
        // a triangle is scored only when its two sub-chains could still beat the old shell
        const double sub = std::min(best[i][k], best[k][j]);
        if (!(sub > q_need) || !(sub > best[i][j])) continue;
        const double q = std::min(sub, tri_quality(i, k, j));
        if (q > best[i][j]) {
          best[i][j] = q;
          arg[i][j] = k;
        }
      }
    }
  // the chosen triangles, by an explicit stack of sub-chains
  out.n = 0;
  if (arg[0][np - 1] < 0) return -1.0;
  int stack[2 * N], top = 0;
  stack[top++] = 0;
  stack[top++] = np - 1;
  while (top > 0) {
    const int j = stack[--top], i = stack[--top];
    if (j - i < 2) continue;
    const int k = arg[i][j];
    out.ikj[out.n][0] = i;
    out.ikj[out.n][1] = k;
    out.ikj[out.n][2] = j;
    ++out.n;
    stack[top++] = i;
    stack[top++] = k;
    stack[top++] = k;
    stack[top++] = j;
  }
  return best[0][np - 1];
}

template <int D, class Model>
OpResult Engine<D, Model>::commit(CavityT& cav) {
  ANISO_CHECK(cav.applicable(), "commit of a cavity that was not accepted");
  switch (cav.kind) {
    case CavityKind::kSplit: commit_split(cav); break;
    case CavityKind::kCollapse:
    case CavityKind::kMerge: commit_collapse(cav); break;
    case CavityKind::kSwap: replace_cavity(mesh_, cav.old_cells, cav.fresh, cav.new_facets, replace_); break;
    case CavityKind::kMove: commit_move(cav); break;
    case CavityKind::kEmpty: ANISO_CHECK(false, "commit of an empty cavity");
  }
  cav.outcome = OpResult::kRejectedTopology;  // spent: the mesh has changed
  return OpResult::kApplied;
}

}  // namespace aniso
