#pragma once
/// EmbeddingModel2: the engine's length model for the higher-dimensional embedding (HDE) of
/// Dassi, Si, Perotto and Streckenbach. A function f on the plane lifts the domain to the
/// surface Φ(x, y) = (x, y, s_f f, s_g f_x, s_g f_y) ⊂ R⁵; the mesh is made uniform and isotropic
/// *there*: edge lengths are distances in R⁵ and element quality is the equilateral ratio of the
/// lifted triangle. No metric is built; the anisotropy in the plane follows from the lift.
///
/// All lengths are divided by the target length L, so the engine's "unit edge" is an edge of
/// length L in R⁵. Vertices stay in the plane (the engine places and validates them there); each
/// carries f, ∇f and the Hessian H sampled from a LiftSource2.
///
/// The induced metric of the lift (its first fundamental form) is G = I + s_f² ∇f∇fᵀ + s_g² H²
/// (over L²); the model uses it only where the engine needs a metric in the plane: the length of
/// a small displacement and the ideal apex of a triangle for smoothing.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/predicates.hpp"
#include "core/types.hpp"
#include "core/vec.hpp"
#include "metric/clip.hpp"
#include "model/lift_source.hpp"
#include "model/spd2.hpp"

namespace aniso {

struct EmbeddedPoint2 {
  Vec2 x;
  double f = 0;
  Vec2 g;
  Sym2 h;
  Index hint = kNone;
};

struct EmbeddingScales {
  double s_f = 1.0;       ///< weight of f in the lift
  double s_g = 1.0;       ///< weight of ∇f in the lift
  double length = 1.0;    ///< L: the target edge length in R⁵
  double min_size = 0.0;  ///< size floor: edges count at most l / min_size, G clipped to 1 / min_size² (0: none)
};

class EmbeddingModel2 {
 public:
  using Point = EmbeddedPoint2;
  static constexpr const char* kName = "embedding";

  EmbeddingModel2(const LiftSource2& source, const EmbeddingScales& scales)
      : source_(source),
        sx_(1.0 / scales.length),
        sf_(scales.s_f / scales.length),
        sg_(scales.s_g / scales.length),
        inv_min_size_(scales.min_size > 0 ? 1.0 / scales.min_size : 0.0) {}

  Point point(Index v, const Vec2& x) const {
    const double* d = &data_[kStride * static_cast<size_t>(v)];
    return {x, d[0], Vec2{{d[1], d[2]}}, Sym2{{d[3], d[4], d[5]}}, hint_[v]};
  }
  Point make(const Vec2& x, const Point& near) const {
    const LiftSample s = source_.eval(x, near.hint);
    return {x, s.f, s.grad, s.hess, s.hint};
  }
  void store(Index v, const Point& p) {
    if (static_cast<size_t>(v) >= hint_.size()) {
      data_.resize(kStride * (static_cast<size_t>(v) + 1));
      hint_.resize(static_cast<size_t>(v) + 1, kNone);
    }
    double* d = &data_[kStride * static_cast<size_t>(v)];
    d[0] = p.f;
    d[1] = p.g[0];
    d[2] = p.g[1];
    for (int c = 0; c < 3; ++c) d[3 + c] = p.h.m[c];
    hint_[v] = p.hint;
  }

  /// |Φ(b) − Φ(a)|² / L².
  double chord2(const Point& a, const Point& b) const {
    const Vec2 dx = b.x - a.x, dg = b.g - a.g;
    const double df = b.f - a.f;
    return sx_ * sx_ * dot(dx, dx) + sf_ * sf_ * df * df + sg_ * sg_ * dot(dg, dg);
  }

  /// Length in R⁵ over L of the lifted edge: the chord where the endpoint derivatives explain
  /// the change of f and of ∇f along the edge, else the polyline through lifted points sampled
  /// by bisection where they do not (a layer crossed between two flat ends is invisible to the
  /// chord: f jumps while both endpoint slopes vanish). See lifted_polyline().
  double length(const Point& a, const Point& b) const {
    double l;
    if (consistent(a, b)) {
      l = std::sqrt(chord2(a, b));
    } else {
      Polyline& pl = scratch_;
      lifted_polyline(a, b, pl);
      l = pl.cum[pl.n - 1];
    }
    // The size floor: a lift from recovered derivatives can ask for ever smaller elements where
    // they are noisy; an edge of planar length h counts at most h / min_size.
    if (inv_min_size_ > 0) l = std::min(l, norm(b.x - a.x) * inv_min_size_);
    return l;
  }

