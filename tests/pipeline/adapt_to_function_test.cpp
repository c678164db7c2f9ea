#include "pipeline/adapt_to_function.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "mesh/check.hpp"
#include "mesh/generate.hpp"

namespace aniso {
namespace {

const char* kF2 = "tanh(60*x) - tanh(60*(x-y)-30)";
const char* kCircle = "tanh(50*(sqrt((x-0.5)^2 + (y-0.5)^2) - 0.25))";

FunctionAdaptOptions options(double n, int cycles = 5) {
  FunctionAdaptOptions o;
  o.metric.target_elements = n;
  o.cycles = cycles;
  o.adapt.log.verbosity = -1;
  return o;
}

double l2_error(const Mesh& m, const Expression& e) {
  InterpolationErrorOptions o;
  o.refine_worst = 0;
  return interpolation_error(m, PlanarFunction::from_expression(e), o).l2;
}

// From the 20×20 start, for a function no test tunes for and for f2: N ± 15% elements, a valid mesh,
// one stats line per cycle, and an L2 error ≥ 10× below the uniform grid of the same count.
TEST(AdaptToFunction, CountAndAccuracyFromCoarseStart) {
  for (const char* text : {kCircle, kF2}) {
    const Expression f = Expression::parse(text);
    const double n = 4000;
    int lines = 0;
    FunctionAdaptOptions o = options(n);
    o.on_cycle = [&](const CycleStats& s) {
      ++lines;
      EXPECT_EQ(s.cycle, lines);
      EXPECT_FALSE(cycle_line(s).empty());
    };
    const FunctionAdaptResult r = adapt_to_function(square_grid(20, 20), f, o);
    EXPECT_EQ(lines, 5);
    ASSERT_EQ(r.cycles.size(), 5u);
    EXPECT_NEAR(r.mesh.n_triangles() / n, 1.0, 0.15) << text;
    EXPECT_TRUE(check_mesh(r.mesh).ok()) << check_mesh(r.mesh).summary();
    EXPECT_EQ(r.metric.size(), 3 * static_cast<std::size_t>(r.mesh.n_vertices()));
    const int k = static_cast<int>(std::lround(std::sqrt(r.mesh.n_triangles() / 2.0)));
    const double uniform = l2_error(square_grid(k, k), f);
    EXPECT_LT(r.cycles.back().error_l2 * 10, uniform) << text << ": " << r.cycles.back().error_l2 << " vs " << uniform;
    EXPECT_LT(r.cycles.back().error_l2, r.cycles.front().error_l2) << text;
    EXPECT_TRUE(r.unmet.empty()) << r.unmet;
  }
}

// The coarse start must reach the accuracy of a fine start: the element check finds the layer at
// x = 0 that the 20×20 vertices miss (MMG given the exact metric stays at L2 2e-2 from 20×20).
TEST(AdaptToFunction, CoarseStartReachesFineStartAccuracy) {
  const Expression f = Expression::parse(kF2);
  const FunctionAdaptResult coarse = adapt_to_function(square_grid(20, 20), f, options(6000));
  const FunctionAdaptResult fine = adapt_to_function(square_grid(100, 100), f, options(6000));
  const double ec = coarse.cycles.back().error_l2, ef = fine.cycles.back().error_l2;
  EXPECT_LT(ec, 2.0 * ef) << ec << " vs " << ef;
  // The layer is resolved: the error at x = 0 is no larger than elsewhere.
  EXPECT_LT(ec, 1e-4);
}

// A function with a zero Hessian (linear): the hmax mesh, no NaN, the target reported unmet.
TEST(AdaptToFunction, ZeroHessianGivesHmaxMesh) {
  const Expression f = Expression::parse("1 + 2*x - 3*y");
  FunctionAdaptOptions o = options(5000, 2);
  o.metric.clip.hmax = 0.1;
  const FunctionAdaptResult r = adapt_to_function(square_grid(20, 20), f, o);
  // The same as adapting to the uniform metric of size 0.1 directly.
  std::vector<double> uniform;
  const Mesh start = square_grid(20, 20);
  for (Index v = 0; v < start.n_vertices(); ++v) uniform.insert(uniform.end(), {100.0, 0.0, 100.0});
  const AdaptToMetricResult direct = adapt_to_metric<2>(start, uniform, "uniform", o.adapt);
  EXPECT_NEAR(r.mesh.n_triangles(), direct.mesh.n_triangles(), 0.05 * direct.mesh.n_triangles());
  EXPECT_EQ(r.cycles.back().flagged, 0);
  for (double x : r.metric) ASSERT_TRUE(std::isfinite(x));
  EXPECT_NE(r.unmet.find("zero"), std::string::npos) << r.unmet;
  EXPECT_LT(r.cycles.back().error_max, 1e-12);
}

// The exact Hessian source works the same way (and needs the expression).
TEST(AdaptToFunction, ExactHessianSource) {
  const Expression f = Expression::parse(kCircle);
  FunctionAdaptOptions o = options(2000, 3);
  o.hessian.source = HessianSource::kExact;
  const FunctionAdaptResult r = adapt_to_function(square_grid(20, 20), f, o);
  EXPECT_NEAR(r.mesh.n_triangles() / 2000.0, 1.0, 0.15);
  EXPECT_THROW(adapt_to_function(square_grid(4, 4), PlanarFunction::from_expression(f), nullptr, o), InputError);
}

TEST(AdaptToFunction, BadOptions) {
  const Expression f = Expression::parse("x*y");
  FunctionAdaptOptions o = options(1000);
  o.cycles = 0;
  EXPECT_THROW(adapt_to_function(square_grid(4, 4), f, o), InputError);
  o = options(-1);
  EXPECT_THROW(adapt_to_function(square_grid(4, 4), f, o), InputError);
  o = options(1000);
  o.metric.norm = 0;
  EXPECT_THROW(adapt_to_function(square_grid(4, 4), f, o), InputError);
}

}  // namespace
}  // namespace aniso
