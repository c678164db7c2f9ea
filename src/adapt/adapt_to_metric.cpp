#include "adapt/adapt_to_metric.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "adapt/run.hpp"
#include "core/error.hpp"
#include "mesh/adjacency.hpp"
#include "mesh/check.hpp"
#include "mesh/edges.hpp"
#include "metric/boundary_hausdorff.hpp"
#include "metric/clip.hpp"
#include "metric/complexity.hpp"
#include "metric/eigen.hpp"
#include "metric/gradation.hpp"
#include "metric/spd.hpp"
#include "model/metric_model.hpp"

namespace aniso {

namespace {

/// Throws InputError (naming `what`) unless `mesh` is a valid planar triangle mesh (D = 2) or
/// tetrahedral mesh (D = 3). Missing boundary facets and unused vertices are allowed: the
/// engine adds the facets (ref 0) and drops the vertices.
void check_input_mesh(const Mesh& mesh, int dim, const std::string& what) {
  if (dim == 2 && (mesh.dim != 2 || mesh.n_triangles() == 0))
    throw InputError(what, 0, "not a planar triangle mesh (dimension 2 with triangles)");
  if (dim == 3 && (mesh.dim != 3 || mesh.n_tetrahedra() == 0))
    throw InputError(what, 0, "not a tetrahedral mesh (dimension 3 with tetrahedra)");
  MeshCheckOptions o;
  o.require_boundary_facets = false;
  o.allow_unused_vertices = true;
  const MeshCheck c = check_mesh(mesh, o);
  if (!c.ok()) throw InputError(what, 0, c.problems.front());
}

void check_metric_size(const Mesh& mesh, int dim, const std::vector<double>& metric, const std::string& source) {
  const size_t stride = sym_size(dim);
  if (metric.size() != stride * static_cast<size_t>(mesh.n_vertices()))
    throw InputError(source, 0,
                     "has " + std::to_string(metric.size() / stride) + " metrics for " +
                         std::to_string(mesh.n_vertices()) + " vertices");
}

/// Validates the metric field and the options that shape it (hmin, hmax, aspect ratio, hausd,
/// angle, hgrad), then clips it to the sizes and grades it, in place.
void prepare_metric_field(const Mesh& mesh, int dim, std::vector<double>& metric, const std::string& source,
                          const AdaptToMetricOptions& opt) {
  check_metric_size(mesh, dim, metric, source);
  validate_metric_field(dim, metric, source);
  ClipOptions clip;
  clip.hmin = opt.hmin;
  clip.hmax = opt.hmax;
  clip.max_aspect = opt.max_aspect;
  check_clip_options(clip);
  if (!(opt.hausd > 0)) throw InputError("--hausd", 0, "must be positive");
  if (!(opt.angle_deg >= 0 && opt.angle_deg <= 180)) throw InputError("--angle", 0, "must be in [0, 180] degrees");
  if (!(opt.split_length > 1.0)) throw InputError("--lmax", 0, "must be larger than 1");
  // Curved boundaries: sizes along them whose chords stay within hausd (MMG's rule). Before the
  // clip, so that hmin still bounds them, and before the gradation, which spreads them inwards.
  intersect_boundary_hausdorff(mesh, metric, {opt.hausd, opt.angle_deg, opt.detect_angles});
  clip_metric_field(dim, metric, clip);
  if (opt.hgrad > 0) {
    if (opt.hgrad < 1) throw InputError("--hgrad", 0, "must be at least 1 (or -1 to turn gradation off)");
    GradationOptions g;
    g.beta = opt.hgrad;
    g.space = opt.hgrad_space;
    gradate_metric_field(dim, mesh.xyz, unique_edges(mesh), metric, g);
  }
}

/// InputError when the metric asks for more than `max_elements`, naming the vertex with the
/// smallest size.
template <int D>
void refuse_too_many(const Mesh& mesh, const std::vector<double>& metric, const std::string& source, double expected,
                     double max_elements) {
  if (!(expected > max_elements)) return;
  constexpr size_t kN = sym_size(D);
  Index worst = 0;
  double largest = 0;  // the largest eigenvalue over the vertices: 1 / (smallest size)²
  for (Index v = 0; v < mesh.n_vertices(); ++v) {
    const SymEigen<D> e = sym_eigen(Sym<D>::load(&metric[kN * static_cast<size_t>(v)]));
    const double l = *std::max_element(e.values.begin(), e.values.end());
    if (l > largest) {
      largest = l;
      worst = v;
    }
  }
  char buf[400];
  std::snprintf(buf, sizeof buf,
                "asks for about %.3g elements (%.3g GB, %.2g hours), more than the limit %.3g (--max-elements, -m); its smallest "
                "size is %.3g, at vertex %lld (%.6g, %.6g%s)",
                expected, expected * kBytesPerElement[D] / 1e9, expected / kElementsPerSecond[D] / 3600, max_elements, 1.0 / std::sqrt(largest), static_cast<long long>(worst) + 1,
                mesh.point(worst)[0], mesh.point(worst)[1],
                D == 3 ? (", " + std::to_string(mesh.point(worst)[2])).c_str() : "");
  throw InputError(source, 0, buf);
}

/// How many times the metric's element count the refine passes may make before they stop
/// (AdaptOptions::max_cells): realisable fields end at 1.1-1.4x, the ungraded fields of the
/// randomized stress that have no unit mesh settled or stopped below 10x before that rule.
constexpr double kRunawayFactor = 10.0;

/// Above this median log-ratio an unmet message says that the field changes within its
/// elements (sizes by e^(2/2) = 2.7× across half of the edges): below every run that ended far
/// from the metric's count (≥ 2.69), above the graded runs that met their targets (≤ 1.65) and
/// UGAWG polar-1's settled mesh (aspect 100 turning 0.2 rad per long edge: 1.36).
constexpr double kUnrealisableLogRatio = 2.0;

/// Empty when the operators settled with at least 95% of the edges in [0.71, 1.41]; else why not.
/// `log_ratio()` gives median_edge_log_ratio of the output (computed only for a run that did not
/// settle).
template <class LogRatio>
std::string unmet_targets(const AdaptResult& engine, Index cells, double expected, double in_band, LogRatio log_ratio) {
  if (engine.hit_max_cells) {
    char buf[320];
    std::snprintf(buf, sizeof buf,
                  "the refinement stopped at %.0f times the metric's %.0f elements (%d after the polish): its "
                  "principal directions turn within one of its long sizes, where no mesh has unit edges (a "
                  "gradation in metric space, --hgrad-space metric, makes such a field realisable)",
                  kRunawayFactor, expected, static_cast<int>(cells));
    return buf;
  }
  std::string why;
  if (!engine.converged) {
    why = "the operators did not settle within " + std::to_string(engine.passes) + " passes";
  } else if (in_band < 0.95) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "only %.1f%% of the edges have a metric length in [0.71, 1.41]", 100.0 * in_band);
    why = buf;
  }
  if (why.empty()) return why;
  // The default gradation (mixed space) lets each size grow with the distance along its own
  // axis, so it bounds how fast the sizes change but not how fast the axes turn: a graded field
  // can still turn within one long size. Say so, with the measure, and the rule that does bound
  // turns (on this output as the next start: its edges resolve the field, the start's did not).
  const double ratio = log_ratio();
  if (ratio >= kUnrealisableLogRatio) {
    char buf[400];
    std::snprintf(buf, sizeof buf,
                  ": the metric changes within its elements (across half of the edges a size, in some direction, "
                  "differs by %.2gx or more between the two ends: the sizes change or the axes turn faster than "
                  "elements can follow); a gradation in metric space (--hgrad-space metric) on this output as the next "
                  "start makes it realisable, with more elements",
                  std::exp(ratio / 2));
    why += buf;
  }
  return why;
}