  /// Planar parameter t where the lifted arc length from a reaches the fraction f of the whole
  /// (the midpoint of the lifted edge for f = ½), on the same polyline as length().
  double split_parameter(const Point& a, const Point& b, double fraction = 0.5) const {
    if (consistent(a, b)) return fraction;
    Polyline& pl = scratch_;
    lifted_polyline(a, b, pl);
    const double want = fraction * pl.cum[pl.n - 1];
    for (int k = 1; k < pl.n; ++k)
      if (pl.cum[k] >= want) {
        const double seg = pl.cum[k] - pl.cum[k - 1];
        const double w = seg > 0 ? (want - pl.cum[k - 1]) / seg : 0.5;
        return pl.t[k - 1] + w * (pl.t[k] - pl.t[k - 1]);
      }
    return fraction;
  }

  double local_length(const Point& p, const Vec2& d) const { return std::sqrt(quad_form(induced_metric(p), d)); }

  /// The smaller of two equilateral ratios 4√3 area / Σ l²: of the lifted triangle in R⁵ (area
  /// from the Gram determinant), and of the planar triangle in the mean induced metric G. Three
  /// nearly collinear points of the plane lift to a fine-looking triangle when f bends between
  /// them, and a lift from recovered derivatives (G from interpolated Hessians) need not agree
  /// with its own chords: a triangle must look good both ways. Negative when abc is clockwise.
  double quality(const Point& a, const Point& b, const Point& c) const {
    double u[5], v[5];
    lift_difference(a, b, u);
    lift_difference(a, c, v);
    double uu = 0, vv = 0, uv = 0;
    for (int k = 0; k < 5; ++k) {
      uu += u[k] * u[k];
      vv += v[k] * v[k];
      uv += u[k] * v[k];
    }
    const double area_lift = 0.5 * std::sqrt(std::max(0.0, uu * vv - uv * uv));
    const double sum = uu + vv + (uu + vv - 2 * uv);  // |u|² + |v|² + |u − v|²
    const double q_lift = sum > 0 ? 4.0 * std::sqrt(3.0) * area_lift / sum : 0.0;
    const Sym2 g = (1.0 / 3.0) * (induced_metric(a) + induced_metric(b) + induced_metric(c));
    const Vec2 ab = b.x - a.x, bc = c.x - b.x, ca = a.x - c.x;
    const double sum_g = quad_form(g, ab) + quad_form(g, bc) + quad_form(g, ca);
    const double area_g = 0.5 * std::fabs(cross(ab, c.x - a.x)) * std::sqrt(std::max(0.0, det(g)));
    const double q_g = sum_g > 0 ? 4.0 * std::sqrt(3.0) * area_g / sum_g : 0.0;
    // the sign from the exact predicate: very thin triangles are common here
    const double sign = orient2d(a.x.v.data(), b.x.v.data(), c.x.v.data()) > 0 ? 1.0 : -1.0;
    return sign * std::min(q_lift, q_g);
  }

  /// The apex making (v', a, b) equilateral in the mean induced metric of the triangle.
  Vec2 ideal_apex(const Point& a, const Point& b, const Point& v) const {
    return equilateral_apex((1.0 / 3.0) * (induced_metric(a) + induced_metric(b) + induced_metric(v)), a.x, b.x);
  }
  Sym2 local_metric(const Point& p) const { return induced_metric(p); }

