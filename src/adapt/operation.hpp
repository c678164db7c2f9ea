#pragma once
/// Outcome of one local operation: applied, or why it was rejected.
#include <array>
#include <cstdint>

namespace aniso {

enum class OpResult : std::uint8_t {
  kApplied,
  kRejectedInverted,   ///< a new element would be inverted or degenerate
  kRejectedQuality,    ///< the new worst quality is below the floor
  kRejectedLength,     ///< a new edge would be too long (collapse) or nothing to gain
  kRejectedBoundary,   ///< boundary, corner, required or Hausdorff rule
  kRejectedTopology,   ///< would make the mesh non-manifold or pinch it
  kCount
};

/// Counts of outcomes per operation kind, for summaries and tuning.
struct OpCounts {
  std::array<long, static_cast<int>(OpResult::kCount)> n{};
  void add(OpResult r) { ++n[static_cast<int>(r)]; }
  long applied() const { return n[0]; }
};

}  // namespace aniso
