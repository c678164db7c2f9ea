#include "report.hpp"

#include "adapt/adapt_surface.hpp"
#include "cli.hpp"

#include <cstdio>

namespace aniso::cli {

nlohmann::json summary_json(const MeshSummary& s) { return nlohmann::json::parse(s.json()); }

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

}  // namespace aniso::cli
