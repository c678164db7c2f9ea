// Swaps: the 2D diagonal flip and the 3D face and edge swaps, with their refusals.
#include "core/error.hpp"
#include "core/predicates.hpp"
#include "engine_fixture.hpp"

namespace aniso {
namespace {

using testing::expect_valid;
using testing::Fixture;
using testing::hub;
using testing::measure;

Mesh quad(const double (&p)[4][2]) {
  Mesh m;
  m.dim = 2;
  for (auto& q : p) m.add_vertex(q);
  m.add_triangle(0, 1, 2);
  m.add_triangle(0, 2, 3);
  for (int i = 0; i < 4; ++i) m.add_edge(i, (i + 1) % 4, 1);
  return m;
}

TEST(SwapEdge, FlipsTheDiagonalWhenQualityGains) {
  // A thin quad whose short diagonal is the better one, triangulated along the long diagonal.
  Fixture<2> f(quad({{0, 0}, {1, -0.2}, {2, 0}, {1, 0.2}}), 0.5);
  EXPECT_EQ(f.eng.swap_edge(0, 2), OpResult::kApplied);
  EXPECT_EQ(f.mesh.find_edge(0, 2), kNone);
  EXPECT_NE(f.mesh.find_edge(1, 3), kNone);
  EXPECT_EQ(f.mesh.n_cells(), 2);
  expect_valid(f.mesh);
  EXPECT_DOUBLE_EQ(measure(f.mesh), 0.4);
  // swapping back would lower the quality: refused
  EXPECT_EQ(f.eng.swap_edge(1, 3), OpResult::kRejectedQuality);
}

TEST(SwapEdge, RefusesABoundaryEdgeAndANonConvexQuad) {
  Fixture<2> f(quad({{0, 0}, {1, 0}, {0.2, 0.2}, {0, 1}}), 1.0);  // (0.2,0.2) makes it non-convex
  EXPECT_EQ(f.eng.swap_edge(0, 2), OpResult::kRejectedInverted);
  EXPECT_EQ(f.eng.swap_edge(0, 1), OpResult::kRejectedBoundary);
}

TEST(SwapEdge, ForLengthsOnlyWhenTheNewDiagonalIsInTheBand) {
  // The long diagonal is 2 units, the short one 0.4: with h = 0.5 the swap for lengths of the
  // (too long, 4) diagonal would make one of 0.8 — in the band.
  Fixture<2> f(quad({{0, 0}, {1, -0.2}, {2, 0}, {1, 0.2}}), 0.5);
  auto& ok = f.eng.evaluate_swap(0, 2, 0.8, true, f.scratch);
  EXPECT_EQ(ok.outcome, OpResult::kApplied);
  Fixture<2> g(quad({{0, 0}, {1, -0.2}, {2, 0}, {1, 0.2}}), 2.0);  // 0.2: far below the band
  EXPECT_EQ(g.eng.evaluate_swap(0, 2, 0.8, true, g.scratch).outcome, OpResult::kRejectedLength);
}

TEST(Delaunay, CriterionMatchesTheEuclideanInCircleTestForTheIdentity) {
  const Sym2 I = Sym2::identity();
  // xyz, zwx with x=(1,0), z=(-1,0); y=(0,1) above; w below
  const Vec2 x{{1, 0}}, y{{0, 1}}, z{{-1, 0}};
  EXPECT_TRUE(delaunay_prefers_swap(x, y, z, Vec2{{0, -0.5}}, I));   // w inside the circle
  EXPECT_FALSE(delaunay_prefers_swap(x, y, z, Vec2{{0, -1.5}}, I));  // w outside
  // stretch y by 10: the metric diag(1, 1/100) makes (0,10) a unit distance away
  Sym2 M;
  M.m[0] = 1;
  M.m[2] = 0.01;
  EXPECT_TRUE(delaunay_prefers_swap(x, Vec2{{0, 10}}, z, Vec2{{0, -5}}, M));
  EXPECT_FALSE(delaunay_prefers_swap(x, Vec2{{0, 10}}, z, Vec2{{0, -15}}, M));
}

TEST(SwapEdge, HubOfNTetrahedraBecomesTwoTimesNMinusTwo) {
  for (int n = 3; n <= 7; ++n) {
    Fixture<3> f(hub(n, 2.5), 1.0);  // a long axis: needles around it
    ASSERT_EQ(f.mesh.n_cells(), n);
    EXPECT_EQ(f.eng.swap_edge(0, 1), OpResult::kApplied) << n;
    EXPECT_EQ(f.mesh.n_cells(), 2 * (n - 2)) << n;
    EXPECT_EQ(f.mesh.find_edge(0, 1), kNone);
    expect_valid(f.mesh);
    EXPECT_EQ(testing::count_boundary_facets(f.mesh), 2 * n);
  }
}

TEST(SwapEdge, KeepsAGoodShell) {
  Fixture<3> f(hub(4, 0.6), 1.0);  // a regular octahedron split along its axis: already best
  EXPECT_EQ(f.eng.swap_edge(0, 1), OpResult::kRejectedQuality);
  EXPECT_EQ(f.mesh.n_cells(), 4);
}

TEST(SwapFace, TwoToThreeAndBack) {
  // two flat tetrahedra on a big triangle: the three around the short axis are better
  Mesh m;
  m.dim = 3;
  const double p[5][3] = {{0, 0, -0.2}, {0, 0, 0.2}, {1, 0, 0}, {-0.5, 0.866, 0}, {-0.5, -0.866, 0}};
  for (auto& q : p) m.add_vertex(q);
  m.add_tetrahedron(2, 3, 4, 1);
  m.add_tetrahedron(2, 4, 3, 0);
  Fixture<3> f(m, 1.0);
  int face = -1;
  for (int i = 0; i < 4; ++i)
    if (f.mesh.c2c[i] != kNone) face = i;
  ASSERT_GE(face, 0);
  EXPECT_EQ(f.eng.swap_face(0, face), OpResult::kApplied);
  EXPECT_EQ(f.mesh.n_cells(), 3);
  EXPECT_NE(f.mesh.find_edge(0, 1), kNone);
  expect_valid(f.mesh);
  // and back: the 3 → 2 of that axis is refused, the three are better
  EXPECT_EQ(f.eng.swap_edge(0, 1), OpResult::kRejectedQuality);
  // a long axis the other way round: 3 → 2, then 2 → 3 refused
  Fixture<3> g(hub(3, 1.5), 1.0);
  ASSERT_EQ(g.eng.swap_edge(0, 1), OpResult::kApplied);
  EXPECT_EQ(g.mesh.n_cells(), 2);
  expect_valid(g.mesh);
  for (Index t = 0; t < g.mesh.cell_capacity(); ++t)
    for (int i = 0; i < 4; ++i) {
      if (g.mesh.alive_cell(t) && g.mesh.c2c[4 * t + i] != kNone) {
        EXPECT_EQ(g.eng.swap_face(t, i), OpResult::kRejectedQuality);
      }
    }
}

TEST(SwapEdge, FlatBoundaryShellSwapsTheSurfaceToo) {
  // two tetrahedra on the long edge a-b of the plane z = 0, apex above
  Mesh m;
  m.dim = 3;
  const double p[5][3] = {{-1, 0, 0}, {1, 0, 0}, {0, -0.4, 0}, {0, 0, 0.6}, {0, 0.4, 0}};
  for (auto& q : p) m.add_vertex(q);
  m.add_tetrahedron(0, 1, 2, 3);
  m.add_tetrahedron(0, 1, 3, 4);
  for (Index t = 0; t < 2; ++t) {
    Index* v = &m.tetrahedra[4 * t];
    if (orient3d(m.point(v[0]), m.point(v[1]), m.point(v[2]), m.point(v[3])) < 0) std::swap(v[2], v[3]);
  }
  Fixture<3> f(m, 1.0);
  EXPECT_EQ(f.eng.swap_edge(0, 1), OpResult::kApplied);
  EXPECT_EQ(f.mesh.n_cells(), 2);
  EXPECT_NE(f.mesh.find_edge(2, 4), kNone);
  EXPECT_EQ(f.mesh.find_edge(0, 1), kNone);
  expect_valid(f.mesh);
  EXPECT_NEAR(measure(f.mesh), 2 * 0.8 * 0.6 / 6, 1e-15);
}

}  // namespace
}  // namespace aniso
