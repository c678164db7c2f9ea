#include "parallel/distributed.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/error.hpp"
#include "core/timer.hpp"
#include "metric/complexity.hpp"
#include "parallel/partition.hpp"

namespace aniso {

void adapt_one_part(MeshPart& part, const AdaptToMetricOptions& options, AdaptResult& counts) {
  if (part.mesh.n_cells() == 0) return;
  AdaptToMetricResult r = adapt_to_metric(part.mesh, std::move(part.metric), "the metric", options);
  part.mesh = std::move(r.mesh);
  part.metric = std::move(r.metric);
  for (int k = 0; k < static_cast<int>(OpResult::kCount); ++k) {
    counts.split.n[k] += r.engine.split.n[k];
    counts.collapse.n[k] += r.engine.collapse.n[k];
    counts.swap.n[k] += r.engine.swap.n[k];
    counts.smooth.n[k] += r.engine.smooth.n[k];
  }
  counts.passes = std::max(counts.passes, r.engine.passes);
  counts.converged = counts.converged && r.engine.converged;
  counts.hit_max_cells = counts.hit_max_cells || r.engine.hit_max_cells;
}

void adapt_parts_in_turn(std::vector<MeshPart>& parts, const AdaptToMetricOptions& options, AdaptResult& counts) {
  for (MeshPart& p : parts) adapt_one_part(p, options, counts);
}

AdaptToMetricOptions part_options(const AdaptToMetricOptions& options) {
  AdaptToMetricOptions o = options;
  o.metric_prepared = true;
  o.log.verbosity = std::min(options.log.verbosity, 0);
  o.on_phase = nullptr;
  return o;
}

AdaptToMetricResult adapt_distributed(const Mesh& mesh, std::vector<double> metric, const std::string& metric_source,
                                      const AdaptToMetricOptions& options, const DistributedOptions& distributed,
                                      const PartAdapter& adapt_parts) {
  if (distributed.parts < 1) throw InputError("parts", 0, "at least one part");
  if (distributed.rounds < 0) throw InputError("rounds", 0, "at least one round (0: the default)");
  if (distributed.parts == 1) return adapt_to_metric(mesh, std::move(metric), metric_source, options);
  const int dim = mesh.n_tetrahedra() > 0 ? 3 : 2;
  // Fewer parts for a small mesh (the others stay empty; one part is the serial run): see
  // min_part_cells.
  // The field as given decides (a bad metric is refused below, by the serial rules).
  const int n_parts = [&] {
    if (!(distributed.min_part_cells > 0) || mesh.n_vertices() == 0 || metric.size() != static_cast<size_t>(sym_size(dim)) * static_cast<size_t>(mesh.n_vertices()))
      return distributed.parts;
    const double expected = expected_element_count(dim, metric_complexity(mesh, metric));
    if (!std::isfinite(expected)) return distributed.parts;
    return static_cast<int>(std::clamp(std::ceil(expected / distributed.min_part_cells), 1.0, double(distributed.parts)));
  }();
  if (n_parts == 1) return adapt_to_metric(mesh, std::move(metric), metric_source, options);
  AdaptToMetricResult res;
  Stopwatch sw;
  prepare_adaptation_input(mesh, dim, metric, metric_source, options);
  res.expected_elements = expected_element_count(dim, metric_complexity(mesh, metric));
  res.before = summarize_with_metric(mesh, metric);
  res.times.add("prepare", sw.seconds());
  const AdaptToMetricOptions parts_opt = part_options(options);
  MeshPart current{mesh, std::move(metric)};
  // The coarse stage brings the first cuts to about the field's sizes. On tetrahedra always: from
  // the start's cuts the parts stall (polar-1 from 10³: 14k tetrahedra, 49% in band, against 45k
  // and 80% serial). In the plane parts refine from any cut, and from a start finer than the
  // stage's mesh would be the stage would make the parts' background coarser than the start's:
  // linear-2d from 20x20 (800 cells, the stage 400) had 77.9% of its edges in band against 81.5%
  // without it and 81.9% serial; from 60x60 to 122k triangles it makes the run 2.3x faster.
  const double stage_cells = res.expected_elements / std::pow(distributed.coarse, dim);
  if (distributed.coarse > 1 && (dim == 3 || stage_cells > mesh.n_cells())) {
    sw.restart();
    const double scale = distributed.coarse * distributed.coarse;
    std::vector<double> coarser = current.metric;
    for (double& x : coarser) x /= scale;
    // No polish: every cell of the stage is adapted again by the rounds, and its polish was a
    // quarter of it (linear layer of 470k tetrahedra by 2 parts: the stage 4.0 s against 5.6,
    // the result 91.34% in band against 91.43%, the serial run's 90.31%).
    AdaptToMetricOptions stage_opt = parts_opt;
    stage_opt.polish = false;
    AdaptToMetricResult r = adapt_to_metric(mesh, std::move(coarser), metric_source, stage_opt);
    current.mesh = std::move(r.mesh);
    current.metric = std::move(r.metric);
    for (double& x : current.metric) x *= scale;
    res.times.add("coarse", sw.seconds());
  }
  std::vector<char> previous_cuts;
  res.engine.converged = true;
  const int rounds = distributed.rounds > 0 ? distributed.rounds : dim == 2 ? 3 : 2;
  for (int round = 0; round < rounds; ++round) {
    sw.restart();
    const std::vector<int> part = partition_cells(current.mesh, cell_work(current.mesh, current.metric), n_parts,
                                                  round > 0 ? &previous_cuts : nullptr);
    std::vector<char> on_cut;
    std::vector<MeshPart> parts = split_mesh(current.mesh, current.metric, part, distributed.parts, on_cut);
    res.times.add("partition", sw.seconds());
    sw.restart();
    adapt_parts(parts, parts_opt, res.engine);
    res.times.add("parts", sw.seconds());
    sw.restart();
    current = merge_parts(current.mesh, current.metric, on_cut, parts, &previous_cuts);
    res.times.add("merge", sw.seconds());
    char line[160];
    std::snprintf(line, sizeof line, "round %d: %lld cells in %d parts", round + 1,
                  static_cast<long long>(current.mesh.n_cells()), n_parts);
    options.log.info(2, line);
    if (options.on_phase) options.on_phase("round", current.mesh.n_cells(), current.mesh.n_vertices());
  }
  // the last round's cuts, frozen in it, adapted once more here with the cells around them
  if (distributed.zone_rings > 0) {
    sw.restart();
    current = readapt_zone(current, previous_cuts, distributed.zone_rings,
                           [&](MeshPart& zone) { adapt_one_part(zone, parts_opt, res.engine); });
    res.times.add("zone", sw.seconds());
  }
  res.mesh = std::move(current.mesh);
  res.mesh.ref_names = mesh.ref_names;
  res.metric = std::move(current.metric);
  res.after = summarize_with_metric(res.mesh, res.metric);
  if (res.engine.hit_max_cells)
    res.unmet = "a part's refinement stopped at its runaway limit";
  else if (res.after.in_band < 0.95) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "only %.1f%% of the edges have a metric length in [0.71, 1.41]", 100.0 * res.after.in_band);
    res.unmet = buf;
  }
  return res;
}

}  // namespace aniso
