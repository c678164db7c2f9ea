#include "mesh/locate_3d.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "core/predicates.hpp"
#include "mesh/adjacency.hpp"

namespace aniso {

namespace {
// Face i of a tetrahedron (opposite local vertex i), ordered so that orient3d(face, p) > 0
// exactly when p is on the outer side of the face.
constexpr int kFace[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};

/// orient3d, with the common exact zero of four points sharing a coordinate (a point on an
/// axis-aligned boundary face) answered without the slow exact evaluation.
double orient(const double* a, const double* b, const double* c, const double* d) {
  for (int k = 0; k < 3; ++k)
    if (a[k] == b[k] && a[k] == c[k] && a[k] == d[k]) return 0.0;
  return orient3d(a, b, c, d);
}
}  // namespace

TetLocator::TetLocator(const std::vector<double>& xyz, const std::vector<Index>& tets)
    : TetLocator(xyz, tets, build_adjacency(tets, 4, static_cast<Index>(xyz.size() / 3))) {}

TetLocator::TetLocator(const std::vector<double>& xyz, const std::vector<Index>& tets, CellAdjacency adjacency)
    : xyz_(xyz), tet_(tets), adj_(std::move(adjacency)) {
  const Index nt = static_cast<Index>(tet_.size() / 4);
  double hi[3];
  for (int k = 0; k < 3; ++k) {
    lo_[k] = std::numeric_limits<double>::max();
    hi[k] = -std::numeric_limits<double>::max();
  }
  for (size_t i = 0; i < xyz_.size(); i += 3)
    for (int k = 0; k < 3; ++k) {
      lo_[k] = std::min(lo_[k], xyz_[i + k]);
      hi[k] = std::max(hi[k], xyz_[i + k]);
    }
  // About one tetrahedron per bucket, with buckets shaped like the bounding box.
  double ext[3], vol = 1.0;
  for (int k = 0; k < 3; ++k) {
    ext[k] = std::max(hi[k] - lo_[k], 1e-300);
    vol *= ext[k];
  }
  const double side = std::cbrt(vol / std::max<double>(1.0, nt));
  for (int k = 0; k < 3; ++k) {
    n_[k] = std::clamp(static_cast<int>(ext[k] / side), 1, 256);
    cell_[k] = ext[k] / n_[k];
  }
  const size_t nb = static_cast<size_t>(n_[0]) * n_[1] * n_[2];
  std::vector<Index> count(nb + 1, 0);
  auto for_buckets = [&](Index t, auto&& f) {
    int l[3], h[3];
    bucket_range(t, l, h);
    for (int i = l[0]; i <= h[0]; ++i)
      for (int j = l[1]; j <= h[1]; ++j)
        for (int k = l[2]; k <= h[2]; ++k) f((static_cast<size_t>(k) * n_[1] + j) * n_[0] + i);
  };
  for (Index t = 0; t < nt; ++t)
    if (tet_[4 * t] >= 0) for_buckets(t, [&](size_t b) { ++count[b + 1]; });
  for (size_t b = 1; b < count.size(); ++b) count[b] += count[b - 1];
  bucket_start_ = count;
  bucket_items_.resize(count.back());
  for (Index t = 0; t < nt; ++t)
    if (tet_[4 * t] >= 0) for_buckets(t, [&](size_t b) { bucket_items_[count[b]++] = t; });
}

int TetLocator::bucket_of(double x, int axis) const {
  return std::clamp(static_cast<int>((x - lo_[axis]) / cell_[axis]), 0, n_[axis] - 1);
}

void TetLocator::bucket_range(Index t, int lo[3], int hi[3]) const {
  for (int k = 0; k < 3; ++k) {
    double a = std::numeric_limits<double>::max(), b = -a;
    for (int i = 0; i < 4; ++i) {
      const double c = xyz_[3 * static_cast<size_t>(tet_[4 * t + i]) + k];
      a = std::min(a, c);
      b = std::max(b, c);
    }
    lo[k] = bucket_of(a, k);
    hi[k] = bucket_of(b, k);
  }
}

TetLocation TetLocator::weights_in(Index t, const double* p) const {
  const double* v[4];
  for (int i = 0; i < 4; ++i) v[i] = &xyz_[3 * static_cast<size_t>(tet_[4 * t + i])];
  const double vol = orient3d(v[0], v[1], v[2], v[3]);
  double w[4];
  w[0] = orient(p, v[1], v[2], v[3]);
  w[1] = orient(v[0], p, v[2], v[3]);
  w[2] = orient(v[0], v[1], p, v[3]);
  w[3] = orient(v[0], v[1], v[2], p);
  TetLocation loc;
  loc.tet = t;
  loc.inside = w[0] >= 0 && w[1] >= 0 && w[2] >= 0 && w[3] >= 0;
  double s = 0;
  for (int i = 0; i < 4; ++i) {
    // Outside: drop the negative weights (the point moves onto the face or edge it is past).
    w[i] = vol > 0 ? std::max(0.0, w[i] / vol) : 0.25;
    s += w[i];
  }
  if (!(s > 0)) {
    for (double& x : w) x = 0.25;
    s = 1.0;
  }
  for (int i = 0; i < 4; ++i) loc.bary[i] = w[i] / s;
  return loc;
}

TetLocation TetLocator::locate(const double* p, Index hint) const {
  const Index nt = static_cast<Index>(tet_.size() / 4);
  Index t = (hint >= 0 && hint < nt && tet_[4 * hint] >= 0) ? hint : kNone;
  if (t == kNone) return nearest(p);
  // The budget guards against cycling on degenerate input; a walk across the whole mesh takes
  // about n^(1/3) steps.
  const Index max_steps = 64 + 8 * static_cast<Index>(std::cbrt(static_cast<double>(nt)));
  Index came_from = kNone;
  for (Index step = 0; step < max_steps; ++step) {
    const Index* v = &tet_[4 * static_cast<size_t>(t)];
    int exit_face = -1;
    for (int k = 0; k < 4; ++k) {
      const int i = (k + step) & 3;
      const Index slot = 4 * t + i;
      if (came_from != kNone && adj_.neighbor[slot] == came_from) continue;
      const double* a = &xyz_[3 * static_cast<size_t>(v[kFace[i][0]])];
      const double* b = &xyz_[3 * static_cast<size_t>(v[kFace[i][1]])];
      const double* c = &xyz_[3 * static_cast<size_t>(v[kFace[i][2]])];
      if (orient(a, b, c, p) > 0) {
        exit_face = i;
        break;
      }
    }
    if (exit_face < 0) return weights_in(t, p);
    const Index nb = adj_.neighbor[4 * t + exit_face];
    if (nb == kNone) return nearest(p);  // outside across the boundary, or a concave pocket
    came_from = 4 * t + exit_face;
    t = nb / 4;
  }
  return nearest(p);
}

TetLocation TetLocator::nearest(const double* p) const {
  // Rings of buckets around p until a containing tetrahedron is found; otherwise keep the one
  // whose clamped point is closest, and stop once the ring radius exceeds that distance.
  int b[3];
  for (int k = 0; k < 3; ++k) b[k] = bucket_of(p[k], k);
  TetLocation best;
  double best_d2 = std::numeric_limits<double>::max();
  const int max_ring = std::max({n_[0], n_[1], n_[2]});
  const double min_cell = std::min({cell_[0], cell_[1], cell_[2]});
  for (int ring = 0; ring <= max_ring; ++ring) {
    for (int i = b[0] - ring; i <= b[0] + ring; ++i)
      for (int j = b[1] - ring; j <= b[1] + ring; ++j)
        for (int k = b[2] - ring; k <= b[2] + ring; ++k) {
          if (i < 0 || j < 0 || k < 0 || i >= n_[0] || j >= n_[1] || k >= n_[2]) continue;
          if (std::max({std::abs(i - b[0]), std::abs(j - b[1]), std::abs(k - b[2])}) != ring) continue;
          const size_t bk = (static_cast<size_t>(k) * n_[1] + j) * n_[0] + i;
          for (Index s = bucket_start_[bk]; s < bucket_start_[bk + 1]; ++s) {
            const TetLocation loc = weights_in(bucket_items_[s], p);
            if (loc.inside) return loc;
            double q[3] = {0, 0, 0};
            for (int c = 0; c < 4; ++c)
              for (int d = 0; d < 3; ++d)
                q[d] += loc.bary[c] * xyz_[3 * static_cast<size_t>(tet_[4 * loc.tet + c]) + d];
            const double d2 = (q[0] - p[0]) * (q[0] - p[0]) + (q[1] - p[1]) * (q[1] - p[1]) +
                              (q[2] - p[2]) * (q[2] - p[2]);
            if (d2 < best_d2) {
              best_d2 = d2;
              best = loc;
            }
          }
        }
    if (best.tet != kNone) {
      const double r = ring * min_cell;
      if (best_d2 <= r * r) break;
    }
  }
  return best;
}

}  // namespace aniso
