#pragma once
/// Vertex smoothing in the metric, with two goals:
///   - lengths: each neighbour x_j proposes the point on the ray x_j → v at unit metric distance
///     from x_j; the target is their mean. The move is kept when the worst quality of the ball
///     does not drop, or when the edges get closer to unit length while the worst quality stays
///     above `smooth_quality_floor`.
///   - quality: each triangle (v, a, b) of the ball proposes the apex that would make it the
///     unit equilateral triangle over ab in its metric (the model's ideal_apex); the target is
///     their mean, kept only when the worst quality of the ball rises.
/// Targets are tried with relaxation 1, 1/2, 1/4; no triangle may invert. A boundary vertex
/// slides along its reconstructed curve by the tangential part of the move instead.
#include <algorithm>
#include <cmath>

#include "adapt/engine_2d.hpp"
#include "core/predicates.hpp"

namespace aniso {

/// Penalty of an edge length l: symmetric in l and 1/l, zero at 1, and much steeper outside
/// [1/√2, √2] so that bringing one edge into the band outweighs small changes inside it.
inline double length_deviation(double l) {
  const double r = l > 1 ? l : 1 / l;  // ≥ 1, the same for l and 1/l
  const double d = r - 1;
  constexpr double kBand = 0.41421356237309515;  // √2 − 1
  const double out = d > kBand ? d - kBand + 0.05 : 0.0;
  return d * d + 20.0 * out * out;
}

template <class Model>
OpResult Engine2<Model>::smooth_vertex(Index v, SmoothGoal goal) {
  TriMesh& m = mesh_;
  if (is_fixed(m, v)) return OpResult::kRejectedBoundary;
  Ball& ball = ball_a;
  m.gather_ball(v, ball);
  const int n = static_cast<int>(ball.tri.size());
  const Point pv = point(v);
  const bool on_boundary = (m.vtag[v] & kTagBoundary) != 0;

  // gather the neighbours (the ccw-next vertex of each ball triangle, plus the far end of an
  // open ball) and the current worst quality and length energy
  ring_a.clear();
  for (int k = 0; k < n; ++k) ring_a.push_back(m.tv[3 * ball.tri[k] + (ball.local[k] + 1) % 3]);
  if (!ball.closed) ring_a.push_back(m.tv[3 * ball.tri[n - 1] + (ball.local[n - 1] + 2) % 3]);
  points.clear();
  for (Index x : ring_a) points.push_back(point(x));
  double old_min = 1e300, old_energy = 0;
  for (int k = 0; k < n; ++k) {
    const Point& pa = points[k];
    const Point& pb = points[(k + 1) % points.size()];
    old_min = std::min(old_min, model_.quality(pv, pa, pb));
  }
  for (const Point& p : points) old_energy += length_deviation(model_.length(pv, p));

  Vec2 sum{{0, 0}};
  int count = 0;
  if (goal == SmoothGoal::kLength) {
    for (const Point& p : points) {
      const double l = model_.length(p, pv);
      if (!(l > 0)) continue;
      sum = sum + (p.x + (1.0 / l) * (pv.x - p.x));
      ++count;
    }
  } else {
    for (int k = 0; k < n; ++k) {
      sum = sum + model_.ideal_apex(points[k], points[(k + 1) % points.size()], pv);
      ++count;
    }
  }
  if (count == 0) return OpResult::kRejectedLength;
  const Vec2 target = (1.0 / count) * sum;
  // a move of a small fraction of an edge is not worth its cost (nor its stamp)
  if (model_.local_length(pv, target - pv.x) < min_move_) return OpResult::kRejectedLength;

  // A boundary vertex slides along its curve instead: by the target's tangential offset, on
  // the boundary edge on that side.
  Index slide_edge = kNone;
  double slide_s = 0;
  bool slide_from_start = true;
  if (on_boundary) {
    Index u, w;
    if (!boundary_neighbours(m, v, u, w)) return OpResult::kRejectedBoundary;
    const Vec2 tangent = boundary_tangent(m, v, w);
    const double along = dot(target - pv.x, tangent);
    const Index far = along > 0 ? w : u;
    const double len = norm(m.point(far) - pv.x);
    slide_s = std::min(0.45, std::fabs(along) / len);
    if (slide_s < 1e-4) return OpResult::kRejectedLength;
    Index e[3];
    const int ne = boundary_edges_at(m, v, e, 3);
    for (int k = 0; k < ne; ++k)
      if (m.be[2 * e[k]] == far || m.be[2 * e[k] + 1] == far) slide_edge = e[k];
    if (slide_edge == kNone) return OpResult::kRejectedBoundary;
    slide_from_start = m.be[2 * slide_edge] == v;
  }

  for (double relax : {1.0, 0.5, 0.25}) {
    Vec2 x;
    if (!on_boundary)
      x = pv.x + relax * (target - pv.x);
    else
      x = boundary_point(m, slide_edge, slide_from_start ? relax * slide_s : 1.0 - relax * slide_s);
    bool valid = true;
    for (int k = 0; k < n && valid; ++k)
      valid = orient2d(x.v.data(), points[k].x.v.data(), points[(k + 1) % points.size()].x.v.data()) > 0;
    if (!valid) continue;
    const Point px = model_.make(x, pv);
    double new_min = 1e300, new_energy = 0;
    for (int k = 0; k < n; ++k) new_min = std::min(new_min, model_.quality(px, points[k], points[(k + 1) % points.size()]));
    bool keep;
    if (goal == SmoothGoal::kQuality) {
      // better worst quality, without pushing an edge out of the length band
      keep = new_min > old_min * (1.0 + 1e-6);
      for (size_t j = 0; j < points.size() && keep; ++j) {
        const double l_new = model_.length(px, points[j]);
        if (l_new > opt_.split_length || l_new < opt_.collapse_length) {
          const double l_old = model_.length(pv, points[j]);
          keep = length_deviation(l_new) <= length_deviation(l_old);
        }
      }
    } else {
      for (const Point& p : points) new_energy += length_deviation(model_.length(px, p));
      // the worst quality does not drop, or the edges get closer to unit length while the
      // worst quality stays above the relaxed floor
      keep = new_min >= old_min || (new_energy < old_energy && new_min >= opt_.smooth_quality_floor);
    }
    if (!keep) continue;
    m.xyz[2 * v] = x[0];
    m.xyz[2 * v + 1] = x[1];
    model_.store(v, px);
    for (int k = 0; k < n; ++k) m.touch(ball.tri[k]);
    return OpResult::kApplied;
  }
  return OpResult::kRejectedQuality;
}

}  // namespace aniso

