#include "adapt/adapt_surface.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "adapt/driver.hpp"
#include "adapt/discrete_surface.hpp"
#include "adapt/refine_deviation.hpp"
#include "adapt/run.hpp"
#include "adapt/surface_geometry.hpp"
#include "core/error.hpp"
#include "mesh/surface_check.hpp"
#include "metric/curvature_metric.hpp"
#include "metric/gradation.hpp"
#include "metric/intersect.hpp"
#include "mesh/edges.hpp"
#include "metric/log_euclidean.hpp"
#include "metric/spd.hpp"
#include "model/metric_field.hpp"
#include "model/metric_model.hpp"
#include "model/surface_embedding_model.hpp"

namespace aniso {

namespace {

double bounding_diagonal(const Mesh& m) {
  Vec3 lo{{1e300, 1e300, 1e300}}, hi{{-1e300, -1e300, -1e300}};
  for (Index v = 0; v < m.n_vertices(); ++v)
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], m.xyz[3 * v + k]);
      hi[k] = std::max(hi[k], m.xyz[3 * v + k]);
    }
  return norm(hi - lo);
}

Vec3 vertex(const Mesh& m, Index v) { return Vec3::load(&m.xyz[3 * static_cast<size_t>(v)]); }

/// How far triangle c strays from the surface: the largest distance over the triangle
/// (triangle_max), and the maximum of the quadratic through its edges' midpoint deviations,
/// e(λ) = 4 Σ λ_i λ_j s_ij (signed: a saddle's deviations cancel in part), on a grid of step 1/24.
double triangle_deviation(const SurfaceMesh& m, Index c, const SurfaceGeometry& f) {
  const Vec3 x[3] = {m.point(m.cell(c)[0]), m.point(m.cell(c)[1]), m.point(m.cell(c)[2])};
  const int patch = m.cref[c];
  double worst = triangle_max([&](double l1, double l2) { return f.distance((1.0 - l1 - l2) * x[0] + l1 * x[1] + l2 * x[2], patch); });
  auto signed_distance = [&](const Vec3& y) { return f.signed_distance(y, patch); };
  const double s01 = signed_distance(0.5 * (x[0] + x[1])), s12 = signed_distance(0.5 * (x[1] + x[2])),
               s20 = signed_distance(0.5 * (x[2] + x[0]));
  constexpr int kFine = 24;
  for (int i = 0; i <= kFine; ++i)
    for (int j = 0; i + j <= kFine; ++j) {
      const double a = double(i) / kFine, b = double(j) / kFine, o = 1.0 - a - b;
      worst = std::max(worst, std::fabs(4.0 * (o * a * s01 + a * b * s12 + b * o * s20)));
    }
  return worst;
}

}  // namespace

SurfaceDistance measure_surface_distance(const Mesh& m, const SurfaceGeometry& f) {
  SurfaceDistance d;
  // triangles around each vertex, for each triangle's neighbourhood
  std::vector<std::vector<Index>> around(m.n_vertices());
  for (Index t = 0; t < m.n_triangles(); ++t)
    for (int k = 0; k < 3; ++k) around[m.triangles[3 * t + k]].push_back(t);
  constexpr int kLevels = 4;  // barycentric grid i + j + k = 4: 15 samples
  double sum = 0;
  long n = 0;
  std::vector<Index> near;
  for (Index t = 0; t < m.n_triangles(); ++t) {
    const Vec3 a = vertex(m, m.triangles[3 * t]), b = vertex(m, m.triangles[3 * t + 1]), c = vertex(m, m.triangles[3 * t + 2]);
    near.clear();
    for (int k = 0; k < 3; ++k)
      for (Index u : around[m.triangles[3 * t + k]]) near.push_back(u);
    std::sort(near.begin(), near.end());
    near.erase(std::unique(near.begin(), near.end()), near.end());
    for (int i = 0; i <= kLevels; ++i)
      for (int j = 0; i + j <= kLevels; ++j) {
        const double wa = double(kLevels - i - j) / kLevels, wb = double(i) / kLevels, wc = double(j) / kLevels;
        const Vec3 x = wa * a + wb * b + wc * c;
        const Vec3 p = f.project(x, m.triangle_ref[t]);
        const double dist = norm(x - p);
        d.to_surface_max = std::max(d.to_surface_max, dist);
        sum += dist;
        ++n;
        double back = 1e300;
        for (Index u : near)
          back = std::min(back, point_triangle_distance(p, vertex(m, m.triangles[3 * u]), vertex(m, m.triangles[3 * u + 1]),
                                                        vertex(m, m.triangles[3 * u + 2])));
        d.to_mesh_max = std::max(d.to_mesh_max, back);
      }
    const Vec3 nt = cross(b - a, c - a), ns = f.normal(f.project((1.0 / 3.0) * (a + b + c), m.triangle_ref[t]), m.triangle_ref[t]);
    const double cosine = std::clamp(std::fabs(dot(nt, ns)) / (norm(nt) * norm(ns)), 0.0, 1.0);
    d.normal_angle_max_deg = std::max(d.normal_angle_max_deg, std::acos(cosine) * 180.0 / 3.14159265358979323846);
  }
  d.to_surface_mean = n ? sum / n : 0;
  return d;
}

