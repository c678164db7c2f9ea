#include "fem/level_set.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/error.hpp"
#include "mesh/measure.hpp"

namespace aniso {

namespace {

void check_size(const Mesh& mesh, const std::vector<double>& phi, const char* who) {
  if (mesh.dim != 2 || mesh.n_triangles() == 0)
    throw InputError("", 0, std::string(who) + ": needs a planar triangle mesh");
  if (phi.size() != static_cast<size_t>(mesh.n_vertices()))
    throw InputError("", 0, std::string(who) + ": " + std::to_string(phi.size()) + " values for " +
                                std::to_string(mesh.n_vertices()) + " vertices");
}

/// The point of edge (p, q) where the linear function with end values (a, b) of opposite
/// "signs" (a < 0 ≤ b or b < 0 ≤ a) vanishes.
std::array<double, 2> crossing(const double* p, const double* q, double a, double b) {
  const double t = a / (a - b);
  return {p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])};
}

double segment_distance2(const double* s, const double* p) {
  const double dx = s[2] - s[0], dy = s[3] - s[1];
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((p[0] - s[0]) * dx + (p[1] - s[1]) * dy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  const double ex = s[0] + t * dx - p[0], ey = s[1] + t * dy - p[1];
  return ex * ex + ey * ey;
}

/// A polygon vertex carrying the values of the two linear functions being clipped.
struct ClipPoint {
  double x, y, f, g;
};
using Polygon = std::vector<ClipPoint>;

/// The part of `poly` where value(point) < 0 (negative) or ≥ 0 (!negative), value = f or g.
Polygon clip(const Polygon& poly, bool on_f, bool negative) {
  Polygon out;
  const size_t n = poly.size();
  auto value = [&](const ClipPoint& p) { return on_f ? p.f : p.g; };
  auto kept = [&](const ClipPoint& p) { return negative ? value(p) < 0 : value(p) >= 0; };
  for (size_t i = 0; i < n; ++i) {
    const ClipPoint& a = poly[i];
    const ClipPoint& b = poly[(i + 1) % n];
    if (kept(a)) out.push_back(a);
    if (kept(a) != kept(b)) {
      const double t = value(a) / (value(a) - value(b));
      out.push_back({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), a.f + t * (b.f - a.f), a.g + t * (b.g - a.g)});
    }
  }
  return out;
}

double polygon_area(const Polygon& poly) {
  double s = 0;
  for (size_t i = 0; i < poly.size(); ++i) {
    const ClipPoint& a = poly[i];
    const ClipPoint& b = poly[(i + 1) % poly.size()];
    s += a.x * b.y - a.y * b.x;
  }
  return 0.5 * std::fabs(s);
}

/// |{f < 0, g ≥ 0}| + |{f ≥ 0, g < 0}| over the triangle (p0, p1, p2) with f and g linear.
double symmetric_difference(const std::array<ClipPoint, 3>& tri) {
  const Polygon whole(tri.begin(), tri.end());
  const Polygon inside_h = clip(whole, true, true), outside_h = clip(whole, true, false);
  return polygon_area(clip(inside_h, false, false)) + polygon_area(clip(outside_h, false, true));
}

}  // namespace

double negative_fraction(double a, double b, double c) {
  const int negatives = (a < 0) + (b < 0) + (c < 0);
  if (negatives == 0) return 0.0;
  if (negatives == 3) return 1.0;
  // rotate so that `a` is the vertex alone on its side; the corner triangle cut off at it has
  // the fraction (a/(a − b))·(a/(a − c)) of the area
  if ((b < 0) != (a < 0) && (b < 0) != (c < 0)) std::swap(a, b);
  else if ((c < 0) != (a < 0) && (c < 0) != (b < 0)) std::swap(a, c);
  const double corner = (a / (a - b)) * (a / (a - c));
  return a < 0 ? corner : 1.0 - corner;
}

namespace {
/// The area of {φ + offset < 0}: enclosed_area, and the mass correction's trial shifts.
double area_below(const Mesh& mesh, const std::vector<double>& phi, double offset) {
  double area = 0;
  for (Index t = 0; t < mesh.n_triangles(); ++t) {
    const Index* v = &mesh.triangles[3 * static_cast<size_t>(t)];
    const double f = negative_fraction(phi[v[0]] + offset, phi[v[1]] + offset, phi[v[2]] + offset);
    if (f > 0) area += f * triangle_area(mesh, t);
  }
  return area;
}
}  // namespace

double enclosed_area(const Mesh& mesh, const std::vector<double>& phi) {
  check_size(mesh, phi, "enclosed_area");
  return area_below(mesh, phi, 0.0);
}

