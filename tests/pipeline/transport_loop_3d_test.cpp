// The level-set transport loop on tetrahedral meshes (pipeline/transport_loop.hpp): the same
// loop as in the plane — valid meshes at every step, a translated ball followed (its shape
// error against the exact one), adaptation beating a uniform mesh of as many vertices, moving
// nodes, and the velocity's dimension checked against the mesh's.
#include "pipeline/transport_loop.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/error.hpp"
#include "mesh/check.hpp"
#include "mesh/generate.hpp"

namespace aniso {
namespace {

/// A ball of radius 0.2 carried from (0.35, 0.4, 0.5) to (0.65, 0.5, 0.5) by v = (0.5, 1/6, 0).
TransportSpec translated_ball() {
  TransportSpec t;
  t.phi = {"sqrt((x-0.35)^2+(y-0.4)^2+(z-0.5)^2)-0.2"};
  t.velocity = {"0.5", "1/6", "0"};
  t.dt = 0.1;
  t.t_end = 0.6;
  t.reinit_every = 2;
  t.exact = {"sqrt((x-0.65)^2+(y-0.5)^2+(z-0.5)^2)-0.2"};
  return t;
}

InterfaceSpec layer() {
  InterfaceSpec s;
  s.every = 2;
  s.width = 0.02;
  s.layers = 3;
  s.hmax = 0.2;
  s.curvature_error = 2e-3;
  s.initial_cycles = 2;
  return s;
}

TEST(TransportLoop3, FollowsATranslatedBallWithValidMeshesAtEveryStep) {
  TransportCallbacks cb;
  int states = 0;
  cb.on_state = [&](const TransportStep& s, const Mesh& mesh, const std::vector<std::vector<double>>& phi) {
    ASSERT_EQ(mesh.dim, 3);
    ASSERT_TRUE(check_mesh(mesh).ok()) << "step " << s.step << ": " << check_mesh(mesh).summary();
    ASSERT_EQ(phi.front().size(), static_cast<size_t>(mesh.n_vertices()));
    for (double f : phi.front()) ASSERT_TRUE(std::isfinite(f)) << "step " << s.step;
    ++states;
  };
  const TransportResult r = run_transport(cube_grid(6, 6, 6), translated_ball(), layer(), cb);
  EXPECT_EQ(states, 7);
  EXPECT_EQ(r.remeshes, 3);
  // the P1 ball is inscribed in the sphere: 3.5% smaller with this coarse tangential size
  EXPECT_NEAR(r.area_start, 4 * M_PI / 3 * 0.008, 0.05 * 4 * M_PI / 3 * 0.008);
  EXPECT_LT(r.area_rel_error, 1e-10);  // the mass correction
  EXPECT_GT(r.shape_error_l1, 0.0);
  // a shift δ of the sphere costs 4πR²δ ≈ 0.5δ: 2e-3 is δ = 4e-3, a fifth of the width
  EXPECT_LT(r.shape_error_l1, 2e-3) << r.shape_error_l1;
  std::printf("[ ball     ] %.0f vertices on average, L1 %.3g\n", r.vertices_mean, r.shape_error_l1);
  EXPECT_EQ(r.history.back().elements, r.mesh.n_tetrahedra());
}

TEST(TransportLoop3, AdaptationBeatsAUniformMeshOfAsManyVertices) {
  const TransportResult adapted = run_transport(cube_grid(6, 6, 6), translated_ball(), layer());
  const int n = static_cast<int>(std::ceil(std::cbrt(adapted.vertices_mean))) - 1;
  InterfaceSpec fixed = layer();
  fixed.every = 0;
  const TransportResult uniform = run_transport(cube_grid(n, n, n), translated_ball(), fixed);
  EXPECT_GE(uniform.vertices_mean, adapted.vertices_mean * 0.95);
  std::printf("[ ball     ] adapted %.0f vertices L1 %.3g, uniform %d^3 L1 %.3g\n", adapted.vertices_mean,
              adapted.shape_error_l1, n, uniform.shape_error_l1);
  EXPECT_GT(uniform.shape_error_l1, 2 * adapted.shape_error_l1)  // printed below
      << "uniform " << uniform.shape_error_l1 << " adapted " << adapted.shape_error_l1;
}

TEST(TransportLoop3, MovingNodesKeepEveryMeshValidAndTheBallAsWellFollowed) {
  const TransportResult remeshed = run_transport(cube_grid(6, 6, 6), translated_ball(), layer());
  InterfaceSpec s = layer();
  s.every = 3;
  s.moving_nodes = true;
  TransportCallbacks cb;
  cb.on_state = [&](const TransportStep& st, const Mesh& mesh, const std::vector<std::vector<double>>&) {
    ASSERT_TRUE(check_mesh(mesh).ok()) << "step " << st.step << ": " << check_mesh(mesh).summary();
  };
  const TransportResult moved = run_transport(cube_grid(6, 6, 6), translated_ball(), s, cb);
  EXPECT_EQ(moved.remeshes + moved.moves, moved.steps);
  EXPECT_GE(moved.moves, 2);
  std::printf("[ ball     ] moving nodes: %d moves, %d fallbacks, L1 %.3g (remeshed %.3g)\n", moved.moves, moved.fallbacks,
              moved.shape_error_l1, remeshed.shape_error_l1);
  EXPECT_LE(moved.shape_error_l1, 2 * remeshed.shape_error_l1)
      << "moved " << moved.shape_error_l1 << " remeshed " << remeshed.shape_error_l1 << " moves " << moved.moves;
}

TEST(TransportLoop3, TheVelocityHasTheMeshsDimension) {
  TransportSpec t = translated_ball();
  t.velocity = {"0.5", "0"};
  EXPECT_THROW(run_transport(cube_grid(2, 2, 2), t, layer()), InputError);
  t = translated_ball();
  EXPECT_THROW(run_transport(square_grid(4, 4), t, layer()), InputError);
}

}  // namespace
}  // namespace aniso
