#pragma once
/// EdgeTable: the few tagged edges of a tetrahedral mesh (ridges, required edges) with their
/// refs, in an open-addressing hash table keyed by the unordered vertex pair.
///
/// A tetrahedral mesh has no edge array, and only a thin subset of its edges carries data:
/// the feature lines of the boundary. A hash table keeps them in O(1) per lookup without a
/// per-tetrahedron edge structure. Linear probing in a power-of-two table kept at most half
/// full; deletion shifts the following run back (no tombstones), so lookups stay short however
/// many splits and collapses rename the ridges.
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "core/types.hpp"

namespace aniso {

struct EdgeInfo {
  int ref = 0;
  std::uint8_t tag = 0;  ///< EntityTag bits (kTagRidgeEntity, kTagRequiredEntity)
};

class EdgeTable {
 public:
  EdgeTable() { rehash(16); }

  /// The data of edge {a, b}, or nullptr.
  const EdgeInfo* find(Index a, Index b) const {
    const std::uint64_t k = key(a, b);
    for (std::size_t i = slot(k);; i = (i + 1) & mask_) {
      if (keys_[i] == k) return &vals_[i];
      if (keys_[i] == 0) return nullptr;
    }
  }
  /// Inserts or overwrites edge {a, b}.
  void insert(Index a, Index b, const EdgeInfo& info) {
    if (2 * (size_ + 1) > keys_.size()) rehash(2 * keys_.size());
    const std::uint64_t k = key(a, b);
    std::size_t i = slot(k);
    while (keys_[i] != 0 && keys_[i] != k) i = (i + 1) & mask_;
    if (keys_[i] == 0) ++size_;
    keys_[i] = k;
    vals_[i] = info;
  }
  /// Removes edge {a, b}; false when it was not there.
  bool erase(Index a, Index b) {
    const std::uint64_t k = key(a, b);
    std::size_t i = slot(k);
    while (keys_[i] != k) {
      if (keys_[i] == 0) return false;
      i = (i + 1) & mask_;
    }
    // Backward-shift deletion: move up every later entry of the run whose home slot does not
    // lie cyclically in (i, j].
    std::size_t j = i;
    for (;;) {
      keys_[i] = 0;
      for (;;) {
        j = (j + 1) & mask_;
        if (keys_[j] == 0) {
          --size_;
          return true;
        }
        const std::size_t home = slot(keys_[j]);
        const bool between = i <= j ? (i < home && home <= j) : (i < home || home <= j);
        if (!between) break;
      }
      keys_[i] = keys_[j];
      vals_[i] = vals_[j];
      i = j;
    }
  }
  std::size_t size() const { return size_; }
  void clear() { rehash(16); }

  /// Calls f(a, b, info) for every edge (a < b), in table order.
  template <class F>
  void for_each(F&& f) const {
    for (std::size_t i = 0; i < keys_.size(); ++i)
      if (keys_[i] != 0)
        f(static_cast<Index>((keys_[i] >> 32) - 1), static_cast<Index>((keys_[i] & 0xffffffffu) - 1), vals_[i]);
  }

 private:
  static std::uint64_t key(Index a, Index b) {
    if (a > b) std::swap(a, b);
    // +1 so that no key is 0, the empty marker
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a) + 1u) << 32) |
           (static_cast<std::uint32_t>(b) + 1u);
  }
  std::size_t slot(std::uint64_t k) const {
    k ^= k >> 33;
    k *= 0xff51afd7ed558ccdULL;
    k ^= k >> 33;
    return static_cast<std::size_t>(k) & mask_;
  }
  void rehash(std::size_t cap) {
    std::vector<std::uint64_t> old_keys(cap, 0);
    std::vector<EdgeInfo> old_vals(cap);
    old_keys.swap(keys_);
    old_vals.swap(vals_);
    mask_ = cap - 1;
    size_ = 0;
    for (std::size_t i = 0; i < old_keys.size(); ++i) {
      if (old_keys[i] == 0) continue;
      std::size_t s = slot(old_keys[i]);
      while (keys_[s] != 0) s = (s + 1) & mask_;
      keys_[s] = old_keys[i];
      vals_[s] = old_vals[i];
      ++size_;
    }
  }

  std::vector<std::uint64_t> keys_;
  std::vector<EdgeInfo> vals_;
  std::size_t mask_ = 0, size_ = 0;
};

}  // namespace aniso
