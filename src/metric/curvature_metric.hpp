#pragma once
/// The curvature metric of a surface for a Hausdorff bound: the sizes under which a piecewise
/// linear surface stays within a distance D of the smooth one.
///
/// A chord of length h across a normal section of curvature κ strays κh²/8 from it; a triangle of
/// a surface curved by κ₁, κ₂ strays most inside. With the sizes
///   h_i = sqrt(c · D / |κ_i|)   along the principal directions t_i,
/// the surface is, in the metric's unit coordinates ξ, the paraboloid (c·D/2)(±ξ₁² ± ξ₂²): a
/// triangle with unit edges strays c·D/6 where the surface is convex (at its centroid), about a
/// quarter less on a saddle (the edges' midpoints, c·D/8), and the longest triangles a unit mesh
/// keeps (edges near √2) twice that. So c is a trade: small, every triangle is within D and most
/// far within; large, fewer triangles and the largest stray. The surface pipeline takes the large
/// c and splits the few triangles that stray beyond D afterwards (adapt_surface.cpp), which
/// measured fewer triangles at the same bound: on the torus R = 1, r = 0.25 at D = 1e-3, c = 4
/// alone made 8684 triangles at 1.17e-3, c = 3.3 alone 10734 at 1.0e-3, c = 4.5 (saddles ×1.4)
/// with the splits 7832 at 1.0e-3 (the independent checker's distance, both ways).
/// The normal direction gets the smaller size. Sizes are clipped to [hmin, hmax] (a plane or a
/// cylinder's axis has no curvature); `iso` takes the smaller size in both directions.
#include <limits>

#include "core/vec.hpp"

namespace aniso {

/// Principal curvatures and directions at a point of a surface: κ[i] along the unit tangent
/// dir[i], signed with respect to `normal` (κ > 0: the surface bends away from the normal).
struct SurfaceCurvature {
  Vec3 normal;
  double kappa[2] = {0, 0};
  Vec3 dir[2];
};

struct CurvatureMetricOptions {
  double hausd = 1e-3;  ///< the bound D (mesh units)
  double hmin = 0;
  double hmax = std::numeric_limits<double>::infinity();
  bool iso = false;
  double max_aspect = std::numeric_limits<double>::infinity();  ///< the larger size at most this × the smaller
  double factor = 4.5;         ///< c above
  double saddle_factor = 1.4;  ///< c is multiplied by this where κ₁κ₂ < 0
};

/// The options of a bound `hausd` on a surface whose bounding box has this diagonal: hmax, when
/// not given (not finite), a tenth of the diagonal.
inline CurvatureMetricOptions curvature_options(double hausd, double hmin, double hmax, bool iso, double diagonal) {
  CurvatureMetricOptions o;
  o.hausd = hausd;
  o.hmin = hmin;
  o.hmax = hmax < std::numeric_limits<double>::infinity() ? hmax : 0.1 * diagonal;
  o.iso = iso;
  return o;
}

/// The size along a principal direction of curvature kappa.
double curvature_size(double kappa, const CurvatureMetricOptions& options);
/// The metric (1/length², 3×3) of the sizes above at a point with curvature k.
Sym3 curvature_metric(const SurfaceCurvature& k, const CurvatureMetricOptions& options);

}  // namespace aniso
