// The level-set transport loop (pipeline/transport_loop.hpp): valid meshes at every step, the
// interface followed (shape error against the exact translated disc), adaptation beating a fixed
// mesh of as many vertices, the mass correction's effect, and bad specifications refused.
#include "pipeline/transport_loop.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "mesh/check.hpp"
#include "mesh/generate.hpp"

namespace aniso {
namespace {

/// A disc of radius 0.2 carried from x = 0.3 to x = 0.7 by v = (0.5, 0.1 cos(πt)).
TransportSpec translated_disc() {
  TransportSpec t;
  t.phi = {"sqrt((x-0.3)^2+(y-0.5)^2)-0.2"};
  t.velocity = {"0.5", "0.1*cos(pi*t)"};
  t.dt = 0.1;
  t.t_end = 0.8;
  // y moves by ∫0^0.8 0.1 cos(πt) dt = 0.1 sin(0.8π)/π
  t.exact = {"sqrt((x-0.7)^2+(y-0.5-0.1*sin(0.8*pi)/pi)^2)-0.2"};
  return t;
}

InterfaceSpec thin_layer() {
  InterfaceSpec s;
  s.width = 0.005;
  s.layers = 4;
  s.hmax = 0.1;
  s.curvature_error = 2e-5;
  s.initial_cycles = 3;
  return s;
}

TEST(TransportLoop, FollowsATranslatedDiscWithValidMeshesAtEveryStep) {
  TransportCallbacks cb;
  int states = 0;
  cb.on_state = [&](const TransportStep& s, const Mesh& mesh, const std::vector<std::vector<double>>& phi) {
    ASSERT_TRUE(check_mesh(mesh).ok()) << "step " << s.step << ": " << check_mesh(mesh).summary();
    ASSERT_EQ(phi.size(), 1u);
    ASSERT_EQ(phi.front().size(), static_cast<size_t>(mesh.n_vertices()));
    for (double f : phi.front()) ASSERT_TRUE(std::isfinite(f)) << "step " << s.step;
    ++states;
  };
  const TransportResult r = run_transport(square_grid(10, 10), translated_disc(), thin_layer(), cb);
  EXPECT_EQ(states, 9);  // the initial state and 8 steps
  EXPECT_EQ(r.steps, 8);
  EXPECT_EQ(r.remeshes, 8);
  EXPECT_NEAR(r.area_start, M_PI * 0.04, 1e-3);
  EXPECT_LT(r.area_rel_error, 1e-10);  // the mass correction's doing
  // the L1 error of a shift by δ is about 4Rδ: 1e-4 is a shift of 1.2e-4, a fortieth of a layer
  EXPECT_GT(r.shape_error_l1, 0.0);
  EXPECT_LT(r.shape_error_l1, 1e-4);  // measured 2.3e-5
  EXPECT_GT(r.vertices_mean, 100);
  EXPECT_LT(r.vertices_mean, 5000);
  EXPECT_EQ(r.history.size(), 9u);
}

TEST(TransportLoop, AdaptationBeatsAFixedMeshOfAsManyVertices) {
  const TransportResult adapted = run_transport(square_grid(10, 10), translated_disc(), thin_layer());
  // a uniform grid with at least the adapted run's mean vertex count, the same steps
  const int n = static_cast<int>(std::ceil(std::sqrt(adapted.vertices_mean))) - 1;
  InterfaceSpec fixed = thin_layer();
  fixed.every = 0;
  const TransportResult uniform = run_transport(square_grid(n, n), translated_disc(), fixed);
  EXPECT_GE(uniform.vertices_mean, adapted.vertices_mean * 0.95);
  EXPECT_EQ(uniform.remeshes, 0);
  EXPECT_GT(uniform.shape_error_l1, 5 * adapted.shape_error_l1)  // measured 58x
      << "uniform " << uniform.shape_error_l1 << " adapted " << adapted.shape_error_l1;
}

TEST(TransportLoop, WithoutTheMassCorrectionTheAreaDrifts) {
  TransportSpec t = translated_disc();
  t.mass_correction = false;
  InterfaceSpec fixed = thin_layer();
  fixed.every = 0;
  const TransportResult r = run_transport(square_grid(30, 30), t, fixed);
  EXPECT_GT(r.area_rel_error, 1e-4);  // the interpolations' drift is visible
  EXPECT_LT(r.area_rel_error, 0.2);  // 6.7% on this 30x30 grid
  for (const TransportStep& s : r.history) EXPECT_EQ(s.shift, 0.0);
}

TEST(TransportLoop, MovingNodesKeepEveryMeshValidAndTheInterfaceAsWellFollowed) {
  // the single vortex, short and coarse: stretched and brought back
  TransportSpec t;
  t.phi = {"sqrt((x-0.5)^2+(y-0.75)^2)-0.15"};
  t.velocity = {"-sin(pi*x)^2*sin(2*pi*y)*cos(pi*t)", "sin(pi*y)^2*sin(2*pi*x)*cos(pi*t)"};
  t.dt = 0.05;
  t.t_end = 1;
  t.exact = t.phi;
  t.mass_correction = false;
  t.reinit_every = 5;
  InterfaceSpec s = thin_layer();
  s.every = 5;
  const TransportResult remeshed = run_transport(square_grid(10, 10), t, s);
  s.moving_nodes = true;
  TransportCallbacks cb;
  cb.on_state = [&](const TransportStep& st, const Mesh& mesh, const std::vector<std::vector<double>>&) {
    ASSERT_TRUE(check_mesh(mesh).ok()) << "step " << st.step << ": " << check_mesh(mesh).summary();
  };
  const TransportResult moved = run_transport(square_grid(10, 10), t, s, cb);
  EXPECT_EQ(moved.remeshes + moved.moves, moved.steps);
  EXPECT_GE(moved.moves, 12);  // of 16 steps between remeshings
  EXPECT_EQ(moved.remeshes, 4 + moved.fallbacks);
  EXPECT_LE(moved.area_rel_error, 2 * remeshed.area_rel_error)
      << "moved " << moved.area_rel_error << " remeshed " << remeshed.area_rel_error << " moves " << moved.moves << " fallbacks " << moved.fallbacks;
  EXPECT_LE(moved.shape_error_l1, 2 * remeshed.shape_error_l1)
      << "moved " << moved.shape_error_l1 << " remeshed " << remeshed.shape_error_l1;
}

TEST(TransportLoop, MovingNodesFallBackToRemeshingWhenAMoveWouldInvert) {
  // half a turn in 10 steps about the centre, remeshing every 5: the fade is wider than the
  // domain, the walls' rows shear past inversion, and the steps remesh instead
  TransportSpec t;
  t.phi = {"sqrt((x-0.5)^2+(y-0.75)^2)-0.15"};
  t.velocity = {"-2*pi*(y-0.5)", "2*pi*(x-0.5)"};
  t.dt = 0.05;
  t.t_end = 0.5;
  t.exact = {"sqrt((x-0.5)^2+(y-0.25)^2)-0.15"};
  InterfaceSpec s = thin_layer();
  s.every = 5;
  s.moving_nodes = true;
  TransportCallbacks cb;
  cb.on_state = [&](const TransportStep& st, const Mesh& mesh, const std::vector<std::vector<double>>&) {
    ASSERT_TRUE(check_mesh(mesh).ok()) << "step " << st.step << ": " << check_mesh(mesh).summary();
  };
  const TransportResult r = run_transport(square_grid(10, 10), t, s, cb);
  EXPECT_GT(r.fallbacks, 0);
  EXPECT_EQ(r.remeshes, 2 + r.fallbacks);
  EXPECT_LT(r.shape_error_l1, 1e-3);
}

TEST(TransportLoop, SeveralLevelSetsAreFollowedTogether) {
  // two discs carried apart by the same flow: each keeps its area and shape, the mesh follows both
  TransportSpec t = translated_disc();
  t.phi = {"sqrt((x-0.3)^2+(y-0.5)^2)-0.2", "sqrt((x-0.25)^2+(y-0.85)^2)-0.08"};
  t.velocity[1] = "0";
  t.exact = {"sqrt((x-0.7)^2+(y-0.5)^2)-0.2", "sqrt((x-0.65)^2+(y-0.85)^2)-0.08"};
  const TransportResult both = run_transport(square_grid(10, 10), t, thin_layer());
  ASSERT_EQ(both.phi.size(), 2u);
  ASSERT_EQ(both.shape_errors.size(), 2u);
  EXPECT_NEAR(both.areas_start[1], M_PI * 0.0064, 2e-4);
  EXPECT_LT(both.area_rel_error, 1e-10);
  for (double e : both.shape_errors) EXPECT_LT(e, 1e-4);
  EXPECT_NEAR(both.shape_error_l1, both.shape_errors[0] + both.shape_errors[1], 1e-15);
  // the small disc alone on the same mesh budget: the two-set mesh resolves it as well
  TransportSpec one = t;
  one.phi = {t.phi[1]};
  one.exact = {t.exact[1]};
  const TransportResult small = run_transport(square_grid(10, 10), one, thin_layer());
  EXPECT_GT(both.vertices_mean, small.vertices_mean);
  EXPECT_LT(both.shape_errors[1], 2 * small.shape_error_l1 + 1e-6);
  t.exact = {t.exact[0]};  // one exact for two level sets
  EXPECT_THROW(run_transport(square_grid(4, 4), t, thin_layer()), InputError);
}

TEST(TransportLoop, RefusesBadSpecifications) {
  const Mesh m = square_grid(4, 4);
  TransportSpec t = translated_disc();
  t.dt = 0;
  EXPECT_THROW(run_transport(m, t, thin_layer()), InputError);
  t = translated_disc();
  t.t_end = -1;
  EXPECT_THROW(run_transport(m, t, thin_layer()), InputError);
  InterfaceSpec s = thin_layer();
  s.width = 0;
  EXPECT_THROW(run_transport(m, translated_disc(), s), InputError);
  s = thin_layer();
  s.hmin = 1;
  EXPECT_THROW(run_transport(m, translated_disc(), s), InputError);
  EXPECT_THROW(run_transport(cube_grid(2, 2, 2), translated_disc(), thin_layer()), InputError);
}

}  // namespace
}  // namespace aniso
