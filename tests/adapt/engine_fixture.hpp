#pragma once
/// Code-built fixtures for the engine's operators, in both dimensions: a mesh, an isotropic
/// analytic metric of size h, the model and the engine, with the boundary classified.
#include <gtest/gtest.h>

#include <cmath>

#include "adapt/collapse.hpp"
#include "adapt/smooth.hpp"
#include "adapt/split.hpp"
#include "adapt/swap.hpp"
#include "mesh/check.hpp"
#include "mesh/generate.hpp"
#include "model/metric_model.hpp"

namespace aniso::testing {

template <int D>
struct Fixture {
  explicit Fixture(const Mesh& m, double h = 1.0, const EngineOptions<D>& options = {})
      : mesh(SimplexMesh<D, D>::from_mesh(m)),
        field([h](const Vec<D>&) { return Sym<D>::identity(1.0 / (h * h)); }),
        model(field),
        eng(mesh, model, options) {
    eng.boundary().classify();
    for (Index v = 0; v < mesh.vertex_capacity(); ++v) model.store(v, model.make(mesh.point(v), {}));
  }
  SimplexMesh<D, D> mesh;
  AnalyticMetric<D> field;
  MetricModel<D> model;
  Engine<D, MetricModel<D>> eng;
  Cavity<D, MetricPoint<D>> scratch, scratch2;  ///< for evaluations by hand
};

template <int D, int A>
void expect_valid(const SimplexMesh<D, A>& m) {
  const MeshCheck c = check_mesh(m.to_mesh());
  EXPECT_TRUE(c.ok()) << c.summary();
}

/// Index of the vertex at p (exact coordinates), or kNone.
template <int D, int A>
Index vertex_at(const SimplexMesh<D, A>& m, double x, double y, double z = 0) {
  const double p[3] = {x, y, z};
  for (Index v = 0; v < m.vertex_capacity(); ++v) {
    if (!m.alive_vertex(v)) continue;
    bool same = true;
    for (int k = 0; k < A; ++k) same = same && m.coords(v)[k] == p[k];
    if (same) return v;
  }
  return kNone;
}

/// Boundary facets (without a neighbour) carrying `ref`.
template <int D, int A>
int count_ref(const SimplexMesh<D, A>& m, int ref) {
  int n = 0;
  for (Index c = 0; c < m.cell_capacity(); ++c)
    if (m.alive_cell(c))
      for (int i = 0; i <= D; ++i) n += m.c2c[(D + 1) * c + i] == kNone && m.fref[(D + 1) * c + i] == ref;
  return n;
}

/// Boundary facets without a neighbour.
template <int D, int A>
int count_boundary_facets(const SimplexMesh<D, A>& m) {
  int n = 0;
  for (Index c = 0; c < m.cell_capacity(); ++c)
    if (m.alive_cell(c))
      for (int i = 0; i <= D; ++i) n += m.c2c[(D + 1) * c + i] == kNone;
  return n;
}

/// The total area or volume.
template <int D>
double measure(const SimplexMesh<D, D>& m) {
  double s = 0;
  for (Index c = 0; c < m.cell_capacity(); ++c) {
    if (!m.alive_cell(c)) continue;
    const Vec<D> a = m.point(m.cell(c)[0]), u = m.point(m.cell(c)[1]) - a, v = m.point(m.cell(c)[2]) - a;
    if constexpr (D == 2) s += 0.5 * cross(u, v);
    else s += dot(u, cross(v, m.point(m.cell(c)[3]) - a)) / 6;
  }
  return s;
}

/// A shell of n tetrahedra around the edge a = (0,0,-h), b = (0,0,h), ring on the unit circle.
inline Mesh hub(int n, double h) {
  Mesh m;
  m.dim = 3;
  const double a[3] = {0, 0, -h}, b[3] = {0, 0, h};
  m.add_vertex(a);
  m.add_vertex(b);
  for (int k = 0; k < n; ++k) {
    const double p[3] = {std::cos(2 * M_PI * k / n), std::sin(2 * M_PI * k / n), 0};
    m.add_vertex(p);
  }
  for (int k = 0; k < n; ++k) m.add_tetrahedron(0, 1, 2 + k, 2 + (k + 1) % n);
  return m;
}

}  // namespace aniso::testing
