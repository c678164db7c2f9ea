// Surface meshes before the engine: the generators make closed, consistently oriented
// 2-manifolds; validate_surface refuses what is not one, naming the triangle and the reason.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "core/vec.hpp"
#include "mesh/generate_surface.hpp"
#include "mesh/surface_check.hpp"

namespace aniso {
namespace {

std::string refusal(const Mesh& m) {
  try {
    validate_surface(m, "s.mesh");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

/// Signed volume enclosed (divergence theorem): positive when the normals point outwards.
double enclosed_volume(const Mesh& m) {
  double v = 0;
  for (Index t = 0; t < m.n_triangles(); ++t) {
    const Vec3 a = Vec3::load(m.point(m.triangles[3 * t])), b = Vec3::load(m.point(m.triangles[3 * t + 1])),
               c = Vec3::load(m.point(m.triangles[3 * t + 2]));
    v += dot(a, cross(b, c)) / 6.0;
  }
  return v;
}

TEST(SurfaceGenerators, ClosedOrientedOutwardWithTheRightVolume) {
  constexpr double kPi = 3.14159265358979323846;
  const Mesh torus = torus_surface(1.0, 0.25, 96, 24), sphere = sphere_surface(1.0, 12),
             cylinder = cylinder_surface(1.0, 2.0, 48, 8, 6);
  for (const Mesh* m : {&torus, &sphere, &cylinder}) {
    EXPECT_EQ(refusal(*m), "");
    EXPECT_TRUE(is_closed_surface(*m));
  }
  // inscribed polyhedra: a little under the exact volumes, never negative (inward normals)
  EXPECT_NEAR(enclosed_volume(torus), 2 * kPi * kPi * 1.0 * 0.0625, 0.02 * 2 * kPi * kPi * 0.0625);
  EXPECT_NEAR(enclosed_volume(sphere), 4.0 / 3.0 * kPi, 0.02 * 4.0 / 3.0 * kPi);
  EXPECT_NEAR(enclosed_volume(cylinder), 2 * kPi, 0.02 * 2 * kPi);
  // the cylinder's caps are exactly flat and carry refs 2 and 3
  for (Index t = 0; t < cylinder.n_triangles(); ++t) {
    if (cylinder.triangle_ref[t] == 1) continue;
    const double z = cylinder.triangle_ref[t] == 2 ? 0.0 : 2.0;
    for (int k = 0; k < 3; ++k) EXPECT_EQ(cylinder.point(cylinder.triangles[3 * t + k])[2], z);
  }
}

TEST(ValidateSurface, RefusesWhatIsNotAnOrientedManifoldNamingTheTriangle) {
  const Mesh good = sphere_surface(1.0, 3);
  Mesh flipped = good;  // one triangle turned: it runs its edges as its neighbours do
  std::swap(flipped.triangles[3 * 5 + 1], flipped.triangles[3 * 5 + 2]);
  EXPECT_NE(refusal(flipped).find("inconsistent orientation"), std::string::npos) << refusal(flipped);
  EXPECT_NE(refusal(flipped).find("triangle 6"), std::string::npos) << refusal(flipped);

  Mesh duplicate = good;  // the same triangle twice (and so its edges three times)
  for (int k = 0; k < 3; ++k) duplicate.triangles.push_back(good.triangles[3 * 7 + k]);
  duplicate.triangle_ref.push_back(1);
  duplicate.triangle_tags.push_back(0);
  EXPECT_NE(refusal(duplicate).find("duplicates triangle 8"), std::string::npos) << refusal(duplicate);

  Mesh fin = good;  // a third triangle on an edge: non-manifold
  const Index a = good.triangles[0], b = good.triangles[1];
  fin.xyz.insert(fin.xyz.end(), {0.0, 0.0, 0.0});
  fin.vertex_ref.push_back(0);
  fin.vertex_tags.push_back(0);
  fin.triangles.insert(fin.triangles.end(), {a, b, fin.n_vertices() - 1});
  fin.triangle_ref.push_back(1);
  fin.triangle_tags.push_back(0);
  EXPECT_NE(refusal(fin).find("non-manifold edge"), std::string::npos) << refusal(fin);

  Mesh nan = good;
  nan.xyz[3 * good.triangles[3 * 2]] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(refusal(nan).find("is not finite"), std::string::npos) << refusal(nan);

  Mesh flat = good;  // a zero-area triangle
  for (int k = 0; k < 3; ++k) flat.xyz[3 * good.triangles[3 * 4 + 2] + k] = flat.xyz[3 * good.triangles[3 * 4] + k];
  EXPECT_NE(refusal(flat).find("degenerate"), std::string::npos) << refusal(flat);

  Mesh open = good;  // a hole is fine: open surfaces are surfaces
  open.triangles.resize(open.triangles.size() - 3);
  open.triangle_ref.pop_back();
  open.triangle_tags.pop_back();
  EXPECT_EQ(refusal(open), "");
  EXPECT_FALSE(is_closed_surface(open));
}

}  // namespace
}  // namespace aniso