namespace aniso {

/// Pattern search for the position of v that maximises the worst quality of its ball: steps of
/// `step0` metric units along 8 directions (the tangent only, on the boundary), the best
/// improving move taken, the step halved when none improves, until it falls below 1/64 of a
/// unit. No edge may be pushed out of the length band, no triangle inverted. Slower than a
/// smoothing move, so it is kept for the vertices of the worst elements.
template <class Model>
OpResult Engine2<Model>::optimize_vertex(Index v, double step0) {
  TriMesh& m = mesh_;
  if (is_fixed(m, v)) return OpResult::kRejectedBoundary;
  Ball& ball = ball_a;
  m.gather_ball(v, ball);
  const int n = static_cast<int>(ball.tri.size());
  ring_a.clear();
  for (int k = 0; k < n; ++k) ring_a.push_back(m.tv[3 * ball.tri[k] + (ball.local[k] + 1) % 3]);
  if (!ball.closed) ring_a.push_back(m.tv[3 * ball.tri[n - 1] + (ball.local[n - 1] + 2) % 3]);
  points.clear();
  for (Index x : ring_a) points.push_back(point(x));
  const size_t np = points.size();
  Point cur = point(v);
  auto worst = [&](const Point& p) {
    double q = 1e300;
    for (int k = 0; k < n; ++k) {
      if (orient2d(p.x.v.data(), points[k].x.v.data(), points[(k + 1) % np].x.v.data()) <= 0) return -1.0;
      q = std::min(q, model_.quality(p, points[k], points[(k + 1) % np]));
    }
    return q;
  };
  auto lengths_ok = [&](const Point& p, const Point& old) {
    for (const Point& x : points) {
      const double l = model_.length(p, x);
      if ((l > opt_.split_length || l < opt_.collapse_length) &&
          length_deviation(l) > length_deviation(model_.length(old, x)))
        return false;
    }
    return true;
  };
  const bool on_boundary = (m.vtag[v] & kTagBoundary) != 0;
  Index u = kNone, w = kNone;
  if (on_boundary && !boundary_neighbours(m, v, u, w)) return OpResult::kRejectedBoundary;
  const Point start = cur;
  double q_cur = worst(cur);
  bool moved = false;
  for (double step = step0; step > step0 / 64;) {
    Point best = cur;
    double q_best = q_cur;
    const int ndir = on_boundary ? 2 : 8;
    for (int k = 0; k < ndir; ++k) {
      Vec2 x;
      if (on_boundary) {
        // slide on the boundary curve towards u or w by `step` metric units
        const Index far = k == 0 ? w : u;
        const double len = model_.length(cur, point(far));
        const double s = std::min(0.45, step / len);
        Index e[3], edge = kNone;
        const int ne = boundary_edges_at(m, v, e, 3);
        for (int j = 0; j < ne; ++j)
          if (m.be[2 * e[j]] == far || m.be[2 * e[j] + 1] == far) edge = e[j];
        if (edge == kNone) continue;
        // the curve of `edge` runs between v (at its current place) and far
        x = boundary_point(m, edge, m.be[2 * edge] == v ? s : 1.0 - s);
      } else {
        const double a = k * 0.7853981633974483;
        const Vec2 d{{std::cos(a), std::sin(a)}};
        x = cur.x + (step / model_.local_length(cur, d)) * d;
      }
      // planar validity first: a trial point outside the ball is not worth lifting (a field
      // source would search its whole background for it)
      bool inside = true;
      for (int j = 0; j < n && inside; ++j)
        inside = orient2d(x.v.data(), points[j].x.v.data(), points[(j + 1) % np].x.v.data()) > 0;
      if (!inside) continue;
      const Point p = model_.make(x, cur);
      const double q = worst(p);
      if (q > q_best * (1.0 + 1e-9) && lengths_ok(p, start)) {
        q_best = q;
        best = p;
      }
    }
    if (q_best > q_cur) {
      cur = best;
      q_cur = q_best;
      moved = true;
      if (on_boundary) {
        // the boundary curves are rebuilt from the vertex's new place at the next step
        m.xyz[2 * v] = cur.x[0];
        m.xyz[2 * v + 1] = cur.x[1];
      }
    } else {
      step *= 0.5;
    }
  }
  if (!moved) return OpResult::kRejectedQuality;
  m.xyz[2 * v] = cur.x[0];
  m.xyz[2 * v + 1] = cur.x[1];
  model_.store(v, cur);
  for (int k = 0; k < n; ++k) m.touch(ball.tri[k]);
  return OpResult::kApplied;
}

}  // namespace aniso
