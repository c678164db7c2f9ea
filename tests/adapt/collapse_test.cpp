// Edge collapse and merge in both dimensions, and each rule of the collapse on its own, both ways.
#include "engine_fixture.hpp"
#include "fixtures.hpp"

namespace aniso {
namespace {

using testing::count_ref;
using testing::expect_valid;
using testing::Fixture;
using testing::measure;
using testing::vertex_at;

/// A triangle (0,0) (1,0) (0,1) split at an interior point: three triangles, every vertex but
/// the centre on the boundary, one ref for the three sides and no corner without angle
/// detection.
Mesh fan_of_three() {
  Mesh m;
  m.dim = 2;
  const double p[4][2] = {{0, 0}, {1, 0}, {0, 1}, {0.3, 0.3}};
  for (auto& q : p) m.add_vertex(q);
  m.add_triangle(0, 1, 3);
  m.add_triangle(1, 2, 3);
  m.add_triangle(2, 0, 3);
  m.add_edge(0, 1, 1);
  m.add_edge(1, 2, 1);
  m.add_edge(2, 0, 1);
  return m;
}

EngineOptions<2> no_corners() {
  EngineOptions<2> o;
  o.boundary.detect_angles = false;
  o.boundary.hausd = 10;
  return o;
}

TEST(CollapseEdge, InteriorVertexIntoANeighbour) {
  Fixture<2> f(square_grid(2, 2), 2.0);
  // centre vertex 4 (0.5,0.5) into vertex 0 (0,0) along the diagonal: 2 triangles go
  EXPECT_EQ(f.eng.collapse_edge(4, 0), OpResult::kApplied);
  EXPECT_EQ(f.mesh.n_cells(), 6);
  EXPECT_EQ(f.mesh.n_vertices(), 8);
  expect_valid(f.mesh);
  EXPECT_DOUBLE_EQ(measure(f.mesh), 1.0);
}

TEST(CollapseEdge, CornersStayAndBoundaryVerticesSlideOnlyAlongTheBoundary) {
  Fixture<2> f(square_grid(2, 2), 2.0);
  EXPECT_EQ(f.eng.collapse_edge(0, 4), OpResult::kRejectedBoundary);  // corner
  // vertex 3 = (0.5, 0) on the bottom side: not into the centre (would leave the boundary)
  EXPECT_EQ(f.eng.collapse_edge(3, 4), OpResult::kRejectedBoundary);
  // along the bottom side into the corner (0,0): allowed, 1 triangle goes
  EXPECT_EQ(f.eng.collapse_edge(3, 0), OpResult::kApplied);
  EXPECT_EQ(f.mesh.n_cells(), 7);
  EXPECT_EQ(count_ref(f.mesh, 1), 1);
  expect_valid(f.mesh);
}

TEST(CollapseRules, BoundaryAllowsBothWays) {
  Fixture<2> f(square_grid(2, 2), 2.0);
  auto& inward = f.eng.evaluate_collapse(3, 4, f.scratch);  // boundary vertex off its side
  EXPECT_EQ(inward.outcome, OpResult::kRejectedBoundary);
  auto& along = f.eng.evaluate_collapse(3, 0, f.scratch);
  EXPECT_EQ(f.eng.boundary_allows(along), OpResult::kApplied);
  auto& interior = f.eng.evaluate_collapse(4, 3, f.scratch);  // interior vertex onto the side
  EXPECT_EQ(f.eng.boundary_allows(interior), OpResult::kApplied);
}

TEST(CollapseRules, TheLinkConditionRefusesAPinch) {
  // Vertex 0 collapsing into 1 along the side: 2 is a neighbour of both but not opposite the
  // edge (the triangle on the edge is (0, 1, 3)). The collapse would leave one triangle (1, 2,
  // 3) with the edge (1, 2) twice. The other rules let it through to this one.
  Fixture<2> f(fan_of_three(), 1.0, no_corners());
  ASSERT_FALSE(is_fixed(f.mesh, 0));
  auto& cav = f.eng.evaluate_collapse(0, 1, f.scratch);
  EXPECT_EQ(cav.outcome, OpResult::kRejectedTopology);
  EXPECT_EQ(f.eng.boundary_allows(cav), OpResult::kApplied);
  EXPECT_FALSE(f.eng.link_condition_holds(cav));
  // the centre into a corner of the triangle: no common neighbour besides the opposite ones
  auto& ok = f.eng.evaluate_collapse(3, 0, f.scratch);
  EXPECT_TRUE(f.eng.link_condition_holds(ok));
  EXPECT_EQ(ok.outcome, OpResult::kApplied);
  EXPECT_EQ(f.mesh.n_cells(), 3);  // evaluations never touch the mesh
}

/// An interior vertex v = (0,0) with a star-shaped but non-convex link: A (1,0), B (0.2,0.2)
/// (reflex), C (0,1), D (−1,0), E (0,−1). v seen from C is behind B; from D it is not.
Mesh star() {
  Mesh m;
  m.dim = 2;
  const double p[6][2] = {{0, 0}, {1, 0}, {0.2, 0.2}, {0, 1}, {-1, 0}, {0, -1}};
  for (auto& q : p) m.add_vertex(q);
  for (Index k = 1; k <= 5; ++k) m.add_triangle(0, k, k % 5 + 1);
  for (Index k = 1; k <= 5; ++k) m.add_edge(k, k % 5 + 1, 1);
  return m;
}

TEST(CollapseRules, RenamedCellsPositiveBothWays) {
  Fixture<2> f(star(), 10.0);
  auto& bad = f.eng.evaluate_collapse(0, 3, f.scratch);  // into C: the cone over A-B inverts
  EXPECT_EQ(bad.outcome, OpResult::kRejectedInverted);
  EXPECT_FALSE(f.eng.renamed_cells_positive(bad));
  auto& good = f.eng.evaluate_collapse(0, 4, f.scratch);  // into D
  EXPECT_TRUE(f.eng.renamed_cells_positive(good));
  EXPECT_EQ(good.outcome, OpResult::kApplied);
}

TEST(CollapseRules, NewEdgesShortEnoughBothWays) {
  // In a fine metric the centre's collapse into a corner makes edges of length 1/0.3 and more.
  Fixture<2> fine(square_grid(2, 2), 0.3);
  auto& bad = fine.eng.evaluate_collapse(4, 0, fine.scratch);
  EXPECT_EQ(bad.outcome, OpResult::kRejectedLength);
  EXPECT_FALSE(fine.eng.new_edges_short_enough(bad));
  Fixture<2> coarse(square_grid(2, 2), 2.0);
  auto& good = coarse.eng.evaluate_collapse(4, 0, coarse.scratch);
  EXPECT_TRUE(coarse.eng.new_edges_short_enough(good));
}

TEST(CollapseRules, QualityAcceptableBothWays) {
  // (0.5, 0) into the corner (1, 0) leaves the triangle ((1,0), (1,0.5)... ) fine; a high floor
  // refuses what the default floor allows.
  EngineOptions<2> strict;
  strict.quality_floor = 0.99;
  Fixture<2> f(square_grid(2, 2), 2.0, strict);
  auto& cav = f.eng.evaluate_collapse(4, 0, f.scratch);
  EXPECT_EQ(cav.outcome, OpResult::kRejectedQuality);
  EXPECT_FALSE(f.eng.quality_acceptable(cav));
  Fixture<2> g(square_grid(2, 2), 2.0);
  auto& ok = g.eng.evaluate_collapse(4, 0, g.scratch);
  EXPECT_TRUE(g.eng.quality_acceptable(ok));
  EXPECT_GT(ok.quality, 0.0);
}

TEST(CollapseRules, StaysWithinHausdBothWays) {
  // A boundary vertex bulging 0.05 out of the bottom side: its removal moves the boundary by
  // 0.05, refused with hausd 0.01, accepted with 0.1.
  Mesh m = square_grid(2, 2);
  m.xyz[2 * 3 + 1] = -0.05;
  for (double hausd : {0.01, 0.1}) {
    EngineOptions<2> o;
    o.boundary.hausd = hausd;
    o.boundary.angle_deg = 60;  // the bulge's turn (11°) is no corner
    Fixture<2> f(m, 2.0, o);
    auto& cav = f.eng.evaluate_collapse(3, 0, f.scratch);
    EXPECT_EQ(f.eng.stays_within_hausd(cav), hausd > 0.05) << hausd;
    EXPECT_EQ(cav.outcome, hausd > 0.05 ? OpResult::kApplied : OpResult::kRejectedBoundary) << hausd;
  }
}

TEST(CollapseRules, StaysWithinHausdSeesTheFacetThatTakesOverTheBoundary) {
  // An ear: the boundary vertex v = (0.5, −0.05) has both its boundary edges in one triangle
  // (u, v, w), which the collapse of v into w deletes: no cell is renamed, and the boundary
  // facet that replaces u-v-w is the ear's third side u-w, 0.05 away from v.
  Mesh m;
  m.dim = 2;
  const double p[4][2] = {{0, 0}, {0.5, -0.05}, {1, 0}, {0.5, 0.5}};
  for (auto& q : p) m.add_vertex(q);
  m.add_triangle(0, 1, 2);
  m.add_triangle(0, 2, 3);
  for (Index k = 0; k < 4; ++k) m.add_edge(k, (k + 1) % 4, 1);
  for (double hausd : {0.01, 0.1}) {
    EngineOptions<2> o;
    o.boundary.hausd = hausd;
    o.boundary.angle_deg = 60;
    Fixture<2> f(m, 2.0, o);
    ASSERT_FALSE(is_fixed(f.mesh, 1));
    auto& cav = f.eng.evaluate_collapse(1, 2, f.scratch);
    EXPECT_EQ(f.eng.stays_within_hausd(cav), hausd > 0.05) << hausd;
    EXPECT_EQ(cav.outcome, hausd > 0.05 ? OpResult::kApplied : OpResult::kRejectedBoundary) << hausd;
  }
}

TEST(Cavity, EitherOfTwoEvaluatedCollapsesCanBeCommitted) {
  Fixture<2> f(square_grid(2, 2), 2.0);
  auto& a = f.eng.evaluate_collapse(4, 0, f.scratch);
  auto& b = f.eng.evaluate_collapse(4, 8, f.scratch2);
  ASSERT_TRUE(a.applicable());
  ASSERT_TRUE(b.applicable());
  EXPECT_EQ(f.eng.commit(b), OpResult::kApplied);  // the second one, after the first was evaluated
  EXPECT_FALSE(f.mesh.alive_vertex(4));
  EXPECT_EQ(f.mesh.n_cells(), 6);
  EXPECT_EQ(f.mesh.point(8)[0], 1.0);  // 4 went to (1,1), which stayed
  EXPECT_NE(f.mesh.find_edge(8, 0), kNone);
  expect_valid(f.mesh);
  EXPECT_FALSE(b.applicable());  // spent
}

TEST(CollapseEdge, UndoesAnInteriorTetrahedralSplit) {
  Fixture<3> f(cube_grid(2, 2, 2), 1.0);
  const Index a = vertex_at(f.mesh, 0, 0, 0), b = vertex_at(f.mesh, 0.5, 0.5, 0.5);
  Index v = kNone;
  ASSERT_EQ(f.eng.split_edge(a, b, 0.5, &v), OpResult::kApplied);
  EXPECT_EQ(f.eng.collapse_edge(v, b), OpResult::kApplied);
  EXPECT_EQ(f.mesh.n_cells(), 48);
  EXPECT_EQ(f.mesh.n_vertices(), 27);
  EXPECT_NE(f.mesh.find_edge(a, b), kNone);
  expect_valid(f.mesh);
  EXPECT_NEAR(measure(f.mesh), 1.0, 1e-15);
}

TEST(CollapseEdge, TetrahedralCornersStayAndSurfaceVerticesMoveOnlyOnTheSurface) {
  Fixture<3> f(cube_grid(2, 2, 2), 1.0);
  const Index corner = vertex_at(f.mesh, 0, 0, 0), centre = vertex_at(f.mesh, 0.5, 0.5, 0.5);
  EXPECT_EQ(f.eng.collapse_edge(corner, centre), OpResult::kRejectedBoundary);
  const Index b = vertex_at(f.mesh, 0.5, 0.5, 0);
  Index v = kNone;
  ASSERT_EQ(f.eng.split_edge(corner, b, 0.5, &v), OpResult::kApplied);  // a new vertex on z = 0
  EXPECT_EQ(f.eng.collapse_edge(v, centre), OpResult::kRejectedBoundary);  // would leave the face
  EXPECT_EQ(f.eng.collapse_edge(v, b), OpResult::kApplied);
  EXPECT_EQ(f.mesh.n_cells(), 48);
  EXPECT_EQ(count_ref(f.mesh, 5), 8);
  expect_valid(f.mesh);
  EXPECT_NEAR(measure(f.mesh), 1.0, 1e-15);
}

TEST(CollapseEdge, RidgeVertexOnlyAlongItsRidge) {
  Fixture<3> f(cube_grid(2, 2, 2), 1.0);
  const Index a = vertex_at(f.mesh, 0, 0, 0), b = vertex_at(f.mesh, 0.5, 0, 0);
  Index v = kNone;
  ASSERT_EQ(f.eng.split_edge(a, b, 0.5, &v), OpResult::kApplied);
  const Index off = vertex_at(f.mesh, 0.5, 0, 0.5);  // on the face y = 0, off the ridge
  ASSERT_NE(f.mesh.find_edge(v, off), kNone);
  EXPECT_EQ(f.eng.collapse_edge(v, off), OpResult::kRejectedBoundary);
  EXPECT_EQ(f.eng.collapse_edge(v, b), OpResult::kApplied);
  EXPECT_TRUE(is_ridge_edge(f.mesh, a, b));
  EXPECT_EQ(f.mesh.edges.size(), 24u);
  expect_valid(f.mesh);
}

TEST(MergeEdge, BothEndsGoToTheMidpointInSpace) {
  // the main diagonal of the first cube, split in its middle: merge the upper half (in a coarse
  // metric, so that no edge of the moved centre becomes too long)
  Fixture<3> f(cube_grid(2, 2, 2), 1.0);
  const Index a = vertex_at(f.mesh, 0, 0, 0), b = vertex_at(f.mesh, 0.5, 0.5, 0.5);
  Index v = kNone;
  ASSERT_EQ(f.eng.split_edge(a, b, 0.5, &v), OpResult::kApplied);
  const int before = f.mesh.n_cells();
  auto& cav = f.eng.evaluate_merge(v, b, f.scratch);
  ASSERT_TRUE(cav.applicable());
  EXPECT_GT(cav.quality, 0.0);
  ASSERT_EQ(f.eng.commit(cav), OpResult::kApplied);
  EXPECT_EQ(f.mesh.n_cells(), before - 6);  // the six tetrahedra of the merged edge's shell
  EXPECT_FALSE(f.mesh.alive_vertex(v));
  const Vec3 p = f.mesh.point(b);  // half way between v (0.25) and b (0.5), the metric being constant
  for (int k = 0; k < 3; ++k) EXPECT_DOUBLE_EQ(p[k], 0.375);
  expect_valid(f.mesh);
  EXPECT_NEAR(measure(f.mesh), 1.0, 1e-15);
}

TEST(MergeEdge, BothEndsOfAStraightSideGoToItsMidpointInThePlane) {
  Fixture<2> f(square_grid(4, 1), 2.0);
  const Index a = vertex_at(f.mesh, 0.25, 0.0), b = vertex_at(f.mesh, 0.5, 0.0);
  auto& cav = f.eng.evaluate_merge(a, b, f.scratch);
  ASSERT_TRUE(cav.applicable()) << static_cast<int>(cav.outcome);
  ASSERT_EQ(f.eng.commit(cav), OpResult::kApplied);
  EXPECT_EQ(f.mesh.point(b)[1], 0.0);  // still exactly on the side
  EXPECT_DOUBLE_EQ(f.mesh.point(b)[0], 0.375);
  expect_valid(f.mesh);
  EXPECT_DOUBLE_EQ(measure(f.mesh), 1.0);
}

TEST(MergeEdge, RefusesEndsOfDifferentKinds) {
  Fixture<3> f(cube_grid(2, 2, 2), 1.0);
  const Index face = vertex_at(f.mesh, 0.5, 0.5, 0), centre = vertex_at(f.mesh, 0.5, 0.5, 0.5);
  EXPECT_EQ(f.eng.evaluate_merge(face, centre, f.scratch).outcome, OpResult::kRejectedBoundary);  // surface + interior
  const Index ridge = vertex_at(f.mesh, 0.5, 0, 0);
  EXPECT_EQ(f.eng.evaluate_merge(ridge, vertex_at(f.mesh, 0.5, 0, 0.5), f.scratch).outcome, OpResult::kRejectedBoundary);
  EXPECT_THROW(f.eng.commit(f.scratch), InternalError);  // nothing was accepted
}

}  // namespace
}  // namespace aniso
