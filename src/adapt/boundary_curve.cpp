#include "adapt/boundary_curve.hpp"

#include <algorithm>
#include <cmath>

namespace aniso {

namespace {
constexpr double kPi = 3.14159265358979323846;
// sin of the angle under which a tangent counts as parallel to the chord
constexpr double kStraightSine = 1e-9;
}  // namespace

int BoundaryRules<2, 2>::boundary_neighbours(Index v, Index* out, int* refs, int cap) const {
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

void BoundaryRules<2, 2>::classify() {
  const double cos_limit = std::cos(opt_.angle_deg * kPi / 180.0);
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
    const Vec2 a = m_.point(v) - m_.point(nb[0]), b = m_.point(nb[1]) - m_.point(v);
    if (dot(a, b) / (norm(a) * norm(b)) < cos_limit) m_.vtag[v] |= kTagCorner;
  }
}

bool BoundaryRules<2, 2>::curve_neighbours(Index v, Index& u, Index& w) const {
  if (!(m_.vtag[v] & kTagBoundary) || (m_.vtag[v] & kTagCorner)) return false;
  Index nb[3];
  int refs[3];
  if (boundary_neighbours(v, nb, refs, 3) != 2) return false;
  u = nb[0];
  w = nb[1];
  return true;
}

Vec2 BoundaryRules<2, 2>::tangent(Index v, Index toward) const {
  const Vec2 pv = m_.point(v);
  Vec2 chord = m_.point(toward) - pv;
  chord = (1.0 / norm(chord)) * chord;
  Index u, w;
  if (!curve_neighbours(v, u, w)) return chord;
  if (w != toward) std::swap(u, w);
  if (w != toward) return chord;  // `toward` is not a boundary neighbour: no curve to follow
  // Bessel tangent (the parabola through u, v, w), oriented from u to w.
  const Vec2 a = pv - m_.point(u), b = m_.point(w) - pv;
  const double la = norm(a), lb = norm(b);
  const Vec2 t = (lb / la) * a + (la / lb) * b;
  return (1.0 / norm(t)) * t;
}

Vec2 BoundaryRules<2, 2>::curve_point(Index a, Index b, double s, bool* straight) const {
  const Vec2 pa = m_.point(a), pb = m_.point(b);
  const Vec2 chord = pb - pa;
  const double len = norm(chord);
  const Vec2 ta = tangent(a, b);
  const Vec2 tb = -1.0 * tangent(b, a);  // both oriented from a to b
  const double sa = std::fabs(cross(ta, chord)) / len, sb = std::fabs(cross(tb, chord)) / len;
  if (sa < kStraightSine && sb < kStraightSine) {
    if (straight) *straight = true;
    return pa + s * chord;
  }
  if (straight) *straight = false;
  // At a corner the tangent is the chord; the parabola through the corner and the next two
  // curve vertices gives the curve's own end tangent (end_tangent); when there are no two, the
  // other end's tangent reflected about the chord (a symmetric arc).
  const Vec2 ua = chord * (1.0 / len);
  auto reflect = [&](const Vec2& t) { return 2.0 * dot(t, ua) * ua - t; };
  auto beyond = [&](Index x, Index from) {  // x's curve neighbour other than `from`
    Index u, w;
    if (!curve_neighbours(x, u, w)) return kNone;
    return u == from ? w : u;
  };
  const bool corner_a = is_fixed(m_, a), corner_b = is_fixed(m_, b);
  Vec2 t0 = ta, t1 = tb;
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

bool BoundaryRules<2, 2>::place(Index v, const Ball&, const Vec2& d, Vec2& x) const {
  Index u, w;
  if (!curve_neighbours(v, u, w)) return false;
  const Vec2 pv = m_.point(v);
  const double along = dot(d, tangent(v, w));
  const Index far = along > 0 ? w : u;
  const double s = std::min(0.45, std::fabs(along) / norm(m_.point(far) - pv));
  if (s < 1e-4) return false;
  x = curve_point(v, far, s);
  return true;
}

int BoundaryRules<2, 2>::move_directions(Index v, const Sym2&, Vec2* dirs) const {
  Index u, w;
  if (!curve_neighbours(v, u, w)) return 0;
  dirs[0] = tangent(v, w);
  return 1;
}

double distance_to_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double l2 = dot(ab, ab);
  double s = l2 > 0 ? dot(p - a, ab) / l2 : 0.0;
  s = std::clamp(s, 0.0, 1.0);
  return norm(p - (a + s * ab));
}

}  // namespace aniso
