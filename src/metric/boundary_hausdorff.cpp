#include "metric/boundary_hausdorff.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include "core/vec.hpp"
#include "metric/intersect.hpp"

namespace aniso {

namespace {

constexpr double kPi = 3.14159265358979323846;

/// The unit length along a curve of curvature κ: edges are kept up to √2 of it, and a chord of
/// √2 h strays (√2 h)² κ / 8 = h² κ / 4 from the curve. That is held to 0.6 ε: the new vertices
/// lie on a reconstruction of the input's boundary, not on the exact curve, and the metric
/// between boundary vertices is interpolated; the rest of ε is for those. Measured: a circle
/// given by 26 to 32 vertices, ε = 1e-4 of the radius 0.2 to 1, ends within 0.69–0.83 ε (at 0.8 ε
/// instead, the unequally spaced 32 reached 1.02 ε).
double chord_size(double hausd, double kappa) { return std::sqrt(2.4 * hausd / kappa); }

/// The largest side of the bounding box: a size that constrains nothing.
double extent(const Mesh& mesh) {
  double e = 0;
  for (int d = 0; d < mesh.dim; ++d) {
    double lo = 1e300, hi = -1e300;
    for (Index v = 0; v < mesh.n_vertices(); ++v) {
      lo = std::min(lo, mesh.point(v)[d]);
      hi = std::max(hi, mesh.point(v)[d]);
    }
    e = std::max(e, hi - lo);
  }
  return e;
}

/// 2D: boundary edges are those of one triangle, plus the listed ones (interfaces); each with
/// its ref (0 when unlisted).
void planar_metric(const Mesh& mesh, const BoundaryHausdorffOptions& o, std::vector<double>& out) {
  // the edges of one triangle: sorted, they are the runs of length 1 (a map of every edge took
  // longer than the rest of the preparation on large inputs)
  std::vector<std::pair<Index, Index>> all;
  all.reserve(3 * static_cast<size_t>(mesh.n_triangles()));
  for (Index t = 0; t < mesh.n_triangles(); ++t)
    for (int i = 0; i < 3; ++i) {
      const Index a = mesh.triangles[3 * t + i], b = mesh.triangles[3 * t + (i + 1) % 3];
      all.push_back({std::min(a, b), std::max(a, b)});
    }
  std::sort(all.begin(), all.end());
  std::map<std::pair<Index, Index>, int> ref;  // boundary edge → ref
  for (size_t i = 0; i < all.size();) {
    size_t j = i + 1;
    while (j < all.size() && all[j] == all[i]) ++j;
    if (j - i == 1) ref[all[i]] = 0;
    i = j;
  }
  for (Index e = 0; e < mesh.n_edges(); ++e) {
    const Index a = mesh.edges[2 * e], b = mesh.edges[2 * e + 1];
    ref[{std::min(a, b), std::max(a, b)}] = mesh.edge_ref[e];
  }
  std::vector<std::vector<std::pair<Index, int>>> nb(mesh.n_vertices());
  for (const auto& [e, r] : ref) {
    nb[e.first].push_back({e.second, r});
    nb[e.second].push_back({e.first, r});
  }
  const double cos_limit = std::cos(o.angle_deg * kPi / 180.0), far = extent(mesh);
  for (Index v = 0; v < mesh.n_vertices(); ++v) {
    if (nb[v].size() != 2 || nb[v][0].second != nb[v][1].second) continue;
    if (mesh.vertex_tags[v] & (kTagCorner | kTagRequired)) continue;
    const Vec2 pv = Vec2::load(mesh.point(v)), pu = Vec2::load(mesh.point(nb[v][0].first)),
               pw = Vec2::load(mesh.point(nb[v][1].first));
    const Vec2 a = pv - pu, b = pw - pv, c = pw - pu;
    if (o.detect_angles && dot(a, b) / (norm(a) * norm(b)) < cos_limit) continue;  // a corner
    const double kappa = 2 * std::fabs(cross(a, c)) / (norm(a) * norm(b) * norm(c));
    if (!(kappa > 0)) continue;  // straight
    const double h = chord_size(o.hausd, kappa);
    const Vec2 t = (1.0 / norm(c)) * c, n{{-t[1], t[0]}};
    Sym2 m;
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j <= i; ++j) m(i, j) = t[i] * t[j] / (h * h) + n[i] * n[j] / (far * far);
    m.store(&out[3 * static_cast<size_t>(v)]);
  }
}

/// 3D: the listed boundary triangles.
void surface_metric(const Mesh& mesh, const BoundaryHausdorffOptions& o, std::vector<double>& out) {
  const Index nv = mesh.n_vertices();
  std::vector<Vec3> normal(nv, Vec3{});
  std::vector<std::vector<Index>> faces(nv);
  auto face_normal = [&](Index f) {  // area-weighted (twice the area)
    const Index* p = &mesh.triangles[3 * static_cast<size_t>(f)];
    const Vec3 a = Vec3::load(mesh.point(p[0])), b = Vec3::load(mesh.point(p[1])), c = Vec3::load(mesh.point(p[2]));
    return cross(b - a, c - a);
  };
  for (Index f = 0; f < mesh.n_triangles(); ++f) {
    const Vec3 fn = face_normal(f);
    for (int k = 0; k < 3; ++k) {
      const Index v = mesh.triangles[3 * static_cast<size_t>(f) + k];
      // faces are oriented either way in files: align with the first one seen
      normal[v] = normal[v] + (dot(normal[v], fn) < 0 ? -1.0 : 1.0) * fn;
      faces[v].push_back(f);
    }
  }
  const double cos_limit = std::cos(o.angle_deg * kPi / 180.0), far = extent(mesh);
  // Ridges: surface edges whose two faces differ in ref or turn by more than the ridge angle
  // (or that have not two faces); a vertex with two ridge edges lies on a ridge curve, whose
  // curvature (the circle through it and its two ridge neighbours) sizes it along the ridge.
  std::map<std::pair<Index, Index>, std::vector<Index>> edge_faces;
  for (Index f = 0; f < mesh.n_triangles(); ++f)
    for (int k = 0; k < 3; ++k) {
      const Index a = mesh.triangles[3 * static_cast<size_t>(f) + k], b = mesh.triangles[3 * static_cast<size_t>(f) + (k + 1) % 3];
      edge_faces[{std::min(a, b), std::max(a, b)}].push_back(f);
    }
  std::vector<std::vector<Index>> ridge(nv);
  for (const auto& [e, fs] : edge_faces) {
    bool is_ridge = fs.size() != 2;
    if (!is_ridge) {
      const Vec3 n0 = face_normal(fs[0]), n1 = face_normal(fs[1]);
      is_ridge = mesh.triangle_ref[fs[0]] != mesh.triangle_ref[fs[1]] ||
                 (o.detect_angles && std::fabs(dot(n0, n1)) < cos_limit * norm(n0) * norm(n1));
    }
    if (!is_ridge) continue;
    ridge[e.first].push_back(e.second);
    ridge[e.second].push_back(e.first);
  }
  for (Index v = 0; v < nv; ++v) {
    if (faces[v].empty() || (mesh.vertex_tags[v] & (kTagCorner | kTagRequired))) continue;
    if (!ridge[v].empty()) {
      if (ridge[v].size() != 2) continue;  // a corner of the ridges
      const Vec3 pv = Vec3::load(mesh.point(v)), pu = Vec3::load(mesh.point(ridge[v][0])),
                 pw = Vec3::load(mesh.point(ridge[v][1]));
      const Vec3 a = pv - pu, b = pw - pv, c = pw - pu;
      if (o.detect_angles && dot(a, b) < cos_limit * norm(a) * norm(b)) continue;  // the ridge turns: a corner
      const double kappa = 2 * norm(cross(a, c)) / (norm(a) * norm(b) * norm(c));
      if (!(kappa > 0)) continue;  // a straight ridge
      const double h = chord_size(o.hausd, kappa);
      const Vec3 t = (1.0 / norm(c)) * c;
      Sym3 m;
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j <= i; ++j) m(i, j) = t[i] * t[j] / (h * h) + ((i == j) - t[i] * t[j]) / (far * far);
      m.store(&out[6 * static_cast<size_t>(v)]);
      continue;
    }
    const double ln = norm(normal[v]);
    if (!(ln > 0)) continue;
    const Vec3 n = (1.0 / ln) * normal[v];
    bool smooth = true;
    double kappa = 0;
    const int ref = mesh.triangle_ref[faces[v][0]];
    for (Index f : faces[v]) {
      const Vec3 fn = face_normal(f);
      smooth &= mesh.triangle_ref[f] == ref && !(o.detect_angles && std::fabs(dot(fn, n)) < cos_limit * norm(fn));
      for (int k = 0; k < 3; ++k) {
        const Index u = mesh.triangles[3 * static_cast<size_t>(f) + k];
        if (u == v) continue;
        const Vec3 d = Vec3::load(mesh.point(u)) - Vec3::load(mesh.point(v));
        kappa = std::max(kappa, 2 * std::fabs(dot(n, d)) / dot(d, d));
      }
    }
    if (!smooth || !(kappa > 0)) continue;
    const double h = chord_size(o.hausd, kappa);
    Sym3 m;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j <= i; ++j)
        m(i, j) = ((i == j) - n[i] * n[j]) / (h * h) + n[i] * n[j] / (far * far);
    m.store(&out[6 * static_cast<size_t>(v)]);
  }
}

}  // namespace

