#pragma once
/// A metric field the engine can sample anywhere: the input metric interpolated on the input
/// mesh (BackgroundMetric), or an analytic field (tests, benchmarks).
#include <functional>
#include <utility>

#include "core/types.hpp"
#include "core/vec.hpp"
#include "metric/log_euclidean.hpp"

namespace aniso {

template <int D>
struct MetricSample {
  Sym<D> m;            ///< the metric (1/length²)
  Sym<D> log;          ///< its matrix logarithm (the model's quality averages these)
  Index hint = kNone;  ///< where the field found the point (a background cell), for the next query
};

template <int D>
class MetricField {
 public:
  virtual ~MetricField() = default;
  /// The metric at p; `hint` is a previous sample's hint near p, or kNone.
  virtual MetricSample<D> eval(const Vec<D>& p, Index hint) const = 0;
  /// Whether eval may be called: false for a model that only measures stored vertex metrics
  /// (aniso stats), which then reads edges from their ends alone.
  virtual bool samples() const { return true; }
};

/// A field given by a function of the position (no hint needed).
template <int D>
class AnalyticMetric final : public MetricField<D> {
 public:
  explicit AnalyticMetric(std::function<Sym<D>(const Vec<D>&)> f) : f_(std::move(f)) {}
  MetricSample<D> eval(const Vec<D>& p, Index) const override {
    const Sym<D> m = f_(p);
    return {m, metric_log(m), kNone};
  }

 private:
  std::function<Sym<D>(const Vec<D>&)> f_;
};

}  // namespace aniso
