// The metric length model and the background field, in both dimensions.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "fixtures.hpp"
#include "mesh/generate.hpp"
#include "metric/log_euclidean.hpp"
#include "metric/spd.hpp"
#include "model/background_metric.hpp"
#include "model/length_model.hpp"
#include "model/embedding_model.hpp"
#include "model/metric_model.hpp"

namespace aniso {
namespace {

using testing::jiggled_cube;

static_assert(is_length_model<MetricModel<2>, 2>());
static_assert(is_length_model<MetricModel<3>, 3>());
static_assert(is_length_model<EmbeddingModel<2>, 2>());

Sym3 aniso_metric(double hx, double hy, double hz) {
  Sym3 m;
  m(0, 0) = 1 / (hx * hx);
  m(1, 1) = 1 / (hy * hy);
  m(2, 2) = 1 / (hz * hz);
  return m;
}

TEST(BackgroundMetric, ConstantFieldIsExactAndVerticesGetTheirOwnMetric) {
  const Mesh m = jiggled_cube(3, 2);
  std::vector<double> constant(6 * static_cast<size_t>(m.n_vertices()));
  const Sym3 c = aniso_metric(0.1, 0.2, 0.01);
  for (Index v = 0; v < m.n_vertices(); ++v) c.store(&constant[6 * static_cast<size_t>(v)]);
  const BackgroundMetric<3> field(m, constant);
  const MetricSample<3> s = field.eval(Vec3{{0.31, 0.52, 0.77}}, kNone);
  EXPECT_EQ(s.m.m, c.m);  // bit for bit

  std::vector<double> graded(6 * static_cast<size_t>(m.n_vertices()));
  for (Index v = 0; v < m.n_vertices(); ++v)
    aniso_metric(0.1, 0.1, 0.001 + 0.2 * m.point(v)[2]).store(&graded[6 * static_cast<size_t>(v)]);
  const BackgroundMetric<3> g(m, graded);
  for (Index v = 0; v < m.n_vertices(); v += 7) {
    const MetricSample<3> sv = g.eval(Vec3::load(m.point(v)), g.vertex_hint(v));
    const Sym3 want = Sym3::load(&graded[6 * static_cast<size_t>(v)]);
    for (int k = 0; k < 6; ++k) EXPECT_NEAR(sv.m.m[k], want.m[k], 1e-9 * (1 + std::fabs(want.m[k])));
    const Sym3 l = sym_log(want);
    for (int k = 0; k < 6; ++k) EXPECT_NEAR(sv.log.m[k], l.m[k], 1e-9);
  }
}

TEST(MetricModel, FastExponentialAndQuality3D) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-4.0, 4.0);
  for (int i = 0; i < 200; ++i) {
    Sym3 s;
    for (double& x : s.m) x = u(rng);
    const double tr = (s.m[0] + s.m[2] + s.m[5]) / 3;
    Sym3 shifted = s;
    shifted.m[0] -= tr;
    shifted.m[2] -= tr;
    shifted.m[5] -= tr;
    const Sym3 want = sym_exp(shifted), got = log_euclidean_shape(s);
    double err = 0, size = 0;
    for (int k = 0; k < 6; ++k) {
      err += (got.m[k] - want.m[k]) * (got.m[k] - want.m[k]);
      size += want.m[k] * want.m[k];
    }
    EXPECT_LT(std::sqrt(err / size), 1e-8);
  }
  // the regular tetrahedron of unit edges scores 1 in the identity, and in any scaled copy
  const AnalyticMetric<3> unit([](const Vec3&) { return Sym3::identity(); });
  const MetricModel<3> model(unit);
  const double s3 = std::sqrt(3.0), s6 = std::sqrt(6.0);
  const Vec3 x[4] = {{{0, 0, 0}}, {{1, 0, 0}}, {{0.5, s3 / 2, 0}}, {{0.5, s3 / 6, s6 / 3}}};
  MetricPoint<3> p[4];
  for (int k = 0; k < 4; ++k) p[k] = MetricPoint<3>::with_metric(x[k], Sym3::identity(k == 3 ? 4.0 : 1.0));
  const MetricPoint<3> same = MetricPoint<3>::with_metric(x[3], Sym3::identity());
  const MetricPoint<3>* regular[4] = {&p[0], &p[1], &p[2], &same};
  EXPECT_NEAR(model.quality(regular), 1.0, 1e-12);
  // unequal but proportional metrics: the log-Euclidean mean is a multiple of the identity
  const MetricPoint<3>* scaled[4] = {&p[0], &p[1], &p[2], &p[3]};
  EXPECT_NEAR(model.quality(scaled), 1.0, 1e-9);
  const MetricPoint<3>* inverted[4] = {&p[0], &p[2], &p[1], &p[3]};
  EXPECT_LT(model.quality(inverted), 0.0);
}

