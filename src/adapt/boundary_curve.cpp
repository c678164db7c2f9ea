#include "adapt/boundary_curve.hpp"

#include <algorithm>
#include <cmath>

#include "metric/eigen.hpp"

namespace aniso {

namespace {
constexpr double kPi = 3.14159265358979323846;
// sin of the angle under which a tangent counts as parallel to the chord
constexpr double kStraightSine = 1e-9;
}  // namespace

template <int A>
int BoundaryRules<2, A>::boundary_neighbours(Index v, Index* out, int* refs, int cap) const {
  int n = 0;
  m_.gather_ball(v, ball_);
  for (int k = 0; k < ball_.size(); ++k) {
    const Index c = ball_.cells[k];
    const int l = ball_.local[k];
    for (int j = 0; j < 3; ++j) {
      if (j == l || !m_.is_boundary_facet(3 * c + j)) continue;
      const Index x = m_.cell(c)[3 - l - j];  // facet j holds v and the third vertex
      bool seen = false;
      for (int i = 0; i < n; ++i) seen = seen || out[i] == x;
      if (seen || n >= cap) continue;
      refs[n] = m_.fref[3 * c + j];
      out[n++] = x;
    }
  }
  return n;
}

template <int A>
void BoundaryRules<2, A>::classify() {
  const double cos_limit = std::cos(opt_.angle_deg * kPi / 180.0);
  if constexpr (A == 3) make_ridges();
  for (Index s = 0; s < static_cast<Index>(m_.fref.size()); ++s) {
    if (!m_.alive_cell(slot_cell<2>(s)) || !m_.is_boundary_facet(s) || !(m_.ftag[s] & kTagRequiredEntity)) continue;
    m_.vtag[m_.facet_vertex(s, 0)] |= kTagRequired;
    m_.vtag[m_.facet_vertex(s, 1)] |= kTagRequired;
  }
  for (Index v = 0; v < m_.vertex_capacity(); ++v) {
    if (!m_.alive_vertex(v) || !(m_.vtag[v] & kTagBoundary)) continue;
    if (m_.vtag[v] & kTagRequired) m_.vtag[v] |= kTagCorner;
    Index nb[4];
    int refs[4];
    const int n = boundary_neighbours(v, nb, refs, 4);
    if (n != 2 || refs[0] != refs[1]) {
      m_.vtag[v] |= kTagCorner;
      continue;
    }
    if (!opt_.detect_angles) continue;
    const Point a = m_.point(v) - m_.point(nb[0]), b = m_.point(nb[1]) - m_.point(v);
    if (dot(a, b) / (norm(a) * norm(b)) < cos_limit) m_.vtag[v] |= kTagCorner;
  }
}

template <int A>
bool BoundaryRules<2, A>::curve_neighbours(Index v, Index& u, Index& w) const {
  if (!(m_.vtag[v] & kTagBoundary) || (m_.vtag[v] & kTagCorner)) return false;
  Index nb[3];
  int refs[3];
  if (boundary_neighbours(v, nb, refs, 3) != 2) return false;
  u = nb[0];
  w = nb[1];
  return true;
}

template <int A>
typename BoundaryRules<2, A>::Point BoundaryRules<2, A>::tangent(Index v, Index toward) const {
  const Point pv = m_.point(v);
  Point chord = m_.point(toward) - pv;
  chord = (1.0 / norm(chord)) * chord;
  Index u, w;
  if (!curve_neighbours(v, u, w)) return chord;
  if (w != toward) std::swap(u, w);
  if (w != toward) return chord;  // `toward` is not a boundary neighbour: no curve to follow
  // Bessel tangent (the parabola through u, v, w), oriented from u to w.
  const Point a = pv - m_.point(u), b = m_.point(w) - pv;
  const double la = norm(a), lb = norm(b);
  const Point t = (lb / la) * a + (la / lb) * b;
  return (1.0 / norm(t)) * t;
}

template <int A>
typename BoundaryRules<2, A>::Point BoundaryRules<2, A>::curve_point(Index a, Index b, double s, bool* straight) const {
  const Point pa = m_.point(a), pb = m_.point(b);
  const Point chord = pb - pa;
  const double len = norm(chord);
  const Point ta = tangent(a, b);
  const Point tb = -1.0 * tangent(b, a);  // both oriented from a to b
  const Point ua = chord * (1.0 / len);
  const double sa = norm(ta - dot(ta, ua) * ua), sb = norm(tb - dot(tb, ua) * ua);  // sines to the chord
  if (sa < kStraightSine && sb < kStraightSine) {
    if (straight) *straight = true;
    return pa + s * chord;
  }
  if (straight) *straight = false;
  // At a corner the tangent is the chord; the parabola through the corner and the next two
  // curve vertices gives the curve's own end tangent (end_tangent); when there are no two, the
  // other end's tangent reflected about the chord (a symmetric arc).
  auto reflect = [&](const Point& t) { return 2.0 * dot(t, ua) * ua - t; };
  auto beyond = [&](Index x, Index from) {  // x's curve neighbour other than `from`
    Index u, w;
    if (!curve_neighbours(x, u, w)) return kNone;
    return u == from ? w : u;
  };
  const bool corner_a = is_fixed(m_, a), corner_b = is_fixed(m_, b);
  Point t0 = ta, t1 = tb;
  if (corner_a && !corner_b) {
    const Index c = beyond(b, a);
    t0 = c != kNone ? end_tangent(pa, pb, m_.point(c)) : reflect(tb);
  }
  if (corner_b && !corner_a) {
    const Index c = beyond(a, b);
    t1 = c != kNone ? -1.0 * end_tangent(pb, pa, m_.point(c)) : reflect(ta);
  }
  const double s2 = s * s, s3 = s2 * s;
  const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
  return h00 * pa + (h10 * len) * t0 + h01 * pb + (h11 * len) * t1;
}

template <int A>
bool BoundaryRules<2, A>::place(Index v, const Ball&, const Point& d, Point& x) const {
  Index u, w;
  if (!curve_neighbours(v, u, w)) return false;
  const Point pv = m_.point(v);
  const double along = dot(d, tangent(v, w));
  const Index far = along > 0 ? w : u;
  const double s = std::min(0.45, std::fabs(along) / norm(m_.point(far) - pv));
  if (s < 1e-4) return false;
  x = on_curve(curve_point(v, far, s));
  return true;
}

template <int A>
int BoundaryRules<2, A>::move_directions(Index v, const Sym<A>&, Point* dirs) const {
  Index u, w;
  if (!curve_neighbours(v, u, w)) return 0;
  dirs[0] = tangent(v, w);
  return 1;
}


template <int A>
void BoundaryRules<2, A>::make_ridges() {
  if constexpr (A == 3) {
    const double cos_limit = std::cos(opt_.angle_deg * kPi / 180.0);
    auto normal = [&](Index c) {
      const Index* p = m_.cell(c);
      return cross(m_.point(p[1]) - m_.point(p[0]), m_.point(p[2]) - m_.point(p[0]));
    };
    // An edge listed in the file between two triangles of one ref, neither a ridge (Ridges),
    // required nor a fold, is dropped: it is what a CAD mesher writes along a patch's seam (Gmsh's
    // torus has two such circles), and kept it would pin a line of vertices to a straight-ish
    // curve the surface does not have.
    for (Index v = 0; v < m_.vertex_capacity(); ++v) m_.vtag[v] &= static_cast<std::uint8_t>(~kTagBoundary);
    for (Index c = 0; c < m_.cell_capacity(); ++c) {
      if (!m_.alive_cell(c)) continue;
      for (int i = 0; i < 3; ++i) {
        const Index s = 3 * c + i, nb = m_.c2c[s];
        if (nb != kNone && m_.is_boundary_facet(s) && !(m_.ftag[s] & (kTagRidgeEntity | kTagRequiredEntity)) &&
            m_.cref[c] == m_.cref[slot_cell<2>(nb)]) {
          m_.set_facet(s, kNoFacet, 0);
          m_.set_facet(nb, kNoFacet, 0);
        }
      }
    }
    for (Index c = 0; c < m_.cell_capacity(); ++c) {
      if (!m_.alive_cell(c)) continue;
      for (int i = 0; i < 3; ++i) {
        const Index s = 3 * c + i, nb = m_.c2c[s];
        if (m_.is_boundary_facet(s))
          for (int k = 0; k < 2; ++k) m_.vtag[m_.facet_vertex(s, k)] |= kTagBoundary;
        if (nb == kNone || nb < s || m_.is_boundary_facet(s)) continue;
        const Index c2 = slot_cell<2>(nb);
        bool ridge = m_.cref[c] != m_.cref[c2];
        if (!ridge && opt_.detect_angles) {
          const Vec3 n1 = normal(c), n2 = normal(c2);  // consistently oriented: comparable
          ridge = dot(n1, n2) < cos_limit * norm(n1) * norm(n2);
        }
        if (!ridge) continue;
        m_.set_facet(s, 0, kTagRidgeEntity);
        m_.set_facet(nb, 0, kTagRidgeEntity);
        for (int k = 0; k < 2; ++k) m_.vtag[m_.facet_vertex(s, k)] |= kTagBoundary | kTagRidge;
      }
    }
  }
}

template <int A>
Vec3 BoundaryRules<2, A>::surface_normal(Index v) const {
  if constexpr (A == 3) {
    if (opt_.surface) return opt_.surface->normal(m_.point(v), m_.cref[m_.v2c[v]]);
    m_.gather_ball(v, ball_);
    Vec3 n{};
    for (Index c : ball_.cells) {
      const Index* p = m_.cell(c);
      n = n + cross(m_.point(p[1]) - m_.point(p[0]), m_.point(p[2]) - m_.point(p[0]));
    }
    const double l = norm(n);
    return l > 0 ? (1.0 / l) * n : n;
  } else {
    return Vec3{{0.0, 0.0, 1.0}};
  }
}

template <int A>
int BoundaryRules<2, A>::interior_directions(Index v, const Sym<A>& metric, Point* dirs) const {
  if constexpr (A == 2) {
    for (int k = 0; k < 4; ++k) {
      const double a = k * 0.7853981633974483;
      dirs[k] = Vec2{{std::cos(a), std::sin(a)}};
    }
    return 4;
  } else {
    // the tangent plane's frame, the metric read in it, its principal axes
    const Vec3 n = surface_normal(v);
    Vec3 t1 = std::fabs(n[0]) < 0.6 ? Vec3{{1.0, 0.0, 0.0}} : Vec3{{0.0, 1.0, 0.0}};
    t1 = t1 - dot(t1, n) * n;
    t1 = (1.0 / norm(t1)) * t1;
    const Vec3 t2 = cross(n, t1);
    const SymEigen<2> e = sym_eigen(Sym2{{quad_form(metric, t1), bilinear(metric, t1, t2), quad_form(metric, t2)}});
    const Vec3 a1 = e.vectors[0][0] * t1 + e.vectors[0][1] * t2, a2 = e.vectors[1][0] * t1 + e.vectors[1][1] * t2;
    const double s1 = 1.0 / std::sqrt(e.values[0]), s2 = 1.0 / std::sqrt(e.values[1]);
    dirs[0] = s1 * a1;
    dirs[1] = s2 * a2;
    dirs[2] = s1 * a1 + s2 * a2;
    dirs[3] = s1 * a1 - s2 * a2;
    return 4;
  }
}

template class BoundaryRules<2, 2>;
template class BoundaryRules<2, 3>;

}  // namespace aniso
