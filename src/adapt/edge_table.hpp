#pragma once
/// EdgeTable: the few tagged edges of a mesh (ridges, required edges) with their refs, keyed by
/// the unordered vertex pair.
///
/// A simplex mesh has no edge array, and only a thin subset of its edges carries data: the
/// feature lines of the boundary, a few hundred on a box. A hash map keeps them in O(1) per
/// lookup without a per-cell edge structure. (A hand-written open-addressing table was here
/// before; the engine's profile never showed the lookups, so the standard map does.)
#include <cstdint>
#include <unordered_map>
#include <utility>

#include "core/types.hpp"

namespace aniso {

/// The unordered pair {a, b} as one key (smaller index in the high half), and back.
inline std::uint64_t edge_key(Index a, Index b) {
  if (a > b) std::swap(a, b);
  return static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32 | static_cast<std::uint32_t>(b);
}
inline Index key_first(std::uint64_t k) { return static_cast<Index>(k >> 32); }
inline Index key_second(std::uint64_t k) { return static_cast<Index>(k & 0xffffffffu); }

struct EdgeInfo {
  int ref = 0;
  std::uint8_t tag = 0;  ///< EntityTag bits (kTagRidgeEntity, kTagRequiredEntity)
};

class EdgeTable {
 public:
  /// The data of edge {a, b}, or nullptr.
  const EdgeInfo* find(Index a, Index b) const {
    if (map_.empty()) return nullptr;  // the common case away from boxes: no hashing at all
    const auto it = map_.find(edge_key(a, b));
    return it == map_.end() ? nullptr : &it->second;
  }
  /// Inserts or overwrites edge {a, b}.
  void insert(Index a, Index b, const EdgeInfo& info) { map_[edge_key(a, b)] = info; }
  /// Removes edge {a, b}; false when it was not there.
  bool erase(Index a, Index b) { return map_.erase(edge_key(a, b)) == 1; }
  std::size_t size() const { return map_.size(); }
  void clear() { map_.clear(); }

  /// Calls f(a, b, info) for every edge (a < b), in no particular order.
  template <class F>
  void for_each(F&& f) const {
    for (const auto& [k, info] : map_) f(key_first(k), key_second(k), info);
  }

 private:
  std::unordered_map<std::uint64_t, EdgeInfo> map_;
};

}  // namespace aniso
