#pragma once
/// The P1 interpolation error of a known function on a planar triangle mesh or a tetrahedral
/// mesh: f − Πf, Πf the piecewise linear interpolant of the vertex values f(x_i). (In 3D the same
/// lattices on the tetrahedra, (m+1)(m+2)(m+3)/6 points, and the quadrature without subdivision.)
///
/// Sampling (why it is dense): f − Πf vanishes at the vertices and, for a steep f on a coarse or
/// stretched element, peaks anywhere inside it, so a few points per element miss most of the max.
///   - max: every element is sampled on the barycentric lattice of order m (the points
///     (i, j, k)/m, i + j + k = m: (m+1)(m+2)/2 points with the vertices and m − 1 points per edge
///     included; default m = 8, 45 points). The `refine_worst` elements with the largest lattice
///     error are then sampled again with order `refine_order` (default 48, 1225 points), so the
///     reported max is within a few % of the supremum for smooth f. The max is a lower bound of the
///     L∞ norm, like any sampling.
///   - L2 and H1 semi-norm: the quadrature of the fem layer (p1_error, fem/norms.hpp): a rule exact
///     for polynomials of degree `quadrature_degree` (default 8) on each of the s² sub-triangles
///     of the regular s-subdivision of every element (default s = 2: 100 points per element). The
///     H1 semi-norm needs ∇f (exact from an Expression; absent for a callable without gradient:
///     then NaN).
/// Units: max and l2·|Ω|^(−1/2) in units of f; h1_semi in f/length · length (√∫|∇e|²).
#include <functional>
#include <string>
#include <vector>

#include "core/types.hpp"
#include "expr/expr.hpp"
#include "mesh/mesh.hpp"

namespace aniso {

/// A function of the position (2 coordinates for planar meshes) with an optional exact gradient.
struct PlanarFunction {
  std::function<double(const double* x)> value;
  std::function<void(const double* x, double* grad)> gradient;  ///< may be empty
  std::string description;                                      ///< for messages

  /// Value and exact gradient of an Expression of (x, y), or of (x, y, z) with dim 3.
  static PlanarFunction from_expression(const Expression& e, int dim = 2);
};

struct InterpolationErrorOptions {
  int lattice_order = 8;       ///< m ≥ 1 of the max-error lattice on every element
  int refine_worst = 64;       ///< elements re-sampled more finely (0: none)
  int refine_order = 48;       ///< lattice order of the re-sampling
  int quadrature_degree = 8;   ///< L2 / H1 rule degree (0..60)
  int subdivisions = 2;        ///< s ≥ 1: sub-triangles per element side for L2 / H1
  bool norms = true;           ///< false: the max only (no quadrature)
};

struct InterpolationError {
  double max = 0;          ///< max |f − Πf| over the sample points (units of f)
  double l2 = 0;           ///< ‖f − Πf‖_L2(Ω)
  double h1_semi = 0;      ///< ‖∇(f − Πf)‖_L2(Ω); NaN without a gradient
  double max_point[3]{};   ///< where the max was found (2 or 3 coordinates)
  Index worst_element = kNone;
  long samples = 0;        ///< points evaluated for the max
};

/// The interpolation error of f on a planar triangle or tetrahedral mesh. Throws InputError for another kind of
/// mesh, bad options, or when f is not finite at a vertex or sample point (naming it).
InterpolationError interpolation_error(const Mesh& mesh, const PlanarFunction& f,
                                       const InterpolationErrorOptions& options = {});

/// f at every vertex (n_vertices values). Throws InputError naming the first vertex (1-based)
/// where f is not finite.
std::vector<double> sample_at_vertices(const Mesh& mesh, const PlanarFunction& f);

/// The barycentric lattice of order m ≥ 1 on a triangle: (m+1)(m+2)/2 points, stride 3.
/// `interior_and_edges_only` drops the three vertices.
std::vector<double> barycentric_lattice(int m, bool interior_and_edges_only = false);

/// Per element, the largest |f − Πf| over the lattice of order m (vertices excluded; Πf from
/// `vertex_values`). n_triangles values.
std::vector<double> element_max_errors(const Mesh& mesh, const std::vector<double>& vertex_values,
                                       const PlanarFunction& f, int m);

}  // namespace aniso
