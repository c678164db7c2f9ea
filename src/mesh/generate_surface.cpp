#include "mesh/generate_surface.hpp"

#include <cmath>

namespace aniso {

namespace {

constexpr double kPi = 3.14159265358979323846;

Index add_vertex(Mesh& m, double x, double y, double z) {
  m.xyz.insert(m.xyz.end(), {x, y, z});
  m.vertex_ref.push_back(0);
  m.vertex_tags.push_back(0);
  return m.n_vertices() - 1;
}

void add_triangle(Mesh& m, Index a, Index b, Index c, int ref) {
  m.triangles.insert(m.triangles.end(), {a, b, c});
  m.triangle_ref.push_back(ref);
  m.triangle_tags.push_back(0);
}

/// Two triangles on the quad a b c d (counter-clockwise seen from outside), cut along its
/// shorter diagonal.
void add_quad(Mesh& m, Index a, Index b, Index c, Index d, int ref) {
  auto dist2 = [&](Index p, Index q) {
    double s = 0;
    for (int k = 0; k < 3; ++k) s += (m.xyz[3 * p + k] - m.xyz[3 * q + k]) * (m.xyz[3 * p + k] - m.xyz[3 * q + k]);
    return s;
  };
  if (dist2(a, c) <= dist2(b, d)) {
    add_triangle(m, a, b, c, ref);
    add_triangle(m, a, c, d, ref);
  } else {
    add_triangle(m, a, b, d, ref);
    add_triangle(m, b, c, d, ref);
  }
}

Mesh surface_mesh() {
  Mesh m;
  m.dim = 3;
  return m;
}

}  // namespace

Mesh torus_surface(double R, double r, int nu, int nv) {
  Mesh m = surface_mesh();
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const double u = 2 * kPi * i / nu, v = 2 * kPi * j / nv;
      add_vertex(m, (R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * std::sin(v));
    }
  auto id = [&](int i, int j) { return static_cast<Index>((i % nu) * nv + (j % nv)); };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) add_quad(m, id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1), 1);
  return m;
}

Mesh sphere_surface(double radius, int n) {
  Mesh m = surface_mesh();
  // a face of the cube [-1, 1]³ is the point c + s·e1 + t·e2, s, t ∈ [-1, 1], with e1 × e2 = c
  // (outward); its grid vertices are made once per face and shared along the cube's edges by
  // their rounded position
  const int faces[6][3][3] = {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}},   {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
                              {{0, 1, 0}, {0, 0, 1}, {1, 0, 0}},   {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
                              {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},   {{0, 0, -1}, {0, 1, 0}, {1, 0, 0}}};
  // the vertex of the cube grid at integer coordinates (i, j, k) ∈ [0, n]³ on its surface
  std::vector<Index> ids(static_cast<size_t>(n + 1) * (n + 1) * (n + 1), kNone);
  auto vertex = [&](int i, int j, int k) {
    Index& id = ids[(static_cast<size_t>(i) * (n + 1) + j) * (n + 1) + k];
    if (id == kNone) {
      // equal angles along each face (tan), so the projected cells are nearly square
      const double x = std::tan(kPi / 4 * (2.0 * i / n - 1)), y = std::tan(kPi / 4 * (2.0 * j / n - 1)),
                   z = std::tan(kPi / 4 * (2.0 * k / n - 1));
      const double l = std::sqrt(x * x + y * y + z * z);
      id = add_vertex(m, radius * x / l, radius * y / l, radius * z / l);
    }
    return id;
  };
  for (const auto& f : faces) {
    auto at = [&](int s, int t) {  // grid point s, t ∈ [0, n] of the face
      int g[3];
      for (int k = 0; k < 3; ++k) g[k] = ((f[0][k] + 1) * n + f[1][k] * (2 * s - n) + f[2][k] * (2 * t - n)) / 2;
      return vertex(g[0], g[1], g[2]);
    };
    for (int s = 0; s < n; ++s)
      for (int t = 0; t < n; ++t) add_quad(m, at(s, t), at(s + 1, t), at(s + 1, t + 1), at(s, t + 1), 1);
  }
  return m;
}

Mesh cylinder_surface(double radius, double height, int n_around, int n_along, int n_radial) {
  Mesh m = surface_mesh();
  std::vector<Index> side(static_cast<size_t>(n_around) * (n_along + 1));
  for (int k = 0; k <= n_along; ++k)
    for (int i = 0; i < n_around; ++i) {
      const double a = 2 * kPi * i / n_around;
      side[k * n_around + i] = add_vertex(m, radius * std::cos(a), radius * std::sin(a), height * k / n_along);
    }
  auto ring = [&](int k, int i) { return side[k * n_around + (i % n_around)]; };
  for (int k = 0; k < n_along; ++k)
    for (int i = 0; i < n_around; ++i) add_quad(m, ring(k, i), ring(k, i + 1), ring(k + 1, i + 1), ring(k + 1, i), 1);
  // caps: rings of n_around vertices shrinking to the centre; the outer ring is the rim
  for (int cap = 0; cap < 2; ++cap) {
    const double z = cap == 0 ? 0.0 : height;
    const int ref = 2 + cap;
    std::vector<Index> prev(n_around);
    for (int i = 0; i < n_around; ++i) prev[i] = ring(cap == 0 ? 0 : n_along, i);
    for (int k = n_radial - 1; k >= 0; --k) {
      std::vector<Index> cur(n_around);
      if (k == 0) {
        const Index centre = add_vertex(m, 0.0, 0.0, z);
        for (int i = 0; i < n_around; ++i) {
          const Index a = prev[i], b = prev[(i + 1) % n_around];
          if (cap == 0) add_triangle(m, b, a, centre, ref);  // seen from below: clockwise in xy
          else add_triangle(m, a, b, centre, ref);
        }
        break;
      }
      const double rho = radius * k / n_radial;
      for (int i = 0; i < n_around; ++i) {
        const double a = 2 * kPi * i / n_around;
        cur[i] = add_vertex(m, rho * std::cos(a), rho * std::sin(a), z);
      }
      for (int i = 0; i < n_around; ++i) {
        const Index a = prev[i], b = prev[(i + 1) % n_around], c = cur[(i + 1) % n_around], d = cur[i];
        if (cap == 0) add_quad(m, b, a, d, c, ref);
        else add_quad(m, a, b, c, d, ref);
      }
      prev = cur;
    }
  }
  return m;
}

}  // namespace aniso
