#pragma once
/// Transport by characteristics (semi-Lagrangian), P1 on planar triangle meshes and tetrahedral
/// meshes (issue 16).
///
/// The transport equation ∂φ/∂t + v·∇φ = 0 keeps φ constant along the trajectories of v, so
///   φ(x, t + dt) = φ(X(t; x, t + dt), t),
/// X the foot of the characteristic through x at t + dt, found by integrating dX/ds = v(X, s)
/// backwards from s = t + dt to t (classical Runge–Kutta 4, `substeps` steps). The value at the
/// foot is the P1 interpolant of φ(·, t) on the mesh that holds it, located by the walk of
/// P1Interpolator (TetInterpolator in 3D). The scheme is unconditionally stable (no CFL bound: a value is interpolated,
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

/// A velocity field of the plane or of space: 2 or 3 expressions of x, y (, z) and the time t
/// (a parameter).
class VelocityField {
 public:
  /// Parses the components (2 or 3); throws InputError naming `who` and the component.
  explicit VelocityField(const std::vector<std::string>& components, const std::string& who = "velocity");
  /// The planar field (vx, vy).
  VelocityField(const std::string& vx, const std::string& vy, const std::string& who = "velocity")
      : VelocityField(std::vector<std::string>{vx, vy}, who) {}
  int dim() const { return static_cast<int>(component_.size()); }
  /// v(p, t) (length per time; p has dim() coordinates; the third component 0 in the plane).
  std::array<double, 3> at(const double* p, double t) const;
  /// The foot X(t_end − dt) of the trajectory through p at t_end (RK4 in `substeps` steps).
  std::array<double, 3> foot(const double* p, double t_end, double dt, int substeps) const;
  const std::string& text(int k) const { return component_[k].text(); }

 private:
  // evaluation sets the parameter t: mutable so that a const field can be evaluated (not
  // thread-safe; a field per thread)
  mutable std::vector<Expression> component_;
};

/// φ(·, t + dt) at `points` (stride: the velocity's dimension): the P1 field `phi` of
/// `from.mesh()` at t, read at the feet of the characteristics through the points at t + dt.
/// `Interpolator` is P1Interpolator (planar) or TetInterpolator, of the velocity's dimension.
template <class Interpolator>
std::vector<double> characteristics_step(const Interpolator& from, const std::vector<double>& phi,
                                         const std::vector<double>& points, const VelocityField& velocity,
                                         double t, double dt, int substeps = 4);

}  // namespace aniso
