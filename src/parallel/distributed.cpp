#include "parallel/distributed.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <thread>

#include "core/error.hpp"
#include "core/timer.hpp"
#include "metric/complexity.hpp"
#include "parallel/partition.hpp"

namespace aniso {

void add_counts(AdaptResult& counts, const AdaptResult& r) {
  for (int k = 0; k < static_cast<int>(OpResult::kCount); ++k) {
    counts.split.n[k] += r.split.n[k];
    counts.collapse.n[k] += r.collapse.n[k];
    counts.swap.n[k] += r.swap.n[k];
    counts.smooth.n[k] += r.smooth.n[k];
  }
  counts.passes = std::max(counts.passes, r.passes);
  counts.converged = counts.converged && r.converged;
  counts.hit_max_cells = counts.hit_max_cells || r.hit_max_cells;
}

void adapt_one_part(MeshPart& part, const AdaptToMetricOptions& options, AdaptResult& counts) {
  if (part.mesh.n_cells() == 0) return;
  AdaptToMetricResult r = adapt_to_metric(part.mesh, std::move(part.metric), "the metric", options);
  part.mesh = std::move(r.mesh);
  part.metric = std::move(r.metric);
  add_counts(counts, r.engine);
}

void adapt_parts_in_turn(std::vector<MeshPart>& parts, const AdaptToMetricOptions& options, AdaptResult& counts) {
  for (MeshPart& p : parts) adapt_one_part(p, options, counts);
}

void adapt_parts_on_threads(std::vector<MeshPart>& parts, const AdaptToMetricOptions& options, AdaptResult& counts) {
  // Each part is a mesh of its own and the adaptation keeps no state outside its arguments, so
  // the parts need no locking; the counts are added in part order (the same totals every run).
  std::vector<AdaptResult> each(parts.size());
  std::vector<std::exception_ptr> errors(parts.size());
  auto run = [&](size_t i) {
    try {
      adapt_one_part(parts[i], options, each[i]);
    } catch (...) {
      errors[i] = std::current_exception();
    }
  };
  std::vector<std::thread> threads;
  for (size_t i = 1; i < parts.size(); ++i) threads.emplace_back(run, i);
  if (!parts.empty()) run(0);
  for (std::thread& t : threads) t.join();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);  // the first part's error, as in turn
  for (const AdaptResult& r : each) add_counts(counts, r);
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
  // The coarse stage brings the first cuts to about the field's sizes. On tetrahedra unless the
  // start has half the expected count already (an adapted mesh adapted again: its cuts are at the
  // field's sizes, and the stage would throw its work away — polar-1's 5-cycle protocol by 2
  // threads fell from 98.8% in band to 96.8%, and was 98.8% again without the stage): from a
  // coarse start's cuts the parts stall (polar-1 from 10³: 14k tetrahedra, 49% in band, against
  // 45k and 80% serial). In the plane parts refine from any cut, and from a start finer than the
  // stage's mesh would be the stage would make the parts' background coarser than the start's:
  // linear-2d from 20x20 (800 cells, the stage 400) had 77.9% of its edges in band against 81.5%
  // without it and 81.9% serial; from 60x60 to 122k triangles it makes the run 2.3x faster.
  const double stage_cells = res.expected_elements / std::pow(distributed.coarse, dim);
  const bool coarse_start = dim == 3 ? mesh.n_cells() < 0.5 * res.expected_elements : stage_cells > mesh.n_cells();
  if (distributed.coarse > 1 && coarse_start) {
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
  auto report = [&](int round) {
    char line[160];
    std::snprintf(line, sizeof line, "round %d: %lld cells in %d parts", round + 1,
                  static_cast<long long>(current.mesh.n_cells()), n_parts);
    options.log.info(2, line);
    if (options.on_phase) options.on_phase("round", current.mesh.n_cells(), current.mesh.n_vertices());
  };
  // partition (away from `avoid`'s vertices), adapt the parts, merge; `cuts` gets the new cuts
  auto by_parts = [&](MeshPart& whole, const std::vector<char>* avoid, std::vector<char>& cuts) {
    Stopwatch all;
    sw.restart();
    const std::vector<int> part = partition_cells(whole.mesh, cell_work(whole.mesh, whole.metric), n_parts, avoid);
    std::vector<char> on_cut;
    std::vector<MeshPart> parts = split_mesh(whole.mesh, whole.metric, part, distributed.parts, on_cut);
    res.times.add("partition", sw.seconds());
    sw.restart();
    adapt_parts(parts, parts_opt, res.engine);
    res.times.add("parts", sw.seconds());
    sw.restart();
    whole = merge_parts(whole.mesh, whole.metric, on_cut, parts, &cuts);
    res.times.add("merge", sw.seconds());
    return all.seconds();
  };
  by_parts(current, nullptr, previous_cuts);
  report(0);
  for (int round = 1; round < rounds; ++round) {
    if (distributed.round_rings > 0) {
      // Only the zone of the last cuts, itself by parts cut across it: the rest was adapted
      // once and gains little from more (a converged mesh adapted again costs 0.7 of a fresh
      // run in the plane: every round redid the whole mesh's polish).
      Stopwatch zone_clock;
      double inside = 0;
      std::vector<char> cuts;
      current = readapt_zone(current, previous_cuts, distributed.round_rings,
                             [&](MeshPart& zone, std::vector<char>& marks) {
                               std::vector<char> zone_cuts;
                               inside += by_parts(zone, &marks, zone_cuts);
                               marks.swap(zone_cuts);
                             }, &cuts);
      previous_cuts.swap(cuts);
      res.times.add("zone cut", zone_clock.seconds() - inside);  // cutting the zone out and back in
    } else {
      std::vector<char> cuts;
      by_parts(current, &previous_cuts, cuts);
      previous_cuts.swap(cuts);
    }
    report(round);
  }
  // the last round's cuts, frozen in it, adapted once more here with the cells around them
  if (distributed.zone_rings > 0) {
    sw.restart();
    current = readapt_zone(current, previous_cuts, distributed.zone_rings,
                           [&](MeshPart& zone, std::vector<char>&) { adapt_one_part(zone, parts_opt, res.engine); });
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
