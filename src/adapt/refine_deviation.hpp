#pragma once
/// The Hausdorff guarantee after a metric's work, for any engine: rounds of splits of every cell
/// that strays more than `bound` from its surface, until none does or a round changes nothing (at
/// most 8). `deviation(c)` measures cell c of the engine's mesh; the edge split is the one whose
/// midpoint strays most, `edge_deviation(a, b)` (the longest in the model split the wrong edge of
/// a thin triangle along a ridge again and again: the model's length there came from the flat
/// side). The first round looks at every cell, the next ones at the new cells only. Returns the
/// splits made.
#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

#include "adapt/engine.hpp"
#include "adapt/split.hpp"

namespace aniso {

/// The largest value of f(λ₁, λ₂) ≥ 0 over a triangle in barycentric coordinates (λ₀ = 1 − λ₁ −
/// λ₂), for an f that vanishes at the corners (a distance from the surface of a triangle whose
/// corners lie on it): the grid of step 1/6 and the centroid, the best of them refined by a
/// compass search of steps 1/12 … 1/96. (The grid alone missed the maximum by 1–5% on long thin
/// triangles, measured against an independent checker.)
template <class F>
double triangle_max(F f) {
  double l1 = 1.0 / 3.0, l2 = 1.0 / 3.0;
  double worst = f(l1, l2);
  constexpr int kSteps = 6;
  for (int i = 0; i <= kSteps; ++i)
    for (int j = 0; i + j <= kSteps; ++j) {
      if (i == kSteps || j == kSteps || i + j == 0) continue;
      const double d = f(double(i) / kSteps, double(j) / kSteps);
      if (d > worst) worst = d, l1 = double(i) / kSteps, l2 = double(j) / kSteps;
    }
  for (double h = 1.0 / 12; h > 1.0 / 100; h *= 0.5) {
    const double moves[6][2] = {{h, 0}, {-h, 0}, {0, h}, {0, -h}, {h, -h}, {-h, h}};
    for (const auto& mv : moves) {
      const double a = l1 + mv[0], b = l2 + mv[1];
      if (a < 0 || b < 0 || a + b > 1) continue;
      const double d = f(a, b);
      if (d > worst) worst = d, l1 = a, l2 = b;
    }
  }
  return worst;
}

template <class Engine, class Deviation, class EdgeDeviation>
long refine_to_deviation(Engine& eng, Deviation deviation, EdgeDeviation edge_deviation, double bound) {
  auto& m = eng.mesh();
  long total = 0;
  std::vector<std::pair<Index, Index>> edges;
  std::uint32_t since = 0;
  for (int round = 0; round < 8; ++round) {
    edges.clear();
    const std::uint32_t now = m.next_stamp();
    for (Index c = 0; c < m.cell_capacity(); ++c) {
      if (!m.alive_cell(c) || !m.changed_since(c, since) || deviation(c) <= bound) continue;
      const Index* p = m.cell(c);
      int longest = 0;
      double best = -1;
      for (int e = 0; e < 3; ++e) {
        const double l = edge_deviation(p[Simplex<2>::kEdge[e][0]], p[Simplex<2>::kEdge[e][1]]);
        if (l > best) best = l, longest = e;
      }
      const Index a = p[Simplex<2>::kEdge[longest][0]], b = p[Simplex<2>::kEdge[longest][1]];
      edges.push_back({std::min(a, b), std::max(a, b)});
    }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    long done = 0;
    for (const auto& e : edges)
      if (m.find_edge(e.first, e.second) != kNone && eng.split_edge(e.first, e.second) == OpResult::kApplied) ++done;
    total += done;
    since = now;
    if (done == 0) break;
  }
  return total;
}

}  // namespace aniso
