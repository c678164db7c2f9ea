#include "adapt/discrete_surface.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "adapt/pn_patch.hpp"
#include "metric/eigen.hpp"

namespace aniso {

namespace {

constexpr double kPi = 3.14159265358979323846;

Vec3 unit(const Vec3& v) {
  const double n = norm(v);
  return n > 0 ? (1.0 / n) * v : v;
}

/// The point of triangle (a, b, c) nearest p, as barycentric coordinates (Ericson, 5.1.5).
void closest_barycentric(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c, double w[3]) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  auto set = [&](double u, double v, double x) { w[0] = u, w[1] = v, w[2] = x; };
  if (d1 <= 0 && d2 <= 0) return set(1, 0, 0);
  const Vec3 bp = p - b;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return set(0, 1, 0);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const double v = d1 / (d1 - d3);
    return set(1 - v, v, 0);
  }
  const Vec3 cp = p - c;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return set(0, 0, 1);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    const double x = d2 / (d2 - d6);
    return set(1 - x, 0, x);
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    const double x = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return set(0, 1 - x, x);
  }
  const double denom = 1.0 / (va + vb + vc);
  const double v = vb * denom, x = vc * denom;
  set(1 - v - x, v, x);
}

Index find_root(std::vector<Index>& parent, Index x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

void add_outer(Sym3& s, double w, const Vec3& a, const Vec3& b) {  // w (a bᵀ + b aᵀ) / 2
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j <= i; ++j) s(i, j) += 0.5 * w * (a[i] * b[j] + b[i] * a[j]);
}

}  // namespace

