#pragma once
/// Vertex moves in the model, with two goals:
///   - lengths: each neighbour x proposes the point on the ray x → v at unit model distance from
///     x; the target is their mean. The move is kept when the worst quality of the ball does
///     not drop, or when the edges get closer to unit length while the worst quality stays above
///     smooth_quality_floor;
///   - quality: each facet opposite v proposes the apex of the regular simplex over it in the
///     model (ideal_apex); the target is their mean, kept only when the worst quality of the
///     ball rises and no edge leaves the length band for the worse.
/// Targets are tried with relaxation 1, 1/2, 1/4; no cell may become invalid. A boundary vertex
/// goes where its boundary policy puts it (on its curve, plane, patch or ridge: place()).
///
/// optimize_vertex: a compass search for the position where the worst quality of the ball is
/// best without an edge leaving the band, narrowed by optimize_band_margin, for the worse
/// (kQuality), or where its edges are closest to unit length with the worst quality kept
/// above the relaxed floor (kLength): steps of h model units along fixed directions — in the
/// plane 8 (every 45°: cheap, and finer than the two axes on curved fields), in space ± the
/// model's principal axes (26 directions would triple the cost of the 3D polish); on the
/// boundary, the directions its policy allows — the best improving one taken, h halved when
/// none improves, from 0.25 down to optimize_min_step. For the worst elements and the last
/// edges out of the band, where the averaged targets of smooth_vertex stall.
#include <algorithm>
#include <cmath>

#include "adapt/engine.hpp"
#include "metric/eigen.hpp"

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

template <int D, class Model>
double Engine<D, Model>::quality_with(Index c, int l, const Point& p) const {
  Point q[D + 1];
  const Point* pp[D + 1];
  for (int i = 0; i <= D; ++i) {
    if (i != l) q[i] = point(mesh_.cell(c)[i]);
    pp[i] = i == l ? &p : &q[i];
  }
  return model_.quality(pp);
}

template <int D, class Model>
double Engine<D, Model>::ball_quality_at(const Point& p, double stop_below) const {
  double q_min = 1e300;
  const Point* pp[D + 1];
  ball_q_.resize(ball_pos_.size());
  for (size_t k = 0; k < ball_pos_.size() && q_min >= stop_below; ++k) {
    for (int i = 0; i <= D; ++i) pp[i] = &points_[ball_pos_[k].pos[i]];
    pp[ball_pos_[k].centre] = &p;
    ball_q_[k] = model_.quality(pp);
    q_min = std::min(q_min, ball_q_[k]);
  }
  return q_min;
}

template <int D, class Model>
double Engine<D, Model>::measure_edges(const Point& pv) {
  lengths_.resize(points_.size());
  double energy = 0;
  for (size_t j = 0; j < points_.size(); ++j) {
    lengths_[j] = model_.length(pv, points_[j]);
    energy += length_deviation(lengths_[j]);
  }
  return energy;
}

template <int D, class Model>
bool Engine<D, Model>::smoothing_target(SmoothGoal goal, const Point& pv, Position& target) const {
  Position sum{};
  int count = 0;
  if (goal == SmoothGoal::kLength) {
    // each neighbour proposes the point at unit model distance from it on its ray to v
    for (size_t j = 0; j < points_.size(); ++j) {
      const double l = lengths_[j];
      if (!(l > 0)) continue;
      sum = sum + (points_[j].x + (1.0 / l) * (pv.x - points_[j].x));
      ++count;
    }
  } else {
    // each facet opposite v proposes the apex of the regular simplex over it
    for (const BallCell& bc : ball_pos_) {
      const Point* pf[D];
      for (int j = 0; j < D; ++j) pf[j] = &points_[bc.pos[Simplex<D>::kApexFacet[bc.centre][j]]];
      sum = sum + model_.ideal_apex(pf, pv);
      ++count;
    }
  }
  if (count == 0) return false;
  target = (1.0 / count) * sum;
  return true;
}

template <int D, class Model>
double Engine<D, Model>::gather_move(Index v, CavityT& cav) {
  cav.reset(CavityKind::kMove);
  cav.v = v;
  if (is_fixed(mesh_, v)) return -1;
  mesh_.gather_ball(v, cav.ball);
  collect_neighbours(cav.ball, v, verts_);
  points_.clear();
  for (Index x : verts_) points_.push_back(point(x));
  // The qualities come from the cache, which the commits keep filled (a tetrahedron's costs an
  // exponential, a lifted triangle's a Gram determinant and three induced metrics).
  double q = 1e300;
  for (Index c : cav.ball.cells) q = std::min(q, quality(c));
  return q;
}

