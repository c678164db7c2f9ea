#pragma once
/// The summary `aniso adapt` and `aniso stats` print: edge lengths and element quality in the
/// length model, as histograms, and the share of edges in [1/√2, √2].
#include <algorithm>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "adapt/simplex_mesh.hpp"
#include "core/types.hpp"

namespace aniso {

struct MeshSummary {
  /// Lower ends of the edge-length bins; the last bin is [5, ∞).
  static constexpr std::array<double, 9> kLengthBins = {0, 0.3, 0.6, 0.7071, 0.9, 1.3, 1.4142, 2, 5};
  Index vertices = 0, elements = 0, edges = 0;
  double length_min = 0, length_mean = 0, length_max = 0;
  double in_band = 0;  ///< share of edges with length in [1/√2, √2]
  std::array<long, 9> length_hist{};
  double quality_min = 0, quality_mean = 0, quality_max = 0;
  std::array<long, 10> quality_hist{};  ///< bins of width 0.1 over [0, 1]
  long inverted = 0;                    ///< elements with quality <= 0

  /// Multi-line human-readable text.
  std::string text(const std::string& title) const;
  /// One JSON object (no trailing newline).
  std::string json() const;
};

namespace detail {
inline int length_bin(double l) {
  int b = 0;
  while (b + 1 < 9 && l >= MeshSummary::kLengthBins[b + 1]) ++b;
  return b;
}
}  // namespace detail

/// Accumulates a MeshSummary element by element and edge by edge (for every engine's summarize()).
class SummaryBuilder {
 public:
  SummaryBuilder(Index vertices, Index elements) {
    s_.vertices = vertices;
    s_.elements = elements;
    s_.length_min = 1e300;
    s_.quality_min = 1e300;
  }
  void add_quality(double q) {
    s_.quality_min = std::min(s_.quality_min, q);
    s_.quality_max = std::max(s_.quality_max, q);
    qsum_ += q;
    if (q <= 0) ++s_.inverted;
    ++s_.quality_hist[std::clamp(static_cast<int>(q * 10), 0, 9)];
  }
  void add_length(double l) {
    ++s_.edges;
    lsum_ += l;
    s_.length_min = std::min(s_.length_min, l);
    s_.length_max = std::max(s_.length_max, l);
    ++s_.length_hist[detail::length_bin(l)];
    if (l >= 0.7071067811865476 && l <= 1.4142135623730951) ++band_;
  }
  MeshSummary finish() const {
    MeshSummary s = s_;
    if (s.edges) {
      s.length_mean = lsum_ / s.edges;
      s.in_band = static_cast<double>(band_) / s.edges;
    } else {
      s.length_min = 0;
    }
    if (s.elements) s.quality_mean = qsum_ / s.elements;
    else s.quality_min = 0;
    return s;
  }

 private:
  MeshSummary s_;
  double lsum_ = 0, qsum_ = 0;
  long band_ = 0;
};

/// Summary of a mesh under a length model (anything with point/length/quality); every edge
/// counted once (for_each_changed_edge from stamp 0: all of them).
template <int D, int A, class Model>
MeshSummary summarize(const SimplexMesh<D, A>& m, const Model& model) {
  SummaryBuilder sum(m.n_vertices(), m.n_cells());
  auto pt = [&](Index v) { return model.point(v, m.point(v)); };
  for (Index c = 0; c < m.cell_capacity(); ++c) {
    if (!m.alive_cell(c)) continue;
    typename Model::Point p[D + 1];
    const typename Model::Point* pp[D + 1];
    for (int i = 0; i <= D; ++i) {
      p[i] = pt(m.cell(c)[i]);
      pp[i] = &p[i];
    }
    sum.add_quality(model.quality(pp));
  }
  std::vector<std::uint64_t> keys;
  if (D == 3) keys.reserve(Simplex<D>::kEdges * static_cast<size_t>(m.n_cells()));  // no doubling at the peak
  for_each_changed_edge(
      m, 0, [](Index) { return true; }, [&](Index a, Index b, Index, int) { sum.add_length(model.length(pt(a), pt(b))); },
      keys);
  return sum.finish();
}

}  // namespace aniso
