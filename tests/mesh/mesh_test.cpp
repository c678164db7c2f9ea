#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>

#include "fixtures.hpp"
#include "mesh/adjacency.hpp"
#include "mesh/check.hpp"
#include "mesh/generate.hpp"
#include "mesh/locate.hpp"
#include "mesh/measure.hpp"

namespace aniso {
namespace {

TEST(SquareGrid, CountsAndRefs) {
  const Mesh m = square_grid(20, 20);
  EXPECT_EQ(m.n_vertices(), 21 * 21);
  EXPECT_EQ(m.n_triangles(), 800);
  EXPECT_EQ(m.n_edges(), 80);
  int per_ref[5] = {0, 0, 0, 0, 0};
  for (int r : m.edge_ref) ++per_ref[r];
  for (int r = 1; r <= 4; ++r) EXPECT_EQ(per_ref[r], 20);
  int corners = 0;
  for (auto t : m.vertex_tags) corners += (t & kTagCorner) ? 1 : 0;
  EXPECT_EQ(corners, 4);
  EXPECT_TRUE(check_mesh(m).ok()) << check_mesh(m).summary();
}

TEST(SquareGrid, IsTheGridOfGenPyBitForBit) {
  // ../shared/tools/gen.py: numpy.linspace coordinates i·(1/n), not i/n, and the boundary edges
  // side after side for each k; runs from the two grids differ, so the benchmark protocol run by
  // aniso generate must start from the same doubles.
  const Mesh m = square_grid(20, 20);
  EXPECT_EQ(m.point(3)[1], 3 * (1.0 / 20));  // 0.15000000000000002
  EXPECT_NE(m.point(3)[1], 3 / 20.0);
  EXPECT_EQ(m.point(21 * 20)[0], 1.0);        // the last one is the end itself
  EXPECT_EQ(m.point(21 * 20 + 20)[1], 1.0);
  const int first_edges[8][3] = {{0, 21, 1}, {420, 421, 2}, {41, 20, 3}, {1, 0, 4},
                                 {21, 42, 1}, {421, 422, 2}, {62, 41, 3}, {2, 1, 4}};
  for (int e = 0; e < 8; ++e) {
    EXPECT_EQ(m.edges[2 * e], first_edges[e][0]) << e;
    EXPECT_EQ(m.edges[2 * e + 1], first_edges[e][1]) << e;
    EXPECT_EQ(m.edge_ref[e], first_edges[e][2]) << e;
  }
  const Mesh c = cube_grid(10, 10, 10);
  EXPECT_EQ(c.point(3)[2], 3 * (1.0 / 10));
}

TEST(CubeGrid, CountsRefsAndValidity) {
  const Mesh m = cube_grid(3, 3, 3);
  EXPECT_EQ(m.n_vertices(), 64);
  EXPECT_EQ(m.n_tetrahedra(), 6 * 27);
  EXPECT_EQ(m.n_triangles(), 6 * 9 * 2);
  int per_ref[7] = {0};
  for (int r : m.triangle_ref) ++per_ref[r];
  for (int r = 1; r <= 6; ++r) EXPECT_EQ(per_ref[r], 18);
  EXPECT_TRUE(check_mesh(m).ok()) << check_mesh(m).summary();
}

TEST(Measure, TetrahedraFillTheBoxOfACubeGrid) {
  // a 3 x 2 x 1 box in 6 x 4 x 2 cubes of 6 Kuhn tetrahedra, each 1/48 of a cube of volume 1/8
  const double lo[3] = {0, 0, 0}, hi[3] = {3, 2, 1};
  const Mesh m = cube_grid(6, 4, 2, lo, hi);
  EXPECT_NEAR(tetrahedron_volume(m, 0), 0.125 / 6, 1e-15);
  EXPECT_NEAR(tetrahedra_volume(m), 6.0, 1e-13);
  // the volume is unsigned: an inverted tetrahedron counts its size
  Mesh flipped = m;
  std::swap(flipped.tetrahedra[0], flipped.tetrahedra[1]);
  EXPECT_EQ(tetrahedron_volume(flipped, 0), tetrahedron_volume(m, 0));
  EXPECT_NEAR(planar_area(square_grid(4, 2, 0.0, 0.0, 2.0, 1.0)), 2.0, 1e-15);
}

TEST(Adjacency, TwoTrianglesShareTheDiagonal) {
  const Mesh m = testing::two_triangles();
  const CellAdjacency adj = build_adjacency(m.triangles, 3, m.n_vertices());
  int shared = 0;
  for (Index s = 0; s < 6; ++s)
    if (adj.neighbor[s] != kNone) {
      ++shared;
      EXPECT_EQ(adj.neighbor[adj.neighbor[s]], s);  // mirror of the mirror
    }
  EXPECT_EQ(shared, 2);
}

TEST(CheckMesh, FindsAnInvertedTriangle) {
  Mesh m = testing::two_triangles();
  std::swap(m.triangles[1], m.triangles[2]);
  const MeshCheck c = check_mesh(m);
  EXPECT_FALSE(c.ok());
  EXPECT_NE(c.summary().find("inverted"), std::string::npos) << c.summary();
}

TEST(CheckMesh, FindsAMissingBoundaryEdge) {
  Mesh m = testing::two_triangles();
  m.edges.resize(6);
  m.edge_ref.resize(3);
  m.edge_tags.resize(3);
  const MeshCheck c = check_mesh(m);
  EXPECT_FALSE(c.ok());
  EXPECT_NE(c.summary().find("not listed"), std::string::npos) << c.summary();
}

TEST(CheckMesh, FindsAnIndexOutOfRange) {
  Mesh m = testing::two_triangles();
  m.triangles[4] = 17;
  const MeshCheck c = check_mesh(m);
  EXPECT_FALSE(c.ok());
  EXPECT_NE(c.summary().find("out of range"), std::string::npos) << c.summary();
}

TEST(CheckMesh, FindsANonManifoldEdge) {
  Mesh m = testing::two_triangles();
  const double p[2] = {2.0, 2.0};
  const Index v = m.add_vertex(p);
  // a third triangle on the diagonal (0,0)-(1,1), on the side of the upper triangle
  m.add_triangle(m.triangles[3], m.triangles[4], v);
  const MeshCheck c = check_mesh(m, {false, false, 20});
  EXPECT_FALSE(c.ok());
  EXPECT_NE(c.summary().find("non-manifold"), std::string::npos) << c.summary();
}

// A grid squeezed towards x = 0 (x = s⁴): triangles of aspect up to ~10⁵ near the left side.
Mesh graded_grid(int n) {
  Mesh m = square_grid(n, n);
  for (Index v = 0; v < m.n_vertices(); ++v) m.xyz[2 * v] = std::pow(m.xyz[2 * v], 4);
  return m;
}

std::array<double, 2> at(const Mesh& m, const Location& loc) {
  std::array<double, 2> q{0, 0};
  for (int c = 0; c < 3; ++c)
    for (int d = 0; d < 2; ++d) q[d] += loc.bary[c] * m.xyz[2 * m.triangles[3 * loc.triangle + c] + d];
  return q;
}

TEST(TriangleLocator, FindsEveryPointOfAGradedMeshFromAFarHint) {
  const Mesh m = graded_grid(60);
  const TriangleLocator loc(m.xyz, m.triangles);
  std::uint32_t r = 12345;
  auto uniform = [&] {
    r = r * 1664525u + 1013904223u;
    return (r >> 8) / 16777216.0;
  };
  for (int k = 0; k < 2000; ++k) {
    const double p[2] = {std::pow(uniform(), 4), uniform()};
    const Location l = loc.locate(p, m.n_triangles() - 1 - (k % 7));  // hints on the far right
    ASSERT_NE(l.triangle, kNone);
    EXPECT_TRUE(l.inside) << p[0] << " " << p[1];
    const auto q = at(m, l);
    EXPECT_NEAR(q[0], p[0], 1e-12);
    EXPECT_NEAR(q[1], p[1], 1e-12);
  }
}

TEST(TriangleLocator, ARoundOffOutsideTheBoundaryLandsOnIt) {
  const Mesh m = graded_grid(20);
  const TriangleLocator loc(m.xyz, m.triangles);
  const double p[2] = {-1e-17, 0.4321};  // a round-off left of x = 0
  const Location l = loc.locate(p, m.n_triangles() / 2);
  ASSERT_NE(l.triangle, kNone);
  const auto q = at(m, l);
  EXPECT_NEAR(q[0], 0.0, 1e-15);
  EXPECT_NEAR(q[1], 0.4321, 1e-12);
}

}  // namespace
}  // namespace aniso
