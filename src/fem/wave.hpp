#pragma once
/// The P1 wave equation on a planar triangle mesh (issue 16):
///   u_tt − c² Δu = f(x, y, t) in Ω,   u = 0 on the boundary edges,   u = u_t = 0 at t = 0,
/// in time by the implicit Newmark scheme with β = 1/4, γ = 1/2 (average acceleration):
///   ũ = u + dt v + dt²/4 a,  ṽ = v + dt/2 a,
///   (M + c² dt²/4 K) a' = F(t + dt) − c² K ũ,
///   u' = ũ + dt²/4 a',  v' = ṽ + dt/2 a',
/// M the consistent P1 mass matrix, K the stiffness matrix, F_i = ∫ f φ_i. Unconditionally stable
/// (no CFL bound: the step is chosen for accuracy), second order, and without source it keeps
/// the discrete energy E = ½ vᵀMv + ½ c² uᵀKu exactly (up to the solver's round-off), so that
/// the energy a remeshing loses is measurable as such. The matrix is factored once per mesh
/// (simplicial LDLᵀ).
#include <memory>
#include <string>
#include <vector>

#include "expr/expr.hpp"
#include "mesh/mesh.hpp"

namespace aniso {

/// The heat equation u_t − μΔu = f (same boundary and initial conditions) is solved by the same
/// class with `equation = kHeat`: the θ-scheme (M + θ dt μ K) u' = (M − (1−θ) dt μ K) u +
/// dt (θ F(t + dt) + (1−θ) F(t)) — θ = 1 backward Euler (L-stable, the default), θ = 1/2
/// Crank–Nicolson — its "energy" being ½ uᵀMu; v and a stay zero.
enum class TimeEquation { kWave, kHeat };

/// The state at time t: displacement, velocity, acceleration at every vertex.
struct WaveState {
  double t = 0;
  std::vector<double> u, v, a;
};

struct WaveOptions {
  TimeEquation equation = TimeEquation::kWave;
  double c = 1;           ///< wave speed
  double mu = 1;          ///< diffusivity (heat)
  double theta = 1;       ///< θ in [1/2, 1] (heat)
  double dt = 0;          ///< time step (> 0)
  /// Triangles larger than this (longest edge) integrate the source adaptively — the 7-point rule
  /// on the triangle against the same on its four halves, halving again (up to 4 levels, 256
  /// pieces) where they disagree — so that a narrow source (a Gaussian of width w: give about w)
  /// is not missed by a coarse mesh; 0: the 7-point rule on every triangle as it is.
  double source_resolution = 0;
};

class WaveSolver {
 public:
  /// `source` is an expression of x, y and the parameter t. Throws InputError for a mesh that is
  /// not planar, a degenerate triangle, dt ≤ 0, c ≤ 0, or a source without the parameter t
  /// that fails to parse.
  WaveSolver(const Mesh& mesh, const std::string& source, const WaveOptions& options);
  ~WaveSolver();
  WaveSolver(const WaveSolver&) = delete;
  WaveSolver& operator=(const WaveSolver&) = delete;

  /// The state at rest at time t on this mesh.
  WaveState rest(double t = 0) const;
  /// Advances `s` by one step dt (sizes checked: InputError).
  void step(WaveState& s) const;
  /// Sets the acceleration from the equation at s.t: M a = F(t) − c² K u (a state moved to this
  /// mesh has u and v of its own but an acceleration that must agree with them).
  void equilibrate(WaveState& s) const;
  /// The load vector F_i = ∫ f(·, time) λ_i (n_vertices; Σ F_i = ∫ f).
  std::vector<double> load(double time) const;
  /// ½ vᵀMv + ½ c² uᵀKu (heat: ½ uᵀMu).
  double energy(const WaveState& s) const;
  /// ∫ w² (the P1 mass norm squared) of a vertex field.
  double mass_norm2(const std::vector<double>& w) const;
  const Mesh& mesh() const { return mesh_; }

 private:
  static constexpr int kMaxSourceDepth = 4;
  void step_heat(WaveState& s) const;
  /// Adds ∫ f λ_i over a piece of triangle v to moments; returns ∫ f over it.
  double integrate_source(const Index* v, const double (*corner)[3], double area, int depth, double tolerance,
                          double* moments) const;
  struct Impl;
  const Mesh& mesh_;
  WaveOptions options_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace aniso
