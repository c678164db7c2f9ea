// aniso adapt: metric-driven adaptation of a planar or tetrahedral mesh (MMG-compatible command line).
#include <cmath>
#include <cstdio>
#include <limits>

#include <nlohmann/json.hpp>

#include "adapt/adapt_parametric.hpp"
#include "adapt/adapt_surface.hpp"
#include "adapt/adapt_to_metric.hpp"
#include "cli.hpp"
#include "io/mesh_io.hpp"
#include "io/svg.hpp"
#include "io/vtu.hpp"
#include "metric/natural_metric.hpp"
#include "parallel/distributed.hpp"
#include "parallel/partition.hpp"
#include "parallel/parts.hpp"
#include "metric_options.hpp"
#include "mpi.hpp"
#include "pipeline/adapt_to_function.hpp"
#include "report.hpp"

namespace aniso::cli {

namespace {

struct AdaptArgs {
  std::string input, metric, output, vtu, svg, interp = "log", hgrad_space;  // "": the path's own default
  AdaptToMetricOptions opt;
  bool no_angle = false, json = false, check = false;
  int verbose = 1;
  std::string function;  // --function: the a priori loop instead of a metric
  HessianCliArgs h;
  int cycles = 5;
  double hsiz = 0;               // --hsiz: one isotropic size everywhere (MMG's -hsiz)
  bool optim = false;            // --optim: keep the input's own sizes (MMG's -optim)
  bool defaults = false;         // --defaults: print the parameters' defaults (MMG's -val)
  bool noinsert = false, noswap = false, nomove = false, nosurf = false;
  bool hgrad_given = false;  // --hgrad on the command line (else each path has its default)
  std::string surface;       // --surface: the exact geometry of a surface mesh (implicit F = 0)
  double hausd_rel = 1e-3;   // --hausd-rel: a surface's bound relative to its bounding-box diagonal
  bool hausd_given = false;
  std::string parametric;      // --parametric "X; Y; Z" (of u, v)
  std::vector<double> domain;  // --domain u0 u1 v0 v1
  DistributedOptions distributed;  // --parts K --rounds R: adaptation by parts (in turn, or on MPI ranks)
  bool rank_files = false;         // under mpirun: each rank also writes its part of the result (OUT.<rank>.mesh)
  int threads = 1;                 // --threads N: N parts adapted at once on N threads
};

/// aniso adapt --parametric "X; Y; Z" --domain u0 u1 v0 v1: the parameter rectangle meshed to
/// the surface's metric, mapped to R³ (adapt_parametric.hpp).
int run_adapt_parametric(AdaptArgs& a) {
  Stopwatch total;
  if (!a.input.empty() || !a.metric.empty() || a.hsiz > 0 || a.optim || !a.svg.empty())
    throw InputError("--parametric", 0, "the parametric route makes its own start mesh: no input mesh, --metric, --hsiz, --optim or --svg");
  if (a.domain.size() != 4) throw InputError("--domain", 0, "give u0 u1 v0 v1");
  ParametricOptions po;
  split_parametric(a.parametric, po);
  po.u0 = a.domain[0];
  po.u1 = a.domain[1];
  po.v0 = a.domain[2];
  po.v1 = a.domain[3];
  po.hausd = a.hausd_given ? a.opt.hausd : 0;
  po.hausd_rel = a.hausd_rel;
  po.hmin = a.opt.hmin;
  po.hmax = a.opt.hmax;
  po.iso = a.h.iso;
  po.split_length = a.opt.split_length;
  po.check_each_phase = a.check;
  po.log = a.opt.log;
  if (a.output.empty()) throw InputError("--parametric", 0, "give the output mesh (-o OUT.mesh)");
  check_output_path(a.output, {".mesh", ".meshb", ".msh", ".vtu"});
  if (!a.vtu.empty()) check_output_path(a.vtu, {".vtu"});
  const ParametricResult r = adapt_parametric(po);
  OutputBatch batch;
  write_mesh(batch.add(a.output), r.mesh);
  if (!a.vtu.empty()) write_vtu(batch.add(a.vtu), r.mesh, {}, {});
  batch.commit();
  const SurfaceDistance& d = r.distance;
  if (a.json) {
    nlohmann::json j;
    j["output"] = a.output;
    j["parametric"] = a.parametric;
    j["hausd"] = r.hausd;
    j["after"] = summary_json(r.after);
    j["distance"] = distance_json(d);
    put_outcome(j, r.unmet, total.seconds());
    std::printf("%s\n", j.dump().c_str());
  } else if (a.verbose >= 1) {
    std::printf("parametric  (%s) on [%g, %g] x [%g, %g], Hausdorff bound %.3g\n%s", a.parametric.c_str(), po.u0, po.u1, po.v0,
                po.v1, r.hausd, r.after.text("output " + a.output + " (lengths and quality in the parameter plane's metric)").c_str());
    std::printf("%s", distance_text(d).c_str());
    std::printf("  time         %.3fs\n", total.seconds());
  }
  return finish_outputs(r.unmet);
}

/// aniso adapt SURFACE.mesh --surface F: a surface mesh to its curvature metric (adapt_surface.hpp).
int run_adapt_surface(AdaptArgs& a, const Mesh& in) {
  Stopwatch total;
  // --iso: with --function the Hessian's, on a surface the curvature's
  SurfaceAdaptOptions so = surface_adapt_options(a.opt, a.surface, a.hausd_given, a.hausd_rel, a.hgrad_given, a.h.iso);
  if (a.hsiz > 0 || a.optim || !a.svg.empty())
    throw InputError(a.input, 0, "a surface mesh is adapted to its curvature metric (and --metric): --hsiz, --optim and --svg are not for surfaces");
  if (!a.metric.empty()) {
    std::string used;
    so.metric = load_metric(in, a.input, a.metric, a.opt.hmax, a.opt.log, &used);
    check_output_is_not_input(a.output, a.metric);
  }
  SurfaceAdaptResult r = adapt_surface(in, so);
  OutputBatch batch;
  write_mesh_with_metric(batch.add(a.output), r.mesh, r.metric);
  const std::string sol = sibling_sol_path(a.output);
  if (!sol.empty()) write_medit_sol(batch.add(sol), 3, {metric_field(r.metric, 3)});
  if (!a.vtu.empty()) write_vtu(batch.add(a.vtu), r.mesh, {tensor_array("metric", r.metric, 3)}, {});
  batch.commit();
  const SurfaceDistance& d = r.after_distance;
  if (a.json) {
    nlohmann::json j;
    j["input"] = a.input;
    j["output"] = a.output;
    j["surface"] = a.surface.empty() ? "discrete" : a.surface;
    j["hausd"] = r.hausd;
    j["before"] = summary_json(r.before);
    j["after"] = summary_json(r.after);
    j["distance"] = distance_json(d);
    j["passes"] = r.engine.passes;
    j["converged"] = r.engine.converged;
    put_outcome(j, r.unmet, total.seconds());
    std::printf("%s\n", j.dump().c_str());
  } else if (a.verbose >= 1) {
    const std::string geometry = a.surface.empty() ? "the input made smooth (its PN patches; no --surface)" : a.surface;
    std::printf("surface  %s, Hausdorff bound %.3g%s\n%s%s", geometry.c_str(), r.hausd,
                a.hausd_given ? "" : " (--hausd-rel times the bounding-box diagonal)", r.before.text("input " + a.input).c_str(),
                r.after.text("output " + a.output).c_str());
    std::printf("%s", distance_text(d).c_str());
    std::printf("  time         %.3fs (%d passes)\n", total.seconds(), r.engine.passes);
  }
  return finish_outputs(r.unmet);
}

/// Writes the mesh, its metric (inside a .msh, else the .sol beside it) and the optional
/// pictures, all or nothing. A planar mesh that came in Dimension 3 (`flat`) goes back in it;
/// qualities and pictures are the planar mesh's.
void write_adapt_outputs(const AdaptArgs& a, const Mesh& mesh, const std::vector<double>& metric,
                         const FlatMesh* flat = nullptr) {
  const bool lift = flat && flat->flat;
  const Mesh out = lift ? unflatten(*flat, mesh) : mesh;
  const std::vector<double> out_metric = lift ? with_normal_size(metric) : metric;
  const int dim = out.dim;
  OutputBatch batch;
  write_mesh_with_metric(batch.add(a.output), out, out_metric);
  const std::string sol = sibling_sol_path(a.output);
  if (!sol.empty()) write_medit_sol(batch.add(sol), dim, {metric_field(out_metric, dim)});
  if (!a.vtu.empty()) write_vtu(batch.add(a.vtu), out, {tensor_array("metric", out_metric, dim)},
                                {{"quality", 1, cell_qualities(mesh, metric)}});
  if (!a.svg.empty()) write_svg(batch.add(a.svg), mesh, cell_qualities(mesh, metric), {});
  batch.commit();
}

/// The output paths, before any work: a directory that exists and is writable, a known extension.
void check_adapt_outputs(const AdaptArgs& a) {
  check_output_path(a.output, {".mesh", ".meshb", ".msh", ".vtu"});
  if (!a.vtu.empty()) check_output_path(a.vtu, {".vtu"});
  if (!a.svg.empty()) check_output_path(a.svg, {".svg"});
}

/// aniso adapt --function EXPR: cycles of (Hessian metric of f at the vertices; adapt).
int run_adapt_function(AdaptArgs& a) {
  if (!a.metric.empty()) throw InputError("--metric", 0, "give --metric or --function, not both");
  const Expression f = parse_function_option(a.function);
  a.opt.log.verbosity = a.verbose;
  a.opt.detect_angles = !a.no_angle;
  a.opt.check_each_phase = a.check;
  a.opt.mesh_source = a.input;
  Stopwatch total;
  if (a.output.empty()) a.output = default_output_path(a.input);
  check_adapt_outputs(a);
  const Mesh in = load_mesh(a.input, a.opt.log);
  for (const std::string& out : {a.output, sibling_sol_path(a.output), a.vtu, a.svg})
    if (!out.empty()) check_output_is_not_input(out, a.input);
  const bool volume = in.dim == 3 && in.n_tetrahedra() > 0;
  if (!volume && (in.dim != 2 || in.n_triangles() == 0))
    throw InputError(a.input, 0, "aniso adapt --function adapts planar triangle meshes and tetrahedral meshes");
  if (!volume && f.depends_on(2)) throw InputError("--function", 0, "'" + f.text() + "' uses z on a planar mesh");
  if (volume && !a.svg.empty()) throw InputError("--svg", 0, "pictures are planar: use --vtu for a tetrahedral mesh");
  a.h.hmin = a.opt.hmin;
  a.h.hmax = a.opt.hmax;
  a.h.hgrad = a.hgrad_given ? a.opt.hgrad : volume ? kFunctionGradation3d : kFunctionGradation;
  a.h.anisomax = a.opt.max_aspect;
  FunctionAdaptOptions fo;
  fo.metric = hessian_metric_options(a.h);
  // else the Hessian metric's own rule (metric space, see hessian_metric.hpp), mixed on tetrahedra
  // (kFunctionGradation3d says why)
  if (!a.hgrad_space.empty())
    fo.metric.hgrad_space = a.hgrad_space == "metric" ? GradationSpace::kMetric : GradationSpace::kMixed;
  else if (volume)
    fo.metric.hgrad_space = GradationSpace::kMixed;
  fo.adapt = a.opt;
  fo.cycles = a.cycles;
  fo.hessian = function_hessian_options(a.h, volume ? 3 : 2);
  // progress on stderr, as every command's (stdout holds the result: the summary or the JSON)
  if (!a.json && a.verbose >= 1) fo.on_cycle = [](const CycleStats& s) { std::fprintf(stderr, "%s\n", cycle_line(s).c_str()); };
  FunctionAdaptResult r = adapt_to_function(in, f, fo);
  write_adapt_outputs(a, r.mesh, r.metric);
  if (a.json) {
    nlohmann::json j;
    j["input"] = a.input;
    j["output"] = a.output;
    j["function"] = f.text();
    j["after"] = summary_json(r.last.after);
    for (const CycleStats& s : r.cycles)
      j["cycles"].push_back({{"cycle", s.cycle}, {"elements", s.elements}, {"vertices", s.vertices},
                             {"requested", s.requested_elements}, {"metric_elements", s.metric_elements},
                             {"flagged", s.flagged}, {"in_band", s.in_band}, {"q_min", s.q_min}, {"q_mean", s.q_mean},
                             {"error_max", s.error_max}, {"error_l2", s.error_l2}, {"seconds", s.seconds},
                             {"remade_for_count", s.remade}});
    put_outcome(j, r.unmet, total.seconds());
    std::printf("%s\n", j.dump().c_str());
  } else if (a.verbose >= 1) {
    std::printf("%s  time         %.3fs\n", r.last.after.text("output " + a.output).c_str(), total.seconds());
  }
  return finish_outputs(r.unmet);
}

/// MMG's -val: the parameters and their defaults.
int print_defaults() {
  const AdaptToMetricOptions d;
  std::printf("aniso adapt defaults:\n  --hmin %g\n  --hmax none (the metric's sizes)\n  --hgrad %g\n  --hausd %g\n"
              "  --angle %g\n  --lmax %g\n  --max-elements %g\n  --interp log\n  --hgrad-space mixed\n",
              d.hmin, d.hgrad, d.hausd, d.angle_deg, d.split_length, d.max_elements);
  return kDone;
}

/// Sizes the user gave must be sizes: positive and finite (--hmax infinite means none).
void check_size_options(const AdaptArgs& a) {
  if (!(a.opt.hmax > 0)) throw InputError("--hmax", 0, "must be positive (got " + number(a.opt.hmax) + ")");
  if (!(a.opt.hmin >= 0) || !std::isfinite(a.opt.hmin))
    throw InputError("--hmin", 0, "must be zero or positive and finite (got " + number(a.opt.hmin) + ")");
  if (a.hsiz != 0 && !(a.hsiz > 0 && std::isfinite(a.hsiz)))
    throw InputError("--hsiz", 0, "must be positive and finite (got " + number(a.hsiz) + ")");
  if (!(a.opt.max_elements >= 1)) throw InputError("--max-elements", 0, "must be at least 1");
  if (!(a.opt.max_memory_mb >= 0) || !std::isfinite(a.opt.max_memory_mb))
    throw InputError("--max-memory", 0, "must be a positive number of megabytes");
  const int sources = !a.metric.empty() + (a.hsiz > 0) + a.optim;
  if (sources > 1) throw InputError("adapt", 0, "give one of --metric, --hsiz, --optim");
}

/// The metric of this run and what it came from: --hsiz, --optim (the input's own sizes), a
/// file (given, or IN.solb/IN.sol beside the mesh), or --hmax alone.
std::vector<double> run_metric(const AdaptArgs& a, const Mesh& in, std::string* source, std::string* path) {
  if (a.optim) {
    *source = "--optim (the natural metric of " + a.input + ")";
    return natural_metric(in);
  }
  const bool uniform = a.hsiz > 0;
  std::vector<double> m = load_metric(in, a.input, uniform ? std::string() : a.metric,
                                      uniform ? a.hsiz : a.opt.hmax, a.opt.log, path, uniform);
  const bool beside = a.metric.empty() && path->find("($NodeData)") == std::string::npos;
  *source = !path->empty() ? *path + (beside ? " (found beside the mesh)" : "")
                           : uniform ? "--hsiz " + number(a.hsiz) : "--hmax " + number(a.opt.hmax);
  // a metric file with --hmin/--hmax: the sizes are clipped to them, as MMG does
  if (!path->empty() && (a.opt.hmin > 0 || std::isfinite(a.opt.hmax)))
    *source += ", sizes clipped to [" + number(a.opt.hmin) + ", " + number(a.opt.hmax) + "]";
  return m;
}

int run_adapt(AdaptArgs& a) {
  if (a.defaults) return mpi_world().rank > 0 ? kDone : print_defaults();
  if (a.threads > 1 && (!a.function.empty() || !a.parametric.empty()))
    throw InputError("--threads", 0, "threads adapt to a metric by parts: not with --function or --parametric");
  if (mpi_world().size > 1 && (!a.parametric.empty() || !a.function.empty()))
    throw InputError("mpirun", 0, "a distributed run adapts a mesh to a metric (no --function or --parametric)");
  if (!a.parametric.empty()) {
    check_size_options(a);
    return run_adapt_parametric(a);
  }
  if (a.input.empty()) throw InputError("adapt", 0, "give the input mesh (aniso adapt IN.mesh ...)");
  check_size_options(a);
  a.opt.insert = !a.noinsert;
  a.opt.swap = !a.noswap;
  a.opt.move = !a.nomove;
  a.opt.freeze_boundary = a.nosurf;
  if (!a.function.empty()) return run_adapt_function(a);
  a.opt.log.verbosity = a.verbose;
  a.opt.detect_angles = !a.no_angle;
  a.opt.check_each_phase = a.check;
  a.opt.mesh_source = a.input;
  a.opt.interpolation = a.interp == "size" ? MetricInterpolation::kSize : MetricInterpolation::kLogEuclidean;
  a.opt.hgrad_space = a.hgrad_space == "metric" ? GradationSpace::kMetric : GradationSpace::kMixed;
  // under mpirun the ranks are the parts; ranks ≥ 1 adapt what rank 0 sends them
  const MpiWorld& world = mpi_world();
  if (world.size > 1) {
    if (a.distributed.parts > 1 && a.distributed.parts != world.size)
      throw InputError("--parts", 0, "under mpirun the parts are the ranks (-np " + std::to_string(world.size) + "): no --parts");
    a.distributed.parts = world.size;
    if (a.output.empty()) a.output = default_output_path(a.input);
    if (world.rank > 0) return mpi_worker(part_options(a.opt), a.rank_files ? rank_file_path(a.output, world.rank) : "");
  }
  if (a.threads < 1) throw InputError("--threads", 0, "at least 1 thread");
  if (a.threads > 1) {
    if (world.size > 1) throw InputError("--threads", 0, "under mpirun the parts are the ranks: no --threads");
    if (a.distributed.parts > 1 && a.distributed.parts != a.threads)
      throw InputError("--threads", 0, "one part a thread: --parts " + std::to_string(a.distributed.parts) + " with --threads " + std::to_string(a.threads));
    a.distributed.parts = a.threads;
  }
  Stopwatch total;
  Stopwatch sw;
  if (a.output.empty()) a.output = default_output_path(a.input);
  check_adapt_outputs(a);
  const Mesh loaded = load_mesh(a.input, a.opt.log);
  // a planar mesh written in Dimension 3 (z = c everywhere) is adapted as the planar mesh it is
  const FlatMesh flat = flatten_if_planar(loaded);
  if (loaded.dim == 3 && loaded.n_tetrahedra() == 0 && loaded.n_triangles() > 0 && !flat.flat) {
    for (const std::string& out : {a.output, sibling_sol_path(a.output), a.vtu})
      if (!out.empty()) check_output_is_not_input(out, a.input);
    // (the other ranks wait for planar or volume parts)
    if (world.size > 1) throw InputError(a.input, 0, "a surface mesh is not adapted by parts: run it without mpirun");
    if (a.threads > 1) throw InputError(a.input, 0, "a surface mesh is not adapted by parts: run it without --threads");
    return run_adapt_surface(a, loaded);
  }
  const Mesh& in = flat.flat ? flat.mesh : loaded;
  std::string metric_source, metric_path;
  std::vector<double> metric = run_metric(a, flat.flat && !a.optim ? loaded : in, &metric_source, &metric_path);
  if (flat.flat && !a.optim) metric = planar_block(metric);  // read against the 3D mesh: its xy block
  const double t_read = sw.seconds();
  // outputs may never overwrite an input: checked before the work starts
  if (a.output.empty()) a.output = default_output_path(a.input);
  const std::string sol = sibling_sol_path(a.output);
  for (const std::string& out : {a.output, sol, a.vtu, a.svg}) {
    if (out.empty()) continue;
    check_output_is_not_input(out, a.input);
    if (!metric_path.empty()) check_output_is_not_input(out, metric_path);
  }
  if (!a.svg.empty() && in.dim != 2) throw InputError("--svg", 0, "pictures are planar: use --vtu for a tetrahedral mesh");
  if (flat.flat) a.opt.log.info(1, a.input + ": triangles in the plane z = " + number(flat.z) + ": adapted as a planar mesh, written back in 3D");
  AdaptToMetricResult res =
      a.distributed.parts > 1
          ? adapt_distributed(in, std::move(metric), metric_source, a.opt, a.distributed,
                              world.size > 1   ? mpi_part_adapter()
                              : a.threads > 1 ? PartAdapter(adapt_parts_on_threads)
                                              : PartAdapter(adapt_parts_in_turn))
          : adapt_to_metric(in, std::move(metric), metric_source, a.opt);
  if (world.size > 1 && a.rank_files) {
    // the result cut into one part a rank (METIS, equal expected work), each written by its rank
    // with its cut facets required: together they are the output mesh
    std::vector<char> on_cut;
    const std::vector<int> part = partition_cells(res.mesh, cell_work(res.mesh, res.metric), world.size);
    const std::vector<MeshPart> parts = split_mesh(res.mesh, res.metric, part, world.size, on_cut);
    mpi_release_workers(&parts);
    if (parts[0].mesh.n_cells() > 0) write_mesh(rank_file_path(a.output, 0), parts[0].mesh);
  } else if (world.size > 1) {
    mpi_release_workers();
  }

  sw.restart();
  write_adapt_outputs(a, res.mesh, res.metric, &flat);
  res.times.add("write", sw.seconds());
  PhaseTimes times;
  times.add("read", t_read);
  for (auto& p : res.times.phases()) times.add(p.first, p.second);

  if (a.json) {
    nlohmann::json j = adapt_report_json(adapt_run(res), times, total.seconds());
    j["input"] = a.input;
    j["output"] = a.output;
    j["metric"] = {{"source", metric_source}, {"expected_elements", res.expected_elements}};
    if (res.boundary_deviation >= 0) j["boundary_deviation"] = res.boundary_deviation;
    std::printf("%s\n", j.dump().c_str());
  } else if (a.verbose >= 1) {
    std::printf("metric  %s: about %.0f elements expected (%.3g MB, %.2g s)\n%s", metric_source.c_str(),
                res.expected_elements, res.expected_elements * kBytesPerElement[in.dim] / 1e6,
                res.expected_elements / kElementsPerSecond[in.dim],
                adapt_report_text(adapt_run(res), times, total.seconds(), a.input, a.output).c_str());
    if (res.boundary_deviation >= 0)
      std::printf("  boundary     edges within %.3g of the curved boundary (--hausd %g)\n", res.boundary_deviation,
                  a.opt.hausd);
  }
  return finish_outputs(res.unmet);
}

}  // namespace

Command add_adapt(CLI::App& root) {
  auto args = std::make_shared<AdaptArgs>();
  CLI::App* app = root.add_subcommand("adapt", "adapt a triangle or tetrahedral mesh to a metric field (MMG options accepted), or to a function (--function)");
  app->add_option("input", args->input, "input mesh (.mesh, .meshb, .msh)");  // required but with --defaults
  app->add_option("--metric", args->metric,
                  "metric at the vertices (.sol/.solb tensor, or a scalar size; default: IN.solb, then IN.sol)");
  app->add_option("-o,--output", args->output, "output mesh (.mesh, .meshb, .msh); default IN.o.mesh");
  app->add_option("--hmin", args->opt.hmin, "smallest size");
  app->add_option("--hmax", args->opt.hmax, "largest size (also the size when no metric is given)");
  app->add_option("--hgrad", args->opt.hgrad, "gradation (default 1.3; with --function 1.5, on tetrahedra 2.5; -1: off)")
      ->each([args](const std::string&) { args->hgrad_given = true; });
  app->add_option("--hausd", args->opt.hausd, "max distance a boundary (a surface) may move (default 0.01; surfaces: --hausd-rel)")
      ->each([args](const std::string&) { args->hausd_given = true; });
  app->add_option("--hausd-rel", args->hausd_rel, "surfaces: the bound relative to the bounding-box diagonal (default 1e-3)");
  app->add_option("--surface", args->surface, "surfaces: the exact geometry as an implicit F(x, y, z) (the surface F = 0)");
  app->add_option("--aspect-max", args->opt.max_aspect, "largest aspect ratio of the metric");
  auto* angle = app->add_option("--angle", args->opt.angle_deg, "ridge angle in degrees (default 45)");
  app->add_flag("--no-angle", args->no_angle, "no angle detection: only the file's corners")->excludes(angle);
  app->add_option("--lmax", args->opt.split_length, "split edges longer than this in the metric (default √2; collapse below 1/lmax)");
  app->add_option("--hgrad-space", args->hgrad_space,
                  "gradation rule: mixed (default: sizes grow with distance) or metric (Alauzet's metric space; "
                  "the default with --function on planar meshes)")
      ->check(CLI::IsMember({"mixed", "metric"}));
  app->add_option("--interp", args->interp, "metric interpolation between input vertices: log (default) or size")
      ->check(CLI::IsMember({"log", "size"}));
  app->add_option("--vtu", args->vtu, "also write a .vtu with quality and metric");
  app->add_option("--svg", args->svg, "also write an .svg picture coloured by quality");
  app->add_flag("--json", args->json, "print the summary as one JSON object");
  app->add_flag("--check", args->check, "validate the mesh after every phase (slow)");
  app->add_option("-v,--verbose", args->verbose, "verbosity: -1 silent, 0 warnings and errors, 1 summary (default), 2 per pass");
  app->add_option("--function", args->function, "adapt to this expression of x, y (the a priori loop) instead of a metric");
  app->add_option("--cycles", args->cycles, "--function: cycles of (metric from f at the vertices; adapt), default 5");
  app->add_option("--hsiz", args->hsiz, "one isotropic size everywhere, instead of a metric (MMG's -hsiz)");
  app->add_flag("--optim", args->optim, "keep the input's own sizes: adapt to its natural metric (MMG's -optim)");
  app->add_option("--max-elements", args->opt.max_elements,
                  "refuse a metric whose unit mesh would have more elements than this (default 5e7)");
  app->add_option("--max-memory", args->opt.max_memory_mb,
                  "refuse a metric whose run would need more than this many MB (MMG's -m; estimated)");
  app->add_flag("--noinsert", args->noinsert, "no vertex inserted or removed: swaps and moves only (MMG's -noinsert)");
  app->add_flag("--noswap", args->noswap, "no edge or face swapped (MMG's -noswap)");
  app->add_flag("--nomove", args->nomove, "no vertex moved (MMG's -nomove)");
  app->add_flag("--nosurf", args->nosurf, "the boundary kept as it is: no boundary vertex or facet changed (MMG's -nosurf)");
  app->add_option("--parametric", args->parametric,
                  "a parametric surface \"X; Y; Z\" of u, v, meshed in its parameter plane (no input mesh; with --domain)");
  app->add_option("--domain", args->domain, "--parametric: the parameter rectangle u0 u1 v0 v1")->expected(4);
  app->add_option("--parts", args->distributed.parts,
                  "adapt by K parts with frozen cuts, repartitioned every round (what mpirun -np K does, here in one process)");
  app->add_option("--rounds", args->distributed.rounds, "--parts: rounds of (partition, adapt the parts, merge), default 3 in 2D, 2 in 3D");
  app->add_option("--threads", args->threads,
                  "adapt by N parts at once on N threads (the --parts scheme; default 1; the same mesh as --parts N)");
  app->add_option("--round-rings", args->distributed.round_rings,
                  "--parts: rounds after the first adapt the cells within N rings of the last cuts (default 16; 0: the whole mesh)");
  app->add_option("--part-cells", args->distributed.min_part_cells,
                  "--parts: at least this many expected elements per part, fewer parts otherwise (default 10000; 0: always K)");
  app->add_flag("--rank-files", args->rank_files, "under mpirun: each rank also writes its part of the result to OUT.<rank>.mesh");
  app->add_option("--coarse", args->distributed.coarse, "--parts: first adapt the whole to sizes this many times larger (default 2; 1: no)");
  app->add_flag("--defaults", args->defaults, "print the parameters' defaults and exit (MMG's -val)");
  add_hessian_options(app, args->h, false);
  app->footer(
      "MMG's command line works as is: -in -out -sol -met -hmin -hmax -hsiz -hausd -hgrad -ar -nr -optim\n"
      "-noinsert -noswap -nomove -nosurf -d (= --check) -val (= --defaults) -m (= --max-memory) -v;\n-A -nofem -opnbdy -octree "
      "are what Aniso does anyway; the other MMG options are refused by name (exit 2). README.md: the table.");
  return {app, [args] { return run_adapt(*args); }};
}

}  // namespace aniso::cli
