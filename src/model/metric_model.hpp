#pragma once
/// MetricModel<D, A>: the engine's length model for a metric field, in the plane (D = A = 2), in
/// space (D = A = 3) and on a surface (triangles in R³, D = 2, A = 3: the metric is a 3×3 field
/// read in each triangle's own plane). Built on the pure metric functions of src/metric.
///
/// Each vertex carries its metric (sampled from the field when the vertex is made or moved), its
/// logarithm and a hint for the next field query near it. Edge lengths use the two endpoint
/// metrics with the geometric rule of metric/length.hpp, and in space a middle metric where the
/// endpoint metrics turn (length()). Element quality is the mean ratio of
/// metric/quality.hpp in the mean of the vertex metrics:
///   - log-Euclidean, exp(Σ log M_i / (D + 1)) (the default in 3D): across a boundary layer the
///     vertex metrics of one tetrahedron differ by factors of two and more, and the plain mean
///     keeps the largest eigenvalue of each, so a tetrahedron that the metric at its centroid
///     (what an independent checker uses) scores 0.29 scored 0.41 — the engine did not see its
///     worst elements. The log-Euclidean mean scored the same ones within 0.01 (UGAWG polar-1).
///     Each vertex keeps its log M, so the mean costs one exponential of the traceless part (the
///     quality does not depend on the scale), and none where the metrics are equal.
///   - arithmetic, Σ M_i / (D + 1) (the default in 2D: see kDefaultMean).
#include <cmath>
#include <vector>

#include "core/types.hpp"
#include "core/vec.hpp"
#include "metric/length.hpp"
#include "metric/log_euclidean.hpp"
#include "metric/quality.hpp"
#include "metric/spd.hpp"
#include "model/metric_field.hpp"

namespace aniso {

template <int D>
struct MetricPoint {
  Vec<D> x;
  Sym<D> m;    ///< the metric (1/length²)
  Sym<D> log;  ///< log m
  Index hint = kNone;
  /// A point with metric m (its logarithm computed here).
  static MetricPoint with_metric(const Vec<D>& x, const Sym<D>& m, Index hint = kNone) {
    return {x, m, metric_log(m), hint};
  }
};

/// How the metric of a simplex is made from its vertices' (quality, ideal apex).
enum class MetricMean { kLogEuclidean, kArithmetic };

template <int D, int A = D>
class MetricModel {
 public:
  using Point = MetricPoint<A>;
  static constexpr int kDim = D;
  static constexpr int kAmbient = A;  ///< the positions are in R^A
  static constexpr const char* kName = "metric";
  static constexpr int kN = sym_size(A);
  /// The mean of each dimension by default. 2D: the plain mean, measured against the
  /// log-Euclidean one on the reference protocol and the function and solve loops: the same
  /// protocol figures within 0.06 points, the boundary-layer solve 5% worse, the circular front
  /// 1% worse (a planar triangle's vertex metrics differ less than a tetrahedron's across a
  /// layer, and the plain mean is cheaper).
  static constexpr MetricMean kDefaultMean = D == 2 ? MetricMean::kArithmetic : MetricMean::kLogEuclidean;

  explicit MetricModel(const MetricField<A>& field, MetricMean mean = kDefaultMean)
      : field_(field), mean_(mean), mid_density_(D == 3 && A == 3 && reads_logs()), field_middle_(field.samples()) {}

  /// Whether the model reads its points' logarithms (only the log-Euclidean mean does).
  bool reads_logs() const { return mean_ == MetricMean::kLogEuclidean; }

