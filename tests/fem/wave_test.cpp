// The P1 Newmark wave solver (fem/wave.hpp): exact energy conservation once the source is off,
// second-order convergence on a manufactured solution, a narrow source found on a coarse mesh by
// the adaptive source rule, bad input.
#include "fem/wave.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "mesh/generate.hpp"

namespace aniso {
namespace {

TEST(WaveSolver, KeepsTheEnergyOnceTheSourceIsOff) {
  const Mesh m = square_grid(24, 24);
  WaveOptions o;
  o.dt = 0.01;
  // a pulse at the centre for t < 0.1, then nothing
  const WaveSolver solver(m, "(t < 0.1 ? sin(pi*t/0.1)^2 : 0) * exp(-((x-0.5)^2+(y-0.5)^2)/0.01)", o);
  WaveState s = solver.rest();
  for (int k = 0; k < 10; ++k) solver.step(s);
  const double e0 = solver.energy(s);
  EXPECT_GT(e0, 0);
  for (int k = 0; k < 100; ++k) {
    solver.step(s);
    EXPECT_NEAR(solver.energy(s), e0, 1e-10 * e0) << "step " << k;
  }
  for (Index v : m.edges) EXPECT_EQ(s.u[v], 0.0);  // the Dirichlet condition
}

TEST(WaveSolver, ConvergesAtSecondOrderOnAManufacturedSolution) {
  // u = t³ sin(πx) sin(πy): at rest at t = 0 (u = u_t = u_tt = 0), f = u_tt − Δu
  const std::string f = "(6*t + 2*pi^2*t^3) * sin(pi*x)*sin(pi*y)";
  double previous = 0;
  for (int n : {8, 16, 32}) {
    const Mesh m = square_grid(n, n);
    WaveOptions o;
    o.dt = 0.4 / n;  // dt ∝ h: the error of both orders halves-squared together
    const WaveSolver solver(m, f, o);
    WaveState s = solver.rest();
    while (s.t < 1 - 1e-12) solver.step(s);
    std::vector<double> e(m.n_vertices());
    double norm = 0;
    for (Index i = 0; i < m.n_vertices(); ++i) {
      const double exact = s.t * s.t * s.t * std::sin(M_PI * m.point(i)[0]) * std::sin(M_PI * m.point(i)[1]);
      e[i] = s.u[i] - exact;
      norm += exact * exact;
    }
    const double error = std::sqrt(solver.mass_norm2(e));
    if (previous > 0) {
      EXPECT_GT(previous / error, 3.3) << n;  // second order: 4 per halving
    }
    previous = error;
  }
  EXPECT_LT(previous, 5e-3);
}

TEST(WaveSolver, FindsANarrowSourceBetweenTheQuadraturePointsOfACoarseMesh) {
  // a Gaussian of width 0.01 and mass 1 on 4x4 squares (h = 0.25): the 7-point rule alone misses
  // most of it; the adaptive rule integrates it to its mass
  const Mesh m = square_grid(4, 4);
  const std::string f = "exp(-((x-0.41)^2+(y-0.57)^2)/0.0001)/(pi*0.0001)";
  WaveOptions coarse, adaptive;
  coarse.dt = adaptive.dt = 0.01;
  adaptive.source_resolution = 0.01;
  double mass_coarse = 0, mass_adaptive = 0;
  for (double v : WaveSolver(m, f, coarse).load(0.0)) mass_coarse += v;
  for (double v : WaveSolver(m, f, adaptive).load(0.0)) mass_adaptive += v;
  EXPECT_NEAR(mass_adaptive, 1.0, 0.01);
  EXPECT_GT(std::fabs(mass_coarse - 1.0), 0.3) << mass_coarse;  // what the adaptive rule is for
}

TEST(HeatSolver, ConvergesAtTheSchemesOrderOnAManufacturedSolution) {
  // u = t sin(πx) sin(πy), u(0) = 0: f = u_t − μΔu = (1 + 2π²μ t) sin(πx) sin(πy)
  for (const double theta : {1.0, 0.5}) {
    double previous = 0;
    for (int n : {8, 16, 32}) {
      const Mesh m = square_grid(n, n);
      WaveOptions o;
      o.equation = TimeEquation::kHeat;
      o.mu = 0.1;
      o.theta = theta;
      o.dt = 0.8 / n;
      const WaveSolver solver(m, "(1 + 2*pi^2*0.1*t) * sin(pi*x)*sin(pi*y)", o);
      WaveState s = solver.rest();
      while (s.t < 1 - 1e-12) solver.step(s);
      std::vector<double> e(m.n_vertices());
      for (Index i = 0; i < m.n_vertices(); ++i)
        e[i] = s.u[i] - s.t * std::sin(M_PI * m.point(i)[0]) * std::sin(M_PI * m.point(i)[1]);
      const double error = std::sqrt(solver.mass_norm2(e));
      if (previous > 0) {
        // backward Euler: first order in dt (ratio 2); Crank–Nicolson: second (ratio 4)
        EXPECT_GT(previous / error, theta == 1.0 ? 1.7 : 3.3) << "theta " << theta << " n " << n;
      }
      previous = error;
    }
  }
}

TEST(HeatSolver, DecaysWithoutSource) {
  const Mesh m = square_grid(12, 12);
  WaveOptions o;
  o.equation = TimeEquation::kHeat;
  o.dt = 0.01;
  const WaveSolver solver(m, "(t < 0.05 ? 1 : 0) * exp(-((x-0.5)^2+(y-0.5)^2)/0.01)", o);
  WaveState s = solver.rest();
  for (int k = 0; k < 5; ++k) solver.step(s);
  double previous = solver.energy(s);
  for (int k = 0; k < 20; ++k) {
    solver.step(s);
    EXPECT_LT(solver.energy(s), previous) << k;
    previous = solver.energy(s);
  }
  o.theta = 0.3;
  EXPECT_THROW(WaveSolver(m, "0", o), InputError);
}

TEST(WaveSolver, RefusesBadInput) {
  const Mesh m = square_grid(2, 2);
  WaveOptions o;
  o.dt = 0;
  EXPECT_THROW(WaveSolver(m, "0", o), InputError);
  o.dt = 0.1;
  o.c = -1;
  EXPECT_THROW(WaveSolver(m, "0", o), InputError);
  o.c = 1;
  EXPECT_THROW(WaveSolver(m, "sin(", o), InputError);
  EXPECT_THROW(WaveSolver(m, "s", o), InputError);
  EXPECT_THROW(WaveSolver(cube_grid(1, 1, 1), "0", o), InputError);
  const WaveSolver ok(m, "x*t", o);
  WaveState s = ok.rest();
  s.u.pop_back();
  EXPECT_THROW(ok.step(s), InputError);
}

}  // namespace
}  // namespace aniso