CellAdjacency cell_adjacency(const Mesh& mesh) {
  return mesh.n_tetrahedra() > 0 ? build_adjacency(mesh.tetrahedra, 4, mesh.n_vertices())
                                 : build_adjacency(mesh.triangles, 3, mesh.n_vertices());
}

/// A field that is never sampled: for models that only read stored vertex metrics.
template <int D>
class NoField final : public MetricField<D> {
 public:
  MetricSample<D> eval(const Vec<D>&, Index) const override {
    ANISO_CHECK(false, "a stored-metric model was asked for a new point");
    return {};
  }
  bool samples() const override { return false; }
};

/// -nosurf: every boundary facet required for the run (no split, swap or collapse touches it)
/// and its vertices fixed.
template <int D>
void freeze_boundary(SimplexMesh<D, D>& m) {
  for (Index s = 0; s < static_cast<Index>(m.fref.size()); ++s) {
    if (m.fref[s] == kNoFacet || !m.alive_cell(slot_cell<D>(s))) continue;
    m.ftag[s] |= kTagRequiredEntity;
    for (int k = 0; k < D; ++k) m.vtag[m.facet_vertex(s, k)] |= kTagRequired;
  }
}

/// The marks freeze_boundary added, off again, so that a later run without -nosurf is free: the
/// input's vertices get their own corner and required tags back (frozen, every boundary vertex
/// had become a required corner), the facets lose the required tag unless the input had some.
void unfreeze_boundary(const Mesh& in, const std::vector<Index>& old_to_new, Mesh& out) {
  constexpr std::uint8_t kFixed = kTagCorner | kTagRequired;
  for (Index v = 0; v < in.n_vertices(); ++v) {
    const Index w = old_to_new[v];  // the input's vertices keep their numbers in the work mesh
    if (w != kNone) out.vertex_tags[w] = static_cast<std::uint8_t>((out.vertex_tags[w] & ~kFixed) | (in.vertex_tags[v] & kFixed));
  }
  auto any = [](const std::vector<std::uint8_t>& tags) {
    return std::any_of(tags.begin(), tags.end(), [](std::uint8_t t) { return (t & kTagRequiredEntity) != 0; });
  };
  auto clear = [](std::vector<std::uint8_t>& tags) {
    for (auto& t : tags) t = static_cast<std::uint8_t>(t & ~kTagRequiredEntity);
  };
  if (!any(in.edge_tags)) clear(out.edge_tags);
  if (in.n_tetrahedra() > 0 && !any(in.triangle_tags)) clear(out.triangle_tags);  // 3D: the boundary faces
}