std::vector<double> boundary_hausdorff_metric(const Mesh& mesh, const BoundaryHausdorffOptions& options) {
  std::vector<double> out(sym_size(mesh.dim) * static_cast<size_t>(mesh.n_vertices()), 0.0);
  if (!(options.hausd > 0)) return out;
  if (mesh.dim == 2) planar_metric(mesh, options, out);
  else if (mesh.n_tetrahedra() > 0) surface_metric(mesh, options, out);
  return out;
}

int intersect_boundary_hausdorff(const Mesh& mesh, std::vector<double>& metric, const BoundaryHausdorffOptions& options) {
  const std::vector<double> b = boundary_hausdorff_metric(mesh, options);
  const int n = sym_size(mesh.dim);
  int shrunk = 0;
  for (Index v = 0; v < mesh.n_vertices(); ++v) {
    double* m = &metric[n * static_cast<size_t>(v)];
    const double* c = &b[n * static_cast<size_t>(v)];
    if (c[0] == 0) continue;  // no size here (a tensor's first entry is positive)
    if (n == 3) {
      const Sym2 r = intersect_metrics(Sym2::load(m), Sym2::load(c));
      if (r.m != Sym2::load(m).m) ++shrunk;
      r.store(m);
    } else {
      const Sym3 r = intersect_metrics(Sym3::load(m), Sym3::load(c));
      if (r.m != Sym3::load(m).m) ++shrunk;
      r.store(m);
    }
  }
  return shrunk;
}

}  // namespace aniso