  /// G = sx² I + s_f² ∇f∇fᵀ + s_g² H² (all over L²): the lift's first fundamental form, its
  /// eigenvalues clipped to 1/min_size² when there is a size floor.
  Sym2 induced_metric(const Point& p) const {
    const Sym2& h = p.h;
    const double h2_11 = h.m[0] * h.m[0] + h.m[1] * h.m[1];
    const double h2_12 = h.m[1] * (h.m[0] + h.m[2]);
    const double h2_22 = h.m[1] * h.m[1] + h.m[2] * h.m[2];
    Sym2 g;
    g.m[0] = sx_ * sx_ + sf_ * sf_ * p.g[0] * p.g[0] + sg_ * sg_ * h2_11;
    g.m[1] = sf_ * sf_ * p.g[0] * p.g[1] + sg_ * sg_ * h2_12;
    g.m[2] = sx_ * sx_ + sf_ * sf_ * p.g[1] * p.g[1] + sg_ * sg_ * h2_22;
    // The size floor again: no direction asks for elements thinner than min_size. Quality reads
    // this metric, so a sliver whose height is below the floor looks like one, however good its
    // lifted shape (a lift from recovered derivatives near a singularity makes such slivers look
    // fine in R⁵, and the solver then meets a numerically singular system).
    // (the trace bounds the largest eigenvalue: no eigen-decomposition when it is under the cap)
    const double cap = inv_min_size_ * inv_min_size_;
    if (inv_min_size_ > 0 && g.m[0] + g.m[2] > cap)
      g = clip_sizes(g, 1.0 / inv_min_size_, std::numeric_limits<double>::infinity());
    return g;
  }

 private:
  static constexpr size_t kStride = 6;  // f, g (2), h (3)

  void lift_difference(const Point& a, const Point& b, double* out) const {
    out[0] = sx_ * (b.x[0] - a.x[0]);
    out[1] = sx_ * (b.x[1] - a.x[1]);
    out[2] = sf_ * (b.f - a.f);
    out[3] = sg_ * (b.g[0] - a.g[0]);
    out[4] = sg_ * (b.g[1] - a.g[1]);
  }

  /// A sampled lifted edge: planar parameters and cumulative R⁵ lengths (over L).
  struct Polyline {
    static constexpr int kMax = 129;
    double t[kMax], cum[kMax];
    int n = 0;
  };

  /// True when f and ∇f change along ab as their derivatives at a and b predict (trapezoid
  /// rule of the derivative, to a tenth of the change or of an edge's worth of lift): then the
  /// lifted edge is nearly straight and its chord is its length.
  bool consistent(const Point& a, const Point& b) const {
    const Vec2 e = b.x - a.x;
    const double tol2 = 0.01 * chord2(a, b);
    const double df = b.f - a.f, df_pred = 0.5 * dot(a.g + b.g, e);
    const double ef = sf_ * (df - df_pred);
    if (ef * ef > tol2) return false;
    const Vec2 dg = b.g - a.g;
    const Vec2 dg_pred{{0.5 * (a.h.m[0] * e[0] + a.h.m[1] * e[1] + b.h.m[0] * e[0] + b.h.m[1] * e[1]),
                        0.5 * (a.h.m[1] * e[0] + a.h.m[2] * e[1] + b.h.m[1] * e[0] + b.h.m[2] * e[1])}};
    const Vec2 eg = sg_ * (dg - dg_pred);
    return dot(eg, eg) <= tol2;
  }

  /// Samples the lifted edge ab by recursive bisection of the segments that fail consistent(),
  /// down to 1/128 of the edge.
  void lifted_polyline(const Point& a, const Point& b, Polyline& pl) const {
    pl.n = 0;
    pl.t[pl.n] = 0;
    pl.cum[pl.n++] = 0;
    refine_segment(a, 0.0, b, 1.0, 7, pl);
  }
  void refine_segment(const Point& a, double ta, const Point& b, double tb, int depth, Polyline& pl) const {
    // A P1 source is linear inside its triangles: a segment shorter than the triangle holding
    // its start is already exact (its chord is its length).
    const double linear = source_.linear_size(a.hint);
    const bool below_resolution = linear > 0 && norm(b.x - a.x) < linear;
    if (depth == 0 || below_resolution || consistent(a, b) || pl.n + 2 >= Polyline::kMax) {
      pl.t[pl.n] = tb;
      pl.cum[pl.n] = pl.cum[pl.n - 1] + std::sqrt(chord2(a, b));
      ++pl.n;
      return;
    }
    const Point m = make(0.5 * (a.x + b.x), a);
    refine_segment(a, ta, m, 0.5 * (ta + tb), depth - 1, pl);
    refine_segment(m, 0.5 * (ta + tb), b, tb, depth - 1, pl);
  }

  const LiftSource2& source_;
  double sx_, sf_, sg_;
  double inv_min_size_;
  mutable Polyline scratch_;
  std::vector<double> data_;
  std::vector<Index> hint_;
};

}  // namespace aniso