template <int D, class Model>
void Engine<D, Model>::index_ball(const Ball& ball) {
  ball_pos_.resize(ball.cells.size());
  for (int k = 0; k < ball.size(); ++k) {
    BallCell& bc = ball_pos_[k];
    const Index* p = mesh_.cell(ball.cells[k]);
    bc.centre = ball.local[k];
    for (int i = 0; i <= D; ++i) bc.pos[i] = vpos_[p[i]];
    bc.pos[bc.centre] = 0;  // the centre's vpos_ is stale
    bc.cell = ball.cells[k];
    bc.bulge = facet_bulge(bc.cell, bc.centre);
  }
  // the curved boundary chords at the centre (2D: its two boundary edges), for the hausd rule
  ball_chords_.clear();
  if constexpr (D == 2 && A == 2) {
    const Index v = ball.size() > 0 ? mesh_.cell(ball.cells[0])[ball.local[0]] : kNone;
    for (int k = 0; k < ball.size(); ++k)
      for (int i = 0; i <= D; ++i) {
        const Index c = ball.cells[k];
        if (i == ball.local[k] || !mesh_.is_boundary_facet((D + 1) * c + i)) continue;
        const double bulge = facet_bulge(c, i);
        if (!(bulge > 0)) continue;
        const Index far = mesh_.cell(c)[3 - i - ball.local[k]];  // facet i holds the centre and far
        const Position pf = mesh_.point(far);
        ball_chords_.push_back({pf, norm(pf - mesh_.point(v)), bulge, std::max(boundary_drift(v), boundary_drift(far))});
      }
  }
}

template <int D, class Model>
typename Engine<D, Model>::CavityT& Engine<D, Model>::evaluate_smooth(Index v, SmoothGoal goal, CavityT& cav) {
  const double old_min = gather_move(v, cav);
  if (old_min < 0) return cav.conclude(OpResult::kRejectedBoundary);
  const Ball& ball = cav.ball;
  const Point pv = point(v);
  // the length energy, and whether every edge is near unit length
  const double old_energy = measure_edges(pv);
  bool in_band = true;
  for (const double l : lengths_) in_band &= (l * opt_.smooth_skip_band >= 1.0) & (l <= opt_.smooth_skip_band);  // no branches
  // a good ball with every edge near unit length has little to gain from a move for lengths
  if (goal == SmoothGoal::kLength && in_band && old_min >= opt_.smooth_skip_quality) return cav.conclude(OpResult::kRejectedLength);

  index_ball(ball);
  Position target;
  if (!smoothing_target(goal, pv, target)) return cav.conclude(OpResult::kRejectedLength);
  Position step = target - pv.x;
  if (on_boundary(v)) {
    // The move the boundary allows (on its curve, within its side) is what the relaxation
    // shortens: relaxing first and placing after tried the same clamped point three times, and
    // a boundary vertex in a layer normal to the boundary, whose target lies far along it, was
    // never moved (f2, one pass from its 4th cycle: mean quality 0.923 against 0.946).
    Position x1;
    if (!place(v, ball, step, x1)) return cav.conclude(OpResult::kRejectedBoundary);
    step = x1 - pv.x;
  }
  for (double relax : {1.0, 0.5, 0.25}) {
    Position x;
    if (!place(v, ball, relax * step, x)) return cav.conclude(OpResult::kRejectedBoundary);
    // a move of a small fraction of an edge is not worth its cost (nor its stamp)
    if (relax == 1.0 && model_.local_length(pv, x - pv.x) < min_move_) return cav.conclude(OpResult::kRejectedLength);
    if (!ball_valid_at(x, pv.x)) continue;
    const Point px = model_.make(x, pv);
    // below this the move is refused whatever the rest gives: stop scoring there
    const double hopeless = goal == SmoothGoal::kQuality ? old_min * (1.0 + 1e-6) : std::min(old_min, opt_.smooth_quality_floor);
    const double new_min = ball_quality_at(px, hopeless);
    if (new_min < hopeless) continue;
    bool keep;
    if (goal == SmoothGoal::kQuality) {
      // better worst quality, without pushing an edge out of the length band
      keep = new_min > old_min * (1.0 + 1e-6);
      for (size_t j = 0; j < points_.size() && keep; ++j) {
        const double l_new = model_.length(px, points_[j]);
        if (l_new > opt_.split_length || l_new < opt_.collapse_length)
          keep = length_deviation(l_new) <= length_deviation(lengths_[j]);
      }
    } else {
      // the lengths are measured only when the worst quality alone does not decide
      keep = new_min >= old_min;
      if (!keep && new_min >= opt_.smooth_quality_floor) {
        double new_energy = 0;
        for (const Point& p : points_) new_energy += length_deviation(model_.length(px, p));
        keep = new_energy < old_energy;
      }
    }
    if (!keep) continue;
    cav.point = px;
    cav.quality = new_min;
    cav.cell_quality = ball_q_;  // every cell scored: new_min is not below `hopeless`
    return cav.conclude(OpResult::kApplied);
  }
  return cav.conclude(OpResult::kRejectedQuality);
}

