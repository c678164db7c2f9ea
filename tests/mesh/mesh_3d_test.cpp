// The 3D mesh structures: Hilbert order, tetrahedral adjacency, point location.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>

#include "mesh/adjacency.hpp"
#include "fixtures.hpp"
#include "mesh/generate.hpp"
#include "mesh/hilbert_3d.hpp"
#include "mesh/locate_3d.hpp"

namespace aniso {
namespace {

using testing::jiggled_cube;

TEST(Hilbert, ConsecutiveCellsAreFaceNeighbours) {
  const int bits = 3, n = 1 << bits;
  std::vector<std::array<int, 3>> cell(static_cast<size_t>(n) * n * n, {-1, -1, -1});
  for (int x = 0; x < n; ++x)
    for (int y = 0; y < n; ++y)
      for (int z = 0; z < n; ++z) {
        const std::uint64_t h = hilbert_index_3d(x, y, z, bits);
        ASSERT_LT(h, cell.size());
        EXPECT_EQ(cell[h][0], -1) << "two cells on one curve position";
        cell[h] = {x, y, z};
      }
  for (size_t h = 1; h < cell.size(); ++h) {
    const int d = std::abs(cell[h][0] - cell[h - 1][0]) + std::abs(cell[h][1] - cell[h - 1][1]) +
                  std::abs(cell[h][2] - cell[h - 1][2]);
    EXPECT_EQ(d, 1) << "curve position " << h;
  }
}

TEST(Hilbert, OrderIsAPermutation) {
  const Mesh m = jiggled_cube(5, 3);
  const std::vector<Index> order = hilbert_order_3d(m.xyz.data(), m.n_vertices());
  std::vector<int> seen(m.n_vertices(), 0);
  for (Index v : order) ++seen[v];
  for (int s : seen) EXPECT_EQ(s, 1);
}

/// The adjacency by brute force: every pair of live cells sharing a facet's vertex set.
static CellAdjacency brute_force_adjacency(const std::vector<Index>& cells, int k) {
  CellAdjacency adj;
  adj.neighbor.assign(cells.size(), kNone);
  std::map<std::vector<Index>, std::vector<Index>> slots;  // sorted facet -> k*cell + i
  for (size_t c = 0; c < cells.size() / k; ++c) {
    if (cells[k * c] < 0) continue;
    for (int i = 0; i < k; ++i) {
      std::vector<Index> f(k - 1);
      sorted_facet(&cells[k * c], k, i, f.data());
      slots[f].push_back(static_cast<Index>(k * c + i));
    }
  }
  for (const auto& [facet, s] : slots)
    if (s.size() == 2) adj.neighbor[s[0]] = s[1], adj.neighbor[s[1]] = s[0];
    else if (s.size() > 2) ++adj.nonmanifold_facets;
  return adj;
}

TEST(Adjacency, MatchesBruteForceOnTetrahedraAndTriangles) {
  Mesh m = cube_grid(3, 4, 5);
  m.tetrahedra[4 * 17] = kNone;  // a dead tetrahedron is skipped
  const CellAdjacency a = build_adjacency(m.tetrahedra, 4, m.n_vertices());
  EXPECT_EQ(a.neighbor, brute_force_adjacency(m.tetrahedra, 4).neighbor);
  EXPECT_EQ(a.nonmanifold_facets, 0);
  for (Index v = 0; v < m.n_vertices(); ++v) {
    const Index t = a.vertex_cell[v];
    ASSERT_NE(t, kNone);
    const Index* p = &m.tetrahedra[4 * static_cast<size_t>(t)];
    EXPECT_TRUE(p[0] == v || p[1] == v || p[2] == v || p[3] == v);
  }
  // the boundary triangles of the grid, and a fan of three triangles on one edge (non-manifold)
  std::vector<Index> tri = m.triangles;
  tri.insert(tri.end(), {0, 1, 7, 0, 1, 8, 1, 0, 9});
  const CellAdjacency b = build_adjacency(tri, 3, m.n_vertices());
  const CellAdjacency r = brute_force_adjacency(tri, 3);
  EXPECT_EQ(b.neighbor, r.neighbor);
  EXPECT_EQ(b.nonmanifold_facets, r.nonmanifold_facets);
  EXPECT_GE(b.nonmanifold_facets, 1);
}

TEST(TetAdjacency, CountsAFaceSharedByThreeTetrahedra) {
  Mesh m;
  m.dim = 3;
  const double p[5][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (auto& q : p) m.add_vertex(q);
  m.add_tetrahedron(0, 1, 2, 3);
  m.add_tetrahedron(0, 2, 1, 4);
  m.add_tetrahedron(0, 1, 2, 3);  // the same face once more
  const CellAdjacency a = build_adjacency(m.tetrahedra, 4, m.n_vertices());
  EXPECT_GE(a.nonmanifold_facets, 1);
}

TEST(TetLocator, FindsPointsAndTheirWeightsFromAnyHint) {
  const Mesh m = jiggled_cube(6, 11);
  const TetLocator loc(m.xyz, m.tetrahedra);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 500; ++i) {
    const double p[3] = {u(rng), u(rng), u(rng)};
    const TetLocation l = loc.locate(p, static_cast<Index>(rng() % m.n_tetrahedra()));
    ASSERT_NE(l.tet, kNone);
    EXPECT_TRUE(l.inside);
    double q[3] = {0, 0, 0}, sum = 0;
    for (int k = 0; k < 4; ++k) {
      EXPECT_GE(l.bary[k], 0.0);
      sum += l.bary[k];
      for (int d = 0; d < 3; ++d) q[d] += l.bary[k] * m.point(m.tetrahedra[4 * l.tet + k])[d];
    }
    EXPECT_NEAR(sum, 1.0, 1e-12);
    for (int d = 0; d < 3; ++d) EXPECT_NEAR(q[d], p[d], 1e-12);
  }
  // just outside: the nearest tetrahedron, clamped weights
  const double out[3] = {0.5, 0.5, 1.0 + 1e-9};
  const TetLocation l = loc.locate(out, 0);
  ASSERT_NE(l.tet, kNone);
  EXPECT_FALSE(l.inside);
  for (double w : l.bary) EXPECT_GE(w, 0.0);
}

}  // namespace
}  // namespace aniso
