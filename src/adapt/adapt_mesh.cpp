#include "adapt/adapt_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "adapt/adapt_input.hpp"
#include "core/error.hpp"
#include "mesh/check.hpp"
#include "mesh/edges.hpp"
#include "metric/clip.hpp"
#include "metric/gradation.hpp"
#include "metric/spd.hpp"
#include "model/metric_model_2d.hpp"

namespace aniso {

namespace {

/// A field that is never sampled: for models that only read stored vertex metrics.
class NoField final : public MetricField2 {
 public:
  MetricSample2 eval(const Vec2&, Index) const override {
    ANISO_CHECK(false, "a stored-metric model was asked for a new point");
    return {};
  }
};

void store_vertex_metrics(MetricModel2& model, const TriMesh& tm, const std::vector<double>& metric,
                          const BackgroundMetric2* bg) {
  for (Index v = 0; v < tm.vertex_capacity(); ++v)
    model.store(v, MetricPoint2{tm.point(v), Sym2::load(&metric[3 * static_cast<size_t>(v)]),
                                bg ? bg->vertex_hint(v) : kNone});
}

}  // namespace

AdaptMeshResult adapt_planar(const Mesh& mesh, std::vector<double> metric, const std::string& metric_source,
                             const AdaptMeshOptions& opt) {
  AdaptMeshResult res;
  Stopwatch sw;
  check_input_mesh(mesh, 2, opt.mesh_source);
  prepare_metric_field(mesh, 2, metric, metric_source, opt);
  res.times.add("prepare", sw.seconds());

  sw.restart();
  BackgroundMetric2 background(mesh, metric, opt.interpolation);
  TriMesh tm = TriMesh::from_mesh(mesh);
  MetricModel2 model(background);
  store_vertex_metrics(model, tm, metric, &background);
  res.before = summarize(tm, model);
  AdaptOptions2 ao =
      driver_options(BoundaryOptions{opt.angle_deg, opt.detect_angles, opt.hausd}, opt.log, opt.check_each_phase);
  if (!(opt.split_length > 1.0)) throw InputError("--lmax", 0, "must be larger than 1");
  ao.engine.split_length = opt.split_length;
  ao.engine.collapse_length = 1.0 / opt.split_length;
  ao.engine.collapse_max_new_length = std::min(ao.engine.collapse_max_new_length, opt.split_length);
  res.times.add("setup", sw.seconds());
  res.engine = adapt_2d(tm, model, ao);
  for (const auto& p : res.engine.times.phases()) res.times.add(p.first, p.second);

  sw.restart();
  res.after = summarize(tm, model);
  std::vector<Index> old_to_new;
  res.mesh = tm.to_mesh(&old_to_new);
  res.metric.assign(3 * static_cast<size_t>(res.mesh.n_vertices()), 0.0);
  for (Index v = 0; v < tm.vertex_capacity(); ++v)
    if (old_to_new[v] != kNone) model.point(v, tm.point(v)).m.store(&res.metric[3 * static_cast<size_t>(old_to_new[v])]);
  res.times.add("finish", sw.seconds());
  res.unmet = unmet_targets(res.engine.converged, res.engine.passes, res.after.in_band);
  return res;
}

MeshSummary summarize_planar(const Mesh& mesh, const std::vector<double>& metric) {
  check_input_mesh(mesh, 2, "mesh");
  const NoField none;
  MetricModel2 model(none);
  const TriMesh tm = TriMesh::from_mesh(mesh);
  store_vertex_metrics(model, tm, metric, nullptr);
  return summarize(tm, model);
}

std::vector<double> triangle_qualities(const Mesh& mesh, const std::vector<double>& metric) {
  const NoField none;
  MetricModel2 model(none);
  std::vector<double> q(mesh.n_triangles());
  auto pt = [&](Index v) {
    return MetricPoint2{Vec2::load(mesh.point(v)), Sym2::load(&metric[3 * static_cast<size_t>(v)]), kNone};
  };
  for (Index t = 0; t < mesh.n_triangles(); ++t) {
    const Index* v = &mesh.triangles[3 * static_cast<size_t>(t)];
    q[t] = model.quality(pt(v[0]), pt(v[1]), pt(v[2]));
  }
  return q;
}

}  // namespace aniso
