#pragma once
/// Level-set transport with interface-adapted meshes: `aniso solve` on a problem file with a
/// "transport" section (issue 16; docs/problems.md).
///
/// The level set φ (negative inside) is carried by a velocity field v(x, y, t) (v(x, y, z, t) on a
/// tetrahedral mesh: the same loop, the cells tetrahedra, the zero set triangles) by
/// characteristics (fem/characteristics.hpp), re-initialised to a signed distance every few
/// steps (fem/level_set.hpp), and the mesh follows the interface:
///
///   start: the initial mesh adapted `initial_cycles` times to the interface metric of φ₀;
///   every `every` steps (the remeshing step n):
///     1. predict φ at t + j·dt, j = 1..every, on the current mesh (one characteristics read each);
///     2. the window metric: the intersection over j of the interface metric of Coupez
///        (metric/interface_metric.hpp: P layers across the width 4ε, background size hmax)
///        with a curvature term, |∇²φ|/(8 e) in the band, so that the P1 interpolation error
///        of φ stays about e along curved parts and at corners, where the interface metric alone
///        leaves the tangential size at hmax;
///     3. the engine adapts the current mesh to it (the interface cannot leave its refined band
///        before the next remeshing);
///     4. φ at t + dt on the new mesh straight from the old one: the new vertices' feet are
///        located in the old mesh — the transfer and the transport step are one interpolation;
///   other steps: a characteristics step on the same mesh — or, with `moving_nodes`, the vertices
///     near the interface moved along the flow (forward RK4 trajectories) keeping their values,
///     which is the transport itself without an interpolation, the move fading out away from the
///     interface and near the walls (move_with_flow in the .cpp); when a moved triangle would
///     invert, the step remeshes instead;
///   after each step: re-initialisation (every `reinit_every` steps), then the mass correction
///   (a uniform shift of φ restoring the initial enclosed area, when `mass_correction`).
///
/// The shape error at the end is ∫|H(φ_h) − H(φ_exact)| when the exact final level set is given.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "mesh/mesh.hpp"

namespace aniso {

struct TransportSpec {
  /// φ₀ of each level set, expressions of x, y (negative inside); several level sets are
  /// carried together (a multidomain problem: the mesh follows every interface, the window
  /// metric being the intersection of theirs)
  std::vector<std::string> phi;
  std::vector<std::string> velocity;  ///< v: one expression of x, y (, z) and t per coordinate
  double dt = 0, t_end = 0;      ///< time step (rounded so that whole steps reach t_end), final time
  int substeps = 4;              ///< RK4 steps per characteristic foot
  int reinit_every = 1;          ///< steps between re-initialisations (0: never)
  bool mass_correction = true;   ///< restore the initial area after each step
  /// φ at t_end of each level set, for the shape error: empty, or one per level set ("" for none)
  std::vector<std::string> exact;
};

struct InterfaceSpec {
  int every = 1;           ///< steps between remeshings (0: the mesh stays fixed)
  double width = 0;        ///< ε (length): half width of the smoothed Heaviside
  double layers = 4;       ///< P: elements across the layer 4ε
  double hmax = 0;         ///< background size (0: a tenth of the domain's extent)
  double hmin = 0;         ///< smallest size (0: none)
  double curvature_error = 0;  ///< e (length) of the curvature term (0: none)
  double band = 0;         ///< re-initialisation band (length; 0: 12 ε + the distance moved over `every` steps)
  int initial_cycles = 4;  ///< adaptations to φ₀ before the first step
  /// Between remeshings the vertices move with the flow instead of staying (`--moving-nodes`);
  /// the remeshing then targets the interface one step ahead only, as the refined band travels
  /// with the interface afterwards.
  bool moving_nodes = false;
};

struct TransportStep {
  int step = 0;            ///< 0: the initial state
  double t = 0;
  Index vertices = 0, elements = 0;
  double area = 0;         ///< of {φ < 0} (its volume in 3D), summed over the level sets
  std::vector<double> areas;  ///< per level set
  double shift = 0;        ///< the mass correction's largest shift this step (over the level sets)
  bool remeshed = false;
  bool moved = false;      ///< the vertices moved with the flow (moving_nodes)
  double seconds = 0;      ///< wall time since the start
};

struct TransportResult {
  Mesh mesh;
  std::vector<std::vector<double>> phi;  ///< per level set, at the vertices
  std::vector<TransportStep> history;  ///< the initial state, then one per step
  double area_start = 0, area_end = 0;  ///< summed over the level sets
  double area_rel_error = 0;            ///< the largest over the level sets
  std::vector<double> areas_start, areas_end;
  /// Σ over the level sets with an exact final level set; −1 when none has one
  double shape_error_l1 = -1;
  std::vector<double> shape_errors;     ///< per level set (−1 without an exact one)
  double vertices_mean = 0;            ///< over the steps' meshes (the initial one excluded)
  Index vertices_max = 0;
  int steps = 0, remeshes = 0;
  int moves = 0;      ///< steps whose vertices moved with the flow
  int fallbacks = 0;  ///< moves refused (a triangle would invert) and remeshed instead
  double dt = 0;                       ///< the step used
  double seconds = 0;
};

struct TransportCallbacks {
  std::function<void(const TransportStep&)> on_step;
  /// Called with the mesh and the level sets after each step (and the initial state, step 0).
  std::function<void(const TransportStep&, const Mesh&, const std::vector<std::vector<double>>&)> on_state;
};

/// Runs the transport on `start`, a planar triangle mesh or a tetrahedral mesh (the velocity
/// with as many components as the mesh has coordinates). Throws InputError for bad
/// specifications (named by their keys), or another kind of mesh.
TransportResult run_transport(const Mesh& start, const TransportSpec& transport, const InterfaceSpec& interface,
                              const TransportCallbacks& callbacks = {});

/// The window metric of step 2 above for the level sets on `mesh` at t (n_vertices * 3).
std::vector<double> transport_window_metric(const Mesh& mesh, const std::vector<std::vector<double>>& phi, double t, double dt,
                                            const TransportSpec& transport, const InterfaceSpec& interface);

/// One human-readable line of a step's stats.
std::string transport_step_line(const TransportStep& s, double area_start);

}  // namespace aniso
