// aniso solve: the solve → recover → adapt loop on a problem file (issue 5).
#include <cmath>
#include <cstdio>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "cli.hpp"
#include "core/error.hpp"
#include "io/mesh_io.hpp"
#include "io/svg.hpp"
#include "io/vtu.hpp"
#include "pipeline/solve_loop.hpp"
#include "report.hpp"

namespace aniso::cli {

namespace {

struct SolveArgs {
  std::string problem, outdir = "solve-out", method;
  double target = 0;
  int cycles = -1;
  bool json = false;
  bool moving_nodes = false;
  std::string frames;  ///< a PNG per saved step into this folder (time-dependent problems)
  int remesh_every = -1;
  int verbose = 1;
};

/// Writes a text file through the batch (temporary, renamed at commit).
void write_text(OutputBatch& batch, const std::string& path, const std::string& text) {
  const std::string tmp = batch.add(path);
  std::FILE* f = std::fopen(tmp.c_str(), "w");
  if (!f) throw InputError(path, 0, "cannot write the file");
  std::fputs(text.c_str(), f);
  if (std::fclose(f) != 0) throw InputError(path, 0, "cannot write the file");
}

/// A ParaView time series: OUTDIR/series/step_NNNNNN.vtu per saved step and the series.pvd index.
class TimeSeries {
 public:
  TimeSeries(OutputBatch& batch, std::string outdir) : batch_(batch), outdir_(std::move(outdir)) {}
  void add(int step, double t, const Mesh& mesh, const std::vector<NamedArray>& arrays) {
    namespace fs = std::filesystem;
    char name[64];
    std::snprintf(name, sizeof name, "step_%06d.vtu", step);
    // made once the specification has passed its checks and the first mesh exists, so that a bad
    // problem leaves nothing behind
    if (entries_.empty()) fs::create_directories(fs::path(outdir_) / "series");
    write_vtu(batch_.add((fs::path(outdir_) / "series" / name).string()), mesh, arrays, {});
    char entry[160];
    std::snprintf(entry, sizeof entry, "<DataSet timestep=\"%.10g\" part=\"0\" file=\"series/%s\"/>\n", t, name);
    entries_ += entry;
  }
  /// series.pvd, when a step was saved.
  void write_index() {
    if (entries_.empty()) return;
    write_text(batch_, (std::filesystem::path(outdir_) / "series.pvd").string(),
          "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n" + entries_ +
              "</Collection>\n</VTKFile>\n");
  }

