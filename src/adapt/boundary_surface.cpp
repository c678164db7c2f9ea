#include "adapt/boundary_surface.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "adapt/pn_patch.hpp"
#include "metric/eigen.hpp"

namespace aniso {

namespace {

constexpr double kPi = 3.14159265358979323846;
// sin of the angle under which a tangent counts as parallel to the chord (a straight ridge) or
// a normal as square to it (a planar face)
constexpr double kStraightSine = 1e-9;
// relative cross product under which two face normals count as parallel (a planar surface)
constexpr double kPlanarSine = 1e-12;

Vec3 unit(const Vec3& v) {
  const double n = norm(v);
  return n > 0 ? (1.0 / n) * v : v;
}

/// Bessel tangent of the curve through u, v, w at v (the parabola's), oriented from u to w.
Vec3 bessel_tangent(const Vec3& u, const Vec3& v, const Vec3& w) {
  const Vec3 a = v - u, b = w - v;
  const double la = norm(a), lb = norm(b);
  if (!(la > 0) || !(lb > 0)) return unit(w - u);
  return unit((lb / la) * a + (la / lb) * b);
}

struct SurfaceEdge {
  std::uint64_t key;
  Index slot;
};

/// True when face slot s traverses the edge from a to b (in its Simplex<3>::kFacet order).
bool face_runs(const VolumeMesh& m, Index s, Index a, Index b) {
  const Index* p = &m.c2v[4 * static_cast<size_t>(s / 4)];
  for (int k = 0; k < 3; ++k)
    if (p[Simplex<3>::kFacet[s % 4][k]] == a && p[Simplex<3>::kFacet[s % 4][(k + 1) % 3]] == b) return true;
  return false;
}

/// Outward normal of face slot s (4t + i), not normalised (twice the area).
Vec3 face_normal(const VolumeMesh& m, Index s) {
  const Index* p = &m.c2v[4 * static_cast<size_t>(s / 4)];
  const Vec3 a = m.point(p[Simplex<3>::kFacet[s % 4][0]]), b = m.point(p[Simplex<3>::kFacet[s % 4][1]]), c = m.point(p[Simplex<3>::kFacet[s % 4][2]]);
  return cross(b - a, c - a);
}

/// Ridges of the surface (see the header): ref changes, folds, non-manifold surface edges.
void detect_ridges(VolumeMesh& m, const BoundaryOptions& opt) {
  const double cos_limit = std::cos(opt.angle_deg * kPi / 180.0);
  std::vector<SurfaceEdge> se;
  for (Index s = 0; s < static_cast<Index>(m.fref.size()); ++s) {
    if (!m.alive_cell(s / 4) || m.fref[s] == kNoFacet) continue;
    if (m.c2c[s] != kNone && m.c2c[s] < s) continue;  // an interface face once
    const Index* p = &m.c2v[4 * static_cast<size_t>(s / 4)];
    for (int k = 0; k < 3; ++k)
      se.push_back({edge_key(p[Simplex<3>::kFacet[s % 4][k]], p[Simplex<3>::kFacet[s % 4][(k + 1) % 3]]), s});
  }
  std::sort(se.begin(), se.end(), [](const SurfaceEdge& x, const SurfaceEdge& y) {
    return x.key < y.key || (x.key == y.key && x.slot < y.slot);
  });
  for (size_t i = 0; i < se.size();) {
    size_t j = i + 1;
    while (j < se.size() && se[j].key == se[i].key) ++j;
    const Index a = key_first(se[i].key), b = key_second(se[i].key);
    bool ridge = j - i != 2;
    if (!ridge) {
      const Index s1 = se[i].slot, s2 = se[i + 1].slot;
      ridge = m.fref[s1] != m.fref[s2];
      if (!ridge && opt.detect_angles) {
        Vec3 n1 = face_normal(m, s1), n2 = face_normal(m, s2);
        // consistently oriented faces run along a shared edge in opposite directions
        if (face_runs(m, s1, a, b) == face_runs(m, s2, a, b)) n2 = -1.0 * n2;
        ridge = dot(n1, n2) < cos_limit * norm(n1) * norm(n2);
      }
    }
    if (ridge && !m.edges.find(a, b)) m.edges.insert(a, b, {0, kTagRidgeEntity});
    i = j;
  }
}

/// The (up to two) ridge neighbours of v, found in `ball` (the ball of v). Returns their count.
int ridge_neighbours(const VolumeMesh& m, Index v, const Ball& ball, Index out[2]) {
  int n = 0;
  for (int k = 0; k < ball.size(); ++k) {
    const Index* p = &m.c2v[4 * static_cast<size_t>(ball.cells[k])];
    for (int i = 0; i < 4; ++i) {
      const Index x = p[i];
      if (x == v || (n > 0 && out[0] == x) || (n > 1 && out[1] == x)) continue;
      if (is_ridge_edge(m, v, x)) {
        if (n < 2) out[n] = x;
        ++n;
      }
    }
  }
  return n;
}

/// Recomputes the normal (surface vertex), tangent (ridge vertex) and planar tag of boundary
/// vertex v from the faces and ridge edges around it. `ball` is scratch.
void update_surface_vertex(VolumeMesh& m, Index v, Ball& ball) {
  double* nv = &m.vdir[3 * static_cast<size_t>(v)];
  m.vtag[v] &= static_cast<std::uint8_t>(~kTagPlanar);
  for (int k = 0; k < 3; ++k) nv[k] = 0.0;
  if (is_fixed(m, v) || !(m.vtag[v] & kTagBoundary)) return;
  m.gather_ball(v, ball);
  if (m.vtag[v] & kTagRidge) {
    Index r[2];
    if (ridge_neighbours(m, v, ball, r) != 2) return;
    bessel_tangent(m.point(r[0]), m.point(v), m.point(r[1])).store(nv);
    return;
  }
  // The face normals weighted by Max's rule, 1 / (|e1|² |e2|²) with e1, e2 the face's edges at v
  // (times the face's cross product e1 × e2): exact for a vertex whose neighbours lie on a
  // sphere through it, where area weights tilted by up to 7° at the irregular fan of a coarse
  // sphere (and its PN patches sank 7.5e-3 of the radius 0.5 there, against 1e-3 now). Interface
  // faces are seen from both sides, so each is taken once and turned to agree with the sum so far.
  Vec3 sum{{0, 0, 0}}, first{{0, 0, 0}};
  bool planar = true, have_first = false;
  for (int k = 0; k < ball.size(); ++k) {
    const Index t = ball.cells[k];
    for (int i = 0; i < 4; ++i) {
      const Index s = 4 * t + i;
      if (i == ball.local[k] || m.fref[s] == kNoFacet) continue;
      if (m.c2c[s] != kNone && m.c2c[s] < s) continue;
      Vec3 n = face_normal(m, s);
      double w = 1;
      for (int j = 0; j < 3; ++j) {
        const Index u = m.facet_vertex(s, j);
        if (u != v) w *= dot(m.point(u) - m.point(v), m.point(u) - m.point(v));
      }
      n = (1.0 / w) * n;
      if (m.c2c[s] != kNone && dot(n, sum) < 0) n = -1.0 * n;
      if (!have_first) {
        first = n;
        have_first = true;
      } else if (norm(cross(n, first)) > kPlanarSine * norm(n) * norm(first) || dot(n, first) < 0) {
        planar = false;
      }
      sum = sum + n;
    }
  }
  if (!have_first) return;
  unit(sum).store(nv);
  if (planar) m.vtag[v] |= kTagPlanar;
}

/// Unit mean normal of the boundary faces containing the shell's edge (zero if none).
Vec3 shell_boundary_normal(const VolumeMesh& m, const Shell& sh) {
  Vec3 sum{{0, 0, 0}};
  for (int k = 0; k < sh.size(); ++k) {
    const Index t = sh.cells[k];
    // the faces of tet k containing ab are opposite ring[k] and ring[k+1]
    for (int e = 0; e < 2; ++e) {
      const Index s = 4 * t + m.local_index(t, sh.ring_at(k + e));
      if (m.fref[s] == kNoFacet) continue;
      Vec3 n = unit(face_normal(m, s));
      if (m.c2c[s] != kNone && dot(n, sum) < 0) n = -1.0 * n;
      sum = sum + n;
    }
  }
  return unit(sum);
}

/// Surface vertex u's normal mirrored in the bisecting plane of the chord u → a: the normal at
/// a of a circular arc from u with u's normal (exact in slope on a parabola).
Vec3 mirrored_normal(const VolumeMesh& m, Index a, Index u) {
  const Vec3 e = unit(m.point(a) - m.point(u)), nu = m.direction(u);
  return nu - (2 * dot(nu, e)) * e;
}

/// The normal the surface reconstruction uses at end `a` of the surface edge of `shell`: the
/// vertex normal of a surface vertex. A ridge or corner vertex has no normal of its own; the
/// surface's there, on the shell's side, is the mean of its surface neighbours' normals on that
/// side (faces of the shell's ref within the ridge angle of the shell's faces), each mirrored in
/// the bisecting plane of its chord to a (the ends of a circular arc; exact in slope on a
/// parabola). Without such neighbours, the mean normal of the faces on the edge: a chord's
/// normal, with which a bent face reconstructed from ridges three cells apart sank 8e-3 below
/// it.
Vec3 edge_end_normal(const VolumeMesh& m, Index a, const Shell& sh, double cos_limit, Ball& ball) {
  if (is_surface_vertex(m, a)) return m.direction(a);
  const Vec3 faces = shell_boundary_normal(m, sh);
  int ref = kNoFacet;
  for (int k = 0; k < sh.size() && ref == kNoFacet; ++k)
    for (int e = 0; e < 2 && ref == kNoFacet; ++e) ref = m.fref[4 * sh.cells[k] + m.local_index(sh.cells[k], sh.ring_at(k + e))];
  m.gather_ball(a, ball);
  Vec3 sum{{0, 0, 0}};
  for (int k = 0; k < ball.size(); ++k)
    for (int i = 0; i < 4; ++i) {
      const Index s = 4 * ball.cells[k] + i;
      if (i == ball.local[k] || m.fref[s] != ref) continue;
      const Vec3 fn = unit(face_normal(m, s));
      if (std::fabs(dot(fn, faces)) < cos_limit) continue;  // across a fold of the same ref
      for (int j = 0; j < 3; ++j) {
        const Index u = m.facet_vertex(s, j);
        if (u == a || !is_surface_vertex(m, u)) continue;
        Vec3 na = mirrored_normal(m, a, u);
        if (dot(na, faces) < 0) na = -1.0 * na;
        sum = sum + na;
      }
    }
  return norm(sum) > 0 ? unit(sum) : faces;
}

/// The point at parameter s ∈ [0, 1] from a to b on the ridge curve through ridge edge ab (exactly
/// a + s (b − a) when straight).
Vec3 ridge_curve_point(const VolumeMesh& m, Index a, Index b, double s, Ball& ball) {
  const Vec3 pa = m.point(a), pb = m.point(b);
  const Vec3 chord = pb - pa;
  const double len = norm(chord);
  const Vec3 u = (1.0 / len) * chord;
  // tangents oriented from a to b; a corner end has none
  const bool ta_ok = is_ridge_vertex(m, a), tb_ok = is_ridge_vertex(m, b);
  Vec3 ta = ta_ok ? m.direction(a) : u, tb = tb_ok ? m.direction(b) : u;
  if (dot(ta, u) < 0) ta = -1.0 * ta;
  if (dot(tb, u) < 0) tb = -1.0 * tb;
  const double sa = norm(cross(ta, u)), sb = norm(cross(tb, u));
  if (sa <= kStraightSine && sb <= kStraightSine) {
    return pa + s * chord;
  }
  // At a corner, the parabola through it and the next two ridge vertices (end_tangent); when
  // the next one is a corner too, the other end's tangent reflected about the chord.
  auto reflect = [&](const Vec3& t) { return 2.0 * dot(t, u) * u - t; };
  auto beyond = [&](Index x, Index from) {  // x's ridge neighbour other than `from`
    m.gather_ball(x, ball);
    Index r[2];
    if (ridge_neighbours(m, x, ball, r) != 2) return kNone;
    return r[0] == from ? r[1] : r[0];
  };
  if (!ta_ok && tb_ok) {
    const Index c = beyond(b, a);
    ta = c != kNone ? end_tangent(pa, pb, m.point(c)) : reflect(tb);
  }
  if (!tb_ok && ta_ok) {
    const Index c = beyond(a, b);
    tb = c != kNone ? -1.0 * end_tangent(pb, pa, m.point(c)) : reflect(ta);
  }
  const double s2 = s * s, s3 = s2 * s;
  const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
  return h00 * pa + (h10 * len) * ta + h01 * pb + (h11 * len) * tb;
}

/// The point at s from a to b on the PN curve of a smooth surface edge with unit normals na, nb
/// at its ends; the chord point when both normals are square to the chord (planar surface).
Vec3 surface_curve_point(const Vec3& a, const Vec3& b, const Vec3& na, const Vec3& nb, double s) {
  const Vec3 e = b - a;
  const double len = norm(e);
  const double wa = dot(e, na), wb = -dot(e, nb);
  if (std::fabs(wa) <= kStraightSine * len && std::fabs(wb) <= kStraightSine * len) {
    return a + s * e;
  }
  // PN edge curve: the cubic Bézier with inner control points on the tangent planes.
  const Vec3 c1 = (1.0 / 3.0) * (2.0 * a + b - wa * na);
  const Vec3 c2 = (1.0 / 3.0) * (2.0 * b + a - wb * nb);
  const double r = 1 - s;
  return (r * r * r) * a + (3 * r * r * s) * c1 + (3 * r * s * s) * c2 + (s * s * s) * b;
}

/// Projects the displacement d of surface vertex v onto the plane of normal n. When n is an
/// axis direction (two components exactly zero), that coordinate of d is set exactly to zero.
Vec3 tangential_part(const Vec3& d, const Vec3& n) {
  Vec3 r = d;
  for (int k = 0; k < 3; ++k)
    if (n[(k + 1) % 3] == 0.0 && n[(k + 2) % 3] == 0.0) {
      r[k] = 0.0;  // an axis-aligned plane: leave that coordinate exactly as it is
      return r;
    }
  const double nn = dot(n, n);
  return nn > 0 ? d - (dot(d, n) / nn) * n : d;
}

/// The normals the PN patch of boundary face slot s uses at its three corners (kFacet order),
/// turned to the face's side: a surface vertex's own; at a ridge or corner vertex the face's
/// surface corners' normals mirrored to it, as edge_end_normal does (the face's own normal is a
/// chord's), else the face's normal.
void face_corner_normals(const VolumeMesh& m, Index s, Vec3 nq[3]) {
  const Index* p = m.cell(s / 4);
  Index x[3];
  for (int j = 0; j < 3; ++j) x[j] = p[Simplex<3>::kFacet[s % 4][j]];
  const Vec3 un = unit(cross(m.point(x[1]) - m.point(x[0]), m.point(x[2]) - m.point(x[0])));
  for (int j = 0; j < 3; ++j) {
    nq[j] = un;
    if (is_surface_vertex(m, x[j])) {
      nq[j] = m.direction(x[j]);
    } else {
      Vec3 sum{{0, 0, 0}};
      for (int o = 0; o < 3; ++o)
        if (o != j && is_surface_vertex(m, x[o])) {
          Vec3 mn = mirrored_normal(m, x[j], x[o]);
          if (dot(mn, un) < 0) mn = -1.0 * mn;
          sum = sum + mn;
        }
      if (norm(sum) > 0) nq[j] = unit(sum);
    }
    if (dot(nq[j], un) < 0) nq[j] = -1.0 * nq[j];
  }
}

/// The point of the PN surface over the faces around v (v at its old place) that lies along the
/// normal of the face containing the tangential trial point y. False when y leaves the faces.
bool lift_to_surface(const VolumeMesh& m, const Ball& ball, const Vec3& y, Vec3& out) {
  for (int k = 0; k < ball.size(); ++k) {
    const Index t = ball.cells[k];
    for (int i = 0; i < 4; ++i) {
      const Index s = 4 * t + i;
      if (i == ball.local[k] || m.fref[s] == kNoFacet) continue;
      const Index* p = m.cell(t);
      Vec3 q[3], nq[3];
      for (int j = 0; j < 3; ++j) q[j] = m.point(p[Simplex<3>::kFacet[i][j]]);
      const Vec3 n = cross(q[1] - q[0], q[2] - q[0]);
      const double nn = dot(n, n);
      if (!(nn > 0)) continue;
      double w[3];
      for (int j = 0; j < 3; ++j) w[j] = dot(cross(q[(j + 1) % 3] - y, q[(j + 2) % 3] - y), n) / nn;
      if (w[0] < -1e-12 || w[1] < -1e-12 || w[2] < -1e-12) continue;
      face_corner_normals(m, s, nq);
      out = pn_patch_point(q, nq, w);
      return true;
    }
  }
  return false;
}

}  // namespace

double surface_deviation(const VolumeMesh& m) {
  // the PN patch at the centroid and the edge midpoints of every boundary face, against the face
  static constexpr double kSamples[4][3] = {{1 / 3.0, 1 / 3.0, 1 / 3.0}, {0.5, 0.5, 0}, {0, 0.5, 0.5}, {0.5, 0, 0.5}};
  double worst = 0;
  for (Index s = 0; s < static_cast<Index>(m.fref.size()); ++s) {
    if (m.fref[s] == kNoFacet || !m.alive_cell(s / 4) || (m.c2c[s] != kNone && m.c2c[s] < s)) continue;
    Vec3 q[3], nq[3];
    for (int j = 0; j < 3; ++j) q[j] = m.point(m.cell(s / 4)[Simplex<3>::kFacet[s % 4][j]]);
    const Vec3 un = unit(cross(q[1] - q[0], q[2] - q[0]));
    if (!(norm(un) > 0)) continue;
    face_corner_normals(m, s, nq);
    for (const auto& w : kSamples) worst = std::max(worst, std::fabs(dot(pn_patch_point(q, nq, w) - q[0], un)));
  }
  return worst;
}

void classify_boundary(VolumeMesh& m, const BoundaryOptions& opt) {
  const Index nv = m.vertex_capacity();
  for (Index s = 0; s < static_cast<Index>(m.ftag.size()); ++s)
    if (m.alive_cell(s / 4) && m.fref[s] != kNoFacet && (m.ftag[s] & kTagRequiredEntity))
      for (int k = 0; k < 3; ++k) m.vtag[m.c2v[4 * (s / 4) + Simplex<3>::kFacet[s % 4][k]]] |= kTagRequired;
  detect_ridges(m, opt);
  std::vector<int> ridges(static_cast<size_t>(nv), 0);
  m.edges.for_each([&](Index a, Index b, const EdgeInfo& e) {
    if (e.tag & kTagRequiredEntity) {
      m.vtag[a] |= kTagRequired;
      m.vtag[b] |= kTagRequired;
    }
    if (e.tag & kTagRidgeEntity) {
      ++ridges[a];
      ++ridges[b];
    }
  });
  for (Index v = 0; v < nv; ++v) {
    m.vtag[v] &= static_cast<std::uint8_t>(~(kTagRidge | kTagPlanar));
    if (!m.alive_vertex(v) || !(m.vtag[v] & kTagBoundary)) continue;
    if (m.vtag[v] & kTagRequired) m.vtag[v] |= kTagCorner;
    if (ridges[v] > 0) m.vtag[v] |= kTagRidge;
    if (ridges[v] == 1 || ridges[v] > 2) m.vtag[v] |= kTagCorner;
  }
  Ball ball;
  const double cos_limit = std::cos(opt.angle_deg * kPi / 180.0);
  for (Index v = 0; v < nv; ++v) {
    if (!m.alive_vertex(v) || !(m.vtag[v] & kTagBoundary)) continue;
    if (is_ridge_vertex(m, v) && opt.detect_angles) {
      // a ridge that turns sharply at v makes v a corner
      m.gather_ball(v, ball);
      Index r[2];
      if (ridge_neighbours(m, v, ball, r) == 2) {
        const Vec3 a = m.point(v) - m.point(r[0]), b = m.point(r[1]) - m.point(v);
        if (dot(a, b) < cos_limit * norm(a) * norm(b)) m.vtag[v] |= kTagCorner;
      }
    }
    update_surface_vertex(m, v, ball);
  }
}





double point_triangle_distance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  // Ericson, Real-Time Collision Detection §5.1.5: the closest point by Voronoi regions.
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return norm(ap);
  const Vec3 bp = p - b;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return norm(bp);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return norm(p - (a + (d1 / (d1 - d3)) * ab));
  const Vec3 cp = p - c;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return norm(cp);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return norm(p - (a + (d2 / (d2 - d6)) * ac));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return norm(p - (b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b)));
  const double denom = 1.0 / (va + vb + vc);
  return norm(p - (a + (vb * denom) * ab + (vc * denom) * ac));
}


