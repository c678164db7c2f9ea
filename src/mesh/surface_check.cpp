#include "mesh/surface_check.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "core/error.hpp"
#include "core/vec.hpp"

namespace aniso {

namespace {

struct HalfEdge {
  Index lo, hi;  ///< the edge's vertices, sorted
  Index tri;
  bool forward;  ///< the triangle runs lo → hi
};

std::vector<HalfEdge> half_edges(const Mesh& m) {
  std::vector<HalfEdge> h;
  h.reserve(3 * static_cast<size_t>(m.n_triangles()));
  for (Index t = 0; t < m.n_triangles(); ++t)
    for (int k = 0; k < 3; ++k) {
      const Index a = m.triangles[3 * t + k], b = m.triangles[3 * t + (k + 1) % 3];
      h.push_back({std::min(a, b), std::max(a, b), t, a < b});
    }
  std::sort(h.begin(), h.end(), [](const HalfEdge& x, const HalfEdge& y) {
    return x.lo < y.lo || (x.lo == y.lo && (x.hi < y.hi || (x.hi == y.hi && x.tri < y.tri)));
  });
  return h;
}

std::string name(Index t) { return "triangle " + std::to_string(t + 1); }
std::string edge_name(Index a, Index b) { return "edge " + std::to_string(a + 1) + "-" + std::to_string(b + 1); }

}  // namespace

void validate_surface(const Mesh& m, const std::string& source) {
  for (Index t = 0; t < m.n_triangles(); ++t) {
    const Index* p = &m.triangles[3 * static_cast<size_t>(t)];
    if (p[0] == p[1] || p[1] == p[2] || p[0] == p[2]) throw InputError(source, 0, name(t) + " repeats a vertex");
    Vec3 x[3];
    for (int k = 0; k < 3; ++k) {
      x[k] = Vec3::load(&m.xyz[3 * static_cast<size_t>(p[k])]);
      for (int i = 0; i < 3; ++i)
        if (!std::isfinite(x[k][i])) throw InputError(source, 0, name(t) + ": vertex " + std::to_string(p[k] + 1) + " is not finite");
    }
    if (!(norm(cross(x[1] - x[0], x[2] - x[0])) > 0)) throw InputError(source, 0, name(t) + " is degenerate (zero area)");
  }
  std::vector<std::array<Index, 4>> sorted(m.n_triangles());
  for (Index t = 0; t < m.n_triangles(); ++t) {
    std::array<Index, 4> s = {m.triangles[3 * t], m.triangles[3 * t + 1], m.triangles[3 * t + 2], t};
    std::sort(s.begin(), s.begin() + 3);
    sorted[t] = s;
  }
  std::sort(sorted.begin(), sorted.end());
  for (size_t i = 1; i < sorted.size(); ++i)
    if (std::equal(sorted[i].begin(), sorted[i].begin() + 3, sorted[i - 1].begin()))
      throw InputError(source, 0, name(sorted[i][3]) + " duplicates " + name(sorted[i - 1][3]));
  const std::vector<HalfEdge> h = half_edges(m);
  for (size_t i = 0; i < h.size();) {
    size_t j = i + 1;
    while (j < h.size() && h[j].lo == h[i].lo && h[j].hi == h[i].hi) ++j;
    if (j - i > 2)
      throw InputError(source, 0, "non-manifold " + edge_name(h[i].lo, h[i].hi) + ": shared by " + std::to_string(j - i) +
                                      " triangles (" + name(h[i].tri) + ", " + name(h[i + 1].tri) + ", " + name(h[i + 2].tri) + ")");
    if (j - i == 2 && h[i].forward == h[i + 1].forward)
      throw InputError(source, 0, "inconsistent orientation: " + name(h[i].tri) + " and " + name(h[i + 1].tri) +
                                      " run the same way along " + edge_name(h[i].lo, h[i].hi));
    i = j;
  }
}

bool is_closed_surface(const Mesh& m) {
  const std::vector<HalfEdge> h = half_edges(m);
  for (size_t i = 0; i < h.size();) {
    size_t j = i + 1;
    while (j < h.size() && h[j].lo == h[i].lo && h[j].hi == h[i].hi) ++j;
    if (j - i != 2) return false;
    i = j;
  }
  return true;
}

}  // namespace aniso
