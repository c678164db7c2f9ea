#include "metric/natural_metric.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "core/error.hpp"
#include "mesh/check.hpp"
#include "mesh/generate.hpp"
#include "metric/length.hpp"
#include "metric/recovery.hpp"

namespace aniso {
namespace {

/// A rhombus of n x n equilateral cells of side h (2 triangles each), positively oriented.
Mesh equilateral_lattice(int n, double h) {
  Mesh m;
  m.dim = 2;
  auto id = [&](int i, int j) { return static_cast<Index>(j * (n + 1) + i); };
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const double p[2] = {h * (i + 0.5 * j), h * 0.5 * std::sqrt(3.0) * j};
      m.add_vertex(p);
    }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      m.add_triangle(id(i, j), id(i + 1, j), id(i, j + 1));
      m.add_triangle(id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
    }
  return m;
}

template <int D>
Sym<D> metric_at(const std::vector<double>& field, Index v) {
  return Sym<D>::load(&field[static_cast<std::size_t>(v) * sym_size(D)]);
}

/// Metric lengths of the edges (both endpoint metrics, geometric model of length.hpp; with equal
/// end metrics it is the plain sqrt(eᵀMe)), split by whether both ends are interior.
template <int D>
void edge_lengths(const Mesh& m, const std::vector<double>& metric, std::vector<double>& interior,
                  std::vector<double>& touching_boundary) {
  const VertexGraph g = build_vertex_graph(m);
  const std::vector<std::uint8_t> b = topological_boundary_vertices(m);
  for (Index v = 0; v < m.n_vertices(); ++v)
    for (const Index* p = g.begin(v); p != g.end(v); ++p) {
      if (*p < v) continue;
      const double l =
          metric_edge_length<D>(m.point(v), m.point(*p), metric_at<D>(metric, v), metric_at<D>(metric, *p));
      (b[v] || b[*p] ? touching_boundary : interior).push_back(l);
    }
}

TEST(NaturalMetric, EquilateralLatticeGivesUnitInteriorEdges) {
  const double h = 0.1;
  const Mesh m = equilateral_lattice(8, h);
  ASSERT_TRUE(check_mesh(m, {false}).ok());
  const std::vector<double> metric = natural_metric(m);
  const std::vector<std::uint8_t> b = topological_boundary_vertices(m);
  for (Index v = 0; v < m.n_vertices(); ++v) {
    if (b[v]) continue;
    const Sym2 mv = metric_at<2>(metric, v);
    EXPECT_NEAR(mv.m[0] * h * h, 1, 1e-12);
    EXPECT_NEAR(mv.m[1] * h * h, 0, 1e-12);
    EXPECT_NEAR(mv.m[2] * h * h, 1, 1e-12);
  }
  std::vector<double> in, bd;
  edge_lengths<2>(m, metric, in, bd);
  ASSERT_GT(in.size(), 100u);
  for (double l : in) EXPECT_NEAR(l, 1, 1e-12);
  std::printf("[ lengths  ] equilateral lattice, edges at the boundary: %.3f .. %.3f\n",
              *std::min_element(bd.begin(), bd.end()), *std::max_element(bd.begin(), bd.end()));
}

TEST(NaturalMetric, RightTriangleGridAndItsStretchedImageGiveUnitInteriorEdges) {
  // The metric is affine-covariant: a grid stretched 100:1 is the same lattice for its metric.
  for (double hy : {1.0, 0.01}) {
    const int n = 10;
    const Mesh m = square_grid(n, n, 0, 0, 1, hy);
    const std::vector<double> metric = natural_metric(m);
    const std::vector<std::uint8_t> b = topological_boundary_vertices(m);
    const double h = 1.0 / n, k = hy / n;
    for (Index v = 0; v < m.n_vertices(); ++v) {
      if (b[v]) continue;
      // Σ X⊗X = [4h² 2hk; 2hk 4k²] over ±(h,0), ±(0,k), ±(h,k); M = 3 Σ⁻¹ = [1/h² −1/2hk; · 1/k²]
      const Sym2 mv = metric_at<2>(metric, v);
      EXPECT_NEAR(mv.m[0] * h * h, 1, 1e-12);
      EXPECT_NEAR(mv.m[1] * h * k, -0.5, 1e-12);
      EXPECT_NEAR(mv.m[2] * k * k, 1, 1e-12);
    }
    std::vector<double> in, bd;
    edge_lengths<2>(m, metric, in, bd);
    ASSERT_EQ(in.size(), 3u * 8 * 8 + 2 * 8);  // 3 per interior square of the 8x8 core, plus its rims
    for (double l : in) EXPECT_NEAR(l, 1, 1e-12);
    const double lo = *std::min_element(bd.begin(), bd.end()), hi = *std::max_element(bd.begin(), bd.end());
    std::printf("[ lengths  ] right-triangle grid %gx%g, edges at the boundary: %.3f .. %.3f\n", 1.0, hy, lo,
                hi);
    EXPECT_GT(lo, 0.7);
    EXPECT_LT(hi, 1.3);
  }
}

TEST(NaturalMetric, KuhnCubeLatticeHasItsKnownLengths) {
  // 14 neighbours ±(all nonzero 0/1 vectors): M = (7/6h²)(I − J/4), so axis edges and the body
  // diagonal have squared length 7/8, face diagonals 7/6: the formula is exact only for edge
  // sets isotropic in their metric.
  const int n = 4;
  const Mesh m = cube_grid(n, n, n);
  const std::vector<double> metric = natural_metric(m);
  const std::vector<std::uint8_t> b = topological_boundary_vertices(m);
  const double h = 1.0 / n;
  const VertexGraph g = build_vertex_graph(m);
  int checked = 0;
  for (Index v = 0; v < m.n_vertices(); ++v) {
    if (b[v]) continue;
    const Sym3 mv = metric_at<3>(metric, v);
    for (const Index* p = g.begin(v); p != g.end(v); ++p) {
      const Vec3 e = Vec3::load(m.point(*p)) - Vec3::load(m.point(v));
      int ones = 0;
      for (int a = 0; a < 3; ++a) ones += std::fabs(e[a]) > 0.5 * h ? 1 : 0;
      EXPECT_NEAR(quad_form(mv, e), ones == 2 ? 7.0 / 6.0 : 7.0 / 8.0, 1e-12);
      ++checked;
    }
  }
  EXPECT_EQ(checked, 27 * 14);
}

TEST(NaturalMetric, MeanSquaredLengthIsOneAtEveryVertexOfAPerturbedMesh) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-0.02, 0.02);
  for (int dim : {2, 3}) {
    Mesh m = dim == 2 ? square_grid(8, 8) : cube_grid(4, 4, 4);
    for (double& x : m.xyz)
      if (x != 0.0 && x != 1.0) x += u(rng);
    ASSERT_TRUE(check_mesh(m).ok());
    const std::vector<double> metric = natural_metric(m);
    const VertexGraph g = build_vertex_graph(m);
    for (Index v = 0; v < m.n_vertices(); ++v) {
      double sum = 0;
      for (const Index* p = g.begin(v); p != g.end(v); ++p) {
        if (dim == 2)
          sum += quad_form(metric_at<2>(metric, v), Vec2::load(m.point(*p)) - Vec2::load(m.point(v)));
        else
          sum += quad_form(metric_at<3>(metric, v), Vec3::load(m.point(*p)) - Vec3::load(m.point(v)));
      }
      EXPECT_NEAR(sum / g.degree(v), 1.0, 1e-12) << "dim " << dim << " vertex " << v;
    }
  }
}

