#include "report.hpp"

#include "adapt/adapt_surface.hpp"
#include "cli.hpp"
#include "pipeline/hde.hpp"
#include "pipeline/problem_file.hpp"
#include "pipeline/solve_loop.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace aniso::cli {

nlohmann::json summary_json(const MeshSummary& s) { return nlohmann::json::parse(s.json()); }

namespace {
nlohmann::json finite_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

/// The keys every time-dependent run reports (the names).
nlohmann::json time_run_report(const ProblemFile& pf, int steps, double dt, int remeshes, double vertices_mean,
                               Index vertices_max, const Mesh& last, double seconds) {
  nlohmann::json j;
  j["problem"] = pf.path;
  j["name"] = pf.name;
  j["steps"] = steps;
  j["dt"] = dt;
  j["remeshes"] = remeshes;
  j["vertices_mean"] = vertices_mean;
  j["vertices_max"] = vertices_max;
  j["vertices"] = last.n_vertices();
  j["elements"] = last.n_cells();
  j["seconds"] = seconds;
  return j;
}
}  // namespace

nlohmann::json solve_report_json(const ProblemFile& pf, const SolveLoopResult& r) {
  nlohmann::json j;
  j["problem"] = pf.path;
  j["name"] = pf.name;
  j["method"] = pf.loop.method == AdaptMethod::kMetric ? "metric" : "hde";
  j["target"] = pf.loop.target;
  j["elements"] = r.mesh.n_cells();
  j["vertices"] = r.mesh.n_vertices();
  j["e_tot"] = finite_or_null(r.e_tot);
  j["sigma_max"] = finite_or_null(r.sigma_max);
  j["sigma_mean"] = finite_or_null(r.sigma_mean);
  j["seconds"] = r.seconds;
  if (!r.unmet.empty()) j["unmet"] = r.unmet;
  nlohmann::json cycles = nlohmann::json::array();
  for (const SolveCycle& c : r.cycles)
    cycles.push_back({{"cycle", c.cycle}, {"elements", c.elements}, {"vertices", c.vertices},
                      {"requested", c.requested}, {"change", finite_or_null(c.change)}, {"e_tot", finite_or_null(c.error)},
                      {"sigma_max", finite_or_null(c.sigma_max)},
                      {"seconds", {{"solve", c.solve_s}, {"recover", c.recover_s}, {"metric", c.metric_s},
                                   {"adapt", c.adapt_s}, {"transfer", c.transfer_s}}}});
  j["cycles"] = cycles;
  return j;
}


nlohmann::json adapt_report_json(const AdaptRun& r, const PhaseTimes& times, double total_seconds) {
  nlohmann::json j;
  j["before"] = summary_json(r.before);
  j["after"] = summary_json(r.after);
  nlohmann::json t = nlohmann::json::object();
  for (const auto& p : times.phases()) t[p.first] = p.second;
  j["seconds"] = t;
  j["seconds_total"] = total_seconds;
  j["passes"] = r.passes;
  j["converged"] = r.converged;
  j["operations"] = {{"split", r.split}, {"collapse", r.collapse}, {"swap", r.swap}, {"smooth", r.smooth}};
  j["targets_met"] = r.unmet.empty();
  if (!r.unmet.empty()) j["unmet"] = r.unmet;
  return j;
}

std::string adapt_report_text(const AdaptRun& r, const PhaseTimes& times, double total_seconds,
                              const std::string& input, const std::string& output) {
  std::string s = r.before.text("input  " + input) + r.after.text("output " + output);
  char buf[256];
  std::snprintf(buf, sizeof buf, "  operations   %ld splits, %ld collapses, %ld swaps, %ld moves in %d passes%s\n",
                r.split, r.collapse, r.swap, r.smooth, r.passes, r.converged ? "" : " (not settled)");
  s += buf;
  s += "  time        ";
  for (const auto& p : times.phases()) {
    std::snprintf(buf, sizeof buf, " %s %.3fs", p.first.c_str(), p.second);
    s += buf;
  }
  std::snprintf(buf, sizeof buf, "; total %.3fs (%.0f elements/s)\n", total_seconds,
                total_seconds > 0 ? r.after.elements / total_seconds : 0.0);
  s += buf;
  return s;
}

std::string default_output_path(const std::string& input) {
  const auto slash = input.find_last_of('/');
  const auto dot = input.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return input + ".o.mesh";
  return input.substr(0, dot) + ".o" + input.substr(dot);
}

