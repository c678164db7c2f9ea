// Google Benchmark kernels of the planar engine: whole adaptations of the unit square, reported
// as triangles of output per second (counter "tris/s"), and the point location under it.
#include <benchmark/benchmark.h>

#include <cmath>

#include "adapt/adapt_to_metric.hpp"
#include "mesh/generate.hpp"
#include "mesh/locate.hpp"

namespace {

using namespace aniso;

std::vector<double> linear_2d_metric(const Mesh& m, double k) {
  std::vector<double> metric(3 * static_cast<size_t>(m.n_vertices()));
  for (Index v = 0; v < m.n_vertices(); ++v) {
    const double hy = 0.001 + 2 * (0.1 - 0.001) * std::fabs(m.point(v)[1] - 0.5);
    metric[3 * v] = k * k / 0.01;
    metric[3 * v + 1] = 0;
    metric[3 * v + 2] = k * k / (hy * hy);
  }
  return metric;
}

/// One pass of linear-2d with every size divided by k, from an n x n grid, gradation off.
void BM_AdaptLinear2d(benchmark::State& state) {
  const double k = static_cast<double>(state.range(0));
  const Mesh start = square_grid(static_cast<int>(state.range(1)), static_cast<int>(state.range(1)));
  const std::vector<double> metric = linear_2d_metric(start, k);
  AdaptToMetricOptions opt;
  opt.hgrad = -1;
  opt.log.verbosity = -1;
  Index tris = 0;
  for (auto _ : state) {
    const AdaptToMetricResult r = adapt_to_metric<2>(start, metric, "bench", opt);
    tris = r.mesh.n_triangles();
    benchmark::DoNotOptimize(tris);
  }
  state.counters["triangles"] = static_cast<double>(tris);
  state.counters["tris/s"] = benchmark::Counter(static_cast<double>(tris), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_AdaptLinear2d)->Args({3, 20})->Args({10, 60})->Unit(benchmark::kMillisecond);

/// An isotropic metric h on the unit square from a 10 x 10 grid: the refinement path only.
void BM_AdaptUniform(benchmark::State& state) {
  const double h = 1.0 / static_cast<double>(state.range(0));
  const Mesh start = square_grid(10, 10);
  std::vector<double> metric(3 * static_cast<size_t>(start.n_vertices()), 0.0);
  for (Index v = 0; v < start.n_vertices(); ++v) metric[3 * v] = metric[3 * v + 2] = 1 / (h * h);
  AdaptToMetricOptions opt;
  opt.log.verbosity = -1;
  Index tris = 0;
  for (auto _ : state) {
    tris = adapt_to_metric<2>(start, metric, "bench", opt).mesh.n_triangles();
    benchmark::DoNotOptimize(tris);
  }
  state.counters["tris/s"] = benchmark::Counter(static_cast<double>(tris), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_AdaptUniform)->Arg(100)->Arg(300)->Unit(benchmark::kMillisecond);

/// Point location by walking from the previous point's triangle, points along a line.
void BM_LocateWalk(benchmark::State& state) {
  const Mesh m = square_grid(300, 300);
  const TriangleLocator loc(m.xyz, m.triangles);
  Index hint = 0;
  double t = 0;
  for (auto _ : state) {
    t += 1e-3;
    if (t > 1) t = 0;
    const double p[2] = {t, 0.5 + 0.4 * std::sin(7 * t)};
    const Location l = loc.locate(p, hint);
    hint = l.triangle;
    benchmark::DoNotOptimize(hint);
  }
}
BENCHMARK(BM_LocateWalk);

}  // namespace
