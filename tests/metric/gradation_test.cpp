#include "metric/gradation.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <queue>
#include <random>

#include "core/error.hpp"
#include "mesh/edges.hpp"
#include "mesh/generate.hpp"
#include "metric/ellipse.hpp"
#include "metric/spd.hpp"
#include "metric_test_util.hpp"

namespace aniso {
namespace {

// ---- unique_edges (src/mesh/edges.hpp), used by gradation ----

TEST(UniqueEdges, SquareGridCount) {
  const Mesh m = square_grid(4, 3);
  const std::vector<Index> e = unique_edges(m);
  // horizontal + vertical + one diagonal per square
  EXPECT_EQ(e.size() / 2, static_cast<std::size_t>(4 * 4 + 3 * 5 + 4 * 3));
  for (std::size_t k = 0; k < e.size(); k += 2) {
    EXPECT_LT(e[k], e[k + 1]);
    if (k > 0) {
      EXPECT_TRUE(std::make_pair(e[k - 2], e[k - 1]) < std::make_pair(e[k], e[k + 1]));
    }
  }
}

TEST(UniqueEdges, CubeGridSatisfiesEuler) {
  // V − E + F − T = 1 for a ball; F = (4T + boundary triangles) / 2.
  const Mesh m = cube_grid(2, 3, 2);
  const long v = m.n_vertices(), t = m.n_tetrahedra(), f = (4 * t + m.n_triangles()) / 2;
  const long e = static_cast<long>(unique_edges(m).size() / 2);
  EXPECT_EQ(v - e + f - t, 1);
}

TEST(UniqueEdges, SkipsDeadCellsAndFallsBackToEdges) {
  Mesh m = square_grid(1, 1);
  m.triangles[3] = kNone;  // second triangle (0, 3, 1) dead, first is (0, 2, 3)
  EXPECT_EQ(unique_edges(m), (std::vector<Index>{0, 2, 0, 3, 2, 3}));
  Mesh lines;
  const double p[2] = {0, 0};
  for (int i = 0; i < 3; ++i) lines.add_vertex(p);
  lines.add_edge(2, 1);
  lines.add_edge(1, 2);
  lines.add_edge(0, 1);
  EXPECT_EQ(unique_edges(lines), (std::vector<Index>{0, 1, 1, 2}));
}

// ---- gradation ----

template <int D>
std::vector<double> isotropic_field(const std::vector<double>& h) {
  std::vector<double> f;
  for (double x : h) {
    const Sym<D> m = isotropic_metric<D>(x);
    f.insert(f.end(), m.m.begin(), m.m.end());
  }
  return f;
}

/// Multi-source Dijkstra: h(q) = min(h0(q), min_p h(p) + |pq| ln β) — the exact result of
/// metric-space gradation on isotropic metrics (growth h_p (1 + ℓ ln β) = h_p + |pq| ln β).
std::vector<double> graded_sizes(const Mesh& mesh, const std::vector<Index>& edges, std::vector<double> h,
                                 double beta) {
  const Index n = mesh.n_vertices();
  std::vector<std::vector<Index>> nb(n);
  for (std::size_t k = 0; k < edges.size(); k += 2) {
    nb[edges[k]].push_back(edges[k + 1]);
    nb[edges[k + 1]].push_back(edges[k]);
  }
  using Item = std::pair<double, Index>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> pq;
  for (Index v = 0; v < n; ++v) pq.push({h[v], v});
  while (!pq.empty()) {
    const auto [d, p] = pq.top();
    pq.pop();
    if (d > h[p]) continue;
    for (Index q : nb[p]) {
      double len2 = 0;
      for (int i = 0; i < mesh.dim; ++i) len2 += std::pow(mesh.point(q)[i] - mesh.point(p)[i], 2);
      const double cand = h[p] + std::sqrt(len2) * std::log(beta);
      if (cand < h[q]) {
        h[q] = cand;
        pq.push({cand, q});
      }
    }
  }
  return h;
}

TEST(Gradation, ConstantAndSmoothFieldsAreUnchangedToTheBit) {
  const Mesh m = square_grid(20, 20);
  const std::vector<Index> edges = unique_edges(m);
  std::vector<double> f = isotropic_field<2>(std::vector<double>(m.n_vertices(), 0.05));
  const std::vector<double> before = f;
  gradate_metric_field(2, m.xyz, edges, f);
  EXPECT_EQ(f, before);
  // Sizes growing linearly with slope 0.1 < ln 1.3 already satisfy the bound.
  std::vector<double> h(m.n_vertices());
  for (Index v = 0; v < m.n_vertices(); ++v) h[v] = 0.02 + 0.1 * m.point(v)[0];
  std::vector<double> g = isotropic_field<2>(h);
  const std::vector<double> g0 = g;
  const GradationStats s = gradate_metric_field(2, m.xyz, edges, g);
  EXPECT_EQ(g, g0);
  EXPECT_EQ(s.changes, 0);
  EXPECT_TRUE(s.converged);
  // Anisotropic constant field too.
  std::vector<double> a;
  const Sym2 ma = metric_from_ellipse(0.3, 0.001, 0.5);
  for (Index v = 0; v < m.n_vertices(); ++v) a.insert(a.end(), ma.m.begin(), ma.m.end());
  const std::vector<double> a0 = a;
  gradate_metric_field(2, m.xyz, edges, a);
  EXPECT_EQ(a, a0);
}

TEST(Gradation, IsotropicJumpMatchesShortestPaths2D) {
  const Mesh m = square_grid(40, 40);
  const std::vector<Index> edges = unique_edges(m);
  std::vector<double> h(m.n_vertices());
  for (Index v = 0; v < m.n_vertices(); ++v) h[v] = m.point(v)[0] < 0.5 ? 0.005 : 0.5;
  std::vector<double> f = isotropic_field<2>(h);
  GradationOptions o;
  o.tolerance = 0;  // propagate every change: the fixed point is the exact shortest path
  const GradationStats s = gradate_metric_field(2, m.xyz, edges, f, o);
  EXPECT_TRUE(s.converged);
  EXPECT_GT(s.changes, 0);
  const std::vector<double> expect = graded_sizes(m, edges, h, 1.3);
  for (Index v = 0; v < m.n_vertices(); ++v) {
    const Sym2 mv = Sym2::load(&f[3 * v]);
    EXPECT_NEAR(eigenvalue_to_size(mv.m[0]), expect[v], 1e-12 * expect[v]);
    EXPECT_EQ(mv.m[1], 0.0);
    EXPECT_EQ(mv.m[0], mv.m[2]);
    if (h[v] == 0.005) {
      EXPECT_EQ(mv.m[0], size_to_eigenvalue(0.005));  // the fine side is kept
    }
  }
  // Adjacent sizes: h_q / h_p ≤ 1 + ℓ ln β ≤ β^ℓ with ℓ = |pq| / h_p, both ways; the jump was
  // a factor 100 across one edge.
  int steep_before = 0;
  for (std::size_t k = 0; k < edges.size(); k += 2)
    for (int side = 0; side < 2; ++side) {
      const Index p = edges[k + side], q = edges[k + 1 - side];
      const double len = std::hypot(m.point(q)[0] - m.point(p)[0], m.point(q)[1] - m.point(p)[1]);
      const double hp = eigenvalue_to_size(f[3 * p]), hq = eigenvalue_to_size(f[3 * q]);
      EXPECT_LE(hq / hp, (1 + len / hp * std::log(1.3)) * (1 + 1e-12));
      EXPECT_LE(hq / hp, std::pow(1.3, len / hp) * (1 + 1e-12));
      steep_before += h[q] / h[p] > std::pow(1.3, len / h[p]);
    }
  EXPECT_GT(steep_before, 40);
}

TEST(Gradation, IsotropicPointSourceMatchesShortestPaths3D) {
  const Mesh m = cube_grid(8, 8, 8);
  const std::vector<Index> edges = unique_edges(m);
  std::vector<double> h(m.n_vertices(), 1.0);
  h[0] = 0.001;
  h[m.n_vertices() - 1] = 0.01;
  std::vector<double> f = isotropic_field<3>(h);
  GradationOptions o;
  o.beta = 1.5;
  o.tolerance = 0;
  EXPECT_TRUE(gradate_metric_field(3, m.xyz, edges, f, o).converged);
  const std::vector<double> expect = graded_sizes(m, edges, h, 1.5);
  for (Index v = 0; v < m.n_vertices(); ++v)
    EXPECT_NEAR(eigenvalue_to_size(f[6 * v]), expect[v], 1e-12 * expect[v]);
}

/// The metric of p carried to q by the gradation rule of `space` (see gradation.hpp).
template <int D>
Sym<D> carried_metric(const Sym<D>& mp, const Vec<D>& e, double beta, GradationSpace space) {
  if (space == GradationSpace::kMetric) {
    const double grow = 1 + std::sqrt(quad_form(mp, e)) * std::log(beta);
    return (1 / (grow * grow)) * mp;
  }
  SymEigen<D> ev = sym_eigen(mp);
  for (int i = 0; i < D; ++i) {
    const double grow = 1 + std::sqrt(ev.values[i]) * std::sqrt(dot(e, e)) * std::log(beta);
    ev.values[i] /= grow * grow;
  }
  return sym_from_eigen(ev);
}

/// Checks the graded field: M_q ≥ M_p carried to q (1 − slack) across every edge in sampled
/// directions, and M_new ≥ M_old (sizes only shrink).
template <int D>
void expect_graded(const Mesh& m, const std::vector<Index>& edges, const std::vector<double>& before,
                   const std::vector<double>& after, double beta, double slack,
                   GradationSpace space = GradationSpace::kMixed) {
  constexpr int N = Sym<D>::N;
  std::mt19937 rng(5);
  std::normal_distribution<double> g(0, 1);
  auto directions = [&](const Sym<D>& big, const Sym<D>& small, double tol) {
    for (int s = 0; s < 8; ++s) {
      Vec<D> u;
      for (int i = 0; i < D; ++i) u[i] = g(rng);
      EXPECT_GE(quad_form(big, u), quad_form(small, u) * (1 - tol));
    }
    // and along the principal axes of `small`, where thin layers live
    const SymEigen<D> e = sym_eigen(small);
    for (int k = 0; k < D; ++k) EXPECT_GE(quad_form(big, e.vectors[k]), e.values[k] * (1 - tol));
  };
  for (Index v = 0; v < m.n_vertices(); ++v)
    directions(Sym<D>::load(&after[N * v]), Sym<D>::load(&before[N * v]), 1e-10);
  for (std::size_t k = 0; k < edges.size(); k += 2)
    for (int side = 0; side < 2; ++side) {
      const Index p = edges[k + side], q = edges[k + 1 - side];
      const Sym<D> mp = Sym<D>::load(&after[N * p]);
      const Vec<D> e = Vec<D>::load(m.point(q)) - Vec<D>::load(m.point(p));
      directions(Sym<D>::load(&after[N * q]), carried_metric(mp, e, beta, space), slack);
    }
}

TEST(Gradation, AnisotropicLayerIsSmoothed2D) {
  // A thin layer along x = 0.5 (sizes 0.5 along it, 1e-3 across) in an isotropic 0.5 field.
  const Mesh m = square_grid(30, 30);
  const std::vector<Index> edges = unique_edges(m);
  std::vector<double> f;
  for (Index v = 0; v < m.n_vertices(); ++v) {
    const bool layer = std::fabs(m.point(v)[0] - 0.5) < 0.02;
    const Sym2 mv = layer ? metric_from_ellipse(0.5, 1e-3, std::acos(-1.0) / 2) : isotropic_metric<2>(0.5);
    f.insert(f.end(), mv.m.begin(), mv.m.end());
  }
  const std::vector<double> before = f;
  GradationOptions o;
  o.tolerance = 1e-6;
  const GradationStats s = gradate_metric_field(2, m.xyz, edges, f, o);
  EXPECT_TRUE(s.converged);
  EXPECT_GT(s.changes, 0);
  expect_graded<2>(m, edges, before, f, 1.3, 1e-5);
  // The size across the layer one cell away grew by 1 + ℓ ln β at most (ℓ = 1/30 / 1e-3).
  for (Index v = 0; v < m.n_vertices(); ++v)
    if (std::fabs(std::fabs(m.point(v)[0] - 0.5) - 1.0 / 30) < 1e-9) {
      const Ellipse e = ellipse_from_metric(Sym2::load(&f[3 * v]));
      EXPECT_LE(e.r2, 1e-3 * (1 + (1.0 / 30 / 1e-3) * std::log(1.3)) * (1 + 1e-9));
      EXPECT_LT(e.r2, 0.1);
    }
}

TEST(Gradation, RandomAnisotropicField3D) {
  const Mesh m = cube_grid(5, 5, 5);
  const std::vector<Index> edges = unique_edges(m);
  std::mt19937 rng(101);
  std::vector<double> f;
  for (Index v = 0; v < m.n_vertices(); ++v) {
    const Sym3 mv = testing::random_spd<3>(rng, 1.0, 1e6);  // sizes 1e-3 .. 1
    f.insert(f.end(), mv.m.begin(), mv.m.end());
  }
  const std::vector<double> before = f;
  GradationOptions o;
  o.beta = 2.0;
  o.tolerance = 1e-6;
  const GradationStats s = gradate_metric_field(3, m.xyz, edges, f, o);
  EXPECT_TRUE(s.converged);
  for (std::size_t k = 0; k < f.size(); k += 6) EXPECT_TRUE(is_spd(Sym3::load(&f[k])));
  expect_graded<3>(m, edges, before, f, 2.0, 1e-5);
}

TEST(Gradation, DefaultToleranceConvergesWithinItsSlack) {
  const Mesh m = square_grid(25, 25);
  const std::vector<Index> edges = unique_edges(m);
  std::mt19937 rng(102);
  std::vector<double> f;
  for (Index v = 0; v < m.n_vertices(); ++v) {
    const Sym2 mv = testing::random_spd<2>(rng, 1.0, 1e6);
    f.insert(f.end(), mv.m.begin(), mv.m.end());
  }
  const std::vector<double> before = f;
  const GradationStats s = gradate_metric_field(2, m.xyz, edges, f);
  EXPECT_TRUE(s.converged);
  EXPECT_LT(s.visits, 20L * m.n_vertices());
  expect_graded<2>(m, edges, before, f, 1.3, 1e-2);
}

TEST(Gradation, RandomAnisotropicField3DMetricSpace) {
  const Mesh m = cube_grid(5, 5, 5);
  const std::vector<Index> edges = unique_edges(m);
  std::mt19937 rng(101);
  std::vector<double> f;
  for (Index v = 0; v < m.n_vertices(); ++v) {
    const Sym3 mv = testing::random_spd<3>(rng, 1.0, 1e6);
    f.insert(f.end(), mv.m.begin(), mv.m.end());
  }
  const std::vector<double> before = f;
  GradationOptions o;
  o.beta = 2.0;
  o.tolerance = 1e-6;
  o.space = GradationSpace::kMetric;
  EXPECT_TRUE(gradate_metric_field(3, m.xyz, edges, f, o).converged);
  expect_graded<3>(m, edges, before, f, 2.0, 1e-5, GradationSpace::kMetric);
}

// Regression: a stretched field whose axes turn (polar-1 in the plane: 0.001 radially, 0.1
// around) lost its long sizes to the metric-space rule; the mixed rule keeps them.
TEST(Gradation, TurningStretchedFieldKeepsItsLongSizesInMixedSpace) {
  const Mesh m = square_grid(20, 20);
  const std::vector<Index> edges = unique_edges(m);
  std::vector<double> f;
  for (Index v = 0; v < m.n_vertices(); ++v) {
    const double x = m.point(v)[0], y = m.point(v)[1];
    const double r = std::hypot(x, y);
    const Sym2 g = metric_from_ellipse(0.001 + 0.198 * std::fabs(r - 0.5), 0.1, r > 0 ? std::atan2(y, x) : 0.0);
    f.insert(f.end(), g.m.begin(), g.m.end());
  }
  // the long (tangential) size of the vertices in the layer, where the field is most stretched
  auto mean_long_size = [&](const std::vector<double>& g) {
    double sum = 0;
    int n = 0;
    for (Index v = 0; v < m.n_vertices(); ++v) {
      if (std::fabs(std::hypot(m.point(v)[0], m.point(v)[1]) - 0.5) > 0.03) continue;
      sum += eigenvalue_to_size(sym_eigen(Sym2::load(&g[3 * v])).values[0]);
      ++n;
    }
    return sum / n;
  };
  std::vector<double> mixed = f, metric = f;
  GradationOptions o;
  gradate_metric_field(2, m.xyz, edges, mixed, o);
  o.space = GradationSpace::kMetric;
  gradate_metric_field(2, m.xyz, edges, metric, o);
  const double before = mean_long_size(f);
  EXPECT_GT(mean_long_size(mixed), 0.8 * before);
  EXPECT_LT(mean_long_size(metric), 0.6 * before);  // what the metric-space rule does here (0.52)
}

TEST(Gradation, OffAndInvalidBeta) {
  const Mesh m = square_grid(4, 4);
  const std::vector<Index> edges = unique_edges(m);
  std::vector<double> h(m.n_vertices(), 1.0);
  h[3] = 1e-3;
  std::vector<double> f = isotropic_field<2>(h);
  const std::vector<double> f0 = f;
  for (double off : {-1.0, 0.0}) {
    GradationOptions o;
    o.beta = off;
    const GradationStats s = gradate_metric_field(2, m.xyz, edges, f, o);
    EXPECT_EQ(s.visits, 0);
    EXPECT_EQ(f, f0);
  }
  GradationOptions bad;
  bad.beta = 0.5;
  EXPECT_THROW(gradate_metric_field(2, m.xyz, edges, f, bad), InputError);
}

TEST(Gradation, BudgetIsReported) {
  const Mesh m = square_grid(30, 30);
  const std::vector<Index> edges = unique_edges(m);
  // The source is the last vertex: the first pass over all vertices reaches it last, so its
  // neighbours need a second visit, beyond a budget of one sweep. (From vertex 0 one pass in
  // queue order would already be exact on this grid.)
  std::vector<double> h(m.n_vertices(), 1.0);
  h.back() = 1e-4;
  std::vector<double> f = isotropic_field<2>(h);
  GradationOptions o;
  o.max_sweeps = 1;
  o.tolerance = 0;
  const GradationStats s = gradate_metric_field(2, m.xyz, edges, f, o);
  EXPECT_FALSE(s.converged);
  EXPECT_EQ(s.visits, m.n_vertices());
}

}  // namespace
}  // namespace aniso
