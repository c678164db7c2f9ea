#pragma once
/// Error measures of a P1 field u_h against a reference u, and the stretching measure σmax.
///
///   l2_squared      = ∫_Ω (u_h − u)² dx          (the benchmark's e_tot: squared, not its root)
///   l2              = √l2_squared                (the L2 norm of the error)
///   h1_semi_squared = ∫_Ω |∇u_h − ∇u|² dx,  h1_semi = √h1_semi_squared
///
/// Each cell is integrated with simplex_rule(d, degree) (default degree 8: 25 points per
/// triangle, 125 per tetrahedron), optionally on the s² sub-triangles of its regular
/// subdivision (triangles only). u_h is the P1 interpolant of the vertex values, exactly.
///
/// Against a reference that is itself a P1 field on another mesh (a fine solution), each
/// quadrature point of the mesh of u_h is located in the reference mesh (walk from the previous
/// point's triangle, transfer.hpp), u and ∇u are taken there (∇u is constant per reference
/// triangle). The integrand is then only piecewise smooth inside a cell (the reference mesh's
/// edges cross it), so the rule is not exact; subdivision is the remedy.
#include <functional>
#include <vector>

#include "core/types.hpp"
#include "expr/expr.hpp"
#include "fem/coefficient.hpp"
#include "mesh/mesh.hpp"

namespace aniso {

/// ∇u at x: writes `dim` components to grad.
using PointGradient = std::function<void(const double* x, double* grad)>;

struct ErrorOptions {
  int degree = 8;        ///< quadrature degree per (sub-)cell
  int subdivisions = 1;  ///< s >= 1: integrate on s² sub-triangles (triangle meshes only)
};

struct ErrorNorms {
  double l2_squared = 0;       ///< ∫ (u_h − u)², units of u² · length^d
  double l2 = 0;
  double h1_semi_squared = 0;  ///< ∫ |∇(u_h − u)|², NaN when no reference gradient was given
  double h1_semi = 0;
  double max_point_error = 0;  ///< max |u_h − u| over the quadrature points (not the L∞ norm)
  double measure = 0;          ///< Σ |K|, the area or volume integrated
};

/// Errors of u_h (one value per vertex) against the exact Expression u (gradient from its exact
/// derivatives), on a planar triangle or tetrahedral mesh. Throws InputError on a wrong mesh
/// kind or u_h size, degree outside [0, 60], subdivisions < 1 or > 1 on tetrahedra.
ErrorNorms p1_error(const Mesh& mesh, const std::vector<double>& uh, const Expression& exact,
                    const ErrorOptions& options = {});

/// The same with callables; `gradient` may be empty (h1 fields are then NaN).
ErrorNorms p1_error(const Mesh& mesh, const std::vector<double>& uh, const PointFunction& exact,
                    const PointGradient& gradient, const ErrorOptions& options = {});

/// Errors of u_h on `mesh` against the P1 field `reference` (one value per vertex) of
/// `reference_mesh`, both planar triangle meshes or both tetrahedral (located by the 3D walk),
/// integrated over the cells of `mesh` (see above). Points of `mesh` outside `reference_mesh`
/// take the value at their closest point of it.
ErrorNorms p1_error_vs_p1(const Mesh& mesh, const std::vector<double>& uh, const Mesh& reference_mesh,
                          const std::vector<double>& reference, const ErrorOptions& options = {});

/// Element stretching over Mesh::triangles (the cells of a planar or surface mesh): the ratio of
/// the longest edge L to the height on it, L / (2A/L) = L²/(2A). 2/√3 ≈ 1.155 for an equilateral
/// triangle, 2 for the right isosceles one; +inf for a zero-area triangle.
struct StretchingStats {
  double max = 0;         ///< σmax
  double mean = 0;        ///< arithmetic mean over the triangles
  Index worst = kNone;    ///< a triangle reaching the max
  Index n_triangles = 0;
};

/// σ of every triangle (n_triangles). Throws InputError on bad sizes or indices.
std::vector<double> triangle_stretching(const Mesh& mesh);
/// Max and mean of triangle_stretching (zeros when there is no triangle).
StretchingStats stretching_stats(const Mesh& mesh);

}  // namespace aniso
