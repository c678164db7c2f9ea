// Google Benchmark kernels of the metric toolbox (src/metric). Each iteration is one call on
// inputs cycled from a pool of 1024 random cases (fixed seed), so the time per iteration is the
// cost of one operation on varied, cache-resident data.
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <random>
#include <vector>

#include "mesh/generate.hpp"
#include "metric/eigen.hpp"
#include "metric/interpolate.hpp"
#include "metric/intersect.hpp"
#include "metric/length.hpp"
#include "metric/quality.hpp"
#include "metric/recovery.hpp"
#include "metric/spd.hpp"

namespace aniso {
namespace {

constexpr int kPool = 1024;  // power of two: index with & (kPool - 1)

/// Random SPD metric: sizes log-uniform in [1e-3, 1] (aspect up to 1e3), random axes.
template <int D>
Sym<D> random_metric(std::mt19937& rng) {
  std::uniform_real_distribution<double> size(std::log(1e-3), 0.0);
  std::normal_distribution<double> g(0.0, 1.0);
  // Orthonormal axes by Gram-Schmidt of Gaussian vectors.
  SymEigen<D> e;
  for (int k = 0; k < D; ++k) {
    Vec<D> v;
    for (int i = 0; i < D; ++i) v[i] = g(rng);
    for (int j = 0; j < k; ++j) v = v - dot(v, e.vectors[j]) * e.vectors[j];
    e.vectors[k] = (1.0 / norm(v)) * v;
    const double h = std::exp(size(rng));
    e.values[k] = 1.0 / (h * h);
  }
  return sym_from_eigen(e);
}

template <int D>
std::vector<Sym<D>> metric_pool(unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<Sym<D>> p(kPool);
  for (auto& m : p) m = random_metric<D>(rng);
  return p;
}

template <int D>
std::vector<Vec<D>> vector_pool(unsigned seed, double scale) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-scale, scale);
  std::vector<Vec<D>> p(kPool);
  for (auto& v : p)
    for (int i = 0; i < D; ++i) v[i] = u(rng);
  return p;
}

template <int D>
void BM_EdgeLength(benchmark::State& state) {
  const auto ma = metric_pool<D>(1), mb = metric_pool<D>(2);
  const auto e = vector_pool<D>(3, 0.01);
  int i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(metric_edge_length(e[i], ma[i], mb[i]));
    i = (i + 1) & (kPool - 1);
  }
}
BENCHMARK(BM_EdgeLength<2>)->Name("edge_length/2d");
BENCHMARK(BM_EdgeLength<3>)->Name("edge_length/3d");

template <int D>
void BM_MidpointParameter(benchmark::State& state) {
  const auto ma = metric_pool<D>(1), mb = metric_pool<D>(2);
  const auto e = vector_pool<D>(3, 0.01);
  int i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(metric_midpoint_parameter(e[i], ma[i], mb[i]));
    i = (i + 1) & (kPool - 1);
  }
}
BENCHMARK(BM_MidpointParameter<2>)->Name("midpoint_parameter/2d");
BENCHMARK(BM_MidpointParameter<3>)->Name("midpoint_parameter/3d");

template <int D>
void BM_Intersect(benchmark::State& state) {
  const auto ma = metric_pool<D>(4), mb = metric_pool<D>(5);
  int i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(intersect_metrics(ma[i], mb[i]));
    i = (i + 1) & (kPool - 1);
  }
}
BENCHMARK(BM_Intersect<2>)->Name("intersect/2d");
BENCHMARK(BM_Intersect<3>)->Name("intersect/3d");

// The containment shortcut (B = A/2 contains A): the common case inside gradation.
template <int D>
void BM_IntersectContained(benchmark::State& state) {
  const auto ma = metric_pool<D>(4);
  int i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(intersect_metrics(ma[i], 0.5 * ma[i]));
    i = (i + 1) & (kPool - 1);
  }
}
BENCHMARK(BM_IntersectContained<2>)->Name("intersect_contained/2d");
BENCHMARK(BM_IntersectContained<3>)->Name("intersect_contained/3d");

