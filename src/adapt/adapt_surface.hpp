#pragma once
/// Library entry point of surface remeshing (`aniso adapt SURFACE.mesh [--surface F] --hausd D`):
/// a triangulated surface in R³ adapted by the one engine (MetricModel<2, 3>, the surface's
/// boundary rules of boundary_curve.hpp) to the curvature metric of its geometry, so that it
/// stays within D of it with as few triangles as the metric allows. The geometry is the exact
/// implicit F = 0 when given (surface_geometry.hpp), else the input made smooth
/// (discrete_surface.hpp: its PN patches, with ridges kept).
///
/// Steps: validate the surface (surface_check.hpp), project its vertices onto F = 0, the
/// curvature metric (metric/curvature_metric.hpp) sampled wherever the engine asks, adapt, split
/// the triangles that still stray beyond D, and measure the result against the geometry both
/// ways (SurfaceDistance).
#include <limits>
#include <string>
#include <vector>

#include "adapt/adapt.hpp"
#include "adapt/summary.hpp"
#include "core/log.hpp"
#include "core/timer.hpp"
#include "mesh/mesh.hpp"

namespace aniso {

struct SurfaceAdaptOptions {
  /// The implicit F(x, y, z) of the exact surface F = 0; empty: the input mesh is the geometry.
  std::string surface;
  /// The Hausdorff bound: absolute when > 0, else hausd_rel times the bounding-box diagonal.
  double hausd = 0;
  double hausd_rel = 1e-3;
  double hmin = 0;
  double hmax = std::numeric_limits<double>::infinity();  ///< inf: a tenth of the diagonal
  bool iso = false;
  double max_aspect = std::numeric_limits<double>::infinity();  ///< --aspect-max
  double hgrad = 1.3;  ///< gradation β of the sizes over the input (≤ 0: none); see adapt_surface.cpp
  double split_length = 1.4142135623730951;  ///< as AdaptToMetricOptions::split_length
  /// A metric at the input's vertices (3×3, Medit order; SPD), or empty: intersected with the
  /// curvature metric (the bound holds whatever the metric), interpolated log-Euclidean over the
  /// nearest input triangle. Its sizes are read in the tangent plane.
  std::vector<double> metric;
  double angle_deg = 45.0;
  bool detect_angles = true;
  bool check_each_phase = false;
  std::string mesh_source = "input mesh";
  Log log;
};

/// The distance between a surface mesh and the exact surface, both ways: from 15 barycentric
/// samples of every triangle to the surface (max, mean), and from the surface back to the mesh
/// (the samples' projections onto the surface, each to the nearest of its triangle and that
/// triangle's neighbours); and the largest angle between a triangle's normal and the surface's
/// at its centroid.
struct SurfaceDistance {
  double to_surface_max = 0, to_surface_mean = 0, to_mesh_max = 0;
  double normal_angle_max_deg = 0;
  double hausdorff() const { return std::max(to_surface_max, to_mesh_max); }
};

struct SurfaceAdaptResult {
  Mesh mesh;
  std::vector<double> metric;  ///< 3×3 per vertex (Medit order)
  MeshSummary before, after;
  AdaptResult engine;
  PhaseTimes times;
  double hausd = 0;  ///< the bound used (absolute)
  SurfaceDistance before_distance, after_distance;
  std::string unmet;
};

SurfaceAdaptResult adapt_surface(const Mesh& mesh, const SurfaceAdaptOptions& options);

/// HDE in R⁶ (`aniso hde SURF.mesh [--surface F] (--target N | --length L) [--scale s]`): the
/// surface lifted to (x, y, z, s·h_Γ·n) made uniform there (model/surface_embedding_model.hpp),
/// with L from the target count: L = sqrt(4 A / (√3 N)), A the lifted area, corrected on each
/// cycle by sqrt(obtained / asked).
struct SurfaceHdeOptions {
  std::string surface;  ///< as SurfaceAdaptOptions::surface
  /// s. 0.5 by default: on the torus R = 1, r = 0.25 at N = 8000 the measured Hausdorff distance
  /// was 1.37e-3 (s 0.25), 1.62e-3 (0.5), 2.14e-3 (1), 2.67e-3 (2): the lift stretches the
  /// triangles as κ₁/κ₂, more than the sqrt(κ₁/κ₂) a Hausdorff bound asks, so a moderate s is
  /// best for distance; a larger s gives the stronger anisotropy of the papers' pictures.
  double scale = 0.5;
  double target = 0;    ///< N (when length is 0)
  double length = 0;    ///< L when > 0
  int cycles = 3;
  double angle_deg = 45.0;
  bool detect_angles = true;
  bool check_each_phase = false;
  std::string mesh_source = "input mesh";
  Log log;
};

struct SurfaceHdeResult {
  Mesh mesh;
  MeshSummary after;  ///< lengths and quality in R⁶ (over L)
  double weight = 0, length = 0, lifted_area = 0;  ///< s·h_Γ, L, A
  AdaptResult engine;
  SurfaceDistance distance;  ///< to the geometry
  std::vector<Index> cycle_elements;
  std::string unmet;
};

SurfaceHdeResult adapt_surface_hde(const Mesh& mesh, const SurfaceHdeOptions& options);

/// The summary of a surface mesh against vertex metrics (3×3, Medit order; empty: Euclidean
/// lengths and the isotropic quality 4√3 A / Σ l²), as `aniso stats` prints it. The mesh is
/// validated first (validate_surface).
MeshSummary summarize_surface(const Mesh& mesh, const std::vector<double>& metric, const std::string& source);

/// The distance of a surface mesh to the implicit surface F = 0, both ways (as the adaptation
/// measures it).
SurfaceDistance surface_distance_to(const Mesh& mesh, const std::string& surface);

class SurfaceGeometry;
/// (The triangle refs of `mesh` name the geometry's patches, see SurfaceGeometry::project.)
SurfaceDistance measure_surface_distance(const Mesh& mesh, const SurfaceGeometry& surface);

}  // namespace aniso
