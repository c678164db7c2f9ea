#pragma once
/// Text and JSON summaries of an adaptation run.
#include <string>

#include <nlohmann/json.hpp>


#include "adapt/adapt_to_metric.hpp"

namespace aniso {
struct SurfaceDistance;  // adapt/adapt_surface.hpp
struct ProblemFile;      // pipeline/problem_file.hpp
struct SolveLoopResult;  // pipeline/solve_loop.hpp
struct HdeResult;        // pipeline/hde.hpp
struct TransportResult;  // pipeline/transport_loop.hpp
struct WaveResult;       // pipeline/wave_loop.hpp
}

namespace aniso::cli {

nlohmann::json summary_json(const MeshSummary& s);
/// A surface's distance to its geometry (adapt, hde, stats on surfaces): the JSON object and the
/// summary's line ("  distance     ...", with its newline).
nlohmann::json distance_json(const SurfaceDistance& d);
/// The end of a command that wrote its outputs: kDone, or kUnmet with the reason on stderr.
int finish_outputs(const std::string& unmet);
/// The JSON's closing members: seconds_total, targets_met and (when some were not) unmet.
void put_outcome(nlohmann::json& j, const std::string& unmet, double seconds);
std::string distance_text(const SurfaceDistance& d);

/// What an adaptation run reports, whichever engine ran (planar or volume).
struct AdaptRun {
  const MeshSummary& before;
  const MeshSummary& after;
  long split, collapse, swap, smooth;
  int passes;
  bool converged;
  const std::string& unmet;
};

/// The report of an AdaptToMetricResult.
template <class Result>
AdaptRun adapt_run(const Result& r) {
  const auto& e = r.engine;
  return {r.before, r.after, e.split.applied(), e.collapse.applied(), e.swap.applied(), e.smooth.applied(),
          e.passes, e.converged, r.unmet};
}

nlohmann::json adapt_report_json(const AdaptRun& r, const PhaseTimes& times, double total_seconds);
std::string adapt_report_text(const AdaptRun& r, const PhaseTimes& times, double total_seconds,
                              const std::string& input, const std::string& output);

/// The report of a steady solve → adapt loop (`aniso solve --json`, report.json, Python's solve).
nlohmann::json solve_report_json(const ProblemFile& pf, const SolveLoopResult& r);

/// The reports of a level-set transport and of a wave (or heat) run; `l2` < 0: no reference.
nlohmann::json transport_report_json(const ProblemFile& pf, const TransportResult& r);
nlohmann::json wave_report_json(const ProblemFile& pf, const WaveResult& r, double l2, double reference_seconds);

/// The report of a planar or volume HDE run but its closing members (`aniso hde --json`, Python's hde).
nlohmann::json hde_report_json(const HdeResult& r);

/// `dir/name.mesh` → `dir/name.o.mesh` (MMG's default output name).
std::string default_output_path(const std::string& input);

}  // namespace aniso::cli
