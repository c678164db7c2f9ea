// Surfaces on the one engine: the exact geometry (projection, curvatures), the surface rules
// (seams dropped, folds made ridges), and adapt_surface end to end on closed surfaces made here:
// within the bound both ways, closed, consistently oriented, normals close, anisotropic where
// the curvatures differ, check_mesh after every phase.
#include <gtest/gtest.h>

#include <cmath>

#include "adapt/adapt_surface.hpp"
#include "adapt/boundary_curve.hpp"
#include "adapt/surface_geometry.hpp"
#include "core/error.hpp"
#include "mesh/generate_surface.hpp"
#include "mesh/surface_check.hpp"

namespace aniso {
namespace {

const char* kTorus = "(sqrt(x^2+y^2)-1)^2+z^2-0.0625";

TEST(ImplicitSurface, ProjectsOntoTheSurfaceWithItsNormalAndCurvatures) {
  const ImplicitSurface sphere(Expression::parse("x^2+y^2+z^2-4"));
  const Vec3 p = sphere.project(Vec3{{2.1, 0.3, -0.2}});
  EXPECT_NEAR(norm(p), 2.0, 1e-14);
  const Vec3 n = sphere.normal(p);
  EXPECT_NEAR(dot(n, (1.0 / norm(p)) * p), 1.0, 1e-14);
  const SurfaceCurvature k = sphere.curvature(p);
  EXPECT_NEAR(k.kappa[0], 0.5, 1e-12);
  EXPECT_NEAR(k.kappa[1], 0.5, 1e-12);
  // the torus at its outer equator: 1/r across the tube, cos θ / (R + r cos θ) = 0.8 around
  const ImplicitSurface torus(Expression::parse(kTorus));
  const SurfaceCurvature t = torus.curvature(Vec3{{1.25, 0.0, 0.0}});
  const double a = std::fabs(t.kappa[0]), b = std::fabs(t.kappa[1]);
  EXPECT_NEAR(std::max(a, b), 4.0, 1e-12);
  EXPECT_NEAR(std::min(a, b), 0.8, 1e-12);
  EXPECT_GT(t.kappa[0] * t.kappa[1], 0);  // convex there
  EXPECT_LT(torus.curvature(Vec3{{0.75, 0.0, 0.0}}).kappa[0] * torus.curvature(Vec3{{0.75, 0.0, 0.0}}).kappa[1], 0);
}

TEST(SurfaceRules, FoldsBecomeRidgesAndSeamsAreDropped) {
  Mesh cyl = cylinder_surface(1.0, 2.0, 32, 4, 3);
  // a listed edge across a smooth part of the side, as a CAD mesher writes a seam
  cyl.edges.insert(cyl.edges.end(), {cyl.triangles[0], cyl.triangles[1]});
  cyl.edge_ref.push_back(7);
  cyl.edge_tags.push_back(0);
  SurfaceMesh m = SurfaceMesh::from_mesh(cyl);
  BoundaryOptions bo;
  BoundaryRules<2, 3> rules(m, bo);
  rules.classify();
  long ridge_slots = 0;
  for (Index s = 0; s < static_cast<Index>(m.fref.size()); ++s) ridge_slots += m.is_boundary_facet(s);
  EXPECT_EQ(ridge_slots, 2 * 2 * 32);  // the two rims, 32 edges each, seen from both sides; no seam
  for (Index v = 0; v < m.vertex_capacity(); ++v) {
    const bool on_rim = m.point(v)[2] == 0.0 || m.point(v)[2] == 2.0 ? std::fabs(std::hypot(m.point(v)[0], m.point(v)[1]) - 1) < 1e-12 : false;
    EXPECT_EQ((m.vtag[v] & kTagBoundary) != 0, on_rim) << v;
  }
}

struct SurfaceCase {
  const char* f;
  Mesh start;
  double hausd;
};

TEST(AdaptSurface, WithinTheBoundBothWaysClosedOrientedAndAnisotropic) {
  const SurfaceCase cases[] = {{kTorus, torus_surface(1.0, 0.25, 64, 16), 2e-3},
                               {"x^2+y^2+z^2-1", sphere_surface(1.0, 6), 2e-3}};
  for (const SurfaceCase& c : cases) {
    SurfaceAdaptOptions o;
    o.surface = c.f;
    o.hausd = c.hausd;
    o.check_each_phase = true;
    o.log.verbosity = 0;
    const SurfaceAdaptResult r = adapt_surface(c.start, o);
    SCOPED_TRACE(c.f);
    EXPECT_TRUE(r.unmet.empty()) << r.unmet;
    EXPECT_LE(r.after_distance.to_surface_max, c.hausd);
    EXPECT_LE(r.after_distance.to_mesh_max, c.hausd);
    EXPECT_LT(r.after_distance.normal_angle_max_deg, 15.0);
    EXPECT_NO_THROW(validate_surface(r.mesh, "out"));
    EXPECT_TRUE(is_closed_surface(r.mesh));
    EXPECT_GT(r.after.in_band, 0.8);
    EXPECT_GT(r.after.quality_min, 0.3);
    // the vertices lie on the surface
    const ImplicitSurface f(Expression::parse(c.f));
    for (Index v = 0; v < r.mesh.n_vertices(); ++v) EXPECT_LT(f.distance(Vec3::load(r.mesh.point(v))), 1e-12);
  }
  // on the torus, where the curvatures differ fourfold, the anisotropic mesh is the smaller one
  SurfaceAdaptOptions o;
  o.surface = kTorus;
  o.hausd = 2e-3;
  o.log.verbosity = 0;
  const Mesh start = torus_surface(1.0, 0.25, 64, 16);
  const Index aniso = adapt_surface(start, o).mesh.n_triangles();
  o.iso = true;
  const Index iso = adapt_surface(start, o).mesh.n_triangles();
  EXPECT_LT(aniso, 0.75 * iso) << aniso << " vs " << iso;
}

TEST(AdaptSurface, TheBoundIsRelativeByDefaultAndBadGeometryIsRefused) {
  SurfaceAdaptOptions o;
  o.surface = kTorus;
  o.log.verbosity = 0;
  o.hausd_rel = 2e-3;
  const Mesh start = torus_surface(1.0, 0.25, 64, 16);
  const SurfaceAdaptResult r = adapt_surface(start, o);
  EXPECT_NEAR(r.hausd, 2e-3 * std::sqrt(2.5 * 2.5 * 2 + 0.5 * 0.5), 1e-3 * r.hausd);  // the bounding box's diagonal
  o.surface = "x^2+y^2+z^2-100";  // another surface, far away
  EXPECT_THROW(adapt_surface(start, o), InputError);
}

TEST(AdaptSurface, DiscreteGeometryStaysNearTheExactSurface) {
  // no --surface: the input (a fine torus) made smooth is the geometry; the result is within
  // the bound of that reconstruction, and so near the exact torus too
  SurfaceAdaptOptions o;
  o.hausd = 2e-3;
  o.log.verbosity = 0;
  o.check_each_phase = true;
  const SurfaceAdaptResult r = adapt_surface(torus_surface(1.0, 0.25, 96, 24), o);
  EXPECT_TRUE(r.unmet.empty()) << r.unmet;
  EXPECT_LE(r.after_distance.hausdorff(), 2e-3);
  const ImplicitSurface exact(Expression::parse(kTorus));
  SurfaceDistance d = measure_surface_distance(r.mesh, exact);
  EXPECT_LE(d.hausdorff(), 2.6e-3);  // the bound, and the reconstruction's own error (PN of a 96 x 24 grid)
  EXPECT_TRUE(is_closed_surface(r.mesh));
  // about as many triangles as the exact geometry needs for the same bound
  o.surface = kTorus;
  o.check_each_phase = false;
  const Index exact_count = adapt_surface(torus_surface(1.0, 0.25, 96, 24), o).mesh.n_triangles();
  EXPECT_LT(r.mesh.n_triangles(), 1.25 * exact_count) << exact_count;
}

TEST(AdaptSurface, DiscreteCylinderKeepsItsRimsAndFlatCaps) {
  SurfaceAdaptOptions o;
  o.hausd = 1e-3;
  o.log.verbosity = 0;
  o.check_each_phase = true;
  const Mesh start = cylinder_surface(1.0, 2.0, 96, 8, 8);
  const SurfaceAdaptResult r = adapt_surface(start, o);
  EXPECT_TRUE(r.unmet.empty()) << r.unmet;
  const Mesh& m = r.mesh;
  EXPECT_TRUE(is_closed_surface(m));
  // the refs are the input's: a vertex of a cap triangle and of a side triangle is a rim vertex
  std::vector<int> seen(m.n_vertices(), 0);
  for (Index t = 0; t < m.n_triangles(); ++t)
    for (int k = 0; k < 3; ++k) seen[m.triangles[3 * t + k]] |= 1 << m.triangle_ref[t];
  int rim[2] = {0, 0};
  for (Index v = 0; v < m.n_vertices(); ++v) {
    const double* p = m.point(v);
    const double rho = std::hypot(p[0], p[1]);
    if (seen[v] & (1 << 2)) {
      EXPECT_EQ(p[2], 0.0) << v;  // the caps exactly flat
    }
    if (seen[v] & (1 << 3)) {
      EXPECT_EQ(p[2], 2.0) << v;
    }
    if ((seen[v] & 2) && (seen[v] & 12)) {
      ++rim[p[2] == 0.0 ? 0 : 1];
      EXPECT_LT(std::fabs(rho - 1.0), 1e-3) << v;  // on the rim circle, within the bound
    }
  }
  // each rim a closed polyline: as many rim edges (listed, with their ref) as rim vertices
  int rim_edges[2] = {0, 0};
  for (Index e = 0; e < m.n_edges(); ++e) {
    const double z0 = m.point(m.edges[2 * e])[2], z1 = m.point(m.edges[2 * e + 1])[2];
    if (z0 == z1 && (z0 == 0.0 || z0 == 2.0)) ++rim_edges[z0 == 0.0 ? 0 : 1];
  }
  for (int k = 0; k < 2; ++k) {
    EXPECT_GT(rim[k], 20);
    EXPECT_EQ(rim_edges[k], rim[k]);
  }
}

TEST(SurfaceHde, TheCountItWasAskedAndCloserThanAUniformMeshOfThatCount) {
  SurfaceHdeOptions o;
  o.surface = kTorus;
  o.target = 3000;
  o.log.verbosity = 0;
  o.check_each_phase = true;
  const Mesh start = torus_surface(1.0, 0.25, 64, 16);
  const SurfaceHdeResult r = adapt_surface_hde(start, o);
  EXPECT_TRUE(r.unmet.empty()) << r.unmet;
  EXPECT_NEAR(r.mesh.n_triangles(), 3000, 0.15 * 3000);
  EXPECT_NO_THROW(validate_surface(r.mesh, "out"));
  EXPECT_TRUE(is_closed_surface(r.mesh));
  EXPECT_GT(r.after.in_band, 0.95);
  // s = 0: the lift is the surface itself, the mesh uniform; the normals' weight does better
  o.scale = 0;
  o.check_each_phase = false;
  const SurfaceHdeResult uniform = adapt_surface_hde(start, o);
  EXPECT_NEAR(uniform.mesh.n_triangles(), 3000, 0.15 * 3000);
  EXPECT_LT(r.distance.hausdorff(), 0.9 * uniform.distance.hausdorff())
      << r.distance.hausdorff() << " vs " << uniform.distance.hausdorff();
  o.target = 0;
  EXPECT_THROW(adapt_surface_hde(start, o), InputError);
}

TEST(AdaptSurface, AUsersMetricIsIntersectedWithTheCurvatureMetric) {
  const Mesh start = torus_surface(1.0, 0.25, 64, 16);
  SurfaceAdaptOptions o;
  o.surface = kTorus;
  o.hausd = 3e-3;
  o.log.verbosity = 0;
  // size 0.03 where x > 0 (finer than the bound asks), 1 elsewhere (coarser: the bound rules)
  for (Index v = 0; v < start.n_vertices(); ++v) {
    const double h = start.point(v)[0] > 0 ? 0.03 : 1.0;
    Sym3 m;
    m(0, 0) = m(1, 1) = m(2, 2) = 1 / (h * h);
    o.metric.insert(o.metric.end(), m.m.begin(), m.m.end());
  }
  const SurfaceAdaptResult r = adapt_surface(start, o);
  EXPECT_TRUE(r.unmet.empty()) << r.unmet;
  EXPECT_LE(r.after_distance.hausdorff(), 3e-3);
  Index fine = 0, coarse = 0;
  for (Index t = 0; t < r.mesh.n_triangles(); ++t) {
    double cx = 0;
    for (int k = 0; k < 3; ++k) cx += r.mesh.point(r.mesh.triangles[3 * t + k])[0];
    (cx > 0 ? fine : coarse) += 1;
  }
  EXPECT_GT(fine, 4 * coarse) << fine << " " << coarse;
  o.metric[0] = -1;  // not SPD
  EXPECT_THROW(adapt_surface(start, o), InputError);
}

}  // namespace
}  // namespace aniso
