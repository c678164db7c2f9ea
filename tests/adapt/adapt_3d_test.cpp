// The 3D driver end to end on small code-built meshes, with check_mesh after every phase:
// boundary kept (on its faces, with its refs), interfaces, required entities, a curved face.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "adapt/adapt_to_metric.hpp"
#include "core/error.hpp"
#include "core/predicates.hpp"
#include "mesh/check.hpp"
#include "mesh/edges.hpp"
#include "mesh/generate.hpp"
#include "metric/natural_metric.hpp"

namespace aniso {
namespace {

using MetricFn = std::function<Sym3(const Vec3&)>;

std::vector<double> sample(const Mesh& m, const MetricFn& f) {
  std::vector<double> out(6 * static_cast<size_t>(m.n_vertices()));
  for (Index v = 0; v < m.n_vertices(); ++v) f(Vec3::load(m.point(v))).store(&out[6 * static_cast<size_t>(v)]);
  return out;
}

Sym3 diag(double hx, double hy, double hz) {
  Sym3 m;
  m(0, 0) = 1 / (hx * hx);
  m(1, 1) = 1 / (hy * hy);
  m(2, 2) = 1 / (hz * hz);
  return m;
}

AdaptToMetricOptions checked() {
  AdaptToMetricOptions o;
  o.check_each_phase = true;
  o.hgrad = -1;
  o.log.verbosity = 0;
  return o;
}

double volume(const Mesh& m) {
  double v = 0;
  for (Index t = 0; t < m.n_tetrahedra(); ++t) {
    const Index* p = &m.tetrahedra[4 * static_cast<size_t>(t)];
    v += orient3d(m.point(p[0]), m.point(p[1]), m.point(p[2]), m.point(p[3])) / 6;
  }
  return v;
}

/// Every boundary triangle lies exactly on the side of the unit cube its ref names.
void expect_on_cube_faces(const Mesh& m) {
  for (Index f = 0; f < m.n_triangles(); ++f) {
    const int ref = m.triangle_ref[f];
    ASSERT_TRUE(ref >= 1 && ref <= 6) << "triangle " << f << " ref " << ref;
    const int axis = (ref - 1) / 2;
    const double side = (ref - 1) % 2;
    for (int k = 0; k < 3; ++k) EXPECT_EQ(m.point(m.triangles[3 * f + k])[axis], side) << "triangle " << f;
  }
}

/// Share of edges with a metric length (endpoint metrics, as the engine measures) in the band.
double in_band(const AdaptToMetricResult& r) { return r.after.in_band; }

TEST(Adapt3D, NaturalMetricPutsNLayersThroughAThinSlab) {
  // Coupez's thin-part rule end to end (issue 14): a slab meshed with one layer of tetrahedra
  // through its thickness, its natural metric with N layers, one adaptation at the default
  // gradation; then the median z-extent of the tetrahedra is at most w/N (N layers), the count
  // stays far below an isotropic mesh at that size, and the faces are kept exactly.
  for (const auto& [w, layers] : {std::pair{0.05, 4}, std::pair{0.03, 3}}) {
    const double lo[3] = {0, 0, 0}, hi[3] = {1, 1, w};
    const Mesh start = cube_grid(10, 10, 1, lo, hi);
    NaturalMetricOptions no;
    no.layers = layers;
    AdaptToMetricOptions ao;
    ao.check_each_phase = true;
    ao.log.verbosity = 0;
    AdaptToMetricResult r = adapt_to_metric<3>(start, natural_metric(start, no), "natural", ao);
    EXPECT_TRUE(check_mesh(r.mesh).ok()) << check_mesh(r.mesh).summary();
    std::vector<double> extent(r.mesh.n_tetrahedra());
    for (Index t = 0; t < r.mesh.n_tetrahedra(); ++t) {
      double zmin = 1e300, zmax = -1e300;
      for (int k = 0; k < 4; ++k) {
        const double z = r.mesh.point(r.mesh.tetrahedra[4 * t + k])[2];
        zmin = std::min(zmin, z), zmax = std::max(zmax, z);
      }
      extent[t] = zmax - zmin;
    }
    std::nth_element(extent.begin(), extent.begin() + extent.size() / 2, extent.end());
    EXPECT_LE(extent[extent.size() / 2], w / layers) << "w " << w;
    // isotropic at w/N: 6 (N/w)^3 w / √2-ish tetrahedra, tens of thousands
    EXPECT_LT(r.mesh.n_tetrahedra(), 0.2 * 12 / std::sqrt(2.0) * std::pow(layers / w, 3) * w) << "w " << w;
    EXPECT_NEAR(volume(r.mesh), w, 1e-14);
    for (Index f = 0; f < r.mesh.n_triangles(); ++f) {
      const int ref = r.mesh.triangle_ref[f];
      const int axis = (ref - 1) / 2;
      const double side = (ref - 1) % 2 ? hi[axis] : 0.0;
      for (int k = 0; k < 3; ++k) ASSERT_EQ(r.mesh.point(r.mesh.triangles[3 * f + k])[axis], side) << "ref " << ref;
    }
  }
}

TEST(Adapt3D, IsotropicCube) {
  const Mesh start = cube_grid(4, 4, 4);
  const MetricFn f = [](const Vec3&) { return Sym3::identity(1 / (0.12 * 0.12)); };
  AdaptToMetricResult r = adapt_to_metric<3>(start, sample(start, f), "analytic", checked());
  EXPECT_TRUE(r.engine.converged);
  EXPECT_GE(in_band(r), 0.95);
  EXPECT_GE(r.after.quality_min, 0.3);
  EXPECT_TRUE(check_mesh(r.mesh).ok()) << check_mesh(r.mesh).summary();
  EXPECT_NEAR(volume(r.mesh), 1.0, 1e-12);
  expect_on_cube_faces(r.mesh);
  // the 8 corners stay, and the 12 cube edges stay ridges
  int corners = 0;
  for (Index v = 0; v < r.mesh.n_vertices(); ++v) corners += (r.mesh.vertex_tags[v] & kTagCorner) != 0;
  EXPECT_EQ(corners, 8);
  // expected count: (12/√2) / h³ elements for a unit mesh of the unit cube
  const double target = 12 / std::sqrt(2.0) / (0.12 * 0.12 * 0.12);
  EXPECT_GT(r.mesh.n_tetrahedra(), 0.9 * target);
  EXPECT_LT(r.mesh.n_tetrahedra(), 1.5 * target);
}

TEST(Adapt3D, GradedLayerTwoCycles) {
  // a small version of the UGAWG linear case
  const MetricFn f = [](const Vec3& p) { return diag(0.2, 0.2, 0.01 + 0.38 * std::fabs(p[2] - 0.5)); };
  Mesh m = cube_grid(5, 5, 5);
  for (int cycle = 0; cycle < 2; ++cycle) {
    AdaptToMetricResult r = adapt_to_metric<3>(m, sample(m, f), "analytic", checked());
    EXPECT_TRUE(r.unmet.empty()) << r.unmet;
    m = std::move(r.mesh);
    if (cycle == 1) {
      EXPECT_GE(in_band(r), 0.96);
      EXPECT_GE(r.after.quality_min, 0.3);
    }
  }
  EXPECT_NEAR(volume(m), 1.0, 1e-12);
  expect_on_cube_faces(m);
}

TEST(Adapt3D, InterfaceStaysWithItsRefAndTheSubdomainsTheirs) {
  Mesh start = cube_grid(4, 4, 4);
  // two subdomains split by z = 0.5, listed as interface triangles with ref 7
  for (Index t = 0; t < start.n_tetrahedra(); ++t) {
    double z = 0;
    for (int k = 0; k < 4; ++k) z += start.point(start.tetrahedra[4 * t + k])[2] / 4;
    start.tetrahedron_ref[t] = z < 0.5 ? 1 : 2;
  }
  const Mesh probe = start;
  for (Index t = 0; t < probe.n_tetrahedra(); ++t)
    for (int f = 0; f < 4; ++f) {
      Index v[3], n = 0;
      for (int k = 0; k < 4; ++k)
        if (k != f) v[n++] = probe.tetrahedra[4 * t + k];
      bool on = true;
      for (Index x : v) on = on && probe.point(x)[2] == 0.5;
      // each interface face once: from the tetrahedron below
      if (on && probe.tetrahedron_ref[t] == 1) start.add_triangle(v[0], v[1], v[2], 7);
    }
  const MetricFn f = [](const Vec3&) { return diag(0.15, 0.15, 0.08); };
  AdaptToMetricResult r = adapt_to_metric<3>(start, sample(start, f), "analytic", checked());
  EXPECT_TRUE(check_mesh(r.mesh).ok());
  EXPECT_NEAR(volume(r.mesh), 1.0, 1e-12);
  double area7 = 0;
  for (Index i = 0; i < r.mesh.n_triangles(); ++i) {
    if (r.mesh.triangle_ref[i] != 7) continue;
    const Vec3 a = Vec3::load(r.mesh.point(r.mesh.triangles[3 * i])), b = Vec3::load(r.mesh.point(r.mesh.triangles[3 * i + 1])),
               c = Vec3::load(r.mesh.point(r.mesh.triangles[3 * i + 2]));
    EXPECT_EQ(a[2], 0.5);
    EXPECT_EQ(b[2], 0.5);
    EXPECT_EQ(c[2], 0.5);
    area7 += 0.5 * norm(cross(b - a, c - a));
  }
  EXPECT_NEAR(area7, 1.0, 1e-12);  // the whole interface, once
  for (Index t = 0; t < r.mesh.n_tetrahedra(); ++t) {
    double z = 0;
    for (int k = 0; k < 4; ++k) z += r.mesh.point(r.mesh.tetrahedra[4 * t + k])[2] / 4;
    EXPECT_EQ(r.mesh.tetrahedron_ref[t], z < 0.5 ? 1 : 2) << "tetrahedron " << t;
  }
}

TEST(Adapt3D, RequiredVerticesAndTrianglesStay) {
  Mesh start = cube_grid(3, 3, 3);
  // a required vertex inside, and the required triangles of the face x = 0
  Index inner = kNone;
  for (Index v = 0; v < start.n_vertices(); ++v)
    if (start.point(v)[0] == 1.0 / 3 && start.point(v)[1] == 1.0 / 3 && start.point(v)[2] == 1.0 / 3) inner = v;
  ASSERT_NE(inner, kNone);
  start.vertex_tags[inner] |= kTagRequired;
  int required = 0;
  for (Index f = 0; f < start.n_triangles(); ++f)
    if (start.triangle_ref[f] == 1) {
      start.triangle_tags[f] |= kTagRequiredEntity;
      ++required;
    }
  const MetricFn f = [](const Vec3&) { return Sym3::identity(1 / (0.1 * 0.1)); };
  AdaptToMetricResult r = adapt_to_metric<3>(start, sample(start, f), "analytic", checked());
  bool found = false;
  for (Index v = 0; v < r.mesh.n_vertices(); ++v)
    found = found || (r.mesh.point(v)[0] == 1.0 / 3 && r.mesh.point(v)[1] == 1.0 / 3 && r.mesh.point(v)[2] == 1.0 / 3);
  EXPECT_TRUE(found);
  int kept = 0;
  for (Index t = 0; t < r.mesh.n_triangles(); ++t) kept += r.mesh.triangle_ref[t] == 1;
  EXPECT_EQ(kept, required);  // not split, not swapped
  EXPECT_GT(r.mesh.n_tetrahedra(), 10 * start.n_tetrahedra());  // while the rest was refined
  EXPECT_TRUE(check_mesh(r.mesh).ok());
}

TEST(Adapt3D, HausdRefinesACurvedFaceUntilItsTrianglesAreWithinIt) {
  // the bent top z = 1 + 0.3 x (1 − x) (curvature about 0.6) under a coarse metric (0.3): only
  // --hausd asks for more surface vertices; 21 points of every top triangle are checked. (From
  // 6 cells across, the reconstruction next to the ridges, one-sided, is itself 6e-4 to 2e-3
  // off the surface: a tighter hausd there needs the exact surface.)
  Mesh start = cube_grid(6, 6, 6);
  auto top = [](double x) { return 1.0 + 0.3 * x * (1 - x); };
  for (Index v = 0; v < start.n_vertices(); ++v) start.point(v)[2] *= top(start.point(v)[0]);
  const MetricFn f = [](const Vec3&) { return Sym3::identity(1 / (0.3 * 0.3)); };
  for (double hausd : {3e-3}) {
    AdaptToMetricOptions o = checked();
    o.hausd = hausd;
    AdaptToMetricResult r = adapt_to_metric<3>(start, sample(start, f), "analytic", o);
    EXPECT_TRUE(check_mesh(r.mesh).ok());
    double worst = 0;
    for (Index i = 0; i < r.mesh.n_triangles(); ++i) {
      if (r.mesh.triangle_ref[i] != 6) continue;
      const double *a = r.mesh.point(r.mesh.triangles[3 * i]), *b = r.mesh.point(r.mesh.triangles[3 * i + 1]),
                   *c = r.mesh.point(r.mesh.triangles[3 * i + 2]);
      for (int u = 0; u <= 5; ++u)
        for (int w = 0; u + w <= 5; ++w) {
          double p[3];
          for (int d = 0; d < 3; ++d) p[d] = (u * a[d] + w * b[d] + (5 - u - w) * c[d]) / 5;
          worst = std::max(worst, std::fabs(p[2] - top(p[0])));
        }
    }
    EXPECT_LT(worst, hausd) << "hausd " << hausd;
  }
}

TEST(Adapt3D, HausdRefinesASphereUntilItsTrianglesAreWithinIt) {
  // the cube [-1, 1]³ blown up onto the unit ball (p |p|∞ / |p|), 6 cells across: a smooth
  // surface with no ridge; the metric (0.5) asks for nothing on it
  Mesh start = cube_grid(8, 8, 8, std::vector<double>{-1, -1, -1}.data(), std::vector<double>{1, 1, 1}.data());
  for (Index v = 0; v < start.n_vertices(); ++v) {
    double* p = start.point(v);
    const double inf = std::max({std::fabs(p[0]), std::fabs(p[1]), std::fabs(p[2])});
    const double l = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    if (l > 0)
      for (int d = 0; d < 3; ++d) p[d] *= inf / l;
    start.vertex_tags[v] = 0;
  }
  for (int& r : start.triangle_ref) r = 1;
  ASSERT_TRUE(check_mesh(start).ok());
  const MetricFn f = [](const Vec3&) { return Sym3::identity(1 / (0.5 * 0.5)); };
  for (double hausd : {3e-3, 1e-3}) {
    AdaptToMetricOptions o = checked();
    o.hausd = hausd;
    o.hgrad = 1.3;  // the surface's sizes spread inwards, as by default
    AdaptToMetricResult r = adapt_to_metric<3>(start, sample(start, f), "analytic", o);
    EXPECT_TRUE(check_mesh(r.mesh).ok());
    double worst = 0;
    for (Index i = 0; i < r.mesh.n_triangles(); ++i) {
      const double *a = r.mesh.point(r.mesh.triangles[3 * i]), *b = r.mesh.point(r.mesh.triangles[3 * i + 1]),
                   *c = r.mesh.point(r.mesh.triangles[3 * i + 2]);
      for (int u = 0; u <= 5; ++u)
        for (int w = 0; u + w <= 5; ++w) {
          double p[3];
          for (int d = 0; d < 3; ++d) p[d] = (u * a[d] + w * b[d] + (5 - u - w) * c[d]) / 5;
          worst = std::max(worst, std::fabs(std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]) - 1));
        }
    }
    EXPECT_LT(worst, hausd) << "hausd " << hausd;
    EXPECT_GT(worst, 0.2 * hausd) << "hausd " << hausd;  // and not refined far beyond it
    // the reported deviation: the faces against their PN patches, the same order as the truth
    EXPECT_LT(r.boundary_deviation, hausd);
    EXPECT_GT(r.boundary_deviation, 0.5 * worst);
  }
}