std::vector<double> zero_segments(const Mesh& mesh, const std::vector<double>& phi) {
  check_size(mesh, phi, "zero_segments");
  std::vector<double> segments;
  for (Index t = 0; t < mesh.n_triangles(); ++t) {
    const Index* v = &mesh.triangles[3 * static_cast<size_t>(t)];
    const int negatives = (phi[v[0]] < 0) + (phi[v[1]] < 0) + (phi[v[2]] < 0);
    if (negatives == 0 || negatives == 3) continue;
    for (int k = 0; k < 3; ++k) {
      const Index a = v[k], b = v[(k + 1) % 3];
      if ((phi[a] < 0) == (phi[b] < 0)) continue;
      const auto p = crossing(mesh.point(a), mesh.point(b), phi[a], phi[b]);
      segments.push_back(p[0]);
      segments.push_back(p[1]);
    }
  }
  return segments;
}

std::vector<double> distances_to_segments(const Mesh& mesh, const std::vector<double>& seg, double cap) {
  if (!(cap > 0) || !std::isfinite(cap)) throw InputError("", 0, "distances_to_segments: the cap must be a positive length");
  const size_t n_seg = seg.size() / 4;
  const Index nv = mesh.n_vertices();
  std::vector<double> distance(nv, cap);
  if (n_seg == 0) return distance;
  // Bucket grid over the segments' box grown by the cap, cells about a cap wide (at most 512
  // per side): a vertex within the cap of a segment finds it in its 3×3 block of cells.
  double lo[2] = {seg[0], seg[1]}, hi[2] = {seg[0], seg[1]};
  for (size_t s = 0; s < n_seg; ++s)
    for (int e = 0; e < 2; ++e)
      for (int k = 0; k < 2; ++k) {
        lo[k] = std::min(lo[k], seg[4 * s + 2 * e + k]);
        hi[k] = std::max(hi[k], seg[4 * s + 2 * e + k]);
      }
  int cells[2];
  double cell[2];
  for (int k = 0; k < 2; ++k) {
    lo[k] -= cap;
    hi[k] += cap;
    cells[k] = static_cast<int>(std::clamp(std::ceil((hi[k] - lo[k]) / cap), 1.0, 512.0));
    cell[k] = (hi[k] - lo[k]) / cells[k];
  }
  auto cell_of = [&](double x, int k) {
    return std::clamp(static_cast<int>(std::floor((x - lo[k]) / cell[k])), 0, cells[k] - 1);
  };
  std::vector<Index> start(static_cast<size_t>(cells[0]) * cells[1] + 1, 0), items;
  auto for_cells = [&](size_t s, auto&& visit) {
    const double* q = &seg[4 * s];
    for (int j = cell_of(std::min(q[1], q[3]), 1); j <= cell_of(std::max(q[1], q[3]), 1); ++j)
      for (int i = cell_of(std::min(q[0], q[2]), 0); i <= cell_of(std::max(q[0], q[2]), 0); ++i)
        visit(static_cast<size_t>(j) * cells[0] + i);
  };
  for (size_t s = 0; s < n_seg; ++s) for_cells(s, [&](size_t c) { ++start[c + 1]; });
  for (size_t c = 1; c < start.size(); ++c) start[c] += start[c - 1];
  items.resize(start.back());
  {
    std::vector<Index> fill(start.begin(), start.end() - 1);
    for (size_t s = 0; s < n_seg; ++s) for_cells(s, [&](size_t c) { items[fill[c]++] = static_cast<Index>(s); });
  }
  const int reach[2] = {static_cast<int>(std::ceil(cap / cell[0])), static_cast<int>(std::ceil(cap / cell[1]))};
  for (Index i = 0; i < nv; ++i) {
    const double* p = mesh.point(i);
    double best2 = cap * cap;
    if (p[0] >= lo[0] && p[0] <= hi[0] && p[1] >= lo[1] && p[1] <= hi[1]) {
      const int ci = cell_of(p[0], 0), cj = cell_of(p[1], 1);
      for (int j = std::max(0, cj - reach[1]); j <= std::min(cells[1] - 1, cj + reach[1]); ++j)
        for (int k = std::max(0, ci - reach[0]); k <= std::min(cells[0] - 1, ci + reach[0]); ++k) {
          const size_t c = static_cast<size_t>(j) * cells[0] + k;
          for (Index m = start[c]; m < start[c + 1]; ++m)
            best2 = std::min(best2, segment_distance2(&seg[4 * static_cast<size_t>(items[m])], p));
        }
    }
    distance[i] = std::sqrt(best2);
  }
  return distance;
}

