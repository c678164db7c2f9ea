#pragma once
/// The element-count feedback of the adaptation loops — the a priori function loop, the
/// embedding's cycles and the solve loop — written once.
///
/// A cycle asks the engine for `asked` elements (a metric scaled to that complexity, or a lift
/// length for that count) and gets `made`: a unit mesh has about 1.0–1.15 times the metric's
/// estimate (edges are accepted anywhere in [1/√2, √2], a start's edges already in the band are
/// kept), an embedding's mesh differs from its equilateral estimate. The next cycle asks for
///     target × (asked / made)^gain,
/// clamped to [min_ratio, max_ratio] × target and to [1/max_step, max_step] × the last request,
/// so that the final mesh lands on the target rather than on the engine's bias. With
/// `trust_repeats`, a ratio made/asked is used only once it repeats within 5% of the previous
/// cycle's: while the mesh is still moving towards the field (early cycles, a layer resolved
/// further each cycle) the engine leaves extra elements behind, and correcting for that transient
/// undershoots.
#include <algorithm>
#include <cmath>
#include <limits>

namespace aniso {

class CountFeedback {
 public:
  struct Options {
    double gain = 1.0;  ///< 1: the full correction; ½: half of it (in log)
    double min_ratio = 0.0, max_ratio = std::numeric_limits<double>::infinity();
    double max_step = std::numeric_limits<double>::infinity();
    bool trust_repeats = false;
  };

  CountFeedback(double target, const Options& options) : target_(target), opt_(options), request_(target) {}

  /// The count to ask for now.
  double request() const { return request_; }
  /// What the cycle that asked for `asked` made.
  void observe(double asked, double made) {
    if (!(asked > 0) || !(made > 0)) return;
    const double ratio = made / asked;
    double next = target_ / std::pow(ratio, opt_.gain);
    if (opt_.trust_repeats) {
      const bool repeats = last_ratio_ > 0 && std::fabs(ratio / last_ratio_ - 1.0) < 0.05;
      last_ratio_ = ratio;
      if (!repeats) next = target_;
    }
    next = std::clamp(next, request_ / opt_.max_step, request_ * opt_.max_step);
    request_ = std::clamp(next, opt_.min_ratio * target_, opt_.max_ratio * target_);
  }

 private:
  double target_;
  Options opt_;
  double request_;
  double last_ratio_ = 0;
};

}  // namespace aniso