  /// Stored data of vertex v (the mesh gives the coordinates).
  Point point(Index v, const Vec<A>& x) const {
    const size_t k = kN * static_cast<size_t>(v);
    Point p{x, Sym<A>::load(&metric_[k]), {}, hint_[v]};
    if (reads_logs()) p.log = Sym<A>::load(&log_[k]);
    return p;
  }
  /// A new point at x; `near` is a stored point close to x (its hint seeds the field query).
  Point make(const Vec<A>& x, const Point& near) const {
    const MetricSample<A> s = field_.eval(x, near.hint);
    return {x, s.m, s.log, s.hint};
  }
  void store(Index v, const Point& p) {
    const bool logs = reads_logs();
    if (static_cast<size_t>(v) >= hint_.size()) {
      metric_.resize(kN * (static_cast<size_t>(v) + 1));
      if (logs) log_.resize(kN * (static_cast<size_t>(v) + 1));
      hint_.resize(static_cast<size_t>(v) + 1, kNone);
    }
    p.m.store(&metric_[kN * static_cast<size_t>(v)]);
    if (logs) p.log.store(&log_[kN * static_cast<size_t>(v)]);
    hint_[v] = p.hint;
  }
  /// Room for `n` vertices without reallocation during the adaptation.
  void reserve(Index n) {
    metric_.reserve(kN * static_cast<size_t>(n));
    if (reads_logs()) log_.reserve(kN * static_cast<size_t>(n));
    hint_.reserve(n);
  }

  /// Edge length: the geometric rule between the end densities; in space, where the two end
  /// metrics do not share their eigenvectors, the two-piece rule through the log-Euclidean middle
  /// metric. On UGAWG polar-1 (axes turning about z) the ends overstated the tangential edges
  /// of the layer (a chord meets the radial size at an angle at both ends and runs along the
  /// circle in the middle): the engine made them short, the checker (the field integrated along
  /// each edge) found 5.4% of the edges out of band, nearly all short; with the middle, 1.2%,
  /// and 9% fewer elements (reference protocol from 10³). Not in the plane: a triangle's metric
  /// is the arithmetic mean there (kDefaultMean) and no logarithms are kept; the turning 2D
  /// fields meet their band with the ends' rule (tests/acceptance/rotating_2d.sh).
  double length(const Point& a, const Point& b) const {
    const Vec<A> e = b.x - a.x;
    const double la = metric_length(a.m, e), lb = metric_length(b.m, e);
    if constexpr (D == 3 && A == 3) {
      double lm;
      if (mid_density(a, b, e, &lm)) return two_piece_edge_length(la, lm, lb);
    }
    return geometric_edge_length(la, lb);
  }
  /// Length of a small displacement d at p.
  double local_length(const Point& p, const Vec<A>& d) const { return std::sqrt(quad_form(p.m, d)); }
  const Sym<A>& local_metric(const Point& p) const { return p.m; }

  /// Parameter t in (0, 1) along a→b at which the metric length from a reaches the fraction f
  /// of the whole under the geometric rule: with r = lb/la, la (r^t − 1)/ln r = f la (r − 1)/ln r,
  /// so t = ln(1 + f(r − 1)) / ln r (t = f for a constant metric; f = ½ is the metric midpoint).
  double split_parameter(const Point& a, const Point& b, double f = 0.5) const {
    const Vec<A> e = b.x - a.x;
    if constexpr (D == 3 && A == 3) {
      double lm;
      if (mid_density(a, b, e, &lm)) return two_piece_split_parameter(metric_length(a.m, e), lm, metric_length(b.m, e), f);
    }
    const double r = std::sqrt(quad_form(b.m, e) / quad_form(a.m, e));
    if (!(r > 0) || !std::isfinite(r)) return f;
    if (std::fabs(r - 1.0) < 1e-3) return f + 0.5 * f * (1.0 - f) * (r - 1.0);
    return std::log1p(f * (r - 1.0)) / std::log(r);
  }

  /// Mean-ratio quality of the simplex p[0..D] in the mean of its vertex metrics: signed in the
  /// plane and in space, unsigned on a surface (CellValidity tells a folded triangle there).
  double quality(const Point* const* p) const {
    double sqrt_det;
    const Sym<A> m = mean_metric(p, &sqrt_det);
    const double* x[D + 1];
    for (int i = 0; i <= D; ++i) x[i] = p[i]->x.v.data();
    if constexpr (D == A) return metric_quality<D>(x, m, sqrt_det);
    else return metric_quality_surface_triangle(x[0], x[1], x[2], m);
  }