namespace {

/// What both surface pipelines start from: the validated input, its geometry (the user's exact
/// surface, else the input made smooth: the only truth then) and the working copy (vertices on
/// the exact surface; triangle refs the geometry's patches in the discrete case).
struct SurfaceSetup {
  std::unique_ptr<SurfaceGeometry> geometry;
  const DiscreteSurface* discrete = nullptr;
  Mesh start;
  double diagonal = 0;
  /// The output's refs back from patches to the input's.
  void restore_refs(Mesh& m) const {
    if (discrete)
      for (Index t = 0; t < m.n_triangles(); ++t) m.triangle_ref[t] = discrete->patch_ref(m.triangle_ref[t]);
  }
};

SurfaceSetup prepare_surface(const Mesh& mesh, const std::string& surface, double angle_deg, bool detect_angles,
                             const std::string& source) {
  validate_surface(mesh, source);
  SurfaceSetup s;
  s.start = mesh;
  s.diagonal = bounding_diagonal(mesh);
  if (surface.empty()) {
    auto f = std::make_unique<DiscreteSurface>(mesh, angle_deg, detect_angles);
    s.discrete = f.get();
    for (Index t = 0; t < s.start.n_triangles(); ++t) s.start.triangle_ref[t] = f->patch(t);
    s.geometry = std::move(f);
    return s;
  }
  auto f = std::make_unique<ImplicitSurface>(Expression::parse(surface));
  // the input's vertices onto F = 0, refused when one is far from it (the wrong F, or units)
  for (Index v = 0; v < s.start.n_vertices(); ++v) {
    const Vec3 x = vertex(s.start, v), p = f->project(x);
    if (!(norm(x - p) <= 0.1 * s.diagonal) || std::fabs(f->value(p)) > 1e-6 * (1.0 + std::fabs(f->value(x))))
      throw InputError(source, 0,
                       "vertex " + std::to_string(v + 1) + " is not near the surface " + surface +
                           " (no point of F = 0 found within a tenth of the mesh's size: the wrong F, or the wrong units?)");
    p.store(&s.start.xyz[3 * static_cast<size_t>(v)]);
  }
  s.geometry = std::move(f);
  return s;
}

}  // namespace