DiscreteSurface::DiscreteSurface(const Mesh& mesh, double angle_deg, bool detect_angles)
    : xyz_(mesh.xyz), tri_(mesh.triangles) {
  const Index nt = n_triangles();
  std::vector<Vec3> fn(nt);
  for (Index t = 0; t < nt; ++t) fn[t] = cross(corner(t, 1) - corner(t, 0), corner(t, 2) - corner(t, 0));
  // the listed ridges and required edges
  struct Key {
    Index lo, hi, slot;  ///< slot: 3 t + k for the triangle's edge k (from corner k), or −1 − edge index
  };
  std::vector<Key> keys;
  for (Index t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) {
      const Index a = tri_[3 * t + k], b = tri_[3 * t + (k + 1) % 3];
      keys.push_back({std::min(a, b), std::max(a, b), 3 * t + k});
    }
  for (Index e = 0; e < mesh.n_edges(); ++e)
    if (mesh.edge_tags[e] & (kTagRidgeEntity | kTagRequiredEntity)) {
      const Index a = mesh.edges[2 * e], b = mesh.edges[2 * e + 1];
      keys.push_back({std::min(a, b), std::max(a, b), -1 - e});
    }
  std::sort(keys.begin(), keys.end(), [](const Key& x, const Key& y) {
    return x.lo < y.lo || (x.lo == y.lo && (x.hi < y.hi || (x.hi == y.hi && x.slot < y.slot)));
  });
  neighbour_.assign(3 * static_cast<size_t>(nt), kNone);
  for (size_t i = 0; i + 1 < keys.size(); ++i)
    if (keys[i].slot >= 0 && keys[i + 1].slot >= 0 && keys[i].lo == keys[i + 1].lo && keys[i].hi == keys[i + 1].hi &&
        (i + 2 >= keys.size() || keys[i + 2].lo != keys[i].lo || keys[i + 2].hi != keys[i].hi)) {
      neighbour_[keys[i].slot] = keys[i + 1].slot / 3;
      neighbour_[keys[i + 1].slot] = keys[i].slot / 3;
    }
  const Index nv = mesh.n_vertices();
  v2t_start_.assign(static_cast<size_t>(nv) + 1, 0);
  for (Index v : tri_) ++v2t_start_[v + 1];
  for (Index v = 0; v < nv; ++v) v2t_start_[v + 1] += v2t_start_[v];
  v2t_.resize(tri_.size());
  {
    std::vector<Index> fill(v2t_start_.begin(), v2t_start_.end() - 1);
    for (Index t = 0; t < nt; ++t)
      for (int k = 0; k < 3; ++k) v2t_[fill[tri_[3 * t + k]]++] = t;
  }
  // sides: corners joined across every smooth edge
  std::vector<Index> parent(3 * static_cast<size_t>(nt)), tri_parent(nt);
  std::iota(parent.begin(), parent.end(), 0);
  std::iota(tri_parent.begin(), tri_parent.end(), 0);
  const double cos_limit = std::cos(angle_deg * kPi / 180.0);
  for (size_t i = 0; i < keys.size();) {
    size_t j = i + 1;
    while (j < keys.size() && keys[j].lo == keys[i].lo && keys[j].hi == keys[i].hi) ++j;
    // listed (negative slots) sort first: a listed ridge is never smooth
    if (j - i == 2 && keys[i].slot >= 0) {
      const Index t1 = keys[i].slot / 3, t2 = keys[i + 1].slot / 3;
      bool ridge = mesh.triangle_ref[t1] != mesh.triangle_ref[t2];
      if (!ridge && detect_angles) ridge = dot(fn[t1], fn[t2]) < cos_limit * norm(fn[t1]) * norm(fn[t2]);
      if (!ridge) {
        const Index p1 = find_root(tri_parent, t1), p2 = find_root(tri_parent, t2);
        if (p1 != p2) tri_parent[p1] = p2;
      }
      if (!ridge)
        for (Index v : {keys[i].lo, keys[i].hi}) {
          auto corner_of = [&](Index t) {
            for (int k = 0; k < 3; ++k)
              if (tri_[3 * t + k] == v) return 3 * t + k;
            return Index{0};
          };
          const Index r1 = find_root(parent, corner_of(t1)), r2 = find_root(parent, corner_of(t2));
          if (r1 != r2) parent[r1] = r2;
        }
    }
    i = j;
  }
  patch_.assign(nt, -1);
  std::vector<int> root_patch(nt, -1);
  for (Index t = 0; t < nt; ++t) {
    const Index r = find_root(tri_parent, t);
    if (root_patch[r] < 0) {
      root_patch[r] = static_cast<int>(patch_ref_.size());
      patch_ref_.push_back(mesh.triangle_ref[t]);
    }
    patch_[t] = root_patch[r];
  }
  // normals per side by Max's weights, then the faces' shape operators, then per side again
  std::vector<Vec3> side_normal(parent.size());
  for (Index c = 0; c < static_cast<Index>(parent.size()); ++c) {
    const Index t = c / 3;
    const int k = c % 3;
    const Vec3 e1 = corner(t, (k + 1) % 3) - corner(t, k), e2 = corner(t, (k + 2) % 3) - corner(t, k);
    side_normal[find_root(parent, c)] = side_normal[find_root(parent, c)] + (1.0 / (dot(e1, e1) * dot(e2, e2))) * cross(e1, e2);
  }
  corner_normal_.resize(3 * parent.size());
  for (Index c = 0; c < static_cast<Index>(parent.size()); ++c) unit(side_normal[find_root(parent, c)]).store(&corner_normal_[3 * c]);
  std::vector<Sym3> side_shape(parent.size());
  std::vector<double> side_area(parent.size(), 0.0);
  for (Index t = 0; t < nt; ++t) {
    const Vec3 n = unit(fn[t]);
    const Vec3 e1 = unit(corner(t, 1) - corner(t, 0)), e2 = cross(n, e1);
    // least squares for S (s11, s12, s22): S (u, v) = (a, b) along the three edges
    double ata[3][3] = {}, atb[3] = {};
    for (int k = 0; k < 3; ++k) {
      const int l = (k + 1) % 3;
      const Vec3 dx = corner(t, l) - corner(t, k);
      const Vec3 dn = Vec3::load(&corner_normal_[3 * (3 * t + l)]) - Vec3::load(&corner_normal_[3 * (3 * t + k)]);
      const double u = dot(dx, e1), v = dot(dx, e2), a = dot(dn, e1), b = dot(dn, e2);
      const double rows[2][3] = {{u, v, 0}, {0, u, v}}, rhs[2] = {a, b};
      for (int r = 0; r < 2; ++r)
        for (int p = 0; p < 3; ++p) {
          atb[p] += rows[r][p] * rhs[r];
          for (int q = 0; q < 3; ++q) ata[p][q] += rows[r][p] * rows[r][q];
        }
    }
    // Cramer's rule on the 3×3 normal equations
    auto det3 = [](const double m[3][3]) {
      return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
             m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    };
    const double d = det3(ata);
    double s[3] = {0, 0, 0};
    if (std::fabs(d) > 0)
      for (int p = 0; p < 3; ++p) {
        double m[3][3];
        for (int r = 0; r < 3; ++r)
          for (int q = 0; q < 3; ++q) m[r][q] = q == p ? atb[r] : ata[r][q];
        s[p] = det3(m) / d;
      }
    Sym3 shape;
    add_outer(shape, s[0], e1, e1);
    add_outer(shape, 2 * s[1], e1, e2);
    add_outer(shape, s[2], e2, e2);
    const double area = 0.5 * norm(fn[t]);
    for (int k = 0; k < 3; ++k) {
      const Index r = find_root(parent, 3 * t + k);
      side_shape[r] = side_shape[r] + area * shape;
      side_area[r] += area;
    }
  }
  corner_shape_.resize(6 * parent.size());
  for (Index c = 0; c < static_cast<Index>(parent.size()); ++c) {
    const Index r = find_root(parent, c);
    (side_area[r] > 0 ? (1.0 / side_area[r]) * side_shape[r] : side_shape[r]).store(&corner_shape_[6 * c]);
  }
  // the grid: cells of about twice the mean edge, at most ~4 per triangle
  Vec3 hi{{-1e300, -1e300, -1e300}};
  lo_ = Vec3{{1e300, 1e300, 1e300}};
  double edge_sum = 0;
  for (Index t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) {
      const Vec3 p = corner(t, k);
      for (int i = 0; i < 3; ++i) lo_[i] = std::min(lo_[i], p[i]), hi[i] = std::max(hi[i], p[i]);
      edge_sum += norm(corner(t, (k + 1) % 3) - p);
    }
  cell_ = std::max(2.0 * edge_sum / std::max<Index>(1, 3 * nt), 1e-12 * (1.0 + norm(hi - lo_)));
  for (;;) {
    double cells = 1;
    for (int i = 0; i < 3; ++i) cells *= (n_[i] = std::max(1, static_cast<int>(std::ceil((hi[i] - lo_[i]) / cell_)) + 1));
    if (cells <= 4.0 * nt + 64) break;
    cell_ *= 1.3;
  }
  auto cell_of = [&](double v, int axis) { return std::clamp(static_cast<int>((v - lo_[axis]) / cell_), 0, n_[axis] - 1); };
  const size_t ncell = static_cast<size_t>(n_[0]) * n_[1] * n_[2];
  cell_start_.assign(ncell + 1, 0);
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<Index> fill;
    if (pass == 1) {
      for (size_t c = 0; c < ncell; ++c) cell_start_[c + 1] += cell_start_[c];
      cell_tris_.resize(cell_start_[ncell]);
      fill.assign(cell_start_.begin(), cell_start_.end() - 1);
    }
    for (Index t = 0; t < nt; ++t) {
      int a[3], b[3];
      for (int i = 0; i < 3; ++i) {
        const double mn = std::min({corner(t, 0)[i], corner(t, 1)[i], corner(t, 2)[i]});
        const double mx = std::max({corner(t, 0)[i], corner(t, 1)[i], corner(t, 2)[i]});
        a[i] = cell_of(mn, i);
        b[i] = cell_of(mx, i);
      }
      for (int i = a[0]; i <= b[0]; ++i)
        for (int j = a[1]; j <= b[1]; ++j)
          for (int k = a[2]; k <= b[2]; ++k) {
            const size_t c = (static_cast<size_t>(i) * n_[1] + j) * n_[2] + k;
            if (pass == 0) ++cell_start_[c + 1];
            else cell_tris_[fill[c]++] = t;
          }
    }
  }
  seen_.assign(nt, 0);
}