  /// The apex making (facet, apex) the regular simplex in the mean metric of the facet and v; on
  /// a surface, in the plane of the facet and v, on v's side.
  Vec<A> ideal_apex(const Point* const* facet, const Point& v) const {
    const Point* p[D + 1];
    Vec<A> x[D];
    for (int i = 0; i < D; ++i) {
      p[i] = facet[i];
      x[i] = facet[i]->x;
    }
    p[D] = &v;
    double unused;
    if constexpr (D == A) return regular_apex(mean_metric(p, &unused), x);
    else return regular_apex_in_plane(mean_metric(p, &unused), x[0], x[1], v.x);
  }


 private:
  /// The length density of e = b − a in the middle metric of the edge, when its end metrics do
  /// not share their eigenvectors (false otherwise: the ends' rule is then the right one). Up to
  /// √frame_turn2 = kFieldTurn between the ends' frames (a turn of 8°), the log-Euclidean mean of the two (a
  /// smoothly turning field, resolved by the edge); beyond, the field itself at the midpoint:
  /// ends whose frames differ that much do not tell what lies between them (a Hessian metric
  /// whose eigenvalues cross, as tanh(10 g) of the gyroid: there the log-Euclidean middle alone
  /// left 0.6-1.4 points more edges out of band than the ends' rule, from 9³, 10³, 11³, and the
  /// field everywhere 3.3x the time of a converged cycle on polar-1).
  bool mid_density(const Point& a, const Point& b, const Vec<A>& e, double* lm) const {
    if (!mid_density_) return false;
    const double turn2 = frame_turn2(a.m, b.m);
    if (turn2 <= kCommute * kCommute) return false;
    if (turn2 > kFieldTurn * kFieldTurn && field_middle_) {
      *lm = metric_length(field_.eval(0.5 * (a.x + b.x), a.hint).m, e);
    } else {
      *lm = log_euclidean_mid_density(a.log, b.log, e);
    }
    return true;
  }
  /// frame_turn2 below kCommute²: the metrics commute to rounding.
  static constexpr double kCommute = 1e-9;
  /// frame_turn2 above kFieldTurn²: the field is asked for the middle metric. On the ends of
  /// polar-1's edges √frame_turn2 is below 0.18 for 90% of them and above 0.2 for 6%; on the
  /// gyroid's above 0.2 for 37%. At 0.2: polar-1 as with the log-Euclidean middle everywhere
  /// (98.6-98.8% in band, 1.17x its time on a converged cycle), the gyroid 90.1-91.2% (the
  /// ends' rule 89.7-90.9%, the field everywhere 91.4-91.8%).
  static constexpr double kFieldTurn = 0.2;

  /// The mean metric of the D + 1 points (see the header), and its √det; the log-Euclidean mean is
  /// taken up to a scale (determinant 1), which neither quality nor ideal_apex depends on.
  Sym<A> mean_metric(const Point* const* p, double* sqrt_det) const {
    constexpr int k = D + 1;
    Sym<A> s;
    if (mean_ == MetricMean::kArithmetic) {
      // no test for equal metrics: cheaper to add them (the test's branch mispredicted)
      for (int i = 0; i < k; ++i) s = s + p[i]->m;
      s = (1.0 / k) * s;
      *sqrt_det = std::sqrt(spd_det(s));
      return s;
    }
    bool equal = true;  // equal metrics spare the exponential
    for (int i = 1; i < k; ++i) equal &= p[i]->m.m == p[0]->m.m;
    if (equal) {
      *sqrt_det = std::sqrt(spd_det(p[0]->m));
      return p[0]->m;
    }
    for (int i = 0; i < k; ++i) s = s + p[i]->log;
    *sqrt_det = 1.0;
    return log_euclidean_shape((1.0 / k) * s);
  }

  const MetricField<A>& field_;
  MetricMean mean_;
  /// Lengths and split points with the log-Euclidean middle metric (metric/length.hpp's
  /// two-piece rule) where the end metrics do not commute. In space only: see length().
  bool mid_density_;
  /// Whether the field may be asked for the middle metric (not by a model measuring stored
  /// vertex metrics: aniso stats; the log-Euclidean middle then for every turn).
  bool field_middle_;
  // per vertex; the logarithms apart, since the arithmetic mean never reads them
  std::vector<double> metric_, log_;
  std::vector<Index> hint_;
};

}  // namespace aniso
