#pragma once
/// The validity policy of the engine, CellValidity<D, A>: whether a cell with its vertices at
/// x[0..D] may replace the cell whose vertices were at old[0..D]. Every operator asks it of
/// every cell it creates or changes, before it touches the mesh.
///   - in the plane (2, 2) and in space (3, 3): the cell is positively oriented, by the exact
///     adaptive predicates (no tolerance: a rounded point on the wrong side is refused);
///   - on a surface (2, 3): the new triangle is not degenerate and its normal stays within
///     kMaxNormalTurn of the normal of the triangle it replaces, so that no operation folds the
///     surface over itself.
/// And the two facet predicates the boundary rules share (FacetGeometry).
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

/// The two facet predicates of the boundary rules, FacetGeometry<D, A>: whether q lies exactly
/// in the line (D = 2) or plane (D = 3) of the facet f[0..D−1], and the distance from p to the
/// facet (a segment, a triangle).
template <int D, int A>
struct FacetGeometry;

template <int A>
struct FacetGeometry<2, A> {
  /// Collinear, exactly: in the plane by orient2d, in space when the three coordinate planes'
  /// projections all are.
  static bool contains(const Vec<A>* f, const Vec<A>& q) {
    if constexpr (A == 2) {
      return orient2d(f[0].v.data(), f[1].v.data(), q.v.data()) == 0;
    } else {
      for (int k = 0; k < 3; ++k) {
        const int i = k, j = (k + 1) % 3;
        const double a[2] = {f[0][i], f[0][j]}, b[2] = {f[1][i], f[1][j]}, c[2] = {q[i], q[j]};
        if (orient2d(a, b, c) != 0) return false;
      }
      return true;
    }
  }
  static double distance(const Vec<A>& p, const Vec<A>* f) { return distance_to_segment(p, f[0], f[1]); }
};

template <>
struct FacetGeometry<3, 3> {
  static bool contains(const Vec3* f, const Vec3& q) { return coplanar(f[0].v.data(), f[1].v.data(), f[2].v.data(), q.v.data()); }
  static double distance(const Vec3& p, const Vec3* f) { return point_triangle_distance(p, f[0], f[1], f[2]); }
};

}  // namespace aniso