TEST(MetricModel, PlanarQualityAndApexInBothMeans) {
  const AnalyticMetric<2> unit([](const Vec2&) { return Sym2::identity(); });
  for (MetricMean mean : {MetricMean::kArithmetic, MetricMean::kLogEuclidean}) {
    const MetricModel<2> model(unit, mean);
    // the equilateral triangle of unit sides scores 1 in the identity, and in any scaled copy
    const double s3 = std::sqrt(3.0);
    MetricPoint<2> p[3];
    const Vec2 x[3] = {{{0, 0}}, {{1, 0}}, {{0.5, s3 / 2}}};
    for (int k = 0; k < 3; ++k) p[k] = MetricPoint<2>::with_metric(x[k], Sym2::identity(k == 2 ? 4.0 : 1.0));
    const MetricPoint<2>* tri[3] = {&p[0], &p[1], &p[2]};
    const double q = model.quality(tri);
    EXPECT_NEAR(q, 1.0, 1e-12);  // either mean is a multiple of the identity
    const MetricPoint<2>* flipped[3] = {&p[0], &p[2], &p[1]};
    EXPECT_LT(model.quality(flipped), 0.0);
    // the ideal apex over (0,0)-(1,0) is the equilateral one, on the left
    const MetricPoint<2>* facet[2] = {&p[0], &p[1]};
    const Vec2 apex = model.ideal_apex(facet, MetricPoint<2>::with_metric(x[2], Sym2::identity()));
    EXPECT_NEAR(apex[0], 0.5, 1e-12);
    EXPECT_NEAR(apex[1], s3 / 2, 1e-12);
  }
  // Where the means differ: metrics diag(1, 1) at two vertices and diag(1, 1e4) at the third.
  // The arithmetic mean is diag(1, 3334), the log-Euclidean one diag(1, 10^(4/3)) up to a scale.
  Sym2 thin = Sym2::identity();
  thin(1, 1) = 1e4;
  const AnalyticMetric<2> f([](const Vec2&) { return Sym2::identity(); });
  const MetricModel<2> arithmetic(f, MetricMean::kArithmetic), logarithmic(f, MetricMean::kLogEuclidean);
  MetricPoint<2> q[3] = {MetricPoint<2>::with_metric({{0, 0}}, Sym2::identity()),
                         MetricPoint<2>::with_metric({{1, 0}}, Sym2::identity()),
                         MetricPoint<2>::with_metric({{0.5, 0.05}}, thin)};
  const MetricPoint<2>* t[3] = {&q[0], &q[1], &q[2]};
  const double* x[3] = {q[0].x.v.data(), q[1].x.v.data(), q[2].x.v.data()};
  Sym2 am = Sym2::identity(), lm = Sym2::identity();
  am(1, 1) = (1 + 1 + 1e4) / 3;
  lm(1, 1) = std::pow(1e4, 1.0 / 3);
  EXPECT_NEAR(arithmetic.quality(t), metric_quality_triangle(x[0], x[1], x[2], am), 1e-12);
  EXPECT_NEAR(logarithmic.quality(t), metric_quality_triangle(x[0], x[1], x[2], lm), 1e-9);
  EXPECT_GT(std::fabs(arithmetic.quality(t) - logarithmic.quality(t)), 0.02);
}

TEST(BackgroundMetric, PlanarVerticesGetTheirOwnMetricInBothSchemes) {
  const Mesh m = square_grid(4, 4);
  std::vector<double> graded(3 * static_cast<size_t>(m.n_vertices()));
  for (Index v = 0; v < m.n_vertices(); ++v) {
    Sym2 s;
    s(0, 0) = 100;
    s(1, 1) = 1 / std::pow(0.001 + 0.2 * m.point(v)[1], 2);
    s.store(&graded[3 * static_cast<size_t>(v)]);
  }
  for (MetricInterpolation scheme : {MetricInterpolation::kLogEuclidean, MetricInterpolation::kSize}) {
    const BackgroundMetric<2> g(m, graded, scheme);
    for (Index v = 0; v < m.n_vertices(); v += 3) {
      const MetricSample<2> s = g.eval(Vec2::load(m.point(v)), g.vertex_hint(v));
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(s.m.m[k], graded[3 * v + k], 1e-9 * (1 + std::fabs(graded[3 * v + k])));
    }
    // between two rows the size scheme is linear in the sizes, the log one geometric
    const double y = 0.125;  // half way between rows 0 and 0.25
    const MetricSample<2> s = g.eval(Vec2{{0.3, y}}, kNone);
    const double h0 = 0.001, h1 = 0.001 + 0.2 * 0.25;
    const double want = scheme == MetricInterpolation::kSize ? 0.5 * (h0 + h1) : std::sqrt(h0 * h1);
    EXPECT_NEAR(1 / std::sqrt(s.m(1, 1)), want, 1e-9);
  }
}

}  // namespace
}  // namespace aniso
