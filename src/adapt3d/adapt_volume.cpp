#include "adapt3d/adapt_volume.hpp"

#include <cmath>
#include <cstdio>
#include <utility>

#include "adapt/adapt_input.hpp"
#include "adapt3d/tet_summary.hpp"
#include "core/error.hpp"
#include "mesh/adjacency_3d.hpp"
#include "mesh/check.hpp"
#include "mesh/edges.hpp"
#include "metric/clip.hpp"
#include "metric/complexity.hpp"
#include "metric/gradation.hpp"
#include "metric/spd.hpp"
#include "model/background_metric_3d.hpp"
#include "model/metric_model_3d.hpp"

namespace aniso {

namespace {

/// A field that is never sampled: for models that only read stored vertex metrics.
class NoField3 final : public MetricField3 {
 public:
  MetricSample3 eval(const Vec3&, Index) const override {
    ANISO_CHECK(false, "a stored-metric model was asked for a new point");
    return {};
  }
};

void store_vertex_metrics(MetricModel3& model, const TetMesh& tm, const std::vector<double>& metric,
                          const BackgroundMetric3* bg) {
  model.store(tm.vertex_capacity() - 1, {});  // size the arrays once
  for (Index v = 0; v < tm.vertex_capacity(); ++v)
    model.store(v, MetricPoint3::with_metric(tm.point(v), Sym3::load(&metric[6 * static_cast<size_t>(v)]),
                                             bg ? bg->vertex_hint(v) : kNone));
}

}  // namespace

AdaptVolumeResult adapt_volume(const Mesh& mesh, std::vector<double> metric, const std::string& metric_source,
                               const AdaptMeshOptions& opt) {
  AdaptVolumeResult res;
  Stopwatch sw;
  check_input_mesh(mesh, 3, opt.mesh_source);
  prepare_metric_field(mesh, 3, metric, metric_source, opt);
  res.times.add("prepare", sw.seconds());

  sw.restart();
  CellAdjacency adjacency = build_tet_adjacency(mesh.tetrahedra, mesh.n_vertices());
  BackgroundMetric3 background(mesh, metric, opt.interpolation, adjacency);
  TetMesh tm = TetMesh::from_mesh(mesh, std::move(adjacency));
  // Room for the expected output (the metric's element count) with a margin, so that the
  // arrays grow rarely during the adaptation.
  const double expected = expected_element_count(3, metric_complexity(mesh, metric));
  const double cap = std::min(1.6 * expected + 1.2 * mesh.n_tetrahedra(), 2e9);
  tm.reserve(static_cast<Index>(cap / 5) + mesh.n_vertices(), static_cast<Index>(cap));
  MetricModel3 model(background);
  model.reserve(static_cast<Index>(cap / 5) + mesh.n_vertices());
  store_vertex_metrics(model, tm, metric, &background);
  res.before = summarize(tm, model);
  AdaptOptions3 ao;
  ao.engine.boundary.hausd = opt.hausd;
  ao.engine.boundary.angle_deg = opt.angle_deg;
  ao.engine.boundary.detect_angles = opt.detect_angles;
  ao.log = opt.log;
  if (opt.check_each_phase)
    ao.after_phase = [](const TetMesh& m, const char* phase) {
      const MeshCheck c = check_mesh(m.to_mesh());
      ANISO_CHECK(c.ok(), std::string("check_mesh after ") + phase + ": " + c.summary());
    };
  res.times.add("setup", sw.seconds());
  res.engine = adapt_3d(tm, model, ao);
  for (const auto& p : res.engine.times.phases()) res.times.add(p.first, p.second);

  sw.restart();
  res.after = summarize(tm, model);
  std::vector<Index> old_to_new;
  res.mesh = tm.to_mesh(&old_to_new);
  res.metric.assign(6 * static_cast<size_t>(res.mesh.n_vertices()), 0.0);
  for (Index v = 0; v < tm.vertex_capacity(); ++v)
    if (old_to_new[v] != kNone)
      model.point(v, tm.point(v)).m.store(&res.metric[6 * static_cast<size_t>(old_to_new[v])]);
  res.times.add("finish", sw.seconds());
  res.unmet = unmet_targets(res.engine.converged, res.engine.passes, res.after.in_band);
  return res;
}

MeshSummary summarize_volume(const Mesh& mesh, const std::vector<double>& metric) {
  check_input_mesh(mesh, 3, "mesh");
  if (metric.size() != 6 * static_cast<size_t>(mesh.n_vertices()))
    throw InputError("metric", 0, "does not have one 3D metric per vertex");
  const NoField3 none;
  MetricModel3 model(none);
  const TetMesh tm = TetMesh::from_mesh(mesh);
  store_vertex_metrics(model, tm, metric, nullptr);
  return summarize(tm, model);
}

std::vector<double> tetrahedron_qualities(const Mesh& mesh, const std::vector<double>& metric) {
  const NoField3 none;
  MetricModel3 model(none);
  std::vector<double> q(static_cast<size_t>(mesh.n_tetrahedra()));
  auto pt = [&](Index v) {
    return MetricPoint3::with_metric(Vec3::load(mesh.point(v)), Sym3::load(&metric[6 * static_cast<size_t>(v)]));
  };
  for (Index t = 0; t < mesh.n_tetrahedra(); ++t) {
    const Index* v = &mesh.tetrahedra[4 * static_cast<size_t>(t)];
    q[t] = model.quality(pt(v[0]), pt(v[1]), pt(v[2]), pt(v[3]));
  }
  return q;
}

}  // namespace aniso
