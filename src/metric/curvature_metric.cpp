#include "metric/curvature_metric.hpp"

#include <algorithm>
#include <cmath>

namespace aniso {

double curvature_size(double kappa, const CurvatureMetricOptions& o) {
  const double k = std::fabs(kappa);
  const double h = k > 0 ? std::sqrt(o.factor * o.hausd / k) : std::numeric_limits<double>::infinity();
  return std::clamp(h, o.hmin, o.hmax);
}

Sym3 curvature_metric(const SurfaceCurvature& k, const CurvatureMetricOptions& o) {
  CurvatureMetricOptions oo = o;
  if (k.kappa[0] * k.kappa[1] < 0) oo.factor *= o.saddle_factor;
  double h0 = curvature_size(k.kappa[0], oo), h1 = curvature_size(k.kappa[1], oo);
  if (o.iso) h0 = h1 = std::min(h0, h1);
  if (h0 > o.max_aspect * h1) h0 = o.max_aspect * h1;
  if (h1 > o.max_aspect * h0) h1 = o.max_aspect * h0;
  const double hn = std::min(h0, h1);
  Sym3 m;
  auto add = [&](const Vec3& t, double h) {
    const double w = 1.0 / (h * h);
    m.m[0] += w * t[0] * t[0];
    m.m[1] += w * t[0] * t[1];
    m.m[2] += w * t[1] * t[1];
    m.m[3] += w * t[0] * t[2];
    m.m[4] += w * t[1] * t[2];
    m.m[5] += w * t[2] * t[2];
  };
  add(k.dir[0], h0);
  add(k.dir[1], h1);
  add(k.normal, hn);
  return m;
}

}  // namespace aniso