TEST(Adapt3D, CurvedTopFaceStaysOnItsSurfaceWithinHausd) {
  // the top of the cube bent into z = 1 + 0.3 x (1 − x), a cylinder-like surface
  Mesh start = cube_grid(4, 4, 4);
  auto top = [](double x) { return 1.0 + 0.3 * x * (1 - x); };
  for (Index v = 0; v < start.n_vertices(); ++v) {
    double* p = start.point(v);
    p[2] *= top(p[0]);
  }
  const MetricFn f = [](const Vec3&) { return Sym3::identity(1 / (0.08 * 0.08)); };
  AdaptToMetricOptions o = checked();
  o.hausd = 0.005;
  AdaptToMetricResult r = adapt_to_metric<3>(start, sample(start, f), "analytic", o);
  EXPECT_TRUE(check_mesh(r.mesh).ok());
  double worst = 0;
  int on_top = 0;
  for (Index i = 0; i < r.mesh.n_triangles(); ++i) {
    if (r.mesh.triangle_ref[i] != 6) continue;
    for (int k = 0; k < 3; ++k) {
      const double* p = r.mesh.point(r.mesh.triangles[3 * i + k]);
      worst = std::max(worst, std::fabs(p[2] - top(p[0])));
      ++on_top;
    }
  }
  EXPECT_GT(on_top, 100);
  EXPECT_LT(worst, o.hausd);
  // the volume under the curved top, 1 + 0.3/6, to the accuracy of the faceting
  EXPECT_NEAR(volume(r.mesh), 1.05, 2e-3);
  // the flat sides are still exactly flat
  for (Index i = 0; i < r.mesh.n_triangles(); ++i) {
    const int ref = r.mesh.triangle_ref[i];
    if (ref == 6) continue;
    const int axis = (ref - 1) / 2;
    for (int k = 0; k < 3; ++k) EXPECT_EQ(r.mesh.point(r.mesh.triangles[3 * i + k])[axis], (ref - 1) % 2);
  }
}

