#pragma once
/// The validity policy of the engine, CellValidity<D, A>: whether a cell with its vertices at
/// x[0..D] may replace the cell whose vertices were at old[0..D]. Every operator asks it of
/// every cell it creates or changes, before it touches the mesh.
///   - in the plane (2, 2) and in space (3, 3): the cell is positively oriented, by the exact
///     adaptive predicates (no tolerance: a rounded point on the wrong side is refused);
///   - on a surface (2, 3): the new triangle is not degenerate and its normal stays within
///     kMaxNormalTurn of the normal of the triangle it replaces, so that no operation folds the
///     surface over itself.
/// And the two facet predicates the boundary rules share: whether a point lies in a boundary
/// facet's line or plane exactly, and its distance to the facet.
#include <cmath>

#include "adapt/boundary_curve.hpp"
#include "adapt/boundary_surface.hpp"
#include "core/predicates.hpp"
#include "core/vec.hpp"

namespace aniso {

template <int D, int A>
struct CellValidity;

template <>
struct CellValidity<2, 2> {
  static bool valid(const double* const* x, const double* const*) { return orient2d(x[0], x[1], x[2]) > 0; }
};

template <>
struct CellValidity<3, 3> {
  static bool valid(const double* const* x, const double* const*) { return orient3d(x[0], x[1], x[2], x[3]) > 0; }
};

template <>
struct CellValidity<2, 3> {
  /// cos of the largest turn of a triangle's normal that one operation may make (60°).
  static constexpr double kMaxNormalTurn = 0.5;
  static Vec3 normal(const double* const* x) {
    const Vec3 a = Vec3::load(x[0]);
    return cross(Vec3::load(x[1]) - a, Vec3::load(x[2]) - a);
  }
  static bool valid(const double* const* x, const double* const* old) {
    const Vec3 n = normal(x), n0 = normal(old);
    const double nn = norm(n), nn0 = norm(n0);
    return nn > 0 && nn0 > 0 && dot(n, n0) > kMaxNormalTurn * nn * nn0;
  }
};

/// True when q lies exactly on the line (D = 2) or plane (D = 3) of the facet f[0..D−1].
inline bool facet_contains(const Vec2* f, const Vec2& q) { return orient2d(f[0].v.data(), f[1].v.data(), q.v.data()) == 0; }
inline bool facet_contains(const Vec3* f, const Vec3& q) {
  return coplanar(f[0].v.data(), f[1].v.data(), f[2].v.data(), q.v.data());
}

/// Distance from p to the facet f[0..D−1] (a segment, a triangle).
inline double facet_distance(const Vec2& p, const Vec2* f) { return distance_to_segment(p, f[0], f[1]); }
inline double facet_distance(const Vec3& p, const Vec3* f) { return point_triangle_distance(p, f[0], f[1], f[2]); }

}  // namespace aniso