bool DiscreteSurface::walk(const Vec3& x, Index t, int patch, double far, Hit& hit) const {
  auto nearest_on = [&](Index u, double w[3]) {
    closest_barycentric(x, corner(u, 0), corner(u, 1), corner(u, 2), w);
    const Vec3 p = w[0] * corner(u, 0) + w[1] * corner(u, 1) + w[2] * corner(u, 2);
    return dot(x - p, x - p);
  };
  double w[3];
  double d2 = nearest_on(t, w);
  for (int step = 0; step < 64; ++step) {
    Index next = kNone;
    double next_d2 = d2, next_w[3];
    auto consider = [&](Index u) {
      if (u == kNone || u == t || (patch >= 0 && patch_[u] != patch)) return;
      double wu[3];
      const double du = nearest_on(u, wu);
      if (du < next_d2) next_d2 = du, next = u, std::copy(wu, wu + 3, next_w);
    };
    for (int k = 0; k < 3; ++k) {
      if (w[(k + 2) % 3] != 0) continue;  // the nearest point is not on edge k
      consider(neighbour_[3 * t + k]);
      if (w[k] == 1 || w[(k + 1) % 3] == 1) {  // on a vertex: every triangle around it
        const Index v = tri_[3 * t + (w[k] == 1 ? k : (k + 1) % 3)];
        for (Index q = v2t_start_[v]; q < v2t_start_[v + 1]; ++q) consider(v2t_[q]);
      }
    }
    if (next == kNone) break;
    t = next;
    d2 = next_d2;
    std::copy(next_w, next_w + 3, w);
  }
  hit.tri = t;
  std::copy(w, w + 3, hit.w);
  return d2 <= far * far;
}

