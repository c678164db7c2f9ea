#pragma once
/// Time-dependent adaptation for the wave equation, and the heat equation (issue 16): `aniso
/// solve` on a problem file with a "wave" or "heat" section (the solver's TimeEquation).
///
/// Windows of `every` steps. At the start of a window (state (u, v, a) at t on mesh M):
///   1. predict: the window's steps solved on M, the Hessian of u recovered at each;
///   2. the window's metric: the intersection over those steps of |H(u)| (as tensors), scaled by
///      the L^p optimum of hessian_metric_field to the target count — so the mesh resolves u
///      wherever it will be during the window (a moving source does not outrun its refinement);
///   3. the engine adapts M to it; (u, v) at t move to the new mesh (WaveTransfer) and a is set
///      from the equation there (the energy before and after is measured: what the remeshing lost);
///   4. the window solved again on the new mesh.
/// With every = 0 the mesh stays fixed (the reference runs).
#include <functional>
#include <string>
#include <vector>

#include "fem/wave.hpp"
#include "mesh/mesh.hpp"

namespace aniso {

struct WaveSpec {
  std::string f;               ///< the source, an expression of x, y, t
  WaveOptions solver;          ///< c, dt, source_resolution
  double t_end = 0;
};

/// How (u, v) move to a new mesh (the acceleration is then set from the equation).
enum class WaveTransfer {
  /// P1 interpolation: dissipative (2.4–9.6% of the energy over examples/wave.json), the lower L2
  /// error (0.0129 against 0.0160 at 4.4k vertices: the damping also takes dispersion error)
  kLinear,
  /// the recovered quadratic Taylor, clamped: the energy within 1% (−0.7%, −0.3%), L2 higher
  kQuadratic,
};

struct WaveAdaptSpec {
  int every = 5;               ///< steps per window (0: fixed mesh)
  double target = 4000;        ///< triangles of each window's mesh
  double norm = 2;             ///< L^p of the Hessian metric
  double hmin = 0, hmax = 0;   ///< size bounds (0: none / a tenth of the domain)
  double hgrad = 1.5;          ///< gradation of the metric (≤ 0: none)
  int predict_every = 1;       ///< the window's Hessians at every this many steps
  WaveTransfer transfer = WaveTransfer::kLinear;
};

struct WaveStepStats {
  int step = 0;
  double t = 0;
  Index vertices = 0, elements = 0;
  double energy = 0;
  double energy_lost = 0;      ///< relative energy lost by this step's remeshing (0 without one)
  bool remeshed = false;
  double seconds = 0;
};

struct WaveResult {
  Mesh mesh;
  WaveState state;
  std::vector<WaveStepStats> history;
  double vertices_mean = 0;
  Index vertices_max = 0;
  int steps = 0, remeshes = 0;
  double energy_end = 0;
  double energy_lost_max = 0;    ///< the largest relative loss at one remeshing
  double energy_lost_total = 0;  ///< Σ of the losses, relative to the energy at each remeshing
  double dt = 0;
  double seconds = 0;
};

struct WaveCallbacks {
  std::function<void(const WaveStepStats&)> on_step;
  std::function<void(const WaveStepStats&, const Mesh&, const WaveState&)> on_state;
};

/// Runs the loop from rest on the planar triangle mesh `start`. Throws InputError for bad
/// specifications or a mesh that is not planar.
WaveResult run_wave(const Mesh& start, const WaveSpec& wave, const WaveAdaptSpec& adapt,
                    const WaveCallbacks& callbacks = {});

/// ‖u_h − u_ref‖ / ‖u_ref‖ in L2 on the reference mesh, u_h interpolated at its vertices.
double relative_l2_difference(const Mesh& mesh, const std::vector<double>& u, const Mesh& reference,
                              const std::vector<double>& u_reference);

}  // namespace aniso