void BM_LogEuclideanMean3(benchmark::State& state) {
  const auto m = metric_pool<2>(6);
  const double w[3] = {0.2, 0.3, 0.5};
  int i = 0;
  for (auto _ : state) {
    const Sym2 three[3] = {m[i], m[(i + 1) & (kPool - 1)], m[(i + 2) & (kPool - 1)]};
    benchmark::DoNotOptimize(log_euclidean_mean(three, w, 3));
    i = (i + 1) & (kPool - 1);
  }
}
BENCHMARK(BM_LogEuclideanMean3)->Name("log_euclidean_mean3/2d");

template <int D>
void BM_SymLog(benchmark::State& state) {
  const auto m = metric_pool<D>(7);
  int i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(sym_log(m[i]));
    i = (i + 1) & (kPool - 1);
  }
}
BENCHMARK(BM_SymLog<2>)->Name("sym_log/2d");
BENCHMARK(BM_SymLog<3>)->Name("sym_log/3d");

template <int D>
void BM_SymExp(benchmark::State& state) {
  std::vector<Sym<D>> l = metric_pool<D>(8);
  for (auto& x : l) x = sym_log(x);
  int i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(sym_exp(l[i]));
    i = (i + 1) & (kPool - 1);
  }
}
BENCHMARK(BM_SymExp<2>)->Name("sym_exp/2d");
BENCHMARK(BM_SymExp<3>)->Name("sym_exp/3d");

template <int D>
void BM_Eigen(benchmark::State& state) {
  const auto m = metric_pool<D>(9);
  int i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(sym_eigen(m[i]));
    i = (i + 1) & (kPool - 1);
  }
}
BENCHMARK(BM_Eigen<2>)->Name("sym_eigen/2d");
BENCHMARK(BM_Eigen<3>)->Name("sym_eigen/3d");

void BM_Quality2D(benchmark::State& state) {
  const auto m = metric_pool<2>(10);
  const auto p = vector_pool<2>(11, 0.01);
  int i = 0;
  for (auto _ : state) {
    const int j = (i + 1) & (kPool - 1), k = (i + 2) & (kPool - 1);
    benchmark::DoNotOptimize(metric_quality_triangle(p[i].v.data(), p[j].v.data(), p[k].v.data(), m[i]));
    i = (i + 1) & (kPool - 1);
  }
}
BENCHMARK(BM_Quality2D)->Name("quality/2d");

void BM_Quality3D(benchmark::State& state) {
  const auto m = metric_pool<3>(12);
  const auto p = vector_pool<3>(13, 0.01);
  int i = 0;
  for (auto _ : state) {
    const int j = (i + 1) & (kPool - 1), k = (i + 2) & (kPool - 1), l = (i + 3) & (kPool - 1);
    benchmark::DoNotOptimize(metric_quality_tetrahedron(p[i].v.data(), p[j].v.data(), p[k].v.data(), p[l].v.data(), m[i]));
    i = (i + 1) & (kPool - 1);
  }
}
BENCHMARK(BM_Quality3D)->Name("quality/3d");

/// Derivative recovery (value, gradient and Hessian at every vertex) of a smooth field on a grid
/// of about 100k vertices: 316² in 2D, 46³ in 3D (574k tetrahedra). Args: dimension, method
/// (0 least squares, 1 double L2). Items = vertices.
void BM_Recovery(benchmark::State& state) {
  const int dim = static_cast<int>(state.range(0));
  const Mesh m = dim == 2 ? square_grid(316, 316) : cube_grid(46, 46, 46);
  std::vector<double> u(static_cast<std::size_t>(m.n_vertices()));
  for (Index v = 0; v < m.n_vertices(); ++v) {
    const double* p = m.point(v);
    u[v] = std::sin(2 * p[0]) * std::cos(3 * p[1]) * (dim == 3 ? std::exp(p[2]) : 1.0);
  }
  RecoveryOptions o;
  o.method = state.range(1) == 0 ? RecoveryMethod::kLeastSquares : RecoveryMethod::kDoubleL2;
  for (auto _ : state) benchmark::DoNotOptimize(recover_derivatives(m, u, o).hessian.data());
  state.SetItemsProcessed(state.iterations() * m.n_vertices());
}
BENCHMARK(BM_Recovery)->Args({2, 0})->Args({2, 1})->Args({3, 0})->Args({3, 1})->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace aniso
