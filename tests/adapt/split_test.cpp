// Edge splits in both dimensions: exact counts, positions and boundary data, then check_mesh.
#include "engine_fixture.hpp"
#include "fixtures.hpp"

namespace aniso {
namespace {

using testing::count_ref;
using testing::expect_valid;
using testing::Fixture;
using testing::vertex_at;

TEST(SplitEdge, InteriorDiagonalOfTwoTrianglesMakesFour) {
  Fixture<2> f(testing::two_triangles(), 0.3);
  Index v = kNone;
  EXPECT_EQ(f.eng.split_edge(0, 3, 0.5, &v), OpResult::kApplied);  // the diagonal (0,0)-(1,1)
  EXPECT_EQ(f.mesh.n_cells(), 4);
  EXPECT_EQ(f.mesh.n_vertices(), 5);
  EXPECT_DOUBLE_EQ(f.mesh.point(v)[0], 0.5);
  EXPECT_DOUBLE_EQ(f.mesh.point(v)[1], 0.5);
  EXPECT_FALSE(f.mesh.vtag[v] & kTagBoundary);
  expect_valid(f.mesh);
}

TEST(SplitEdge, BoundaryEdgeStaysOnTheStraightSideWithItsRef) {
  Fixture<2> f(square_grid(2, 2), 0.3);
  Index v = kNone;
  EXPECT_EQ(f.eng.split_edge(0, 3, 0.5, &v), OpResult::kApplied);  // bottom edge (0,0)-(0.5,0), ref 1
  EXPECT_EQ(f.mesh.n_cells(), 9);
  EXPECT_EQ(f.mesh.point(v)[1], 0.0);  // exactly on y = 0
  EXPECT_DOUBLE_EQ(f.mesh.point(v)[0], 0.25);
  EXPECT_TRUE(f.mesh.vtag[v] & kTagBoundary);
  EXPECT_EQ(f.mesh.vref[v], 1);
  EXPECT_EQ(count_ref(f.mesh, 1), 3);
  expect_valid(f.mesh);
}

TEST(SplitEdge, FractionIsMeasuredFromTheFirstEnd) {
  Fixture<2> f(testing::two_triangles(), 0.3);
  Index v = kNone;
  ASSERT_EQ(f.eng.split_edge(3, 0, 0.25, &v), OpResult::kApplied);  // a quarter of the way from (1,1)
  EXPECT_DOUBLE_EQ(f.mesh.point(v)[0], 0.75);
  ASSERT_EQ(f.eng.split_edge(0, v, 1.0 / 3, &v), OpResult::kApplied);
  EXPECT_DOUBLE_EQ(f.mesh.point(v)[0], 0.25);
  expect_valid(f.mesh);
}

TEST(SplitEdge, NotAnEdgeAndARequiredEdgeAreRefused) {
  Mesh m = square_grid(2, 2);
  m.edge_tags[0] |= kTagRequiredEntity;  // the bottom edge (0,0)-(0.5,0)
  Fixture<2> f(m, 0.3);
  EXPECT_EQ(f.eng.split_edge(0, 8), OpResult::kRejectedTopology);
  EXPECT_EQ(f.eng.split_edge(0, 3), OpResult::kRejectedBoundary);
  EXPECT_EQ(f.mesh.n_cells(), 8);
}

TEST(SplitEdge, AQualityCollapseOfTheChildrenIsRefused) {
  // A needle triangle over a short edge: the split point of the long edge, almost collinear with
  // the opposite vertex, would make a child far worse than its parent.
  Mesh m;
  m.dim = 2;
  const double p[3][2] = {{0, 0}, {1, 0}, {0.5, 0.02}};
  for (auto& q : p) m.add_vertex(q);
  m.add_triangle(0, 1, 2);
  for (auto& t : m.vertex_tags) t |= kTagCorner;  // straight sides: the split point is on the chord
  EngineOptions<2> o;
  o.split_quality_ratio = 0.05;
  Fixture<2> f(m, 0.3, o);
  auto& cav = f.eng.evaluate_split(0, 2, 0.05, f.scratch);
  EXPECT_EQ(cav.outcome, OpResult::kRejectedQuality);
  o.split_quality_ratio = 0;  // the rule off: the same split is made
  Fixture<2> g(m, 0.3, o);
  EXPECT_EQ(g.eng.split_edge(0, 2, 0.05), OpResult::kApplied);
}

TEST(SplitEdge, InteriorTetrahedralDiagonalDoublesItsShell) {
  Fixture<3> f(cube_grid(2, 2, 2), 0.2);
  const Index a = vertex_at(f.mesh, 0, 0, 0), b = vertex_at(f.mesh, 0.5, 0.5, 0.5);
  Index v = kNone;
  ASSERT_EQ(f.eng.split_edge(a, b, 0.5, &v), OpResult::kApplied);
  EXPECT_EQ(f.mesh.n_cells(), 48 + 6);
  EXPECT_EQ(f.mesh.n_vertices(), 28);
  EXPECT_EQ(f.mesh.point(v)[0], 0.25);
  EXPECT_EQ(f.mesh.point(v)[2], 0.25);
  EXPECT_FALSE(f.mesh.vtag[v] & kTagBoundary);
  expect_valid(f.mesh);
  EXPECT_EQ(testing::count_boundary_facets(f.mesh), 48);
}

TEST(SplitEdge, FaceEdgeStaysExactlyOnItsFaceWithItsRef) {
  Fixture<3> f(cube_grid(2, 2, 2), 0.2);
  const Index a = vertex_at(f.mesh, 0, 0, 0), b = vertex_at(f.mesh, 0.5, 0.5, 0);  // diagonal on z = 0
  Shell sh;
  ASSERT_TRUE(gather_shell(f.mesh, a, b, sh));
  Index v = kNone;
  ASSERT_EQ(f.eng.split_edge(a, b, 0.3, &v), OpResult::kApplied);
  EXPECT_EQ(f.mesh.n_cells(), 48 + sh.size());
  EXPECT_EQ(f.mesh.point(v)[2], 0.0);
  EXPECT_DOUBLE_EQ(f.mesh.point(v)[0], 0.15);
  EXPECT_TRUE(is_surface_vertex(f.mesh, v));
  EXPECT_TRUE(f.mesh.vtag[v] & kTagPlanar);
  EXPECT_EQ(count_ref(f.mesh, 5), 8 + 2);
  expect_valid(f.mesh);
}

TEST(SplitEdge, RidgeEdgeMakesARidgeVertexAndTwoRidgeEdges) {
  Fixture<3> f(cube_grid(2, 2, 2), 0.2);
  const Index a = vertex_at(f.mesh, 0, 0, 0), b = vertex_at(f.mesh, 0.5, 0, 0);
  Index v = kNone;
  ASSERT_EQ(f.eng.split_edge(a, b, 0.5, &v), OpResult::kApplied);
  EXPECT_EQ(f.mesh.point(v)[0], 0.25);
  EXPECT_EQ(f.mesh.point(v)[1], 0.0);
  EXPECT_EQ(f.mesh.point(v)[2], 0.0);
  EXPECT_TRUE(is_ridge_vertex(f.mesh, v));
  EXPECT_TRUE(is_ridge_edge(f.mesh, a, v));
  EXPECT_TRUE(is_ridge_edge(f.mesh, v, b));
  EXPECT_FALSE(is_ridge_edge(f.mesh, a, b));
  EXPECT_EQ(f.mesh.edges.size(), 25u);
  EXPECT_EQ(count_ref(f.mesh, 3) + count_ref(f.mesh, 5), 16 + 2);
  expect_valid(f.mesh);
}

}  // namespace
}  // namespace aniso