SurfaceAdaptResult adapt_surface(const Mesh& mesh, const SurfaceAdaptOptions& opt) {
  SurfaceAdaptResult res;
  Stopwatch sw;
  const SurfaceSetup setup = prepare_surface(mesh, opt.surface, opt.angle_deg, opt.detect_angles, opt.mesh_source);
  const Mesh& start = setup.start;
  const SurfaceGeometry& geometry = *setup.geometry;
  const double diagonal = setup.diagonal;
  res.hausd = opt.hausd > 0 ? opt.hausd : opt.hausd_rel * diagonal;
  CurvatureMetricOptions co = curvature_options(res.hausd, opt.hmin, opt.hmax, opt.iso, diagonal);
  co.max_aspect = opt.max_aspect;
  // The field: the curvature metric at every point, intersected with a background on the input
  // (interpolated log-Euclidean over the nearest input triangle) that carries what a point
  // query cannot see: the user's metric (--metric) and the gradation. The background is the
  // curvature metric at the input's vertices ∩ the user's, graded over the input's edges
  // (--hgrad): next to a cylinder's rim (fine along it) the flat cap's sizes then grow by β per
  // unit length instead of jumping to hmax (fans of needles at the rim without it).
  std::vector<double> background;
  if (!opt.metric.empty() && opt.metric.size() != 6 * static_cast<size_t>(mesh.n_vertices()))
    throw InputError(opt.mesh_source, 0, "the metric has " + std::to_string(opt.metric.size() / 6) + " tensors for " +
                                             std::to_string(mesh.n_vertices()) + " vertices");
  const bool graded = opt.hgrad > 0;
  if (graded || !opt.metric.empty()) {
    background.assign(6 * static_cast<size_t>(mesh.n_vertices()), 0.0);
    for (Index v = 0; v < mesh.n_vertices(); ++v) {
      Sym3 m = curvature_metric(geometry.curvature(vertex(start, v)), co);
      if (!opt.metric.empty()) {
        const Sym3 user = Sym3::load(&opt.metric[6 * static_cast<size_t>(v)]);
        if (!is_spd(user)) throw InputError(opt.mesh_source, 0, "metric at vertex " + std::to_string(v + 1) + " is not SPD");
        m = intersect_metrics(user, m);
      }
      m.store(&background[6 * static_cast<size_t>(v)]);
    }
    if (graded) {
      GradationOptions go;
      go.beta = opt.hgrad;
      gradate_metric_field(3, start.xyz, unique_edges(start), background, go);
    }
  }
  std::vector<Sym3> logs;
  std::unique_ptr<DiscreteSurface> own_locator;
  const DiscreteSurface* locator = setup.discrete;
  if (!background.empty()) {
    for (Index v = 0; v < mesh.n_vertices(); ++v) logs.push_back(metric_log(Sym3::load(&background[6 * static_cast<size_t>(v)])));
    if (!locator) {
      own_locator = std::make_unique<DiscreteSurface>(start, opt.angle_deg, opt.detect_angles);
      locator = own_locator.get();
    }
  }
  AnalyticMetric<3> field([&](const Vec3& x) {
    const Sym3 curvature = curvature_metric(geometry.curvature(x), co);
    if (logs.empty()) return curvature;
    double w[3];
    const Index t = locator->locate(x, w);
    Sym3 l;
    for (int k = 0; k < 3; ++k) l = l + w[k] * logs[locator->vertex_of(t, k)];
    return intersect_metrics(metric_exp(l), curvature);
  });
  res.before_distance = measure_surface_distance(start, geometry);
  res.times.add("prepare", sw.seconds());

  sw.restart();
  SurfaceMesh work = SurfaceMesh::from_mesh(start);
  MetricModel<2, 3> model(field);
  BoundaryOptions bo{opt.angle_deg, opt.detect_angles, res.hausd};
  bo.surface = &geometry;
  AdaptOptions<2, 3> ao = driver_options<2, 3>(bo, opt.log, opt.check_each_phase);
  ao.engine.split_length = opt.split_length;
  ao.engine.collapse_length = 1.0 / opt.split_length;
  ao.engine.collapse_max_new_length = std::min(ao.engine.collapse_max_new_length, opt.split_length);
  res.times.add("setup", sw.seconds());
  EngineRun run = run_engine(
      work, model, [&](Index, const Vec3& x) { return model.make(x, MetricPoint<3>{}); }, ao, true);
  for (const auto& p : run.engine.times.phases()) res.times.add(p.first, p.second);
  sw.restart();
  {
    // The curvature metric sizes the mesh so that only its largest triangles stray (those with
    // three edges near the band's top): splitting those makes the bound hold everywhere,
    // measured, at a few percent more triangles instead of a smaller size everywhere.
    Engine<2, MetricModel<2, 3>> eng(work, model, ao.engine);
    auto deviation = [&](Index c) { return triangle_deviation(work, c, geometry); };
    auto edge_deviation = [&](Index a, Index b) {
      return geometry.distance(0.5 * (work.point(a) + work.point(b)), work.cref[work.find_edge(a, b)]);
    };
    if (refine_to_deviation(eng, deviation, edge_deviation, res.hausd) > 0) {
      run.after = summarize(work, model);
      run.mesh = work.to_mesh(&run.old_to_new);
    }
  }
  res.times.add("hausdorff", sw.seconds());

  sw.restart();
  res.mesh = std::move(run.mesh);
  res.mesh.ref_names = mesh.ref_names;
  res.before = run.before;
  res.after = run.after;
  res.engine = run.engine;
  res.metric.assign(6 * static_cast<size_t>(res.mesh.n_vertices()), 0.0);
  for (Index v = 0; v < work.vertex_capacity(); ++v)
    if (run.old_to_new[v] != kNone) model.point(v, work.point(v)).m.store(&res.metric[6 * static_cast<size_t>(run.old_to_new[v])]);
  res.after_distance = measure_surface_distance(res.mesh, geometry);
  setup.restore_refs(res.mesh);
  res.times.add("measure", sw.seconds());
  if (!res.engine.converged) res.unmet = "the adaptation did not settle in " + std::to_string(res.engine.passes) + " passes";
  if (res.after_distance.hausdorff() > res.hausd) {
    if (!res.unmet.empty()) res.unmet += "; ";
    char line[160];
    std::snprintf(line, sizeof line, "measured distance %.3g above the Hausdorff bound %.3g", res.after_distance.hausdorff(),
                  res.hausd);
    res.unmet += line;
  }
  return res;
}

