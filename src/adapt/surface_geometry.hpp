#pragma once
/// The exact geometry of a surface given as an implicit function F(x, y, z) = 0 (--surface):
/// projection of points onto it, its normal and its principal curvatures, all from the
/// expression compiler's exact derivatives.
///
/// Projection is Newton's iteration along the gradient, x ← x − F(x) ∇F(x) / |∇F(x)|², from a
/// point near the surface (a split point on a chord, a vertex moved in its tangent plane): it
/// converges quadratically to the foot of the gradient line, within O(d²κ) of the nearest point
/// for a start at distance d — far below the Hausdorff bounds this serves. The curvatures are
/// the eigenvalues of the shape operator P H P / |∇F| in the tangent plane (P = I − n nᵀ,
/// H = ∇²F, n = ∇F / |∇F|).
#include "adapt/boundary.hpp"
#include "expr/expr.hpp"
#include "metric/curvature_metric.hpp"

namespace aniso {

class ImplicitSurface final : public SurfaceGeometry {
 public:
  explicit ImplicitSurface(Expression f) : f_(std::move(f)) {}
  Vec3 project(const Vec3& x, int patch = -1) const override;
  Vec3 normal(const Vec3& x, int patch = -1) const override;
  SurfaceCurvature curvature(const Vec3& x) const override;
  double value(const Vec3& x) const { return f_.value(x.v.data()); }
  const Expression& expression() const { return f_; }

 private:
  Expression f_;
};

}  // namespace aniso
