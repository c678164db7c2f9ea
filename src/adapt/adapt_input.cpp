#include "adapt/adapt_input.hpp"

#include <cstdio>

#include "core/error.hpp"
#include "mesh/check.hpp"
#include "mesh/edges.hpp"
#include "metric/clip.hpp"
#include "metric/gradation.hpp"
#include "metric/spd.hpp"

namespace aniso {

void check_input_mesh(const Mesh& mesh, int dim, const std::string& what) {
  if (dim == 2 && (mesh.dim != 2 || mesh.n_triangles() == 0))
    throw InputError(what, 0, "not a planar triangle mesh (dimension 2 with triangles)");
  if (dim == 3 && (mesh.dim != 3 || mesh.n_tetrahedra() == 0))
    throw InputError(what, 0, "not a tetrahedral mesh (dimension 3 with tetrahedra)");
  MeshCheckOptions o;
  o.require_boundary_facets = false;  // missing boundary facets are added with ref 0
  o.allow_unused_vertices = true;     // isolated vertices are dropped
  const MeshCheck c = check_mesh(mesh, o);
  if (!c.ok()) throw InputError(what, 0, c.problems.front());
}

void prepare_metric_field(const Mesh& mesh, int dim, std::vector<double>& metric, const std::string& metric_source,
                          const AdaptMeshOptions& opt) {
  const size_t stride = dim == 2 ? 3 : 6;
  if (metric.size() != stride * static_cast<size_t>(mesh.n_vertices()))
    throw InputError(metric_source, 0,
                     "has " + std::to_string(metric.size() / stride) + " metrics for " +
                         std::to_string(mesh.n_vertices()) + " vertices");
  validate_metric_field(dim, metric, metric_source);
  ClipOptions clip;
  clip.hmin = opt.hmin;
  clip.hmax = opt.hmax;
  clip.max_aspect = opt.max_aspect;
  check_clip_options(clip);
  if (!(opt.hausd > 0)) throw InputError("--hausd", 0, "must be positive");
  if (!(opt.angle_deg >= 0 && opt.angle_deg <= 180)) throw InputError("--angle", 0, "must be in [0, 180] degrees");
  clip_metric_field(dim, metric, clip);
  if (opt.hgrad > 0) {
    if (opt.hgrad < 1) throw InputError("--hgrad", 0, "must be at least 1 (or -1 to turn gradation off)");
    GradationOptions g;
    g.beta = opt.hgrad;
    g.space = opt.hgrad_space;
    gradate_metric_field(dim, mesh.xyz, unique_edges(mesh), metric, g);
  }
}

std::string unmet_targets(bool converged, int passes, double in_band) {
  if (!converged) return "the operators did not settle within " + std::to_string(passes) + " passes";
  if (in_band < 0.95) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "only %.1f%% of the edges have a metric length in [0.71, 1.41]", 100.0 * in_band);
    return buf;
  }
  return "";
}

}  // namespace aniso