template <int D, class Model>
typename Engine<D, Model>::CavityT& Engine<D, Model>::evaluate_optimize(Index v, SmoothGoal goal, CavityT& cav) {
  const double q0 = gather_move(v, cav);
  if (q0 < 0) return cav.conclude(OpResult::kRejectedBoundary);
  index_ball(cav.ball);
  const Ball& ball = cav.ball;
  const Point p0 = point(v);
  auto energy = [&](const Point& p) {
    double e = 0;
    for (const Point& y : points_) e += length_deviation(model_.length(p, y));
    return e;
  };
  // the objective, higher is better: the worst quality, or minus the length energy with the
  // worst quality kept above the relaxed floor (or where it was, when below)
  const bool lengths = goal == SmoothGoal::kLength;
  const double q_keep = std::min(q0, opt_.smooth_quality_floor);
  // the lengths from p0, which the quality goal compares with: measured when first asked
  lengths_.assign(points_.size(), -1.0);
  auto length_now = [&](size_t j) {
    if (lengths_[j] < 0) lengths_[j] = model_.length(p0, points_[j]);
    return lengths_[j];
  };
  const double f0 = lengths ? -energy(p0) : q0;

  // the search directions, each one unit of model length long at v
  Position dir[8];
  int nd = 0;
  const auto metric = model_.local_metric(p0);
  Position raw[4];
  const int n = on_boundary(v) ? rules_.move_directions(v, metric, raw) : rules_.interior_directions(v, metric, raw);
  for (int i = 0; i < n; ++i) {
    const double l = model_.local_length(p0, raw[i]);
    if (l > 0) dir[nd++] = (1.0 / l) * raw[i];
  }
  if (nd == 0) return cav.conclude(OpResult::kRejectedBoundary);
  constexpr double kNo = -1e300;
  const double band_lo = opt_.collapse_length * opt_.optimize_band_margin;
  const double band_hi = opt_.split_length / opt_.optimize_band_margin;
  // the objective at x, or kNo when invalid or not above `need`
  auto score = [&](const Position& x, Point& px, double need) {
    if (!ball_valid_at(x, p0.x)) return kNo;
    px = model_.make(x, p0);
    if (lengths) {
      const double f = -energy(px);
      if (!(f > need)) return kNo;
      return ball_quality_at(px, q_keep) >= q_keep ? f : kNo;
    }
    const double qmin = ball_quality_at(px, std::nextafter(need, 2.0));
    if (!(qmin > need)) return kNo;
    // no edge pushed out of the length band (narrowed by the margin) for the worse
    for (size_t j = 0; j < points_.size(); ++j) {
      const double l_new = model_.length(px, points_[j]);
      if ((l_new > band_hi || l_new < band_lo) &&
          length_deviation(l_new) > length_deviation(length_now(j)))
        return kNo;
    }
    return qmin;
  };
  // compass search: the best of the 2 nd moves of size h, else halve h
  Point best = p0, trial;
  double f_best = f0;
  double h = 0.25;
  for (int iter = 0; iter < opt_.optimize_max_steps && h > opt_.optimize_min_step; ++iter) {
    int pick = -1;
    Point pick_point;
    double f_pick = f_best + 1e-6 * std::fabs(f_best) + 1e-12;
    for (int k = 0; k < 2 * nd; ++k) {
      Position x;
      if (!place(v, ball, (best.x - p0.x) + ((k & 1) ? -h : h) * dir[k / 2], x)) continue;
      const double f = score(x, trial, f_pick);
      if (f > f_pick) {
        f_pick = f;
        pick = k;
        pick_point = trial;
        cav.cell_quality = ball_q_;  // every cell scored: the worst is not below the floor
      }
    }
    if (pick < 0) {
      h *= 0.5;
      continue;
    }
    best = pick_point;
    f_best = f_pick;
  }
  if (!(f_best > f0 + 1e-6 * std::fabs(f0) + 1e-12))
    return cav.conclude(lengths ? OpResult::kRejectedLength : OpResult::kRejectedQuality);
  cav.point = best;
  return cav.conclude(OpResult::kApplied);
}

template <int D, class Model>
void Engine<D, Model>::commit_move(CavityT& cav) {
  Mesh& m = mesh_;
  m.set_point(cav.v, cav.point.x);
  model_.store(cav.v, cav.point);
  // The new qualities are known: the evaluation scored every cell at the new point, with the
  // points the cache would be recomputed from (the same value to the bit). Recomputing them
  // was 9% of a tetrahedral run.
  for (int k = 0; k < cav.ball.size(); ++k) m.touch(cav.ball.cells[k], cav.cell_quality[k]);
  if (on_boundary(cav.v) && !is_fixed(m, cav.v)) rules_.refresh(cav.v);
}

}  // namespace aniso