SurfaceHdeResult adapt_surface_hde(const Mesh& mesh, const SurfaceHdeOptions& opt) {
  if (!(opt.length > 0) && !(opt.target >= 1)) throw InputError("hde", 0, "give --target N (elements) or --length L (in R6)");
  if (!(opt.scale >= 0) || !std::isfinite(opt.scale)) throw InputError("--scale", 0, "must be zero or positive");
  SurfaceHdeResult res;
  const SurfaceSetup setup = prepare_surface(mesh, opt.surface, opt.angle_deg, opt.detect_angles, opt.mesh_source);
  const SurfaceGeometry& geometry = *setup.geometry;
  // h_Γ: the mean side of the bounding box (the papers' unit of the normal's weight)
  Vec3 lo{{1e300, 1e300, 1e300}}, hi{{-1e300, -1e300, -1e300}};
  for (Index v = 0; v < mesh.n_vertices(); ++v)
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], mesh.xyz[3 * v + k]), hi[k] = std::max(hi[k], mesh.xyz[3 * v + k]);
  res.weight = opt.scale * ((hi[0] - lo[0]) + (hi[1] - lo[1]) + (hi[2] - lo[2])) / 3.0;
  Mesh current = setup.start;
  const int cycles = opt.length > 0 ? 1 : std::max(1, opt.cycles);
  for (int cycle = 0; cycle < cycles; ++cycle) {
    // the lifted area over the current mesh: every vertex lifted once, by the model itself
    const SurfaceEmbeddingModel lift(geometry, res.weight, 1.0);
    std::vector<SurfacePoint> lifted(current.n_vertices());
    for (Index v = 0; v < current.n_vertices(); ++v) lifted[v] = lift.make(vertex(current, v), SurfacePoint{});
    double area = 0;
    for (Index t = 0; t < current.n_triangles(); ++t) {
      const SurfacePoint* p[3] = {&lifted[current.triangles[3 * t]], &lifted[current.triangles[3 * t + 1]],
                                  &lifted[current.triangles[3 * t + 2]]};
      area += lift.lifted_area(p);
    }
    res.lifted_area = area;
    if (opt.length > 0) res.length = opt.length;
    else if (cycle == 0) res.length = std::sqrt(4.0 * area / (std::sqrt(3.0) * opt.target));
    else res.length *= std::sqrt(static_cast<double>(res.cycle_elements.back()) / opt.target);
    SurfaceMesh work = SurfaceMesh::from_mesh(current);
    SurfaceEmbeddingModel model(geometry, res.weight, res.length);
    BoundaryOptions bo{opt.angle_deg, opt.detect_angles, 0.01};
    bo.surface = &geometry;
    AdaptOptions<2, 3> ao = driver_options<2, 3>(bo, opt.log, opt.check_each_phase);
    EngineRun run = run_engine(
        work, model, [&](Index, const Vec3& x) { return model.make(x, SurfacePoint{}); }, ao, false);
    res.engine = run.engine;
    res.after = run.after;
    current = std::move(run.mesh);
    res.cycle_elements.push_back(current.n_triangles());
  }
  res.distance = measure_surface_distance(current, geometry);
  setup.restore_refs(current);
  res.mesh = std::move(current);
  if (!res.engine.converged) res.unmet = "the adaptation did not settle in " + std::to_string(res.engine.passes) + " passes";
  return res;
}

MeshSummary summarize_surface(const Mesh& mesh, const std::vector<double>& metric, const std::string& source) {
  validate_surface(mesh, source);
  const SurfaceMesh m = SurfaceMesh::from_mesh(mesh);
  AnalyticMetric<3> identity([](const Vec3&) {
    Sym3 s;
    s(0, 0) = s(1, 1) = s(2, 2) = 1.0;
    return s;
  });
  MetricModel<2, 3> model(identity);
  for (Index v = 0; v < mesh.n_vertices(); ++v) {
    const Vec3 x = vertex(mesh, v);
    model.store(v, metric.empty() ? model.make(x, MetricPoint<3>{})
                                  : MetricPoint<3>::with_metric(x, Sym3::load(&metric[6 * static_cast<size_t>(v)])));
  }
  return summarize(m, model);
}

SurfaceDistance surface_distance_to(const Mesh& mesh, const std::string& surface) {
  const ImplicitSurface f(Expression::parse(surface));
  return measure_surface_distance(mesh, f);
}

}  // namespace aniso
