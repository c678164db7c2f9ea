// The parametric route: a height field and a torus patch meshed in their parameter planes,
// within the bound of the exact surface both ways, the image's triangles facing the surface's
// normal; bad parametrisations refused.
#include <gtest/gtest.h>

#include <cmath>

#include "adapt/adapt_parametric.hpp"
#include "core/error.hpp"
#include "mesh/surface_check.hpp"

namespace aniso {
namespace {

ParametricOptions options(const char* xyz, double u0, double u1, double v0, double v1, double hausd) {
  ParametricOptions o;
  split_parametric(xyz, o);
  o.u0 = u0, o.u1 = u1, o.v0 = v0, o.v1 = v1;
  o.hausd = hausd;
  o.log.verbosity = 0;
  o.check_each_phase = true;
  return o;
}

TEST(Parametric, HeightFieldAndTorusPatchWithinTheBound) {
  const ParametricOptions cases[] = {
      options("u; v; 0.3*exp(-20*((u-0.5)^2+(v-0.5)^2))", 0, 1, 0, 1, 1e-3),
      options("(1+0.25*cos(v))*cos(u); (1+0.25*cos(v))*sin(u); 0.25*sin(v)", 0, 3, 0, 3, 2e-3)};
  for (const ParametricOptions& o : cases) {
    SCOPED_TRACE(o.z);
    const ParametricResult r = adapt_parametric(o);
    EXPECT_TRUE(r.unmet.empty()) << r.unmet;
    EXPECT_LE(r.distance.to_surface_max, o.hausd);
    EXPECT_LE(r.distance.to_mesh_max, o.hausd);
    EXPECT_LT(r.distance.normal_angle_max_deg, 15.0);  // signed: a flipped triangle would be 180
    EXPECT_EQ(r.mesh.dim, 3);
    EXPECT_EQ(r.mesh.n_triangles(), r.plane.n_triangles());
    EXPECT_NO_THROW(validate_surface(r.mesh, "out"));
    EXPECT_FALSE(is_closed_surface(r.mesh));  // a patch: its four sides are its border
    EXPECT_GT(r.mesh.n_edges(), 0);
  }
  // the bump is stretched where it bends one way: fewer triangles than isotropic sizes need
  ParametricOptions o = options("u; v; 0.3*exp(-20*((u-0.5)^2+(v-0.5)^2))", 0, 1, 0, 1, 1e-3);
  o.check_each_phase = false;
  const Index aniso = adapt_parametric(o).mesh.n_triangles();
  o.iso = true;
  EXPECT_LT(aniso, adapt_parametric(o).mesh.n_triangles());
}

TEST(Parametric, BadParametrisationsAreRefusedByName) {
  ParametricOptions o;
  EXPECT_THROW(split_parametric("u; v", o), InputError);
  o = options("x; v; u", 0, 1, 0, 1, 1e-3);  // x is not a parameter
  EXPECT_THROW(adapt_parametric(o), InputError);
  o = options("u; 0; v^2", 0, 1, -1, 1, 1e-3);  // X_v = 0 on v = 0
  EXPECT_THROW(adapt_parametric(o), InputError);
  o = options("u; v; u*v", 1, 0, 0, 1, 1e-3);  // empty domain
  EXPECT_THROW(adapt_parametric(o), InputError);
}

}  // namespace
}  // namespace aniso
