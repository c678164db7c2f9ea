#pragma once
/// The parametric route to a surface (`aniso adapt --parametric "X; Y; Z" --domain u0 u1 v0 v1
/// --hausd D`): the parameter rectangle is meshed by the planar engine to the metric that makes
/// edges unit on the surface and within the Hausdorff bound, then mapped to R³.
///
/// At (u, v), with J = [X_u X_v] and the unit normal n: the principal curvatures and directions
/// from the two fundamental forms (II w = κ I w, t = J w), the curvature metric M₃ of
/// metric/curvature_metric.hpp in the tangent plane, and its pull-back M = Jᵀ M₃ J to the
/// parameter plane: a parameter edge e has length sqrt(eᵀ M e) = the length of J e on the
/// surface in M₃ (the first fundamental form carries the surface's stretching, the second its
/// bending). After the metric's work, triangles whose image strays beyond D from the surface
/// (measured from the image of their parameter points, an upper bound of the distance) are split.
/// Works for height fields (X = u, Y = v, Z = h(u, v)) and any regular, non-periodic patch.
#include <limits>
#include <string>

#include "adapt/adapt.hpp"
#include "adapt/adapt_surface.hpp"
#include "adapt/summary.hpp"
#include "core/log.hpp"
#include "mesh/mesh.hpp"

namespace aniso {

struct ParametricOptions {
  std::string x, y, z;  ///< the components, expressions of u and v
  double u0 = 0, u1 = 1, v0 = 0, v1 = 1;
  double hausd = 0;         ///< absolute when > 0, else hausd_rel × the diagonal of the image's box
  double hausd_rel = 1e-3;
  double hmin = 0, hmax = std::numeric_limits<double>::infinity();  ///< on the surface (inf: a tenth of the diagonal)
  bool iso = false;
  double split_length = 1.4142135623730951;
  int start_cells = 16;  ///< the start mesh: this many squares per side of the rectangle
  bool check_each_phase = false;
  Log log;
};

struct ParametricResult {
  Mesh mesh;    ///< the surface mesh in R³ (boundary edges with refs 1 v = v0, 2 u = u1, 3 v = v1, 4 u = u0)
  Mesh plane;   ///< the same mesh in the parameter plane
  MeshSummary after;  ///< in the pulled-back metric
  AdaptResult engine;
  double hausd = 0;
  SurfaceDistance distance;  ///< to the exact surface (nearest points by Gauss–Newton in (u, v))
  std::string unmet;
};

/// Throws InputError on a bad expression (one that reads x, y or z), an empty domain, or a
/// singular point (X_u × X_v = 0) of the parametrisation.
ParametricResult adapt_parametric(const ParametricOptions& options);

/// "X; Y; Z" into its three components (InputError naming --parametric otherwise).
void split_parametric(const std::string& text, ParametricOptions& options);

}  // namespace aniso
