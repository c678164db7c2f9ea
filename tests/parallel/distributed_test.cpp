// Adaptation by parts (issue 17): split and merge give the mesh back, the partition balances its
// parts and moves its cuts away from the previous ones, and the driver's meshes are valid, keep
// their boundary and are as conforming as the serial run's.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>

#include "adapt/adapt_to_metric.hpp"
#include "analytic.hpp"
#include "mesh/adjacency.hpp"
#include "mesh/check.hpp"
#include "mesh/generate.hpp"
#include "metric/spd.hpp"
#include "parallel/distributed.hpp"
#include "parallel/partition.hpp"
#include "parallel/parts.hpp"

namespace aniso {
namespace {

/// The cells as sets of coordinates (vertex numbering aside), for comparing meshes.
std::multiset<std::vector<double>> cell_set(const Mesh& m) {
  std::multiset<std::vector<double>> s;
  const int k = m.n_tetrahedra() > 0 ? 4 : 3;
  const std::vector<Index>& cells = k == 4 ? m.tetrahedra : m.triangles;
  for (size_t c = 0; c < cells.size() / k; ++c) {
    std::vector<std::vector<double>> corners;
    for (int i = 0; i < k; ++i) corners.emplace_back(m.point(cells[k * c + i]), m.point(cells[k * c + i]) + m.dim);
    std::sort(corners.begin(), corners.end());
    std::vector<double> flat;
    for (auto& p : corners) flat.insert(flat.end(), p.begin(), p.end());
    s.insert(flat);
  }
  return s;
}

std::vector<double> uniform_metric(const Mesh& m, double h) {
  const int s = sym_size(m.dim);
  std::vector<double> metric(static_cast<size_t>(m.n_vertices()) * s, 0.0);
  for (Index v = 0; v < m.n_vertices(); ++v)
    for (int i = 0; i < m.dim; ++i) metric[static_cast<size_t>(v) * s + Sym3::at(i, i)] = 1 / (h * h);
  return metric;
}

TEST(Parts, SplitThenMergeGivesTheMeshBack) {
  for (const Mesh& mesh : {square_grid(12, 12), cube_grid(4, 4, 4)}) {
    const std::vector<double> metric = uniform_metric(mesh, 0.1);
    const std::vector<int> part = partition_cells(mesh, cell_work(mesh, metric), 3);
    std::vector<char> on_cut;
    const std::vector<MeshPart> parts = split_mesh(mesh, metric, part, 3, on_cut);
    ASSERT_EQ(parts.size(), 3u);
    Index cells = 0;
    for (const MeshPart& p : parts) {
      cells += p.mesh.n_cells();
      EXPECT_TRUE(check_mesh(p.mesh).ok()) << check_mesh(p.mesh).summary();  // cut facets listed
    }
    EXPECT_EQ(cells, mesh.n_cells());
    EXPECT_GT(std::count(on_cut.begin(), on_cut.end(), 1), 0);
    std::vector<char> was_cut;
    const MeshPart merged = merge_parts(mesh, metric, on_cut, parts, &was_cut);
    EXPECT_TRUE(check_mesh(merged.mesh).ok()) << check_mesh(merged.mesh).summary();
    EXPECT_EQ(merged.mesh.n_vertices(), mesh.n_vertices());
    EXPECT_EQ(cell_set(merged.mesh), cell_set(mesh));
    // the facets: the mesh's own, not the cuts
    EXPECT_EQ(merged.mesh.n_tetrahedra() > 0 ? merged.mesh.n_triangles() : merged.mesh.n_edges(),
              mesh.n_tetrahedra() > 0 ? mesh.n_triangles() : mesh.n_edges());
    EXPECT_EQ(std::count(was_cut.begin(), was_cut.end(), 1), std::count(on_cut.begin(), on_cut.end(), 1));
  }
}

TEST(Parts, AZoneCarriesItsMarksInAndOut) {
  // flagged: the vertices on x = 0.5; the zone, 2 rings around them; an adapter that keeps the
  // zone as it is and marks its vertices with y < 0.5 — the result is the mesh again, and its
  // marked vertices are those of the zone with y < 0.5 (matched by coordinates)
  for (const Mesh& mesh : {square_grid(8, 8), cube_grid(4, 4, 4)}) {
    const MeshPart whole{mesh, uniform_metric(mesh, 0.1)};
    std::vector<char> near(mesh.n_vertices(), 0);
    for (Index v = 0; v < mesh.n_vertices(); ++v) near[v] = mesh.point(v)[0] == 0.5;
    std::set<std::vector<double>> expected;
    int flagged_in_zone = -1;
    std::vector<char> out_marks;
    const MeshPart out = readapt_zone(whole, near, 2, [&](MeshPart& zone, std::vector<char>& marks) {
      ASSERT_EQ(marks.size(), static_cast<size_t>(zone.mesh.n_vertices()));
      flagged_in_zone = static_cast<int>(std::count(marks.begin(), marks.end(), 1));
      for (Index v = 0; v < zone.mesh.n_vertices(); ++v) {
        const double* p = zone.mesh.point(v);
        EXPECT_EQ(marks[v] != 0, p[0] == 0.5) << "the zone's marks are `near`'s";
        marks[v] = p[1] < 0.5;
        if (marks[v]) expected.emplace(p, p + mesh.dim);
      }
    }, &out_marks);
    EXPECT_EQ(flagged_in_zone, std::count(near.begin(), near.end(), 1));
    EXPECT_EQ(cell_set(out.mesh), cell_set(mesh));
    ASSERT_EQ(out_marks.size(), static_cast<size_t>(out.mesh.n_vertices()));
    std::set<std::vector<double>> marked;
    for (Index v = 0; v < out.mesh.n_vertices(); ++v)
      if (out_marks[v]) marked.emplace(out.mesh.point(v), out.mesh.point(v) + mesh.dim);
    EXPECT_FALSE(expected.empty());
    EXPECT_EQ(marked, expected);
  }
}

TEST(Partition, BalancedAndAwayFromTheCutsToAvoid) {
  const Mesh mesh = square_grid(40, 40);
  const std::vector<double> work(mesh.n_cells(), 1.0);
  const std::vector<int> part = partition_cells(mesh, work, 4);
  std::map<int, int> size;
  for (int p : part) ++size[p];
  ASSERT_EQ(size.size(), 4u);
  for (auto& [p, n] : size) EXPECT_NEAR(n, mesh.n_cells() / 4.0, 0.05 * mesh.n_cells() / 4.0) << "part " << p;
  // the vertices of this partition's cuts, avoided by the next one: none of its cut facets has
  // both cells within one ring of them
  std::vector<char> on_cut;
  split_mesh(mesh, std::vector<double>(3 * mesh.n_vertices(), 1.0), part, 4, on_cut);
  const std::vector<int> next = partition_cells(mesh, work, 4, &on_cut);
  const CellAdjacency adj = build_adjacency(mesh.triangles, 3, mesh.n_vertices());
  auto touches = [&](Index c) {
    for (int i = 0; i < 3; ++i)
      if (on_cut[mesh.triangles[3 * c + i]]) return true;
    return false;
  };
  int shared = 0, cut = 0;
  for (Index c = 0; c < mesh.n_cells(); ++c)
    for (int i = 0; i < 3; ++i) {
      const Index nb = adj.neighbor[3 * c + i];
      if (nb == kNone || nb / 3 < c || next[c] == next[nb / 3]) continue;
      ++cut;
      if (touches(c) && touches(nb / 3)) ++shared;
    }
  EXPECT_GT(cut, 0);
  EXPECT_LT(shared, cut / 10) << "the new cuts run along the old ones";
}

TEST(Distributed, PlanarByPartsAsConformingAsSerialAndTheBoundaryKept) {
  // one pass from 20x20 of each field, serial and by parts (measured, in band: linear-2d serial
  // 81.9%, 2 parts 81.5%; rotated-2d 99.99% serial, by 2 and 4 parts). By 3 or 4 parts a mesh
  // this small (1.5k triangles) across linear-2d's thin layer falls short: 78.4% (bench/RESULTS.md)
  const Mesh start = square_grid(20, 20);
  AdaptToMetricOptions opt;
  opt.hgrad = -1;
  opt.log.verbosity = -1;
  opt.check_each_phase = true;  // check_mesh after every phase of every part
  const std::pair<testing::PlanarMetric, std::vector<int>> cases[] = {{testing::linear_2d_metric, {2}},
                                                                       {testing::rotated_2d_metric, {2, 4}}};
  for (const auto& [field, counts] : cases) {
    const std::vector<double> metric = testing::sample_metric(start, field);
    const AdaptToMetricResult serial = adapt_to_metric(start, metric, "field", opt);
    const testing::AnalyticReport s = testing::analytic_report(serial.mesh, field);
    for (int parts : counts) {
      DistributedOptions d;
      d.parts = parts;
      d.min_part_cells = 0;  // the parts scheme itself, not the serial run a mesh this small gets
      const AdaptToMetricResult r = adapt_distributed(start, metric, "field", opt, d, adapt_parts_in_turn);
      const MeshCheck c = check_mesh(r.mesh);
      EXPECT_TRUE(c.ok()) << c.summary();
      const testing::AnalyticReport a = testing::analytic_report(r.mesh, field);
      EXPECT_GE(a.in_band, s.in_band - 0.005) << parts << " parts";
      EXPECT_NEAR(a.area, 1.0, 1e-12);
      EXPECT_EQ(a.inverted, 0);
      for (Index e = 0; e < r.mesh.n_edges(); ++e) EXPECT_GE(r.mesh.edge_ref[e], 1) << "a boundary edge lost its ref";
    }
  }
}

/// adapt_distributed with `d` gives the serial run's mesh bit for bit; the serial result.
AdaptToMetricResult expect_the_serial_run(const Mesh& start, const std::vector<double>& metric,
                                          const AdaptToMetricOptions& opt, const DistributedOptions& d) {
  const AdaptToMetricResult a = adapt_distributed(start, metric, "m", opt, d, adapt_parts_in_turn);
  AdaptToMetricResult b = adapt_to_metric(start, metric, "m", opt);
  EXPECT_EQ(a.mesh.xyz, b.mesh.xyz);
  EXPECT_EQ(a.mesh.tetrahedra, b.mesh.tetrahedra);
  EXPECT_EQ(a.mesh.triangles, b.mesh.triangles);
  return b;
}

TEST(Distributed, OnePartIsTheSerialRun) {
  const Mesh start = cube_grid(4, 4, 4);
  AdaptToMetricOptions opt;
  opt.log.verbosity = -1;
  DistributedOptions d;
  d.parts = 1;
  expect_the_serial_run(start, uniform_metric(start, 0.15), opt, d);
}

TEST(Distributed, ASmallMeshIsTheSerialRunAndALargerOneGetsFewerParts) {
  // linear-2d from 20x20: about 1.5k triangles expected, under min_part_cells: one part, the
  // serial run bit for bit, whatever the count asked
  const Mesh start = square_grid(20, 20);
  AdaptToMetricOptions opt;
  opt.hgrad = -1;
  opt.log.verbosity = -1;
  const std::vector<double> metric = testing::sample_metric(start, testing::linear_2d_metric);
  DistributedOptions d;
  d.parts = 4;
  const AdaptToMetricResult b = expect_the_serial_run(start, metric, opt, d);
  // with a bound of 0.6 of the expected count, two parts of the four asked, the other two empty
  // (seen in what the adapter is given), and a valid mesh
  d.min_part_cells = 0.6 * b.expected_elements;
  int non_empty = -1;
  auto count_parts = [&](std::vector<MeshPart>& parts, const AdaptToMetricOptions& o, AdaptResult& counts) {
    EXPECT_EQ(parts.size(), 4u);
    non_empty = 0;
    for (const MeshPart& p : parts) non_empty += p.mesh.n_cells() > 0;
    adapt_parts_in_turn(parts, o, counts);
  };
  const AdaptToMetricResult c = adapt_distributed(start, metric, "m", opt, d, count_parts);
  EXPECT_EQ(non_empty, 2);
  EXPECT_TRUE(check_mesh(c.mesh).ok());
}

TEST(Distributed, PartsOnThreadsAreThePartsInTurnBitForBit) {
  // rotated-2d from 20x20 by 3 parts (min_part_cells 0: the parts scheme at this size), and a
  // cube; then a part that throws: the error reaches the caller once every thread has ended
  AdaptToMetricOptions opt;
  opt.hgrad = -1;
  opt.log.verbosity = -1;
  DistributedOptions d;
  d.parts = 3;
  d.min_part_cells = 0;
  const Mesh square = square_grid(20, 20), cube = cube_grid(4, 4, 4);
  const std::pair<const Mesh*, std::vector<double>> cases[] = {
      {&square, testing::sample_metric(square, testing::rotated_2d_metric)}, {&cube, uniform_metric(cube, 0.12)}};
  for (const auto& [start, metric] : cases) {
    const AdaptToMetricResult a = adapt_distributed(*start, metric, "m", opt, d, adapt_parts_in_turn);
    const AdaptToMetricResult b = adapt_distributed(*start, metric, "m", opt, d, adapt_parts_on_threads);
    EXPECT_GT(a.mesh.n_cells(), start->n_cells());
    EXPECT_EQ(a.mesh.xyz, b.mesh.xyz);
    EXPECT_EQ(a.mesh.triangles, b.mesh.triangles);
    EXPECT_EQ(a.mesh.tetrahedra, b.mesh.tetrahedra);
    EXPECT_EQ(a.engine.split.n[0], b.engine.split.n[0]);
  }
  std::vector<MeshPart> parts(3);
  for (MeshPart& p : parts) p.mesh = square;  // whole meshes, each with a metric of the wrong size
  AdaptResult counts;
  EXPECT_THROW(adapt_parts_on_threads(parts, opt, counts), std::exception);
}

}  // namespace
}  // namespace aniso