nlohmann::json distance_json(const SurfaceDistance& d) {
  return {{"to_surface_max", d.to_surface_max}, {"to_surface_mean", d.to_surface_mean}, {"to_mesh_max", d.to_mesh_max},
          {"hausdorff", d.hausdorff()}, {"normal_angle_max_deg", d.normal_angle_max_deg}};
}

std::string distance_text(const SurfaceDistance& d) {
  char line[200];
  std::snprintf(line, sizeof line, "  distance     to the surface max %.3g mean %.3g, surface to mesh max %.3g; normals within %.1f deg\n",
                d.to_surface_max, d.to_surface_mean, d.to_mesh_max, d.normal_angle_max_deg);
  return line;
}

int finish_outputs(const std::string& unmet) {
  if (unmet.empty()) return kDone;
  std::fprintf(stderr, "aniso: targets not fully met: %s\n", unmet.c_str());
  return kUnmet;
}

void put_outcome(nlohmann::json& j, const std::string& unmet, double seconds) {
  j["seconds_total"] = seconds;
  j["targets_met"] = unmet.empty();
  if (!unmet.empty()) j["unmet"] = unmet;
}

nlohmann::json hde_report_json(const HdeResult& r) {
  nlohmann::json j;
  j["after"] = summary_json(r.after);
  j["scales"] = {{"s_f", r.scales.s_f}, {"s_g", r.scales.s_g}, {"length", r.scales.length}};
  j["anisotropy"] = {{"max", r.anisotropy_max}, {"mean", r.anisotropy_mean}};
  j["sigma"] = {{"max", r.sigma_max}, {"mean", r.sigma_mean}};
  nlohmann::json cycles = nlohmann::json::array();
  for (const HdeCycle& c : r.cycles)
    cycles.push_back({{"elements", c.elements}, {"s_f", c.s_f}, {"length", c.length}, {"lifted_area", c.lifted_area},
                      {"in_band", c.in_band}, {"quality_min", c.quality_min}, {"seconds", c.seconds}});
  j["cycles"] = cycles;
  return j;
}

nlohmann::json transport_report_json(const ProblemFile& pf, const TransportResult& r) {
  nlohmann::json j = time_run_report(pf, r.steps, r.dt, r.remeshes, r.vertices_mean, r.vertices_max, r.mesh, r.seconds);
  j["moving_nodes"] = pf.interface.moving_nodes;
  j["moves"] = r.moves;
  j["fallbacks"] = r.fallbacks;
  j["area_start"] = r.area_start;
  j["area_end"] = r.area_end;
  j["area_rel_error"] = r.area_rel_error;
  j["mass_correction"] = pf.transport->mass_correction;
  // the largest shift of the mass correction in one step: how far (a length, φ being a distance)
  // one step's interpolation moved the interface on average
  j["largest_shift"] = 0.0;
  for (const TransportStep& s : r.history) j["largest_shift"] = std::max(j["largest_shift"].get<double>(), std::fabs(s.shift));
  j["shape_error_l1"] = r.shape_error_l1 >= 0 ? nlohmann::json(r.shape_error_l1) : nlohmann::json(nullptr);
  if (r.phi.size() > 1) {  // a multidomain problem: per level set as well
    j["level_sets"] = r.phi.size();
    j["areas_start"] = r.areas_start;
    j["areas_end"] = r.areas_end;
    nlohmann::json errors = nlohmann::json::array();
    for (double e : r.shape_errors) errors.push_back(e >= 0 ? nlohmann::json(e) : nlohmann::json(nullptr));
    j["shape_errors_l1"] = errors;
  }
  return j;
}

nlohmann::json wave_report_json(const ProblemFile& pf, const WaveResult& r, double l2, double reference_seconds) {
  nlohmann::json j = time_run_report(pf, r.steps, r.dt, r.remeshes, r.vertices_mean, r.vertices_max, r.mesh, r.seconds);
  j["equation"] = pf.wave->solver.equation == TimeEquation::kHeat ? "heat" : "wave";
  j["energy_end"] = r.energy_end;  // the heat equation's is ½∫u²
  j["energy_lost_max"] = r.energy_lost_max;
  j["energy_lost_total"] = r.energy_lost_total;
  j["l2_rel_error"] = l2 >= 0 ? nlohmann::json(l2) : nlohmann::json(nullptr);
  if (pf.reference) {
    j["reference_vertices"] = pf.reference->n_vertices();
    j["reference_seconds"] = reference_seconds;
  }
  return j;
}

}  // namespace aniso::cli
