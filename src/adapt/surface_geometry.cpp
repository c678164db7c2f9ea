#include "adapt/surface_geometry.hpp"

#include <cmath>

#include "metric/eigen.hpp"

namespace aniso {

Vec3 ImplicitSurface::project(const Vec3& x0, int) const {
  Vec3 x = x0;
  for (int it = 0; it < 30; ++it) {
    const Dual2 d = f_.eval(x.v.data());
    const Vec3 g = d.grad3();
    const double gg = dot(g, g);
    if (!(gg > 0) || !std::isfinite(d.value)) return x;  // a critical point: no direction to go
    const Vec3 step = (d.value / gg) * g;
    x = x - step;
    if (norm(step) <= 1e-15 * (1.0 + norm(x))) break;
  }
  return x;
}

Vec3 ImplicitSurface::normal(const Vec3& x, int) const {
  const Vec3 g = f_.eval(x.v.data()).grad3();
  const double n = norm(g);
  return n > 0 ? (1.0 / n) * g : g;
}

SurfaceCurvature ImplicitSurface::curvature(const Vec3& x) const {
  const Dual2 d = f_.eval(x.v.data());
  const Vec3 g = d.grad3();
  const double gn = norm(g);
  SurfaceCurvature k;
  if (!(gn > 0)) return k;
  k.normal = (1.0 / gn) * g;
  const Vec3& n = k.normal;
  Vec3 t1 = std::fabs(n[0]) < 0.6 ? Vec3{{1.0, 0.0, 0.0}} : Vec3{{0.0, 1.0, 0.0}};
  t1 = t1 - dot(t1, n) * n;
  t1 = (1.0 / norm(t1)) * t1;
  const Vec3 t2 = cross(n, t1);
  const Sym3 h = d.hess3();
  const Sym2 s{{quad_form(h, t1) / gn, bilinear(h, t1, t2) / gn, quad_form(h, t2) / gn}};
  const SymEigen<2> e = sym_eigen(s);
  for (int i = 0; i < 2; ++i) {
    k.kappa[i] = e.values[i];
    k.dir[i] = e.vectors[i][0] * t1 + e.vectors[i][1] * t2;
  }
  return k;
}

}  // namespace aniso