Vec3 BoundaryRules<3, 3>::split_point(const Shell& sh, const Vec3& pa, const Vec3& pb, double s) const {
  const Vec3 chord = pa + s * (pb - pa);
  const Index a = sh.a, b = sh.b;
  const bool ridge = is_ridge_edge(m_, a, b);
  const double cos_limit = std::cos(opt_.angle_deg * 3.14159265358979323846 / 180.0);
  // the ends' directions: ridge tangents (a corner has none: the chord's) or surface normals
  auto ridge_dir = [&](Index v) { return is_ridge_vertex(m_, v) ? m_.direction(v) : unit(pb - pa); };
  const Vec3 na = ridge ? ridge_dir(a) : edge_end_normal(m_, a, sh, cos_limit, ball_),
             nb = ridge ? ridge_dir(b) : edge_end_normal(m_, b, sh, cos_limit, ball_);
  const Vec3 x = ridge ? ridge_curve_point(m_, a, b, s, ball_) : surface_curve_point(pa, pb, na, nb, s);
  // A smooth surface (end normals, or ridge tangents, within the ridge angle) is followed: the
  // sizes from --hausd make its chords short enough (metric/boundary_hausdorff.hpp); clamping the
  // bow there kept a coarse sphere's new vertices near its old flat faces (1.8e-2 off at
  // hausd 1e-3). A fold (a sharper turn, only possible under --no-angle or at a corner's edge)
  // is rounded off by at most hausd.
  const double c = std::fabs(dot(na, nb)) / (norm(na) * norm(nb));
  if (c >= cos_limit) return x;
  const Vec3 bow = x - chord;
  const double dev = norm(bow);
  return dev > opt_.hausd ? chord + (opt_.hausd / dev) * bow : x;
}