/// Metric length of the vector (0, w) at every vertex with x in [x_lo, x_hi].
std::vector<double> across_lengths_2d(const Mesh& m, const std::vector<double>& metric, double w, double x_lo,
                                      double x_hi) {
  std::vector<double> out;
  for (Index v = 0; v < m.n_vertices(); ++v)
    if (m.point(v)[0] >= x_lo && m.point(v)[0] <= x_hi)
      out.push_back(std::sqrt(quad_form(metric_at<2>(metric, v), Vec2{{0, w}})));
  return out;
}

TEST(NaturalMetricLayers, StripsOneAndTwoElementsThickGetNLayers) {
  NaturalMetricOptions o;
  o.layers = 4;
  for (int across : {1, 2}) {
    const double w = 0.1 * across;
    const Mesh m = square_grid(100, across, 0, 0, 10, w);  // square cells of side 0.1
    const std::vector<double> plain = natural_metric(m), thin = natural_metric(m, o);
    // Away from the two ends, the thickness direction is exact and the length across is 1.25 N.
    for (double l : across_lengths_2d(m, thin, w, 0.5, 9.5)) EXPECT_NEAR(l, 5.0, 1e-9) << across;
    for (double l : across_lengths_2d(m, plain, w, 0.5, 9.5)) EXPECT_LT(l, 3.0) << across;
    // The update is along t = (0, ±1): the x-x coefficient cannot change.
    for (Index v = 0; v < m.n_vertices(); ++v)
      if (m.point(v)[0] >= 0.5 && m.point(v)[0] <= 9.5) {
        EXPECT_EQ(thin[3 * v], plain[3 * v]);
      }
  }
}