DiscreteSurface::Hit DiscreteSurface::nearest(const Vec3& x, int patch) const {
  Hit hit;
  if (last_ != kNone && (patch < 0 || patch_[last_] == patch) && walk(x, last_, patch, 0.5 * cell_, hit)) {
    last_ = hit.tri;
    return hit;
  }
  hit = nearest_by_grid(x, patch);
  last_ = hit.tri;
  return hit;
}

DiscreteSurface::Hit DiscreteSurface::nearest_by_grid(const Vec3& x, int patch) const {
  if (++gen_ == 0) {
    std::fill(seen_.begin(), seen_.end(), 0);
    gen_ = 1;
  }
  int c0[3];
  for (int i = 0; i < 3; ++i) c0[i] = std::clamp(static_cast<int>((x[i] - lo_[i]) / cell_), 0, n_[i] - 1);
  Hit best;
  double best_d2 = 1e300;
  const int max_ring = std::max({n_[0], n_[1], n_[2]});
  for (int r = 0; r <= max_ring; ++r) {
    for (int i = c0[0] - r; i <= c0[0] + r; ++i) {
      if (i < 0 || i >= n_[0]) continue;
      for (int j = c0[1] - r; j <= c0[1] + r; ++j) {
        if (j < 0 || j >= n_[1]) continue;
        for (int k = c0[2] - r; k <= c0[2] + r; ++k) {
          if (k < 0 || k >= n_[2]) continue;
          if (std::max({std::abs(i - c0[0]), std::abs(j - c0[1]), std::abs(k - c0[2])}) != r) continue;  // the ring only
          const size_t c = (static_cast<size_t>(i) * n_[1] + j) * n_[2] + k;
          for (Index q = cell_start_[c]; q < cell_start_[c + 1]; ++q) {
            const Index t = cell_tris_[q];
            if (seen_[t] == gen_ || (patch >= 0 && patch_[t] != patch)) continue;
            seen_[t] = gen_;
            double w[3];
            closest_barycentric(x, corner(t, 0), corner(t, 1), corner(t, 2), w);
            const Vec3 p = w[0] * corner(t, 0) + w[1] * corner(t, 1) + w[2] * corner(t, 2);
            const double d2 = dot(x - p, x - p);
            if (d2 < best_d2) {
              best_d2 = d2;
              best.tri = t;
              std::copy(w, w + 3, best.w);
            }
          }
        }
      }
    }
    // every triangle within r cells of x's cell is seen: nothing unseen is nearer than r·cell
    if (best.tri != kNone && std::sqrt(best_d2) <= r * cell_) break;
  }
  return best;
}

