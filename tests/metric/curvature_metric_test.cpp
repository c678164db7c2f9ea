// The curvature metric: sizes sqrt(c D / |κ|) along the principal directions, the saddle factor,
// clipping, --iso, and the normal given the smaller size.
#include <gtest/gtest.h>

#include <cmath>

#include "metric/curvature_metric.hpp"

namespace aniso {
namespace {

double size_along(const Sym3& m, const Vec3& t) { return 1.0 / std::sqrt(quad_form(m, t)); }

SurfaceCurvature frame(double k0, double k1) {
  SurfaceCurvature k;
  k.normal = Vec3{{0.0, 0.0, 1.0}};
  k.dir[0] = Vec3{{1.0, 0.0, 0.0}};
  k.dir[1] = Vec3{{0.0, 1.0, 0.0}};
  k.kappa[0] = k0;
  k.kappa[1] = k1;
  return k;
}

TEST(CurvatureMetric, SizesFromTheBoundAlongEachPrincipalDirection) {
  CurvatureMetricOptions o;
  o.hausd = 1e-3;
  const Sym3 m = curvature_metric(frame(4.0, 0.5), o);
  EXPECT_NEAR(size_along(m, Vec3{{1.0, 0.0, 0.0}}), std::sqrt(o.factor * 1e-3 / 4.0), 1e-12);
  EXPECT_NEAR(size_along(m, Vec3{{0.0, 1.0, 0.0}}), std::sqrt(o.factor * 1e-3 / 0.5), 1e-12);
  EXPECT_NEAR(size_along(m, Vec3{{0.0, 0.0, 1.0}}), std::sqrt(o.factor * 1e-3 / 4.0), 1e-12);  // the smaller
  // a saddle gets the larger factor: its triangles stray less for the same sizes
  const Sym3 s = curvature_metric(frame(4.0, -0.5), o);
  EXPECT_NEAR(size_along(s, Vec3{{1.0, 0.0, 0.0}}), std::sqrt(o.saddle_factor * o.factor * 1e-3 / 4.0), 1e-12);
  // a quarter of the bound, half the sizes
  o.hausd = 0.25e-3;
  EXPECT_NEAR(size_along(curvature_metric(frame(4.0, 0.5), o), Vec3{{1.0, 0.0, 0.0}}),
              0.5 * std::sqrt(o.factor * 1e-3 / 4.0), 1e-12);
}

TEST(CurvatureMetric, ClippedFlatDirectionsAndIso) {
  CurvatureMetricOptions o;
  o.hausd = 1e-3;
  o.hmax = 0.2;
  o.hmin = 0.05;
  const Sym3 flat = curvature_metric(frame(0.0, 1e3), o);  // a cylinder's axis, a sharp bend
  EXPECT_NEAR(size_along(flat, Vec3{{1.0, 0.0, 0.0}}), 0.2, 1e-12);
  EXPECT_NEAR(size_along(flat, Vec3{{0.0, 1.0, 0.0}}), 0.05, 1e-12);
  o.hmin = 0;
  o.iso = true;
  const Sym3 iso = curvature_metric(frame(4.0, 0.5), o);
  EXPECT_NEAR(size_along(iso, Vec3{{0.0, 1.0, 0.0}}), std::sqrt(o.factor * 1e-3 / 4.0), 1e-12);
  EXPECT_NEAR(size_along(iso, Vec3{{1.0, 1.0, 0.0}} * (1 / std::sqrt(2.0))), std::sqrt(o.factor * 1e-3 / 4.0), 1e-12);
}

}  // namespace
}  // namespace aniso
