// The engine's working mesh in every instantiation: balls, shells, round trips, the boundary
// classification, the tagged-edge table, and the validity policies.
#include <gtest/gtest.h>

#include <map>
#include <random>

#include "adapt/boundary_curve.hpp"
#include "adapt/boundary_surface.hpp"
#include "adapt/edge_table.hpp"
#include "adapt/shell.hpp"
#include "adapt/simplex_mesh.hpp"
#include "adapt/validity.hpp"
#include "core/predicates.hpp"
#include "engine_fixture.hpp"
#include "mesh/check.hpp"
#include "mesh/generate.hpp"

namespace aniso {
namespace {

using testing::vertex_at;

TEST(EdgeTable, AgreesWithAMapThroughInsertsAndErasures) {
  EdgeTable table;
  std::map<std::pair<Index, Index>, int> ref;
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> vertex(0, 300);
  for (int step = 0; step < 20000; ++step) {
    Index a = vertex(rng), b = vertex(rng);
    if (a == b) continue;
    const auto key = std::make_pair(std::min(a, b), std::max(a, b));
    if (rng() % 3 == 0) {
      EXPECT_EQ(table.erase(a, b), ref.erase(key) == 1);
    } else {
      table.insert(b, a, {step, kTagRidgeEntity});
      ref[key] = step;
    }
  }
  EXPECT_EQ(table.size(), ref.size());
  for (const auto& [key, step] : ref) {
    const EdgeInfo* e = table.find(key.second, key.first);
    ASSERT_NE(e, nullptr);
    EXPECT_EQ(e->ref, step);
  }
  size_t seen = 0;
  table.for_each([&](Index a, Index b, const EdgeInfo&) {
    EXPECT_LT(a, b);
    EXPECT_TRUE(ref.count({a, b}));
    ++seen;
  });
  EXPECT_EQ(seen, ref.size());
}


TEST(SimplexMesh, BallsAndShellsOfAPlanarGrid) {
  PlanarMesh m = PlanarMesh::from_mesh(square_grid(2, 2));
  Ball ball;
  m.gather_ball(4, ball);  // centre vertex (0.5, 0.5): 6 triangles
  EXPECT_EQ(ball.size(), 6);
  m.gather_ball(0, ball);  // corner (0,0) on the diagonal: 2 triangles
  EXPECT_EQ(ball.size(), 2);
  m.gather_ball(2, ball);  // corner (0,1): 1 triangle
  EXPECT_EQ(ball.size(), 1);
  Shell sh;
  ASSERT_TRUE(gather_shell(m, 4, 0, sh));
  EXPECT_EQ(sh.size(), 2);
  EXPECT_TRUE(sh.closed);
  EXPECT_EQ(sh.boundary_facets, 0);
  ASSERT_TRUE(gather_shell(m, 0, 3, sh));  // on the bottom side
  EXPECT_EQ(sh.size(), 1);
  EXPECT_FALSE(sh.closed);
  EXPECT_EQ(sh.boundary_facets, 1);
  EXPECT_FALSE(gather_shell(m, 0, 8, sh));  // not an edge
}

TEST(SimplexMesh, BallsAndShellsOfTheKuhnGrid) {
  VolumeMesh m = VolumeMesh::from_mesh(cube_grid(2, 2, 2));
  EXPECT_EQ(m.n_cells(), 48);
  EXPECT_EQ(testing::count_boundary_facets(m), 6 * 8);
  Ball ball;
  const Index centre = vertex_at(m, 0.5, 0.5, 0.5);
  m.gather_ball(centre, ball);
  EXPECT_EQ(ball.size(), 24);  // every interior vertex of the Kuhn grid
  Shell shell;
  ASSERT_TRUE(gather_shell(m, centre, vertex_at(m, 0, 0, 0), shell));
  EXPECT_EQ(shell.size(), 6);  // the main diagonal of a cube: its six tetrahedra
  EXPECT_TRUE(shell.closed);
  for (int k = 0; k < shell.size(); ++k)
    EXPECT_GT(orient3d(m.coords(shell.a), m.coords(shell.b), m.coords(shell.ring_at(k)), m.coords(shell.ring_at(k + 1))), 0);
  ASSERT_TRUE(gather_shell(m, vertex_at(m, 0, 0, 0), vertex_at(m, 0.5, 0, 0), shell));
  EXPECT_FALSE(shell.closed);  // on the cube's edge
  EXPECT_EQ(shell.boundary_facets, 2);
  EXPECT_EQ(shell.ring.size(), shell.cells.size() + 1);
}

TEST(SimplexMesh, RoundTripsKeepCellsRefsAndBoundaryFacets) {
  Mesh planar = square_grid(3, 2);
  planar.triangle_ref[1] = 7;
  const Mesh p2 = PlanarMesh::from_mesh(planar).to_mesh();
  EXPECT_EQ(p2.triangles, planar.triangles);  // a planar mesh keeps its order
  EXPECT_EQ(p2.triangle_ref, planar.triangle_ref);
  EXPECT_EQ(p2.n_edges(), planar.n_edges());
  EXPECT_TRUE(check_mesh(p2).ok());
  const Mesh cube = cube_grid(2, 3, 2);
  const Mesh c2 = VolumeMesh::from_mesh(cube).to_mesh();
  EXPECT_EQ(c2.n_tetrahedra(), cube.n_tetrahedra());
  EXPECT_EQ(c2.n_triangles(), cube.n_triangles());
  EXPECT_TRUE(check_mesh(c2).ok());
}

TEST(SimplexMesh, HoldsASurfaceInSpace) {
  // the lateral surface of the unit cube's bottom half: four faces, open at the top
  Mesh m;
  m.dim = 3;
  const double p[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  for (auto& q : p) m.add_vertex(q);
  const Index quads[4][4] = {{0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  for (auto& q : quads) {
    m.add_triangle(q[0], q[1], q[2]);
    m.add_triangle(q[0], q[2], q[3]);
  }
  SurfaceMesh s = SurfaceMesh::from_mesh(m);
  EXPECT_EQ(s.n_cells(), 8);
  Ball ball;
  s.gather_ball(0, ball);
  EXPECT_EQ(ball.size(), 3);  // (0,1,5), (0,5,4) and (3,0,4)... around the bottom corner
  Shell sh;
  ASSERT_TRUE(gather_shell(s, 0, 4, sh));  // the vertical edge between two faces
  EXPECT_TRUE(sh.closed);
  ASSERT_TRUE(gather_shell(s, 0, 1, sh));  // on the open bottom rim
  EXPECT_FALSE(sh.closed);
  EXPECT_EQ(sh.boundary_facets, 1);
  const Mesh back = s.to_mesh();
  EXPECT_EQ(back.dim, 3);
  EXPECT_EQ(back.n_triangles(), 8);
  EXPECT_EQ(back.n_edges(), 8);  // the two rims: the surface's boundary facets
  // The surface validity policy: a triangle is valid while its normal turns by less than 60°.
  const double a[3] = {0, 0, 0}, b[3] = {1, 0, 0}, c[3] = {0, 1, 0};
  const double tilted[3] = {0, 1, 1.5}, folded[3] = {0, -1, 0.1};
  const double* before[3] = {a, b, c};
  const double* mild[3] = {a, b, tilted};  // 56°
  const double* fold[3] = {a, b, folded};  // turned over
  EXPECT_TRUE((CellValidity<2, 3>::valid(mild, before)));
  EXPECT_FALSE((CellValidity<2, 3>::valid(fold, before)));
  const double* flat[3] = {a, b, b};
  EXPECT_FALSE((CellValidity<2, 3>::valid(flat, before)));
}

TEST(Classify, SquareCornersAndRefChanges) {
  PlanarMesh m = PlanarMesh::from_mesh(square_grid(2, 2));
  BoundaryRules<2, 2> rules(m, BoundaryOptions{});
  rules.classify();
  int corners = 0;
  for (Index v = 0; v < m.vertex_capacity(); ++v) corners += is_fixed(m, v);
  EXPECT_EQ(corners, 4);
  Index u, w;
  ASSERT_TRUE(rules.curve_neighbours(3, u, w));  // (0.5, 0): between the two bottom corners
  EXPECT_EQ(std::min(u, w), 0);
  EXPECT_EQ(std::max(u, w), 6);
  EXPECT_FALSE(rules.curve_neighbours(4, u, w));  // interior
  // with angle detection off, a square's corners are still corners: its sides' refs differ
  PlanarMesh n = PlanarMesh::from_mesh(square_grid(2, 2));
  for (Index v = 0; v < n.vertex_capacity(); ++v) n.vtag[v] &= static_cast<std::uint8_t>(~kTagCorner);
  BoundaryOptions off;
  off.detect_angles = false;
  BoundaryRules<2, 2>(n, off).classify();
  corners = 0;
  for (Index v = 0; v < n.vertex_capacity(); ++v) corners += is_fixed(n, v);
  EXPECT_EQ(corners, 4);
}

TEST(Classify, CubeRidgesCornersAndPlanarFaces) {
  VolumeMesh m = VolumeMesh::from_mesh(cube_grid(2, 2, 2));
  classify_boundary(m, BoundaryOptions{});
  EXPECT_EQ(m.edges.size(), 24u);  // 12 cube edges, two segments each
  int corners = 0, ridge = 0, planar = 0;
  for (Index v = 0; v < m.vertex_capacity(); ++v) {
    corners += is_fixed(m, v);
    ridge += is_ridge_vertex(m, v);
    planar += is_surface_vertex(m, v) && (m.vtag[v] & kTagPlanar);
  }
  EXPECT_EQ(corners, 8);
  EXPECT_EQ(ridge, 12);
  EXPECT_EQ(planar, 6);
  // with the ridge angle above 90°, only the ref changes make ridges: the same here
  BoundaryOptions wide;
  wide.angle_deg = 100;
  VolumeMesh w = VolumeMesh::from_mesh(cube_grid(2, 2, 2));
  classify_boundary(w, wide);
  EXPECT_EQ(w.edges.size(), 24u);
}

}  // namespace
}  // namespace aniso
