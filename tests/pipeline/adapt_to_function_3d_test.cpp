// The function loop and the interpolation error on tetrahedral meshes: the error is exact where
// it must be (a linear f), converges as h² for a quadratic; the a priori loop meets its count,
// keeps a valid mesh, and beats the uniform Kuhn cube of the same count on a layer.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "mesh/check.hpp"
#include "mesh/generate.hpp"
#include "pipeline/adapt_to_function.hpp"
#include "pipeline/function_hessian.hpp"
#include "pipeline/hde.hpp"

namespace aniso {
namespace {

InterpolationError error3(const Mesh& m, const char* text) {
  return interpolation_error(m, PlanarFunction::from_expression(Expression::parse(text), 3));
}

TEST(InterpolationError3D, ExactOnLinearAndSecondOrderOnAQuadratic) {
  const Mesh c4 = cube_grid(4, 4, 4), c8 = cube_grid(8, 8, 8);
  EXPECT_LT(error3(c4, "1 + 2*x - 3*y + 0.5*z").max, 1e-14);
  EXPECT_LT(error3(c4, "1 + 2*x - 3*y + 0.5*z").l2, 1e-14);
  const InterpolationError a = error3(c4, "x^2 + y*z"), b = error3(c8, "x^2 + y*z");
  EXPECT_NEAR(a.l2 / b.l2, 4.0, 0.2);  // h²
  EXPECT_NEAR(a.max / b.max, 4.0, 0.2);
  EXPECT_GT(a.samples, 64 * 6 * 80);  // the lattice inside every tetrahedron
  // the sup of x² on a Kuhn cell of side h: at least h²/4 on an edge along x (at its midpoint)
  EXPECT_GE(a.max, 0.25 * 0.25 * 0.25 - 1e-12);
}

TEST(FunctionHessians3D, ExactHessiansAndTheCheckFindsAThinLayer) {
  const Mesh c = cube_grid(6, 6, 6);
  const Expression q = Expression::parse("x^2 + 3*y*z");
  FunctionHessianOptions o;
  o.source = HessianSource::kExact;
  const FunctionHessian fh = function_hessians(c, PlanarFunction::from_expression(q, 3), &q, o);
  ASSERT_EQ(fh.hessians.size(), 6 * static_cast<size_t>(c.n_vertices()));
  // |H| of [[2,0,0],[0,0,3],[0,3,0]]: diag (2, 3, 3), off-diagonal 0 (eigenvalues 2, ±3)
  EXPECT_NEAR(fh.hessians[0], 2, 1e-12);
  EXPECT_NEAR(fh.hessians[2], 3, 1e-12);
  EXPECT_NEAR(fh.hessians[5], 3, 1e-12);
  EXPECT_EQ(fh.n_flagged, 0);  // a quadratic is what the vertex Hessians predict
  // a layer between the grid planes: invisible at the vertices, flagged inside the cells
  const Expression layer = Expression::parse("tanh(200*(x - 1/12))");
  const FunctionHessian fl = function_hessians(c, PlanarFunction::from_expression(layer, 3), &layer, o);
  EXPECT_GT(fl.n_flagged, 0);
}

TEST(AdaptToFunction3D, CountValidAndBetterThanTheUniformCube) {
  const Expression f = Expression::parse("tanh(20*(x + 0.5*y + 0.25*z - 0.8))");
  FunctionAdaptOptions o;
  o.metric.target_elements = 6000;
  o.cycles = 4;
  o.hessian.source = HessianSource::kExact;
  o.adapt.log.verbosity = -1;
  const FunctionAdaptResult r = adapt_to_function(cube_grid(6, 6, 6), f, o);
  EXPECT_NEAR(r.mesh.n_tetrahedra(), 6000, 0.15 * 6000);
  EXPECT_TRUE(check_mesh(r.mesh).ok()) << check_mesh(r.mesh).summary();
  EXPECT_EQ(r.cycles.size(), 4u);
  const double adapted = error3(r.mesh, "tanh(20*(x + 0.5*y + 0.25*z - 0.8))").l2;
  const double uniform = error3(cube_grid(10, 10, 10), "tanh(20*(x + 0.5*y + 0.25*z - 0.8))").l2;  // 6000 tetrahedra
  EXPECT_LT(adapted, 0.25 * uniform) << adapted << " vs " << uniform;
}

TEST(HdeVolume, TheCountInBandValidAndBetterThanTheUniformCube) {
  const char* text = "tanh(20*(sqrt((x-0.5)^2+(y-0.5)^2+(z-0.5)^2)-0.3))";
  const ExpressionLift3 lift(Expression::parse(text));
  HdeOptions o;
  o.target = 4000;
  o.cycles = 3;
  o.log.verbosity = -1;
  const HdeResult r = adapt_hde_volume(cube_grid(6, 6, 6), lift, o);
  EXPECT_TRUE(r.unmet.empty()) << r.unmet;
  EXPECT_NEAR(r.mesh.n_tetrahedra(), 4000, 0.15 * 4000);
  EXPECT_GT(r.after.in_band, 0.95);
  EXPECT_TRUE(check_mesh(r.mesh).ok()) << check_mesh(r.mesh).summary();
  const double adapted = error3(r.mesh, text).l2, uniform = error3(cube_grid(9, 9, 9), text).l2;  // 4374 tetrahedra
  EXPECT_LT(adapted, 0.5 * uniform) << adapted << " vs " << uniform;
  o.target = 0;
  EXPECT_THROW(adapt_hde_volume(cube_grid(2, 2, 2), lift, o), InputError);
}

}  // namespace
}  // namespace aniso
