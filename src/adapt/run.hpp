#pragma once
/// One engine run on a Mesh: what metric adaptation (adapt_to_metric) and the embedding
/// (pipeline/hde) share. The working mesh is the caller's (it still holds the model's vertex
/// numbering afterwards, so the caller can read the model's data out through `old_to_new`).
#include <vector>

#include "adapt/adapt.hpp"
#include "adapt/summary.hpp"
#include "mesh/mesh.hpp"

namespace aniso {

struct EngineRun {
  Mesh mesh;                     ///< the adapted mesh, compacted
  std::vector<Index> old_to_new;  ///< working-mesh vertex → vertex of `mesh` (kNone: gone)
  MeshSummary before, after;     ///< in the model (before: only when asked for)
  AdaptResult engine;
};

/// Gives every vertex v of `work` its model point init(v, x), adapts, summarises, compacts.
template <int D, class Model, class Init>
EngineRun run_engine(SimplexMesh<D, Model::kAmbient>& work, Model& model, Init init,
                     const AdaptOptions<D, Model::kAmbient>& options, bool summarize_before) {
  EngineRun run;
  for (Index v = 0; v < work.vertex_capacity(); ++v)
    if (work.alive_vertex(v)) model.store(v, init(v, work.point(v)));
  if (summarize_before) run.before = summarize(work, model);
  run.engine = adapt(work, model, options);
  run.after = summarize(work, model);
  run.mesh = work.to_mesh(&run.old_to_new);
  return run;
}

}  // namespace aniso
