#pragma once
/// EmbeddingModel<D>: the engine's length model for the higher-dimensional embedding (HDE) of
/// Dassi, Si, Perotto and Streckenbach. A function f lifts the domain to the graph
/// Φ(x) = (x, s_f f, s_g ∇f) ⊂ R^(2D+1) (R⁵ for a planar f, R⁷ in 3D); the mesh is made uniform
/// and isotropic *there*: edge lengths are distances in R^(2D+1) and element quality is the mean
/// ratio of the lifted simplex. No metric is built; the anisotropy in the domain follows from the
/// lift.
///
/// All lengths are divided by the target length L, so the engine's "unit edge" is an edge of
/// length L in the lift. Vertices stay in the domain (the engine places and validates them
/// there); each carries f, ∇f and the Hessian H sampled from a LiftSource<D>.
///
/// The induced metric of the lift, G = I + s_f² ∇f∇fᵀ + s_g² H² (over L², model/lift_metric.hpp),
/// is used only where the engine needs a metric in the domain: the length of a small
/// displacement, the ideal apex for smoothing, and the second half of the quality (below).
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/predicates.hpp"
#include "core/types.hpp"
#include "core/vec.hpp"
#include "metric/clip.hpp"
#include "metric/quality.hpp"
#include "model/lift_metric.hpp"
#include "model/lift_source.hpp"

namespace aniso {

template <int D>
struct EmbeddedPoint {
  Vec<D> x;
  double f = 0;
  Vec<D> g;
  Sym<D> h;
  Index hint = kNone;
};

struct EmbeddingScales {
  double s_f = 1.0;       ///< weight of f in the lift
  double s_g = 1.0;       ///< weight of ∇f in the lift
  double length = 1.0;    ///< L: the target edge length in the lift
  double min_size = 0.0;  ///< size floor: edges count at most l / min_size, G clipped to 1 / min_size² (0: none)
};

template <int D>
class EmbeddingModel {
 public:
  using Point = EmbeddedPoint<D>;
  static constexpr int kDim = D;
  static constexpr int kAmbient = D;  ///< the positions are in R^D
  static constexpr const char* kName = "embedding";
  static constexpr int kLift = 2 * D + 1;  ///< dimension of the lift space

  EmbeddingModel(const LiftSource<D>& source, const EmbeddingScales& scales)
      : source_(source),
        sx_(1.0 / scales.length),
        sf_(scales.s_f / scales.length),
        sg_(scales.s_g / scales.length),
        inv_min_size_(scales.min_size > 0 ? 1.0 / scales.min_size : 0.0) {}

  Point point(Index v, const Vec<D>& x) const {
    const double* d = &data_[kStride * static_cast<size_t>(v)];
    Point p{x, d[0], Vec<D>::load(d + 1), Sym<D>::load(d + 1 + D), hint_[v]};
    return p;
  }
  Point make(const Vec<D>& x, const Point& near) const {
    const LiftSampleT<D> s = source_.eval(x, near.hint);
    return {x, s.f, s.grad, s.hess, s.hint};
  }
  void store(Index v, const Point& p) {
    if (static_cast<size_t>(v) >= hint_.size()) {
      data_.resize(kStride * (static_cast<size_t>(v) + 1));
      hint_.resize(static_cast<size_t>(v) + 1, kNone);
    }
    double* d = &data_[kStride * static_cast<size_t>(v)];
    d[0] = p.f;
    p.g.store(d + 1);
    p.h.store(d + 1 + D);
    hint_[v] = p.hint;
  }

  /// |Φ(b) − Φ(a)|² / L².
  double chord2(const Point& a, const Point& b) const {
    const Vec<D> dx = b.x - a.x, dg = b.g - a.g;
    const double df = b.f - a.f;
    return sx_ * sx_ * dot(dx, dx) + sf_ * sf_ * df * df + sg_ * sg_ * dot(dg, dg);
  }

  /// Length in the lift over L of the lifted edge: the chord where the endpoint derivatives
  /// explain the change of f and of ∇f along the edge, else the polyline through lifted points
  /// sampled by bisection where they do not (a layer crossed between two flat ends is invisible
  /// to the chord: f jumps while both endpoint slopes vanish). See lifted_polyline().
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
    // they are noisy; an edge of length h in the domain counts at most h / min_size.
    if (inv_min_size_ > 0) l = std::min(l, norm(b.x - a.x) * inv_min_size_);
    return l;
  }

  /// Parameter t where the lifted arc length from a reaches the fraction f of the whole (the
  /// midpoint of the lifted edge for f = ½), on the same polyline as length().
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

  double local_length(const Point& p, const Vec<D>& d) const { return std::sqrt(quad_form(induced_metric(p), d)); }
  Sym<D> local_metric(const Point& p) const { return induced_metric(p); }

