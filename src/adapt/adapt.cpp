#include "adapt/adapt.hpp"

#include "adapt/driver.hpp"
#include "core/error.hpp"
#include "mesh/check.hpp"
#include "model/embedding_model.hpp"
#include "model/metric_model.hpp"
#include "model/surface_embedding_model.hpp"

namespace aniso {

template <int D, int A>
AdaptOptions<D, A> driver_options(const BoundaryOptions& boundary, const Log& log, bool check) {
  AdaptOptions<D, A> ao;
  ao.engine.boundary = boundary;
  ao.log = log;
  if (check)
    ao.after_phase = [](const SimplexMesh<D, A>& m, const char* phase) {
      const MeshCheck c = check_mesh(m.to_mesh());
      ANISO_CHECK(c.ok(), std::string("check_mesh after ") + phase + ": " + c.summary());
    };
  return ao;
}

template AdaptOptions<2> driver_options<2>(const BoundaryOptions&, const Log&, bool);
template AdaptOptions<3> driver_options<3>(const BoundaryOptions&, const Log&, bool);
template AdaptOptions<2, 3> driver_options<2, 3>(const BoundaryOptions&, const Log&, bool);
template AdaptResult adapt<2, MetricModel<2>>(SimplexMesh<2, 2>&, MetricModel<2>&, const AdaptOptions<2>&);
template AdaptResult adapt<2, EmbeddingModel<2>>(SimplexMesh<2, 2>&, EmbeddingModel<2>&, const AdaptOptions<2>&);
template AdaptResult adapt<3, MetricModel<3>>(SimplexMesh<3, 3>&, MetricModel<3>&, const AdaptOptions<3>&);
template AdaptResult adapt<2, MetricModel<2, 3>>(SimplexMesh<2, 3>&, MetricModel<2, 3>&, const AdaptOptions<2, 3>&);
template AdaptResult adapt<3, EmbeddingModel<3>>(SimplexMesh<3, 3>&, EmbeddingModel<3>&, const AdaptOptions<3>&);
template AdaptResult adapt<2, SurfaceEmbeddingModel>(SimplexMesh<2, 3>&, SurfaceEmbeddingModel&, const AdaptOptions<2, 3>&);

}  // namespace aniso
