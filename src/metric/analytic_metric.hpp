#pragma once
/// Metrics given in closed form and sampled at the vertices of a mesh: principal sizes along
/// axes, or the tensor itself, each entry an expression of x, y (z). This is `aniso metric
/// --sizes/--tensor`; the analytic fields of the benchmark cases (linear, rotated, polar-1, ...)
/// are written this way, so the adapt → re-sample cycles of the reference protocol run with
/// Aniso alone.
///
/// Sizes are lengths: a size h along the unit axis u means uᵀ M u = 1/h² (ellipse.hpp), and
///   M = Σ_i u_i u_iᵀ / h_i²,   u_i orthonormal.
/// The axes come from one of
///   - nothing: the coordinate axes (h_1 along x, h_2 along y, h_3 along z);
///   - an angle θ (radians): 2D u_1 = (cos θ, sin θ), u_2 = (−sin θ, cos θ), the ellipse of
///     metric_from_ellipse(); 3D the same two turned about z, u_3 = z (fields with an axis,
///     such as UGAWG's polar ones, θ = atan2(y, x));
///   - direction vectors, which need not be unit: 2D d_1 (u_2 is u_1 turned by +90°); 3D d_1
///     and d_2, made orthonormal here (Gram–Schmidt: u_2 along the part of d_2 normal to u_1,
///     u_3 = u_1 × u_2), so a user writes the radial direction as (x, y, 0) without dividing.
/// A tensor is given in the Medit order, m11 m12 m22 (2D), m11 m12 m22 m13 m23 m33 (3D).
///
/// Errors are the user's (InputError), named by the option of `aniso metric` the expression came
/// from (--sizes, --angle, --axes, --tensor), its position, the vertex (1-based) and its
/// coordinates: a value that is not finite, a size ≤ 0, a zero or parallel direction, a tensor
/// that is not positive definite.
#include <array>
#include <vector>

#include "core/vec.hpp"
#include "expr/expr.hpp"
#include "mesh/mesh.hpp"

namespace aniso {

/// Orthonormal axes from directions. 2D: u_0 = d0/|d0|, u_1 = u_0 turned by +90° (d1 unused).
/// 3D: u_0 = d0/|d0|, u_1 = the part of d1 normal to u_0, normalised, u_2 = u_0 × u_1.
/// Returns false (axes untouched) when an entry is not finite, d0 is zero, or (3D) d1 is
/// parallel to d0 (its normal part under 1e-12 |d1|).
template <int D>
bool axes_from_directions(const Vec<D>& d0, const Vec<D>& d1, std::array<Vec<D>, D>* axes);

/// The axes turned by θ (radians) about z: (cos θ, sin θ), (−sin θ, cos θ), and z in 3D.
template <int D>
std::array<Vec<D>, D> axes_from_angle(double theta);

/// What `aniso metric --sizes/--tensor` evaluates. Either `sizes` (D expressions, lengths) with
/// at most one of `angle` (one expression, radians) and `directions` (2D: 2 expressions, d1;
/// 3D: 6, d1 then d2), or `tensor` (sym_size(D) expressions, Medit order) alone.
struct AnalyticMetric {
  std::vector<Expression> sizes;
  std::vector<Expression> angle;
  std::vector<Expression> directions;
  std::vector<Expression> tensor;
};

/// The metric at every vertex of `mesh` (planar, dim 2, or volume, dim 3): stride sym_size(dim),
/// 1/length². Throws InputError for a malformed spec (wrong counts, both an angle and directions,
/// sizes and a tensor, z read on a planar mesh) and for bad values, as described above.
std::vector<double> analytic_metric_field(const Mesh& mesh, const AnalyticMetric& spec);

}  // namespace aniso