  /// The smaller of two mean ratios: of the lifted simplex in R^(2D+1) (measure from the Gram
  /// determinant of its edge vectors), and of the simplex in the domain in the mean induced
  /// metric G. Three nearly collinear points of the plane lift to a fine-looking triangle when f
  /// bends between them, and a lift from recovered derivatives (G from interpolated Hessians)
  /// need not agree with its own chords: an element must look good both ways. Negative when
  /// the simplex is inverted in the domain.
  double quality(const Point* const* p) const {
    double u[D][kLift];
    for (int k = 0; k < D; ++k) lift_difference(*p[0], *p[k + 1], u[k]);
    double gram[D][D];
    for (int i = 0; i < D; ++i)
      for (int j = 0; j <= i; ++j) {
        double s = 0;
        for (int c = 0; c < kLift; ++c) s += u[i][c] * u[j][c];
        gram[i][j] = gram[j][i] = s;
      }
    double sum = 0;  // Σ of the squared lifted edges: |u_i|² and |u_i − u_j|²
    for (int i = 0; i < D; ++i) {
      sum += gram[i][i];
      for (int j = 0; j < i; ++j) sum += gram[i][i] + gram[j][j] - 2 * gram[i][j];
    }
    const double q_lift = mean_ratio<D>(std::sqrt(std::max(0.0, determinant(gram))) / kFactorial, sum);
    Sym<D> g;
    for (int i = 0; i <= D; ++i) g = g + induced_metric(*p[i]);
    g = (1.0 / (D + 1)) * g;
    const double* x[D + 1];
    for (int i = 0; i <= D; ++i) x[i] = p[i]->x.v.data();
    const double q_g = std::fabs(metric_quality<D>(x, g, std::sqrt(std::max(0.0, det(g)))));
    // the sign from the exact predicate: very thin elements are common here
    const double sign = orientation(x) > 0 ? 1.0 : -1.0;
    return sign * std::min(q_lift, q_g);
  }

  /// The apex making (facet, apex) regular in the mean induced metric of the facet and v.
  Vec<D> ideal_apex(const Point* const* facet, const Point& v) const {
    Sym<D> g = induced_metric(v);
    Vec<D> x[D];
    for (int i = 0; i < D; ++i) {
      g = g + induced_metric(*facet[i]);
      x[i] = facet[i]->x;
    }
    return regular_apex((1.0 / (D + 1)) * g, x);
  }

  /// G = sx² I + s_f² ∇f∇fᵀ + s_g² H² (all over L²): the lift's first fundamental form, its
  /// eigenvalues clipped to 1/min_size² when there is a size floor.
  Sym<D> induced_metric(const Point& p) const {
    Sym<D> g = lift_metric_part(p.g, p.h, sf_, sg_);
    for (int i = 0; i < D; ++i) g(i, i) += sx_ * sx_;
    // The size floor again: no direction asks for elements thinner than min_size. Quality reads
    // this metric, so a sliver whose height is below the floor looks like one, however good its
    // lifted shape (a lift from recovered derivatives near a singularity makes such slivers look
    // fine in the lift, and the solver then meets a numerically singular system).
    // (the trace bounds the largest eigenvalue: no eigen-decomposition when it is under the cap)
    const double cap = inv_min_size_ * inv_min_size_;
    double trace = 0;
    for (int i = 0; i < D; ++i) trace += g(i, i);
    if (inv_min_size_ > 0 && trace > cap) g = clip_sizes(g, 1.0 / inv_min_size_, std::numeric_limits<double>::infinity());
    return g;
  }

 private:
  static constexpr size_t kStride = 1 + D + sym_size(D);  // f, ∇f, H
  static constexpr double kFactorial = D == 2 ? 2.0 : 6.0;

  static double determinant(const double (&a)[D][D]) {
    if constexpr (D == 2) return a[0][0] * a[1][1] - a[0][1] * a[1][0];
    else
      return a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
             a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
  }
  static double orientation(const double* const* x) {
    if constexpr (D == 2) return orient2d(x[0], x[1], x[2]);
    else return orient3d(x[0], x[1], x[2], x[3]);
  }

  void lift_difference(const Point& a, const Point& b, double* out) const {
    for (int i = 0; i < D; ++i) {
      out[i] = sx_ * (b.x[i] - a.x[i]);
      out[D + 1 + i] = sg_ * (b.g[i] - a.g[i]);
    }
    out[D] = sf_ * (b.f - a.f);
  }

  /// A sampled lifted edge: parameters and cumulative lifted lengths (over L).
  struct Polyline {
    static constexpr int kMax = 129;
    double t[kMax], cum[kMax];
    int n = 0;
  };

  /// True when f and ∇f change along ab as their derivatives at a and b predict (trapezoid
  /// rule of the derivative, to a tenth of the change or of an edge's worth of lift): then the
  /// lifted edge is nearly straight and its chord is its length.
  bool consistent(const Point& a, const Point& b) const {
    const Vec<D> e = b.x - a.x;
    const double tol2 = 0.01 * chord2(a, b);
    const double df = b.f - a.f, df_pred = 0.5 * dot(a.g + b.g, e);
    const double ef = sf_ * (df - df_pred);
    if (ef * ef > tol2) return false;
    Vec<D> eg;
    for (int i = 0; i < D; ++i) {
      double pred = 0;
      for (int j = 0; j < D; ++j) pred += a.h(i, j) * e[j] + b.h(i, j) * e[j];
      eg[i] = sg_ * ((b.g[i] - a.g[i]) - 0.5 * pred);
    }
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
    // A P1 source is linear inside its cells: a segment shorter than the cell holding its start
    // is already exact (its chord is its length).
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

  const LiftSource<D>& source_;
  double sx_, sf_, sg_;
  double inv_min_size_;
  mutable Polyline scratch_;
  std::vector<double> data_;
  std::vector<Index> hint_;
};

}  // namespace aniso