bool BoundaryRules<3, 3>::feature_allows_collapse(Index v, Index w, const Ball& ball, Index& other) const {
  other = kNone;
  if (!is_ridge_vertex(m_, v)) return true;
  if (!is_ridge_edge(m_, v, w)) return false;
  Index r[2];
  if (ridge_neighbours(m_, v, ball, r) != 2) return false;
  other = r[0] == w ? r[1] : r[0];
  return other != w;
}

bool BoundaryRules<3, 3>::feature_allows_merge(Index v, Index w) const {
  const bool ridge = is_ridge_vertex(m_, v);
  if (ridge != is_ridge_vertex(m_, w)) return false;
  if (ridge) return is_ridge_edge(m_, v, w);
  return (m_.vtag[v] & kTagPlanar) && (m_.vtag[w] & kTagPlanar);
}

bool BoundaryRules<3, 3>::place(Index v, const Ball& ball, const Vec3& d, Vec3& x) const {
  const Vec3 pv = m_.point(v);
  if (is_ridge_vertex(m_, v)) {
    Index r[2];
    if (ridge_neighbours(m_, v, ball, r) != 2) return false;
    const Vec3 t = m_.direction(v);
    const double along = dot(d, t);
    const Index far = dot(m_.point(r[0]) - pv, t) * along > 0 ? r[0] : r[1];
    x = ridge_curve_point(m_, v, far, std::min(0.45, std::fabs(along) / norm(m_.point(far) - pv)), ball_);
    return true;
  }
  if (!is_surface_vertex(m_, v)) return false;
  x = pv + tangential_part(d, m_.direction(v));
  if (m_.vtag[v] & kTagPlanar) return true;
  return lift_to_surface(m_, ball, x, x);
}

int BoundaryRules<3, 3>::move_directions(Index v, const Sym3& metric, Vec3* dirs) const {
  if (is_ridge_vertex(m_, v)) {
    dirs[0] = m_.direction(v);
    return 1;
  }
  if (!is_surface_vertex(m_, v)) return 0;
  // the principal axes, one unit of metric length each, kept when at least a tenth of that
  // remains in the tangent plane
  const SymEigen<3> e = sym_eigen(metric);
  int n = 0;
  for (int i = 0; i < 3; ++i) {
    const Vec3 d = tangential_part((1.0 / std::sqrt(e.values[i])) * e.vectors[i], m_.direction(v));
    if (quad_form(metric, d) > 0.01) dirs[n++] = d;
  }
  return n;
}

void BoundaryRules<3, 3>::refresh(Index v) { update_surface_vertex(m_, v, ball_); }

int BoundaryRules<3, 3>::interior_directions(Index, const Sym3& metric, Vec3* dirs) const {
  const SymEigen<3> e = sym_eigen(metric);
  for (int i = 0; i < 3; ++i) dirs[i] = (1.0 / std::sqrt(e.values[i])) * e.vectors[i];
  return 3;
}

}  // namespace aniso
