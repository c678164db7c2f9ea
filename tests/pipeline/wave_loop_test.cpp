// The wave equation's windows (pipeline/wave_loop.hpp): valid meshes at every step, a window mesh
// closer to a fine reference than a fixed mesh of as many vertices, the energy bookkeeping.
#include "pipeline/wave_loop.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "mesh/check.hpp"
#include "mesh/generate.hpp"

namespace aniso {
namespace {

/// A narrow pulse moving along x for 0.3: the solution's detail travels with it.
WaveSpec moving_pulse() {
  WaveSpec w;
  w.f = "(t < 0.05 ? sin(pi*t/0.1)^2 : 1) * exp(-((x-0.3-t)^2+(y-0.5)^2)/0.0004)/(pi*0.0004)";
  w.solver.dt = 0.01;
  w.solver.source_resolution = 0.02;
  w.t_end = 0.3;
  return w;
}

TEST(WaveLoop, WindowMeshesBeatAFixedMeshOfAsManyVertices) {
  WaveAdaptSpec a;
  a.every = 5;
  a.target = 3000;
  a.hmax = 0.1;
  WaveCallbacks cb;
  cb.on_state = [&](const WaveStepStats& s, const Mesh& mesh, const WaveState& state) {
    ASSERT_TRUE(check_mesh(mesh).ok()) << "step " << s.step << ": " << check_mesh(mesh).summary();
    for (double u : state.u) ASSERT_TRUE(std::isfinite(u)) << "step " << s.step;
  };
  const WaveResult adapted = run_wave(square_grid(10, 10), moving_pulse(), a, cb);
  EXPECT_EQ(adapted.steps, 30);
  EXPECT_EQ(adapted.remeshes, 6);
  EXPECT_GE(adapted.energy_lost_max, -1e-3);  // interpolation may gain a little, never much
  EXPECT_LT(adapted.energy_lost_max, 0.05);
  WaveAdaptSpec fixed;
  fixed.every = 0;
  const int n = static_cast<int>(std::ceil(std::sqrt(adapted.vertices_mean))) - 1;
  const WaveResult uniform = run_wave(square_grid(n, n), moving_pulse(), fixed);
  EXPECT_GE(uniform.vertices_mean, adapted.vertices_mean * 0.95);
  const WaveResult reference = run_wave(square_grid(160, 160), moving_pulse(), fixed);
  const double e_adapted = relative_l2_difference(adapted.mesh, adapted.state.u, reference.mesh, reference.state.u);
  const double e_uniform = relative_l2_difference(uniform.mesh, uniform.state.u, reference.mesh, reference.state.u);
  EXPECT_LT(e_adapted, 0.5 * e_uniform)  // measured 0.017 against 0.15
      << "adapted " << e_adapted << " uniform " << e_uniform;
}

TEST(WaveLoop, TheQuadraticTransferChangesTheEnergyLessThanTheLinearOne) {
  WaveAdaptSpec a;
  a.every = 5;
  a.target = 3000;
  a.hmax = 0.1;
  const WaveResult linear = run_wave(square_grid(10, 10), moving_pulse(), a);
  a.transfer = WaveTransfer::kQuadratic;
  const WaveResult quadratic = run_wave(square_grid(10, 10), moving_pulse(), a);
  EXPECT_GT(linear.energy_lost_total, 0.0);
  // measured: linear loses 2.6%, the quadratic gains 1.7% (its clamped Taylor steepens a little)
  EXPECT_LT(std::fabs(quadratic.energy_lost_total), linear.energy_lost_total)
      << "quadratic " << quadratic.energy_lost_total << " linear " << linear.energy_lost_total;
}

TEST(WaveLoop, RefusesBadSpecifications) {
  const Mesh m = square_grid(4, 4);
  WaveSpec w = moving_pulse();
  w.t_end = 0;
  EXPECT_THROW(run_wave(m, w, {}), InputError);
  WaveAdaptSpec a;
  a.target = 1;
  EXPECT_THROW(run_wave(m, moving_pulse(), a), InputError);
  a = {};
  a.every = -1;
  EXPECT_THROW(run_wave(m, moving_pulse(), a), InputError);
}

}  // namespace
}  // namespace aniso