TEST(NaturalMetricLayers, ThickPartsAndPartsWithEnoughLayersAreLeftAlone) {
  NaturalMetricOptions o;
  o.layers = 4;
  EXPECT_EQ(natural_metric(square_grid(10, 10), o), natural_metric(square_grid(10, 10)));
  // Five elements across already: N = 4 asks for nothing more.
  const Mesh m = square_grid(40, 5, 0, 0, 4, 0.5);
  EXPECT_EQ(natural_metric(m, o), natural_metric(m));
}

TEST(NaturalMetricLayers, TheTwoSidesOfASlotAreNoThinPart) {
  // The unit square (10 x 10 cells) with a slot one cell wide cut from the top down to y = 0.2:
  // the slot walls x = 0.4 and x = 0.5 face each other with no material between them, and the
  // patches (6 rings here) reach across the slot's bottom. Only the two cells thick part under
  // the slot is thin; the arms, 4 and 5 cells thick, already have more than 1.25 N layers (N = 2).
  const Mesh full = square_grid(10, 10);
  Mesh m;
  m.dim = 2;
  m.xyz = full.xyz;
  m.vertex_ref = full.vertex_ref;
  m.vertex_tags = full.vertex_tags;
  for (Index t = 0; t < full.n_triangles(); ++t) {
    const Index* c = &full.triangles[3 * t];
    double cx = 0, cy = 0;
    for (int k = 0; k < 3; ++k) {
      cx += full.point(c[k])[0] / 3;
      cy += full.point(c[k])[1] / 3;
    }
    if (cx > 0.4 && cx < 0.5 && cy > 0.2) continue;
    m.add_triangle(c[0], c[1], c[2]);
  }
  NaturalMetricOptions o;
  o.layers = 2;
  o.thin_rings = 6;
  const std::vector<double> plain = natural_metric(m), thin = natural_metric(m, o);
  for (Index v = 0; v < m.n_vertices(); ++v) {
    const double x = m.point(v)[0], y = m.point(v)[1];
    if (y > 0.25) {
      for (int s = 0; s < 3; ++s) EXPECT_EQ(thin[3 * v + s], plain[3 * v + s]) << x << " " << y;
    } else if (std::fabs(y - 0.1) < 1e-9 && (std::fabs(x - 0.4) < 1e-9 || std::fabs(x - 0.5) < 1e-9)) {
      EXPECT_GT(quad_form(metric_at<2>(thin, v), Vec2{{0, 0.2}}),
                quad_form(metric_at<2>(plain, v), Vec2{{0, 0.2}}));
    }
  }
}

TEST(NaturalMetricLayers, ThinSlabIn3D) {
  const double lo[3] = {0, 0, 0}, hi[3] = {1, 1, 0.1};
  const Mesh m = cube_grid(10, 10, 1, lo, hi);
  NaturalMetricOptions o;
  o.layers = 3;
  const std::vector<double> thin = natural_metric(m, o);
  int checked = 0;
  for (Index v = 0; v < m.n_vertices(); ++v) {
    const double x = m.point(v)[0], y = m.point(v)[1];
    if (x < 0.15 || x > 0.85 || y < 0.15 || y > 0.85) continue;
    EXPECT_NEAR(std::sqrt(quad_form(metric_at<3>(thin, v), Vec3{{0, 0, 0.1}})), 3.75, 1e-9);
    ++checked;
  }
  EXPECT_EQ(checked, 2 * 7 * 7);
}

TEST(NaturalMetric, RefusesBadMeshes) {
  Mesh m = square_grid(2, 2);
  const double p[2] = {5, 5};
  m.add_vertex(p);  // in no cell
  EXPECT_THROW(natural_metric(m), InputError);
  Mesh surface = square_grid(2, 2);
  surface.dim = 3;
  EXPECT_THROW(natural_metric(surface), InputError);
}

}  // namespace
}  // namespace aniso
