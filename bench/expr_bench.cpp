// Google Benchmark kernels of the expression compiler (src/expr): the cost of one evaluation of
// the benchmarks' f2 = tanh(60x) − tanh(60(x−y)−30), value only and with gradient and Hessian,
// against the same formula compiled by C++; and a 3D expression (reads z, so eval() runs the
// 3-coordinate forward mode). Each iteration is one evaluation at a point cycled from a pool of
// 1024 (as metric_bench.cpp cycles its inputs), so the time per iteration is the cost of one.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "expr/expr.hpp"

namespace aniso {
namespace {

constexpr int kPoints = 1024;  // power of two: index with & (kPoints - 1)
const char* const kF2 = "tanh(60*x)-tanh(60*(x-y)-30)";
const char* const kF3 = "tanh(60*x)-tanh(60*(x-y)-30) + sin(x*y*z)";

/// kPoints points of the unit square or cube (stride dim), spread by coprime strides.
std::vector<double> points(int dim) {
  std::vector<double> p(static_cast<std::size_t>(dim) * kPoints);
  const int primes[3] = {997, 991, 983};
  for (int i = 0; i < kPoints; ++i)
    for (int a = 0; a < dim; ++a) p[static_cast<std::size_t>(dim) * i + a] = ((i * 37) % primes[a]) / double(primes[a]);
  return p;
}

void BM_ValueF2(benchmark::State& state) {
  const Expression e = Expression::parse(kF2);
  const std::vector<double> pts = points(2);
  int i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(e.value(&pts[2 * i], 2));
    i = (i + 1) & (kPoints - 1);
  }
}
BENCHMARK(BM_ValueF2)->Name("expr_value/f2");

void BM_EvalF2(benchmark::State& state) {
  const Expression e = Expression::parse(kF2);
  const std::vector<double> pts = points(2);
  int i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(e.eval(&pts[2 * i], 2));
    i = (i + 1) & (kPoints - 1);
  }
}
BENCHMARK(BM_EvalF2)->Name("expr_value_gradient_hessian/f2");

void BM_NativeF2(benchmark::State& state) {
  const std::vector<double> pts = points(2);
  int i = 0;
  for (auto _ : state) {
    const double x = pts[2 * i], y = pts[2 * i + 1];
    benchmark::DoNotOptimize(std::tanh(60 * x) - std::tanh(60 * (x - y) - 30));
    i = (i + 1) & (kPoints - 1);
  }
}
BENCHMARK(BM_NativeF2)->Name("compiled_cxx/f2");

void BM_Value3D(benchmark::State& state) {
  const Expression e = Expression::parse(kF3);
  const std::vector<double> pts = points(3);
  int i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(e.value(&pts[3 * i]));
    i = (i + 1) & (kPoints - 1);
  }
}
BENCHMARK(BM_Value3D)->Name("expr_value/f2_plus_sin_xyz");

void BM_Eval3D(benchmark::State& state) {
  const Expression e = Expression::parse(kF3);
  const std::vector<double> pts = points(3);
  int i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(e.eval(&pts[3 * i]));
    i = (i + 1) & (kPoints - 1);
  }
}
BENCHMARK(BM_Eval3D)->Name("expr_value_gradient_hessian/f2_plus_sin_xyz");

}  // namespace
}  // namespace aniso