 private:
  OutputBatch& batch_;
  std::string outdir_, entries_;
};

/// The steps a time-dependent run saves: every save_every (else every 10 when frames are asked
/// for), and the last.
bool saved_step(int step, int save_every, int last_step, bool frames) {
  const int every = save_every > 0 ? save_every : frames ? 10 : 0;
  return every > 0 && (step % every == 0 || step == last_step);
}

/// A PNG of the mesh coloured by a vertex field (the mean of each triangle's vertices) in [lo, hi].
void write_frame(OutputBatch& batch, const std::string& dir, int step, const Mesh& mesh, const std::vector<double>& field,
                 double lo, double hi, const std::string& label) {
  namespace fs = std::filesystem;
  if (step == 0) fs::create_directories(dir);
  std::vector<double> cell(mesh.n_triangles());
  for (Index t = 0; t < mesh.n_triangles(); ++t)
    cell[t] = (field[mesh.triangles[3 * t]] + field[mesh.triangles[3 * t + 1]] + field[mesh.triangles[3 * t + 2]]) / 3;
  PictureOptions o;
  o.width = 800;
  o.value_min = lo;
  o.value_max = hi > lo ? hi : lo + 1;
  o.legend_label = label;
  char name[64];
  std::snprintf(name, sizeof name, "frame_%06d.png", step);
  write_png(batch.add((fs::path(dir) / name).string()), mesh, cell, o);
}

/// The level sets as VTU point arrays: phi, phi2, phi3, ...
std::vector<NamedArray> phi_arrays(const std::vector<std::vector<double>>& phis) {
  std::vector<NamedArray> arrays;
  for (size_t k = 0; k < phis.size(); ++k) arrays.push_back({k == 0 ? "phi" : "phi" + std::to_string(k + 1), 1, phis[k]});
  return arrays;
}

/// A time-dependent problem: the level-set transport (issue 16).
int run_transport_problem(const SolveArgs& a, const ProblemFile& pf) {
  namespace fs = std::filesystem;
  if (a.verbose >= 1 && !a.json)
    std::printf("aniso solve %s: %s, level-set transport to t = %g, step %g, remeshing every %d steps\n",
                a.problem.c_str(), pf.name.c_str(), pf.transport->t_end, pf.transport->dt, pf.interface.every);
  if (!a.frames.empty() && pf.mesh.dim == 3)
    throw InputError("--frames: pictures are of planar meshes (save the series with output.save_every for ParaView)");
  OutputBatch batch;
  TimeSeries series(batch, a.outdir);
  std::string csv = "step,t,vertices,elements,area,shift,remeshed,moved,seconds\n";
  TransportCallbacks cb;
  const int last_step = static_cast<int>(std::ceil(pf.transport->t_end / pf.transport->dt - 1e-9));
  cb.on_step = [&](const TransportStep& s) {
    char line[200];
    std::snprintf(line, sizeof line, "%d,%.10g,%lld,%lld,%.10g,%.6g,%d,%d,%.3f\n", s.step, s.t, static_cast<long long>(s.vertices),
                  static_cast<long long>(s.elements), s.area,
                  s.shift, s.remeshed ? 1 : 0, s.moved ? 1 : 0, s.seconds);
    csv += line;
  };
  double area_start = 0;
  cb.on_state = [&](const TransportStep& s, const Mesh& mesh, const std::vector<std::vector<double>>& phis) {
    const std::vector<double>& phi = phis.front();
    if (s.step == 0) area_start = s.area;
    if (a.verbose >= 2 || (a.verbose >= 1 && !a.json && s.step % 10 == 0))
      std::fprintf(stderr, "%s\n", transport_step_line(s, area_start).c_str());  // progress on stderr
    if (!saved_step(s.step, pf.save_every, last_step, !a.frames.empty())) return;
    // φ from −4ε (red, inside) to 4ε (blue): the interface's layer in the middle of the map
    if (!a.frames.empty()) write_frame(batch, a.frames, s.step, mesh, phi, -4 * pf.interface.width, 4 * pf.interface.width, "phi");
    if (pf.save_every > 0) series.add(s.step, s.t, mesh, phi_arrays(phis));
  };
  const TransportResult r = run_transport(pf.mesh, *pf.transport, pf.interface, cb);
  fs::create_directories(a.outdir);
  const std::string stem = (fs::path(a.outdir) / "solution").string();
  std::vector<VertexField> phi_fields;
  for (const std::vector<double>& values : r.phi) {
    VertexField phi;
    phi.kind = VertexField::kScalar;
    phi.ncomp = 1;
    phi.values = values;
    phi_fields.push_back(std::move(phi));
  }
  write_mesh(batch.add(stem + ".mesh"), r.mesh);
  write_medit_sol(batch.add((fs::path(a.outdir) / "phi.sol").string()), r.mesh.dim, phi_fields);
  write_vtu(batch.add(stem + ".vtu"), r.mesh, phi_arrays(r.phi), {});
  series.write_index();
  write_text(batch, (fs::path(a.outdir) / "history.csv").string(), csv);
  const nlohmann::json report = transport_report_json(pf, r);
  write_text(batch, (fs::path(a.outdir) / "report.json").string(), report.dump(2) + "\n");
  batch.commit();
  if (a.json)
    std::printf("%s\n", report.dump().c_str());
  else if (a.verbose >= 1) {
    char shape[64] = "";
    if (r.shape_error_l1 >= 0) std::snprintf(shape, sizeof shape, ", L1 shape error %.4g", r.shape_error_l1);
    std::printf("final: t = %g after %d steps, %.0f vertices on average (max %lld), area %.6g -> %.6g (%.2e)%s, %.1f s; "
                "wrote %s.mesh, phi.sol, history.csv and report.json\n",
                pf.transport->t_end, r.steps, r.vertices_mean, static_cast<long long>(r.vertices_max), r.area_start, r.area_end,
                r.area_rel_error, shape, r.seconds, stem.c_str());
  }
  return kDone;
}

/// A wave problem: windows of Hessian-adapted meshes (issue 16).
int run_wave_problem(const SolveArgs& a, const ProblemFile& pf) {
  namespace fs = std::filesystem;
  const WaveSpec& w = *pf.wave;
  if (a.verbose >= 1 && !a.json)
    std::printf("aniso solve %s: %s, %s equation to t = %g, step %g, %s\n", a.problem.c_str(), pf.name.c_str(),
                w.solver.equation == TimeEquation::kHeat ? "heat" : "wave", w.t_end,
                w.solver.dt,
                pf.wave_adapt.every > 0 ? ("windows of " + std::to_string(pf.wave_adapt.every) + " steps").c_str()
                                        : "fixed mesh");
  OutputBatch batch;
  TimeSeries series(batch, a.outdir);
  std::string csv = "step,t,vertices,elements,energy,energy_lost,remeshed,seconds\n";
  const int last_step = static_cast<int>(std::ceil(w.t_end / w.solver.dt - 1e-9));
  WaveCallbacks cb;
  cb.on_step = [&](const WaveStepStats& s) {
    char line[200];
    std::snprintf(line, sizeof line, "%d,%.10g,%lld,%lld,%.10g,%.6g,%d,%.3f\n", s.step, s.t, static_cast<long long>(s.vertices),
                  static_cast<long long>(s.elements), s.energy,
                  s.energy_lost, s.remeshed ? 1 : 0, s.seconds);
    csv += line;
    if (a.verbose >= 2 || (a.verbose >= 1 && !a.json && s.step % 20 == 0))
      std::fprintf(stderr, "step %5d  t %-8.4g %7lld vertices  energy %.6g%s  %.1fs\n", s.step, s.t,
                   static_cast<long long>(s.vertices), s.energy,
                   s.remeshed ? "  remeshed" : "", s.seconds);
  };
  cb.on_state = [&](const WaveStepStats& s, const Mesh& mesh, const WaveState& state) {
    if (!saved_step(s.step, pf.save_every, last_step, !a.frames.empty())) return;
    if (!a.frames.empty()) {  // u symmetric about 0 in each frame's own range
      double m = 0;
      for (double x : state.u) m = std::max(m, std::fabs(x));
      write_frame(batch, a.frames, s.step, mesh, state.u, -m, m, "u");
    }
    if (pf.save_every > 0) series.add(s.step, s.t, mesh, {{"u", 1, state.u}});
  };
  const WaveResult r = run_wave(pf.mesh, w, pf.wave_adapt, cb);
  double l2 = -1, reference_seconds = 0;
  if (pf.reference) {
    WaveAdaptSpec fixed;
    fixed.every = 0;
    const WaveResult ref = run_wave(*pf.reference, w, fixed);
    l2 = relative_l2_difference(r.mesh, r.state.u, ref.mesh, ref.state.u);
    reference_seconds = ref.seconds;
  }
  fs::create_directories(a.outdir);
  const std::string stem = (fs::path(a.outdir) / "solution").string();
  VertexField u;
  u.kind = VertexField::kScalar;
  u.ncomp = 1;
  u.values = r.state.u;
  write_mesh(batch.add(stem + ".mesh"), r.mesh);
  write_medit_sol(batch.add((fs::path(a.outdir) / "u.sol").string()), 2, {u});
  write_vtu(batch.add(stem + ".vtu"), r.mesh, {{"u", 1, r.state.u}}, {});
  series.write_index();
  write_text(batch, (fs::path(a.outdir) / "history.csv").string(), csv);
  const nlohmann::json j = wave_report_json(pf, r, l2, reference_seconds);
  write_text(batch, (fs::path(a.outdir) / "report.json").string(), j.dump(2) + "\n");
  batch.commit();
  if (a.json)
    std::printf("%s\n", j.dump().c_str());
  else if (a.verbose >= 1) {
    char ref[80] = "";
    if (l2 >= 0) std::snprintf(ref, sizeof ref, ", relative L2 to the reference %.4g", l2);
    std::printf("final: t = %g after %d steps, %.0f vertices on average (max %lld), energy lost to remeshing %.3g%% "
                "(largest %.3g%%)%s, %.1f s; wrote %s.mesh, u.sol, history.csv and report.json\n",
                w.t_end, r.steps, r.vertices_mean, static_cast<long long>(r.vertices_max), 100 * r.energy_lost_total, 100 * r.energy_lost_max,
                ref, r.seconds, stem.c_str());
  }
  return kDone;
}

int run_solve(const SolveArgs& a) {
  ProblemFile pf = read_problem_file(a.problem);
  if (pf.transport) {
    if (a.moving_nodes) pf.interface.moving_nodes = true;
    if (a.remesh_every >= 0) pf.interface.every = a.remesh_every;
    return run_transport_problem(a, pf);
  }
  if (pf.wave) {
    if (a.remesh_every >= 0) pf.wave_adapt.every = a.remesh_every;
    if (a.target > 0) pf.wave_adapt.target = a.target;
    return run_wave_problem(a, pf);
  }
  if (a.target > 0) pf.loop.target = a.target;
  if (a.cycles >= 0) pf.loop.cycles = a.cycles;
  if (a.method == "metric") pf.loop.method = AdaptMethod::kMetric;
  if (a.method == "hde") pf.loop.method = AdaptMethod::kHde;
  if (a.verbose >= 1 && !a.json)
    std::printf("aniso solve %s: %s, %s method, target %.0f elements, %d cycles\n", a.problem.c_str(),
                pf.name.c_str(), pf.loop.method == AdaptMethod::kMetric ? "metric" : "hde", pf.loop.target,
                pf.loop.cycles);
  const SolveLoopResult r = solve_adapt_loop(pf, [&](const SolveCycle& c) {
    if (a.verbose >= 1 && !a.json) {
      std::fprintf(stderr, "%s\n", solve_cycle_line(c).c_str());  // progress on stderr
    }
  });
  std::filesystem::create_directories(a.outdir);
  const std::string stem = (std::filesystem::path(a.outdir) / "solution").string();
  VertexField u;
  u.kind = VertexField::kScalar;
  u.ncomp = 1;
  u.values = r.u;
  const nlohmann::json report = solve_report_json(pf, r);
  OutputBatch batch;
  write_mesh(batch.add(stem + ".mesh"), r.mesh);
  // u as u.sol, not solution.sol: beside solution.mesh that name would be read as its metric
  // (MMG's rule, which adapt, stats and render follow), and a solution is not a size
  write_medit_sol(batch.add((std::filesystem::path(a.outdir) / "u.sol").string()), r.mesh.dim, {u});
  write_vtu(batch.add(stem + ".vtu"), r.mesh, {{"u", 1, r.u}}, {});
  if (r.failed_mesh.n_cells() > 0)  // for inspection: the mesh the solver could not use
    write_mesh(batch.add((std::filesystem::path(a.outdir) / "failed.mesh").string()), r.failed_mesh);
  {
    const std::string tmp = batch.add((std::filesystem::path(a.outdir) / "report.json").string());
    std::FILE* f = std::fopen(tmp.c_str(), "w");
    if (!f) throw InputError(tmp, 0, "cannot write the report");
    std::fputs((report.dump(2) + "\n").c_str(), f);
    if (std::fclose(f) != 0) throw InputError(tmp, 0, "cannot write the report");
  }
  batch.commit();
  if (a.json)
    std::printf("%s\n", report.dump().c_str());
  else if (a.verbose >= 1) {
    char err[48] = "no exact solution";  // e_tot is NaN then; "nan" reads as a failure
    if (std::isfinite(r.e_tot)) std::snprintf(err, sizeof err, "e_tot %.4g", r.e_tot);
    std::printf("final: %lld elements, %s, sigma_max %.4g, %.2f s; wrote %s.mesh, .sol, .vtu and %s/report.json\n",
                static_cast<long long>(r.mesh.n_cells()), err, r.sigma_max, r.seconds, stem.c_str(), a.outdir.c_str());
  }
  if (!r.unmet.empty()) {
    std::fprintf(stderr, "aniso: targets not fully met: %s\n", r.unmet.c_str());
    return kUnmet;
  }
  const double ratio = r.mesh.n_cells() / pf.loop.target;
  if (pf.loop.cycles > 0 && (ratio < 0.85 || ratio > 1.15)) {
    std::fprintf(stderr, "aniso: targets not fully met: %lld elements for a target of %.0f\n",
                 static_cast<long long>(r.mesh.n_cells()),
                 pf.loop.target);
    return kUnmet;
  }
  return kDone;
}

}  // namespace

Command add_solve(CLI::App& root) {
  auto args = std::make_shared<SolveArgs>();
  CLI::App* app = root.add_subcommand("solve", "solve a P1 problem and adapt the mesh to its solution (problem file: docs/problems.md)");
  app->add_option("problem", args->problem, "problem file (.json)")->required();
  app->add_option("-o,--output", args->outdir, "output directory (default solve-out)");
  app->add_option("--target", args->target, "override the problem's target element count");
  app->add_option("--cycles", args->cycles, "override the problem's number of adaptation cycles");
  app->add_option("--method", args->method, "override the problem's method: metric or hde")
      ->check(CLI::IsMember({"metric", "hde"}));
  app->add_flag("--json", args->json, "print the report as one JSON object");
  app->add_flag("--moving-nodes", args->moving_nodes,
                "transport: between remeshings, move the vertices with the flow instead of interpolating");
  app->add_option("--frames", args->frames, "time-dependent problems: a PNG per saved step (output.save_every, else 10) into this folder");
  app->add_option("--remesh-every", args->remesh_every, "transport: override interface.every (steps between remeshings; 0: fixed mesh)");
  app->add_option("-v,--verbose", args->verbose, "verbosity: -1 silent, 0 warnings and errors only, 1 summary (default), 2 detail");
  return {app, [args] { return run_solve(*args); }};
}

}  // namespace aniso::cli
