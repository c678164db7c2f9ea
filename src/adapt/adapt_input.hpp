#pragma once
/// What the planar and the volume entry points (adapt_planar, adapt_volume) check and prepare
/// before their engines run: the input mesh, the metric field and its options, and the verdict
/// on the result. One place, so that both read options the same way.
#include <string>
#include <vector>

#include "adapt/adapt_mesh.hpp"
#include "mesh/mesh.hpp"

namespace aniso {

/// Throws InputError (naming `what`) unless `mesh` is a valid planar triangle mesh (dim 2) or
/// tetrahedral mesh (dim 3). Missing boundary facets and unused vertices are allowed: the
/// engines add the facets (ref 0) and drop the vertices.
void check_input_mesh(const Mesh& mesh, int dim, const std::string& what);

/// Validates the metric field (one SPD tensor per vertex of `mesh`, stride sym_size(dim)) and
/// the options that shape it (hmin, hmax, aspect ratio, hausd, angle, hgrad), then clips it to
/// the sizes and grades it (`hgrad` in `hgrad_space`), in place. Throws InputError naming the
/// bad option or `metric_source`.
void prepare_metric_field(const Mesh& mesh, int dim, std::vector<double>& metric, const std::string& metric_source,
                          const AdaptMeshOptions& options);

/// Empty when the operators settled with at least 95% of the edges in [0.71, 1.41]; else why not.
std::string unmet_targets(bool converged, int passes, double in_band);

}  // namespace aniso