/// The largest distance between a boundary edge and the curve the engine reconstructs through
/// it (9 points per edge; in 3D the PN patch of each boundary face): how far the discrete
/// boundary is from the smooth one, what --hausd bounds.
template <int D>
double boundary_deviation(SimplexMesh<D, D>& m, const BoundaryOptions& options) {
  if constexpr (D == 3) {
    (void)options;
    return surface_deviation(m);  // the vertex normals of the run's classification stay
  } else {
    const BoundaryRules<2, 2> rules(m, options);  // the tags of the run's classification stay
    double worst = 0;
    for (Index s = 0; s < static_cast<Index>(m.fref.size()); ++s) {
      if (m.fref[s] == kNoFacet || !m.alive_cell(slot_cell<2>(s)) || !m.is_boundary_facet(s)) continue;
      const Index a = m.facet_vertex(s, 0), b = m.facet_vertex(s, 1);
      for (int k = 1; k < 10; ++k)
        worst = std::max(worst, distance_to_segment(rules.curve_point(a, b, 0.1 * k), m.point(a), m.point(b)));
    }
    return worst;
  }
}

template <int D>
MetricPoint<D> vertex_point(const Mesh& mesh, const std::vector<double>& metric, Index v) {
  return MetricPoint<D>::with_metric(Vec<D>::load(mesh.point(v)), Sym<D>::load(&metric[sym_size(D) * static_cast<size_t>(v)]));
}

template <int D>
MeshSummary summarize_in(const Mesh& mesh, const std::vector<double>& metric) {
  check_input_mesh(mesh, D, "mesh");
  check_metric_size(mesh, D, metric, "metric");
  const NoField<D> none;
  MetricModel<D> model(none);
  const SimplexMesh<D, D> work = SimplexMesh<D, D>::from_mesh(mesh);
  for (Index v = 0; v < work.vertex_capacity(); ++v) model.store(v, vertex_point<D>(mesh, metric, v));
  return summarize(work, model);
}

