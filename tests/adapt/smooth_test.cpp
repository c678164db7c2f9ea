// Vertex smoothing and compass-search optimisation in both dimensions, boundary vertices kept
// exactly on their sides, planes and ridges.
#include "engine_fixture.hpp"

namespace aniso {
namespace {

using testing::expect_valid;
using testing::Fixture;
using testing::vertex_at;

TEST(SmoothVertex, MovesAnOffCentreVertexBackAndKeepsTheMeshValid) {
  Mesh m = square_grid(2, 2);
  m.xyz[2 * 4] = 0.7;  // centre vertex pushed right
  m.xyz[2 * 4 + 1] = 0.35;
  Fixture<2> f(m, 0.5);
  const double before = f.mesh.point(4)[0];
  EXPECT_EQ(f.eng.smooth_vertex(4), OpResult::kApplied);
  EXPECT_LT(std::abs(f.mesh.point(4)[0] - 0.5), std::abs(before - 0.5));
  expect_valid(f.mesh);
}

TEST(SmoothVertex, ABoundaryVertexSlidesExactlyAlongItsSide) {
  Mesh m = square_grid(3, 3);
  m.xyz[2 * 4] = 0.2;  // bottom vertex (1/3, 0) is vertex 4 (i=1, j=0); pushed to x = 0.2
  Fixture<2> f(m, 0.3);
  EXPECT_EQ(f.eng.smooth_vertex(4), OpResult::kApplied);
  EXPECT_EQ(f.mesh.point(4)[1], 0.0);
  EXPECT_GT(f.mesh.point(4)[0], 0.2);
  expect_valid(f.mesh);
  EXPECT_EQ(f.eng.smooth_vertex(0), OpResult::kRejectedBoundary);  // a corner
}

TEST(OptimizeVertex, RaisesTheWorstQualityOfAFlattenedPlanarBall) {
  Mesh m = square_grid(2, 2);
  m.xyz[2 * 4] = 0.85;  // the centre pushed towards the right side
  Fixture<2> f(m, 0.6);
  Ball ball;
  f.mesh.gather_ball(4, ball);
  double before = 1e300, after = 1e300;
  for (Index c : ball.cells) before = std::min(before, f.eng.quality(c));
  EXPECT_EQ(f.eng.optimize_vertex(4), OpResult::kApplied);
  for (Index c : ball.cells) after = std::min(after, f.eng.quality(c));
  EXPECT_GT(after, before + 0.1);
  expect_valid(f.mesh);
}

TEST(SmoothVertex, InteriorTetrahedralVertexMovesBack) {
  Mesh m = cube_grid(2, 2, 2);
  const Index c = vertex_at(SimplexMesh<3, 3>::from_mesh(m), 0.5, 0.5, 0.5);
  m.xyz[3 * c] = 0.6;
  m.xyz[3 * c + 1] = 0.45;
  Fixture<3> f(m, 0.62);  // every Kuhn edge in [1/√2, √2]: the move is judged on quality alone
  EXPECT_EQ(f.eng.smooth_vertex(c, SmoothGoal::kQuality), OpResult::kApplied);
  EXPECT_LT(std::abs(f.mesh.point(c)[0] - 0.5), 0.1);
  expect_valid(f.mesh);
}

TEST(SmoothVertex, FaceVertexStaysExactlyInItsPlane) {
  Mesh m = cube_grid(3, 3, 3);
  const Index v = vertex_at(SimplexMesh<3, 3>::from_mesh(m), 1.0 / 3, 1.0 / 3, 0);
  m.xyz[3 * v] = 0.25;
  Fixture<3> f(m, 0.3);
  EXPECT_EQ(f.eng.smooth_vertex(v, SmoothGoal::kLength), OpResult::kApplied);
  EXPECT_EQ(f.mesh.point(v)[2], 0.0);
  EXPECT_GT(f.mesh.point(v)[0], 0.25);
  expect_valid(f.mesh);
}

TEST(SmoothVertex, RidgeVertexStaysExactlyOnItsRidge) {
  Mesh m = cube_grid(3, 3, 3);
  const Index v = vertex_at(SimplexMesh<3, 3>::from_mesh(m), 1.0 / 3, 0, 0);
  m.xyz[3 * v] = 0.25;
  Fixture<3> f(m, 0.3);
  EXPECT_EQ(f.eng.smooth_vertex(v, SmoothGoal::kLength), OpResult::kApplied);
  EXPECT_EQ(f.mesh.point(v)[1], 0.0);
  EXPECT_EQ(f.mesh.point(v)[2], 0.0);
  EXPECT_GT(f.mesh.point(v)[0], 0.25);
  expect_valid(f.mesh);
}

TEST(OptimizeVertex, RaisesTheWorstQualityOfAFlattenedBall) {
  Mesh m = cube_grid(2, 2, 2);
  const Index c = vertex_at(SimplexMesh<3, 3>::from_mesh(m), 0.5, 0.5, 0.5);
  m.xyz[3 * c] = 0.8;  // pushed towards the face x = 1: flat tetrahedra on that side
  m.xyz[3 * c + 2] = 0.62;
  Fixture<3> f(m, 0.62);
  Ball ball;
  f.mesh.gather_ball(c, ball);
  double before = 1e300, after = 1e300;
  for (Index t : ball.cells) before = std::min(before, f.eng.quality(t));
  EXPECT_EQ(f.eng.optimize_vertex(c), OpResult::kApplied);
  for (Index t : ball.cells) after = std::min(after, f.eng.quality(t));
  EXPECT_GT(after, before + 0.1);
  expect_valid(f.mesh);
  EXPECT_EQ(f.eng.optimize_vertex(vertex_at(f.mesh, 0, 0, 0)), OpResult::kRejectedBoundary);  // a corner
}

TEST(OptimizeVertex, FaceVertexStaysExactlyInItsPlane) {
  Mesh m = cube_grid(2, 2, 2);
  const Index v = vertex_at(SimplexMesh<3, 3>::from_mesh(m), 0.5, 0.5, 0);
  m.xyz[3 * v] = 0.85;
  Fixture<3> f(m, 0.62);
  EXPECT_EQ(f.eng.optimize_vertex(v), OpResult::kApplied);
  EXPECT_EQ(f.mesh.point(v)[2], 0.0);
  EXPECT_LT(f.mesh.point(v)[0], 0.85);
  expect_valid(f.mesh);
}

TEST(OptimizeVertex, ForLengthsBringsEdgesBackIntoTheBand) {
  Mesh m = cube_grid(2, 2, 2);
  const Index c = vertex_at(SimplexMesh<3, 3>::from_mesh(m), 0.5, 0.5, 0.5);
  for (int k = 0; k < 3; ++k) m.xyz[3 * c + k] = 0.3;  // short towards (0,0,0), long towards (1,1,1)
  Fixture<3> f(m, 0.62);
  auto in_band = [&]() {
    Ball ball;
    f.mesh.gather_ball(c, ball);
    int n = 0;
    for (Index t : ball.cells)
      for (int i = 0; i < 4; ++i) {
        const Index x = f.mesh.cell(t)[i];
        if (x == c) continue;
        const double l = f.eng.length(c, x);
        n += l >= 0.7071 && l <= 1.4142;  // each edge counted once per tetrahedron: a proxy
      }
    return n;
  };
  const int before = in_band();
  EXPECT_EQ(f.eng.optimize_vertex(c, SmoothGoal::kLength), OpResult::kApplied);
  EXPECT_GT(in_band(), before);
  expect_valid(f.mesh);
}

}  // namespace
}  // namespace aniso