Index redistance(const Mesh& mesh, std::vector<double>& phi, double band) {
  check_size(mesh, phi, "redistance");
  if (!(band > 0) || !std::isfinite(band)) throw InputError("", 0, "redistance: the band must be a positive length");
  const std::vector<double> seg = zero_segments(mesh, phi);
  const std::vector<double> d = distances_to_segments(mesh, seg, band);
  for (Index i = 0; i < mesh.n_vertices(); ++i) phi[i] = phi[i] < 0 ? -d[i] : d[i];
  return static_cast<Index>(seg.size() / 4);
}

double shift_to_area(const Mesh& mesh, std::vector<double>& phi, double area, double band) {
  check_size(mesh, phi, "shift_to_area");
  auto area_at = [&](double c) { return area_below(mesh, phi, c); };
  // the area decreases as c grows (φ + c < 0 on a smaller set)
  double below = -band, above = band;
  if (!(area_at(below) >= area && area_at(above) <= area)) return 0.0;
  const double tolerance = 1e-12 * std::max(area, 1e-300);
  double c = 0;
  for (int it = 0; it < 200; ++it) {
    c = 0.5 * (below + above);
    const double a = area_at(c);
    if (std::fabs(a - area) <= tolerance) break;
    (a > area ? below : above) = c;
  }
  for (double& f : phi) f += c;
  return c;
}

double shape_error_l1(const Mesh& mesh, const std::vector<double>& phi, const Expression& exact,
                      const ShapeErrorOptions& options) {
  check_size(mesh, phi, "shape_error_l1");
  double sample = options.sample_size;
  if (!(sample > 0)) {
    double lo[2] = {mesh.xyz[0], mesh.xyz[1]}, hi[2] = {lo[0], lo[1]};
    for (Index i = 0; i < mesh.n_vertices(); ++i)
      for (int k = 0; k < 2; ++k) {
        lo[k] = std::min(lo[k], mesh.point(i)[k]);
        hi[k] = std::max(hi[k], mesh.point(i)[k]);
      }
    sample = std::hypot(hi[0] - lo[0], hi[1] - lo[1]) / 2000;
  }
  double error = 0;
  for (Index t = 0; t < mesh.n_triangles(); ++t) {
    const Index* v = &mesh.triangles[3 * static_cast<size_t>(t)];
    const double* p[3] = {mesh.point(v[0]), mesh.point(v[1]), mesh.point(v[2])};
    double size = 0;
    for (int k = 0; k < 3; ++k) size = std::max(size, std::hypot(p[(k + 1) % 3][0] - p[k][0], p[(k + 1) % 3][1] - p[k][1]));
    const double centroid[2] = {(p[0][0] + p[1][0] + p[2][0]) / 3, (p[0][1] + p[1][1] + p[2][1]) / 3};
    const Dual2 e = exact.eval(centroid, 2);
    const int negatives = (phi[v[0]] < 0) + (phi[v[1]] < 0) + (phi[v[2]] < 0);
    const bool exact_uncut = std::fabs(e.value) > 2 * size * std::hypot(e.gradient[0], e.gradient[1]);
    if (exact_uncut && (negatives == 0 || negatives == 3)) {
      if ((e.value < 0) != (negatives == 3)) error += triangle_area(mesh, t);
      continue;
    }
    const int n = std::clamp(static_cast<int>(std::ceil(size / sample)), 1, options.max_subdivision);
    // sub-vertex (i, j), i + j ≤ n: barycentric (1 − (i + j)/n, i/n, j/n)
    auto point = [&](int i, int j) {
      const double b1 = static_cast<double>(i) / n, b2 = static_cast<double>(j) / n, b0 = 1 - b1 - b2;
      ClipPoint q;
      q.x = b0 * p[0][0] + b1 * p[1][0] + b2 * p[2][0];
      q.y = b0 * p[0][1] + b1 * p[1][1] + b2 * p[2][1];
      q.f = b0 * phi[v[0]] + b1 * phi[v[1]] + b2 * phi[v[2]];
      const double xy[2] = {q.x, q.y};
      q.g = exact.value(xy, 2);
      return q;
    };
    std::vector<ClipPoint> row(static_cast<size_t>(n) + 1), next(static_cast<size_t>(n) + 1);
    for (int i = 0; i <= n; ++i) row[i] = point(i, 0);
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i + j + 1 <= n; ++i) next[i] = point(i, j + 1);
      for (int i = 0; i + j < n; ++i) {
        error += symmetric_difference({row[i], row[i + 1], next[i]});
        if (i + j + 1 < n) error += symmetric_difference({row[i + 1], next[i + 1], next[i]});
      }
      std::swap(row, next);
    }
  }
  return error;
}

}  // namespace aniso
