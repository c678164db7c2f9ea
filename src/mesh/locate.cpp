#include "mesh/locate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>

#include "core/predicates.hpp"

namespace aniso {

TriangleLocator::TriangleLocator(const std::vector<double>& xyz, const std::vector<Index>& triangles)
    : TriangleLocator(xyz, triangles, build_adjacency(triangles, 3, static_cast<Index>(xyz.size() / 2))) {}

TriangleLocator::TriangleLocator(const std::vector<double>& xyz, const std::vector<Index>& triangles,
                                 CellAdjacency adjacency)
    : xyz_(xyz), tri_(triangles), adj_(std::move(adjacency)) {
  const Index nt = static_cast<Index>(tri_.size() / 3);
  double hi[2] = {-std::numeric_limits<double>::max(), -std::numeric_limits<double>::max()};
  lo_[0] = lo_[1] = std::numeric_limits<double>::max();
  for (size_t i = 0; i < xyz_.size(); i += 2)
    for (int k = 0; k < 2; ++k) {
      lo_[k] = std::min(lo_[k], xyz_[i + k]);
      hi[k] = std::max(hi[k], xyz_[i + k]);
    }
  // Bucket area ≈ the mean bounding-box area of the triangles (never more buckets than
  // triangles). Each triangle is listed in every bucket its bounding box overlaps, so smaller
  // buckets would multiply the list: a stretched triangle at 45° has a box about its aspect
  // ratio times its area, and buckets of the mean triangle area then cost O(n × aspect) entries
  // (200k triangles of aspect 1000 at 45°: 430 MB and 2 s before this rule). The per-bucket
  // count, hence the fallback's cost, is about Σ box / domain box either way.
  const double w = std::max(hi[0] - lo_[0], 1e-300), h = std::max(hi[1] - lo_[1], 1e-300);
  double box_sum = 0;
  for (Index t = 0; t < nt; ++t) {
    if (tri_[3 * t] < 0) continue;
    double bl[2] = {1e300, 1e300}, bh[2] = {-1e300, -1e300};
    for (int k = 0; k < 3; ++k)
      for (int d = 0; d < 2; ++d) {
        const double c = xyz_[2 * tri_[3 * t + k] + d];
        bl[d] = std::min(bl[d], c);
        bh[d] = std::max(bh[d], c);
      }
    box_sum += (bh[0] - bl[0]) * (bh[1] - bl[1]);
  }
  const double n = std::clamp(box_sum > 0 ? w * h * nt / box_sum : 1.0, 1.0, std::max<double>(1.0, nt));
  nx_ = std::clamp(static_cast<int>(std::sqrt(n * w / h)), 1, 4096);
  ny_ = std::clamp(static_cast<int>(n / nx_), 1, 4096);
  cell_[0] = w / nx_;
  cell_[1] = h / ny_;
  std::vector<Index> count(static_cast<size_t>(nx_) * ny_ + 1, 0);
  auto range = [&](Index t, int& i0, int& i1, int& j0, int& j1) {
    double bl[2] = {1e300, 1e300}, bh[2] = {-1e300, -1e300};
    for (int k = 0; k < 3; ++k)
      for (int d = 0; d < 2; ++d) {
        const double c = xyz_[2 * tri_[3 * t + k] + d];
        bl[d] = std::min(bl[d], c);
        bh[d] = std::max(bh[d], c);
      }
    i0 = std::clamp(static_cast<int>((bl[0] - lo_[0]) / cell_[0]), 0, nx_ - 1);
    i1 = std::clamp(static_cast<int>((bh[0] - lo_[0]) / cell_[0]), 0, nx_ - 1);
    j0 = std::clamp(static_cast<int>((bl[1] - lo_[1]) / cell_[1]), 0, ny_ - 1);
    j1 = std::clamp(static_cast<int>((bh[1] - lo_[1]) / cell_[1]), 0, ny_ - 1);
  };
  for (Index t = 0; t < nt; ++t) {
    if (tri_[3 * t] < 0) continue;
    int i0, i1, j0, j1;
    range(t, i0, i1, j0, j1);
    for (int i = i0; i <= i1; ++i)
      for (int j = j0; j <= j1; ++j) ++count[static_cast<size_t>(j) * nx_ + i + 1];
  }
  for (size_t b = 1; b < count.size(); ++b) count[b] += count[b - 1];
  bucket_start_ = count;
  bucket_items_.resize(count.back());
  for (Index t = 0; t < nt; ++t) {
    if (tri_[3 * t] < 0) continue;
    int i0, i1, j0, j1;
    range(t, i0, i1, j0, j1);
    for (int i = i0; i <= i1; ++i)
      for (int j = j0; j <= j1; ++j) bucket_items_[count[static_cast<size_t>(j) * nx_ + i]++] = t;
  }
}

Location TriangleLocator::clamp_to(Index t, const double* p) const {
  const double* a = &xyz_[2 * tri_[3 * t]];
  const double* b = &xyz_[2 * tri_[3 * t + 1]];
  const double* c = &xyz_[2 * tri_[3 * t + 2]];
  const double area = orient2d(a, b, c);
  Location loc;
  loc.triangle = t;
  double w[3] = {orient2d(p, b, c) / area, orient2d(a, p, c) / area, orient2d(a, b, p) / area};
  loc.inside = w[0] >= 0 && w[1] >= 0 && w[2] >= 0;
  if (!loc.inside) {
    // Project onto the closest point of the triangle: clamp negative weights and renormalise
    // along the edge the point is closest to.
    double best = std::numeric_limits<double>::max();
    double bw[3] = {1, 0, 0};
    const double* v[3] = {a, b, c};
    for (int e = 0; e < 3; ++e) {
      const double* s = v[e];
      const double* q = v[(e + 1) % 3];
      const double dx = q[0] - s[0], dy = q[1] - s[1];
      const double len2 = dx * dx + dy * dy;
      double u = len2 > 0 ? ((p[0] - s[0]) * dx + (p[1] - s[1]) * dy) / len2 : 0.0;
      u = std::clamp(u, 0.0, 1.0);
      const double px = s[0] + u * dx - p[0], py = s[1] + u * dy - p[1];
      const double d2 = px * px + py * py;
      if (d2 < best) {
        best = d2;
        bw[e] = 1 - u;
        bw[(e + 1) % 3] = u;
        bw[(e + 2) % 3] = 0;
      }
    }
    w[0] = bw[0];
    w[1] = bw[1];
    w[2] = bw[2];
  }
  const double s = w[0] + w[1] + w[2];
  for (int k = 0; k < 3; ++k) loc.bary[k] = std::clamp(w[k] / s, 0.0, 1.0);
  return loc;
}

Location TriangleLocator::locate(const double* p, Index hint) const {
  const Index nt = static_cast<Index>(tri_.size() / 3);
  Index t = (hint >= 0 && hint < nt && tri_[3 * hint] >= 0) ? hint : kNone;
  if (t == kNone) return nearest(p);
  // Visibility walk; the step cap guards against cycling on degenerate input.
  const Index max_steps = 64 + 4 * static_cast<Index>(std::sqrt(static_cast<double>(nt))) + nt / 64;
  Index came_from = kNone;
  std::uint32_t rng = 2463534242u;
  for (Index step = 0; step < max_steps; ++step) {
    const Index* v = &tri_[3 * t];
    int exit_side = -1;
    // Try the sides from a pseudo-random first one (a remembering stochastic walk): a fixed
    // order can cycle for ever on a non-Delaunay mesh (thin triangles around a point), a
    // random one reaches the point with probability 1 (Devillers, Pion, Teillaud).
    rng ^= rng << 13;
    rng ^= rng >> 17;
    rng ^= rng << 5;
    const int first = static_cast<int>(rng % 3);
    for (int k = 0; k < 3; ++k) {
      const int i = (k + first) % 3;
      const Index slot = 3 * t + i;
      if (came_from != kNone && adj_.neighbor[slot] == came_from) continue;
      const double* a = &xyz_[2 * v[(i + 1) % 3]];
      const double* b = &xyz_[2 * v[(i + 2) % 3]];
      if (orient2d(a, b, p) < 0) {
        exit_side = i;
        break;
      }
    }
    if (exit_side < 0) {
      Location loc = clamp_to(t, p);
      return loc;
    }
    const Index nb = adj_.neighbor[3 * t + exit_side];
    if (nb == kNone) {
      // Outside across the boundary: a round-off outside (a point on the boundary of another
      // mesh of the same domain) is clamped here; anything farther, or a concave pocket, is
      // left to the bucket search.
      const double* a = &xyz_[2 * v[(exit_side + 1) % 3]];
      const double* b = &xyz_[2 * v[(exit_side + 2) % 3]];
      const double ex = b[0] - a[0], ey = b[1] - a[1];
      const double len2 = ex * ex + ey * ey;
      const double u = len2 > 0 ? ((p[0] - a[0]) * ex + (p[1] - a[1]) * ey) / len2 : -1.0;
      const double dist = len2 > 0 ? std::fabs((p[0] - a[0]) * ey - (p[1] - a[1]) * ex) / std::sqrt(len2) : 1e300;
      if (u >= 0 && u <= 1 && dist <= 1e-10 * std::sqrt(len2)) return clamp_to(t, p);
      return nearest(p);
    }
    came_from = 3 * t + exit_side;
    t = nb / 3;
  }
  return nearest(p);
}

double TriangleLocator::block_clearance2(const double* p, int bi, int bj, int ring) const {
  const double inf = std::numeric_limits<double>::infinity();
  const double x = p[0] - lo_[0], y = p[1] - lo_[1];
  const double left = bi - ring > 0 ? x - (bi - ring) * cell_[0] : inf;
  const double right = bi + ring < nx_ - 1 ? (bi + ring + 1) * cell_[0] - x : inf;
  const double down = bj - ring > 0 ? y - (bj - ring) * cell_[1] : inf;
  const double up = bj + ring < ny_ - 1 ? (bj + ring + 1) * cell_[1] - y : inf;
  const double r = std::max(0.0, std::min(std::min(left, right), std::min(down, up)));
  return r * r;
}

Location TriangleLocator::nearest(const double* p) const {
  // Search rings of buckets around p until a containing triangle is found, or all buckets are
  // visited; keep the triangle whose projection is closest.
  const int bi = std::clamp(static_cast<int>((p[0] - lo_[0]) / cell_[0]), 0, nx_ - 1);
  const int bj = std::clamp(static_cast<int>((p[1] - lo_[1]) / cell_[1]), 0, ny_ - 1);
  Location best;
  double best_d2 = std::numeric_limits<double>::max();
  const int max_ring = std::max(nx_, ny_);
  for (int ring = 0; ring <= max_ring; ++ring) {
    for (int i = bi - ring; i <= bi + ring; ++i)
      for (int j = bj - ring; j <= bj + ring; ++j) {
        if (i < 0 || j < 0 || i >= nx_ || j >= ny_) continue;
        if (std::max(std::abs(i - bi), std::abs(j - bj)) != ring) continue;
        const size_t b = static_cast<size_t>(j) * nx_ + i;
        for (Index k = bucket_start_[b]; k < bucket_start_[b + 1]; ++k) {
          const Location loc = clamp_to(bucket_items_[k], p);
          if (loc.inside) return loc;
          double q[2] = {0, 0};
          for (int c = 0; c < 3; ++c)
            for (int d = 0; d < 2; ++d) q[d] += loc.bary[c] * xyz_[2 * tri_[3 * loc.triangle + c] + d];
          const double d2 = (q[0] - p[0]) * (q[0] - p[0]) + (q[1] - p[1]) * (q[1] - p[1]);
          if (d2 < best_d2) {
            best_d2 = d2;
            best = loc;
          }
        }
      }
    // Once something was found, stop when it is closer than every point outside the searched
    // block of buckets: triangles not yet seen lie wholly outside it (a triangle is listed in
    // every bucket its box overlaps), and nothing lies beyond the grid's own borders.
    if (best.triangle != kNone && best_d2 <= block_clearance2(p, bi, bj, ring)) break;
  }
  return best;
}

}  // namespace aniso
