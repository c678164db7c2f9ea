#pragma once
/// Transport by characteristics (semi-Lagrangian), P1 on planar triangle meshes (issue 16).
///
/// The transport equation ∂φ/∂t + v·∇φ = 0 keeps φ constant along the trajectories of v, so
///   φ(x, t + dt) = φ(X(t; x, t + dt), t),
/// X the foot of the characteristic through x at t + dt, found by integrating dX/ds = v(X, s)
/// backwards from s = t + dt to t (classical Runge–Kutta 4, `substeps` steps). The value at the
/// foot is the P1 interpolant of φ(·, t) on the mesh that holds it, located by the walk of
/// P1Interpolator. The scheme is unconditionally stable (no CFL bound: a value is interpolated,
/// never extrapolated), and exact where φ is linear; its error is that of the interpolation at
/// the feet, once per step — so a larger dt means fewer interpolations, and the points of a new
/// mesh take their values from the old one in the same single interpolation.
/// Feet outside the domain (inflow) take the value at their projection on the mesh.
#include <array>
#include <string>
#include <vector>

#include "expr/expr.hpp"
#include "fem/transfer.hpp"
#include "mesh/mesh.hpp"

namespace aniso {

/// A planar velocity field: two expressions of x, y and the time t (a parameter).
class VelocityField {
 public:
  /// Parses the two components; throws InputError naming `who` and the component.
  VelocityField(const std::string& vx, const std::string& vy, const std::string& who = "velocity");
  /// v(p, t) (length per time).
  std::array<double, 2> at(const double* p, double t) const;
  /// The foot X(t_end − dt) of the trajectory through p at t_end (RK4 in `substeps` steps).
  std::array<double, 2> foot(const double* p, double t_end, double dt, int substeps) const;
  const std::string& text(int k) const { return component_[k].text(); }

 private:
  // evaluation sets the parameter t: mutable so that a const field can be evaluated (not
  // thread-safe; a field per thread)
  mutable std::array<Expression, 2> component_;
};

/// φ(·, t + dt) at `points` (stride 2): the P1 field `phi` of `from.mesh()` at t, read at the feet
/// of the characteristics through the points at t + dt.
std::vector<double> characteristics_step(const P1Interpolator& from, const std::vector<double>& phi,
                                         const std::vector<double>& points, const VelocityField& velocity,
                                         double t, double dt, int substeps = 4);

}  // namespace aniso