TEST(Adapt3D, RefusesBadInput) {
  const Mesh start = cube_grid(2, 2, 2);
  std::vector<double> metric = sample(start, [](const Vec3&) { return Sym3::identity(); });
  metric[6 * 3 + 2] = -1;  // not positive definite
  EXPECT_THROW(adapt_to_metric<3>(start, metric, "bad.sol", checked()), InputError);
  metric.pop_back();
  EXPECT_THROW(adapt_to_metric<3>(start, metric, "short.sol", checked()), InputError);
  Mesh planar = square_grid(2, 2);
  EXPECT_THROW(adapt_to_metric<3>(planar, {}, "x", checked()), InputError);
}

TEST(Adapt3D, TheGradationSpaceOptionReachesTheVolumeEngine) {
  // a thin layer (sizes 0.5, 0.5, 0.02) in a coarse field (sizes 2), graded at 1.3. Carried one
  // grid edge (0.25) away, metric-space gradation scales every size alike (x 4.3: 2.1, 2.1,
  // 0.09), which leaves the neighbours' x and y sizes alone; mixed-space grows each size by
  // 0.25 ln 1.3 (0.57, 0.57, 0.09) and refines them in x and y too: more tetrahedra. (Before
  // the shared metric preparation, --hgrad-space was silently ignored in 3D.)
  const Mesh start = cube_grid(4, 4, 4);
  const MetricFn f = [](const Vec3& p) {
    return std::fabs(p[2] - 0.5) < 0.1 ? diag(0.5, 0.5, 0.02) : diag(2, 2, 2);
  };
  AdaptToMetricOptions o = checked();
  o.check_each_phase = false;
  o.hgrad = 1.3;
  o.hgrad_space = GradationSpace::kMetric;
  const AdaptToMetricResult metric_space = adapt_to_metric<3>(start, sample(start, f), "analytic", o);
  o.hgrad_space = GradationSpace::kMixed;
  const AdaptToMetricResult mixed_space = adapt_to_metric<3>(start, sample(start, f), "analytic", o);
  EXPECT_TRUE(check_mesh(metric_space.mesh).ok());
  EXPECT_TRUE(check_mesh(mixed_space.mesh).ok());
  EXPECT_GT(mixed_space.mesh.n_tetrahedra(), metric_space.mesh.n_tetrahedra());
}

}  // namespace
}  // namespace aniso