template <int D>
std::vector<double> qualities_in(const Mesh& mesh, const std::vector<double>& metric) {
  const NoField<D> none;
  const MetricModel<D> model(none);
  const std::vector<Index>& cells = D == 2 ? mesh.triangles : mesh.tetrahedra;
  std::vector<double> q(cells.size() / (D + 1));
  for (size_t c = 0; c < q.size(); ++c) {
    MetricPoint<D> p[D + 1];
    const MetricPoint<D>* pp[D + 1];
    for (int i = 0; i <= D; ++i) {
      p[i] = vertex_point<D>(mesh, metric, cells[(D + 1) * c + i]);
      pp[i] = &p[i];
    }
    q[c] = model.quality(pp);
  }
  return q;
}

}  // namespace

/// Why a mesh is neither planar nor tetrahedral, in the user's terms.
std::string not_adaptable(const Mesh& mesh) {
  if (mesh.dim == 3 && mesh.n_triangles() > 0)
    return "a surface mesh (triangles in space, not in one plane): surface adaptation is not in Aniso yet; "
           "planar triangle meshes and tetrahedral meshes are";
  return "not a planar triangle mesh nor a tetrahedral mesh";
}

template <int D>
AdaptToMetricResult adapt_to_metric(const Mesh& mesh, std::vector<double> metric, const std::string& metric_source,
                                    const AdaptToMetricOptions& opt) {
  AdaptToMetricResult res;
  Stopwatch sw;
  check_input_mesh(mesh, D, opt.mesh_source);
  if (opt.metric_prepared) check_metric_size(mesh, D, metric, metric_source);
  else prepare_metric_field(mesh, D, metric, metric_source, opt);
  res.expected_elements = expected_element_count(D, metric_complexity(mesh, metric));
  const double limit = opt.max_memory_mb > 0 ? std::min(opt.max_elements, opt.max_memory_mb * 1e6 / kBytesPerElement[D])
                                             : opt.max_elements;
  refuse_too_many<D>(mesh, metric, metric_source, res.expected_elements, limit);
  // a run that will take a while says so before it starts (the summary has it too)
  if (res.expected_elements / kElementsPerSecond[D] > 2) {
    char line[200];
    std::snprintf(line, sizeof line, "adapting to %s: about %.0f elements expected (%.3g MB, %.2g s)", metric_source.c_str(),
                  res.expected_elements, res.expected_elements * kBytesPerElement[D] / 1e6,
                  res.expected_elements / kElementsPerSecond[D]);
    opt.log.info(1, line);
  }
  res.times.add("prepare", sw.seconds());

  sw.restart();
  CellAdjacency adjacency = cell_adjacency(mesh);
  BackgroundMetric<D> background(mesh, metric, opt.interpolation, &adjacency);
  SimplexMesh<D, D> work = SimplexMesh<D, D>::from_mesh(mesh, std::move(adjacency));
  MetricModel<D> model(background);
  if (!model.reads_logs()) background.skip_logarithms();
  // Room for the expected output (the metric's element count) with a margin, so that the arrays
  // grow rarely during the adaptation.
  const double expected = res.expected_elements;
  const double cap = std::min(1.6 * expected + 1.2 * work.n_cells(), 2e9);
  const Index vertices = static_cast<Index>(cap / (D == 2 ? 2 : 5)) + mesh.n_vertices();
  work.reserve(vertices, static_cast<Index>(cap));
  model.reserve(vertices);
  AdaptOptions<D> ao = driver_options<D>(BoundaryOptions{opt.angle_deg, opt.detect_angles, opt.hausd}, opt.log,
                                         opt.check_each_phase);
  ao.engine.split_length = opt.split_length;
  ao.engine.collapse_length = 1.0 / opt.split_length;
  ao.engine.collapse_max_new_length = std::min(ao.engine.collapse_max_new_length, opt.split_length);
  // a start much finer than the field keeps its own count as room (its collapses come first)
  ao.max_cells = std::max({kRunawayFactor * expected, 2.0 * work.n_cells(), 1000.0});
  if (opt.max_passes > 0) ao.max_passes = opt.max_passes;
  if (!opt.polish) ao.polish_passes = ao.finish_passes = 0;
  ao.insert = opt.insert;
  ao.swap = opt.swap;
  ao.move = opt.move;
  if (opt.on_phase) {
    // after the check of --check (if any), so that progress is only reported of valid meshes
    auto check = std::move(ao.after_phase);
    ao.after_phase = [check, &opt](const SimplexMesh<D, D>& m, const char* phase) {
      if (check) check(m, phase);
      opt.on_phase(phase, m.n_cells(), m.n_vertices());
    };
  }
  if (opt.freeze_boundary) freeze_boundary(work);
  res.times.add("setup", sw.seconds());
  EngineRun run = run_engine(
      work, model,
      [&](Index v, const Vec<D>& x) {
        MetricPoint<D> p = vertex_point<D>(mesh, metric, v);
        p.x = x;
        p.hint = background.vertex_hint(v);
        return p;
      },
      ao, true);
  for (const auto& p : run.engine.times.phases()) res.times.add(p.first, p.second);
  res.boundary_deviation = boundary_deviation(work, ao.engine.boundary);

  sw.restart();
  res.mesh = std::move(run.mesh);
  res.mesh.ref_names = mesh.ref_names;  // the refs are kept, so are their names
  res.before = run.before;
  res.after = run.after;
  res.engine = run.engine;
  constexpr size_t kN = sym_size(D);
  res.metric.assign(kN * static_cast<size_t>(res.mesh.n_vertices()), 0.0);
  for (Index v = 0; v < work.vertex_capacity(); ++v)
    if (run.old_to_new[v] != kNone) model.point(v, work.point(v)).m.store(&res.metric[kN * static_cast<size_t>(run.old_to_new[v])]);
  if (opt.freeze_boundary) unfreeze_boundary(mesh, run.old_to_new, res.mesh);
  res.times.add("finish", sw.seconds());
  res.unmet = unmet_targets(res.engine, res.mesh.n_cells(), res.expected_elements, res.after.in_band,
                            [&] { return median_edge_log_ratio(res.mesh, res.metric); });
  return res;
}