Vec3 DiscreteSurface::project(const Vec3& x, int patch) const {
  const Hit h = nearest(x, patch);
  if (h.tri == kNone) return x;
  const Vec3 p[3] = {corner(h.tri, 0), corner(h.tri, 1), corner(h.tri, 2)};
  const Vec3 n[3] = {Vec3::load(&corner_normal_[9 * h.tri]), Vec3::load(&corner_normal_[9 * h.tri + 3]),
                     Vec3::load(&corner_normal_[9 * h.tri + 6])};
  const Vec3 face = unit(cross(p[1] - p[0], p[2] - p[0]));
  const bool planar = dot(n[0], face) > 1 - 1e-14 && dot(n[1], face) > 1 - 1e-14 && dot(n[2], face) > 1 - 1e-14;
  // A flat patch is its plane, past its edges too: a flat cap's border is a ridge whose curve
  // (the boundary rules' reconstruction) lies outside the input's chords, and the cap's points
  // out there are on the cap all the same.
  Vec3 y = planar ? x - dot(x - p[0], face) * face : pn_patch_point(p, n, h.w);
  // a flat patch in a plane x_k = c keeps x_k = c exactly
  if (planar)
    for (int k = 0; k < 3; ++k)
      if (p[0][k] == p[1][k] && p[0][k] == p[2][k]) y[k] = p[0][k];
  return y;
}

Vec3 DiscreteSurface::normal(const Vec3& x, int patch) const {
  const Hit h = nearest(x, patch);
  if (h.tri == kNone) return Vec3{};
  Vec3 n{};
  for (int k = 0; k < 3; ++k) n = n + h.w[k] * Vec3::load(&corner_normal_[9 * h.tri + 3 * k]);
  return unit(n);
}

SurfaceCurvature DiscreteSurface::curvature(const Vec3& x) const {
  const Hit h = nearest(x, -1);
  if (h.tri == kNone) return SurfaceCurvature{};
  SurfaceCurvature k = curvature_on(h.tri, h.w);
  // on an edge (or a corner) of the patch: the other sides there, the more curved one wins
  auto bend = [](const SurfaceCurvature& c) { return std::max(std::fabs(c.kappa[0]), std::fabs(c.kappa[1])); };
  for (int e = 0; e < 3; ++e) {
    if (h.w[(e + 2) % 3] != 0) continue;
    const Index u = neighbour_[3 * h.tri + e];
    if (u == kNone || patch_[u] == patch_[h.tri]) continue;
    double w[3];
    closest_barycentric(x, corner(u, 0), corner(u, 1), corner(u, 2), w);
    const SurfaceCurvature other = curvature_on(u, w);
    if (bend(other) > bend(k)) k = other;
  }
  return k;
}

SurfaceCurvature DiscreteSurface::curvature_on(Index t, const double w[3]) const {
  SurfaceCurvature k;
  Sym3 s;
  Vec3 n{};
  for (int c = 0; c < 3; ++c) {
    s = s + w[c] * Sym3::load(&corner_shape_[6 * (3 * t + c)]);
    n = n + w[c] * Vec3::load(&corner_normal_[9 * t + 3 * c]);
  }
  k.normal = unit(n);
  Vec3 t1 = std::fabs(k.normal[0]) < 0.6 ? Vec3{{1.0, 0.0, 0.0}} : Vec3{{0.0, 1.0, 0.0}};
  t1 = unit(t1 - dot(t1, k.normal) * k.normal);
  const Vec3 t2 = cross(k.normal, t1);
  const SymEigen<2> e = sym_eigen(Sym2{{quad_form(s, t1), bilinear(s, t1, t2), quad_form(s, t2)}});
  for (int i = 0; i < 2; ++i) {
    k.kappa[i] = e.values[i];
    k.dir[i] = e.vectors[i][0] * t1 + e.vectors[i][1] * t2;
  }
  return k;
}

}  // namespace aniso
