#pragma once
/// Where the higher-dimensional embedding gets f, ∇f and the Hessian H at any point of the plane:
/// from an expression (exact derivatives, by the forward-mode compiler of src/expr), or from a P1
/// field on a background mesh whose gradient and Hessian were recovered at its vertices and are
/// interpolated linearly (what a solve → recover → adapt loop has).
#include <vector>

#include "core/types.hpp"
#include "core/vec.hpp"
#include "expr/expr.hpp"
#include "mesh/locate.hpp"
#include "mesh/locate_3d.hpp"
#include "mesh/mesh.hpp"
#include "metric/recovery.hpp"

namespace aniso {

template <int D>
struct LiftSampleT {
  double f = 0;
  Vec<D> grad;
  Sym<D> hess;
  Index hint = kNone;  ///< for the next query near this point; for a P1 source, the cell holding it
};
using LiftSample = LiftSampleT<2>;

/// A corner of a cell of a piecewise-linear lift: position, f and ∇f there.
struct LiftedCorner {
  Vec2 x;
  double f = 0;
  Vec2 g;
};

/// The source of f, ∇f and H in dimension D (the embedding model's field).
template <int D>
class LiftSource {
 public:
  virtual ~LiftSource() = default;
  virtual LiftSampleT<D> eval(const Vec<D>& p, Index hint) const = 0;
  /// A length below which the lift is linear near the sample with this hint (0: no such
  /// length, the source is smooth everywhere). Sampling a lifted edge finer is wasted work.
  virtual double linear_size(Index /*hint*/) const { return 0.0; }
};

/// The planar sources, with the piecewise-linear structure the lifted area uses.
class LiftSource2 : public LiftSource<2> {
 public:
  /// Cells over which f and ∇f are linear, so that the lifted surface is the union of the
  /// lifted triangles of their corners (a P1 field); 0 for a smooth source.
  virtual Index n_linear_cells() const { return 0; }
  virtual void linear_cell(Index /*cell*/, LiftedCorner* /*corners*/) const {}
};

/// f given by an expression in x, y: value, gradient and Hessian exact to round-off.
class ExpressionLift final : public LiftSource2 {
 public:
  explicit ExpressionLift(Expression e) : expr_(std::move(e)) {}
  LiftSample eval(const Vec2& p, Index) const override;

 private:
  Expression expr_;
};

/// f given by an expression in x, y, z (HDE in R⁷ on tetrahedral meshes).
class ExpressionLift3 final : public LiftSource<3> {
 public:
  explicit ExpressionLift3(Expression e) : expr_(std::move(e)) {}
  LiftSampleT<3> eval(const Vec3& p, Index) const override;

 private:
  Expression expr_;
};

/// f given at the vertices of a tetrahedral mesh, its gradient and Hessian recovered there
/// (metric/recovery.hpp); all three interpolated linearly in the tetrahedron holding the point.
class FieldLift3 final : public LiftSource<3> {
 public:
  FieldLift3(const Mesh& mesh, const std::vector<double>& values);
  /// With the derivatives given (gradient 3n, hessian 6n in Sym order), e.g. recovered and then
  /// clipped by the caller.
  FieldLift3(const Mesh& mesh, std::vector<double> values, std::vector<double> gradient, std::vector<double> hessian);
  // the locator refers to this object's arrays (as FieldLift's)
  FieldLift3(const FieldLift3&) = delete;
  FieldLift3& operator=(const FieldLift3&) = delete;
  LiftSampleT<3> eval(const Vec3& p, Index hint) const override;
  /// The shortest edge of the background tetrahedron `hint`: inside it the lift is linear (the
  /// lifted edges' sampling stops there; without it, it located points down to round-off).
  double linear_size(Index hint) const override { return hint >= 0 ? shortest_edge_[hint] : 0.0; }

 private:
  std::vector<double> xyz_;
  std::vector<Index> tet_;
  std::vector<double> f_, g_, h_;
  std::vector<double> shortest_edge_;
  TetLocator locator_;
};

/// f given at the vertices of a planar mesh, with its gradient and Hessian there (recovered by
/// the caller, e.g. metric/recovery.hpp); all three interpolated linearly in the triangle that
/// holds the point.
class FieldLift final : public LiftSource2 {
 public:
  /// values: n; gradient: 2n; hessian: 3n (xx xy yy), all at the vertices of `mesh`.
  FieldLift(const Mesh& mesh, std::vector<double> values, std::vector<double> gradient,
            std::vector<double> hessian);
  /// From values only: gradient and Hessian by quadratic least-squares recovery.
  FieldLift(const Mesh& mesh, const std::vector<double>& values);
  // The locator refers to this object's own arrays: a copy or a move would leave it pointing
  // into the source.
  FieldLift(const FieldLift&) = delete;
  FieldLift& operator=(const FieldLift&) = delete;
  LiftSample eval(const Vec2& p, Index hint) const override;
  Index n_linear_cells() const override { return static_cast<Index>(tri_.size() / 3); }
  void linear_cell(Index cell, LiftedCorner* corners) const override;
  /// The shortest edge of the background triangle `hint`: inside it f, ∇f and H are linear.
  double linear_size(Index hint) const override { return hint >= 0 ? shortest_edge_[hint] : 0.0; }
  /// A triangle of the background that holds vertex v (a hint for it).
  Index vertex_hint(Index v) const { return locator_.adjacency().vertex_cell[v]; }

 private:
  FieldLift(const Mesh& mesh, const std::vector<double>& values, RecoveredDerivatives d);

  std::vector<double> xyz_;
  std::vector<Index> tri_;
  std::vector<double> f_, g_, h_;
  std::vector<double> shortest_edge_;
  TriangleLocator locator_;
};


}  // namespace aniso