template AdaptToMetricResult adapt_to_metric<2>(const Mesh&, std::vector<double>, const std::string&,
                                                const AdaptToMetricOptions&);
template AdaptToMetricResult adapt_to_metric<3>(const Mesh&, std::vector<double>, const std::string&,
                                                const AdaptToMetricOptions&);

AdaptToMetricResult adapt_to_metric(const Mesh& mesh, std::vector<double> metric, const std::string& metric_source,
                                    const AdaptToMetricOptions& options) {
  if (mesh.dim == 3 && mesh.n_tetrahedra() > 0) return adapt_to_metric<3>(mesh, std::move(metric), metric_source, options);
  if (mesh.dim == 2 && mesh.n_tetrahedra() == 0) return adapt_to_metric<2>(mesh, std::move(metric), metric_source, options);
  throw InputError(options.mesh_source, 0, not_adaptable(mesh));
}

void prepare_adaptation_input(const Mesh& mesh, int dim, std::vector<double>& metric, const std::string& metric_source,
                              const AdaptToMetricOptions& options) {
  check_input_mesh(mesh, dim, options.mesh_source);
  prepare_metric_field(mesh, dim, metric, metric_source, options);
  // the runaway guard on the whole (the parts of a distributed run each ask for less)
  const double expected = expected_element_count(dim, metric_complexity(mesh, metric));
  const double limit = options.max_memory_mb > 0 ? std::min(options.max_elements, options.max_memory_mb * 1e6 / kBytesPerElement[dim])
                                                 : options.max_elements;
  if (dim == 3) refuse_too_many<3>(mesh, metric, metric_source, expected, limit);
  else refuse_too_many<2>(mesh, metric, metric_source, expected, limit);
}

MeshSummary summarize_with_metric(const Mesh& mesh, const std::vector<double>& metric) {
  if (mesh.dim == 3 && mesh.n_tetrahedra() > 0) return summarize_in<3>(mesh, metric);
  if (mesh.dim == 2) return summarize_in<2>(mesh, metric);
  throw InputError("mesh", 0, not_adaptable(mesh));
}

std::vector<double> cell_qualities(const Mesh& mesh, const std::vector<double>& metric) {
  return mesh.n_tetrahedra() > 0 ? qualities_in<3>(mesh, metric) : qualities_in<2>(mesh, metric);
}

}  // namespace aniso
