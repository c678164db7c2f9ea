// The 3D branch of aniso adapt: tetrahedral meshes through adapt_volume.
#include <cstdio>

#include <nlohmann/json.hpp>

#include "adapt3d/adapt_volume.hpp"
#include "adapt_3d_cli.hpp"
#include "cli.hpp"
#include "io/mesh_io.hpp"
#include "io/vtu.hpp"
#include "report.hpp"

namespace aniso::cli {

int run_adapt_volume(const Mesh& in, std::vector<double> metric, const std::string& metric_source,
                     const AdaptMeshOptions& options, const VolumeOutputs& out, double read_seconds,
                     const Stopwatch& total) {
  if (!out.svg.empty()) throw InputError("--svg", 0, "pictures are planar: use --vtu for a tetrahedral mesh");
  AdaptVolumeResult res = adapt_volume(in, std::move(metric), metric_source, options);

  Stopwatch sw;
  OutputBatch batch;
  write_mesh(batch.add(out.output), res.mesh);
  const std::string sol = sibling_sol_path(out.output);
  if (!sol.empty()) write_medit_sol(batch.add(sol), 3, {metric_field(res.metric, 3)});
  if (!out.vtu.empty())
    write_vtu(batch.add(out.vtu), res.mesh, {tensor_array("metric", res.metric, 3)},
              {{"quality", 1, tetrahedron_qualities(res.mesh, res.metric)}});
  batch.commit();
  res.times.add("write", sw.seconds());
  PhaseTimes times;
  times.add("read", read_seconds);
  for (auto& p : res.times.phases()) times.add(p.first, p.second);

  if (out.json) {
    nlohmann::json j = adapt_report_json(adapt_run(res), times, total.seconds());
    j["input"] = out.input;
    j["output"] = out.output;
    std::printf("%s\n", j.dump().c_str());
  } else if (out.verbose >= 0) {
    std::printf("%s", adapt_report_text(adapt_run(res), times, total.seconds(), out.input, out.output).c_str());
  }
  if (!res.unmet.empty()) {
    std::fprintf(stderr, "aniso: targets not fully met: %s\n", res.unmet.c_str());
    return kUnmet;
  }
  return kDone;
}

}  // namespace aniso::cli
