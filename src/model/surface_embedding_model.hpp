#pragma once
/// SurfaceEmbeddingModel: the higher-dimensional embedding of a surface Γ ⊂ R³ (HDE in R⁶, the
/// surface case of Dassi, Si, Perotto and Streckenbach): Γ lifted to (x, y, z, w n) with n the
/// unit normal and w = s·h_Γ (h_Γ the mean side of the bounding box, s the user's scale), and
/// the mesh made uniform and isotropic there. Edge lengths are distances in R⁶ over the target
/// length L; nothing else is asked of the user. Where the normal turns fast (curvature) lifted
/// edges are long, so the mesh is fine across the high curvature and stretched along the low:
/// anisotropy without a metric.
///
/// The induced metric of the lift, G = (I + w² S²) / L² with S the shape operator (dn = S dx),
/// is used only where the engine needs a metric: small displacements, the ideal apex, and the
/// second half of the quality (both the lifted triangle and the triangle in G must be good, as
/// in the planar embedding model).
#include <cmath>
#include <vector>

#include "adapt/boundary.hpp"
#include "core/types.hpp"
#include "core/vec.hpp"
#include "metric/quality.hpp"

namespace aniso {

struct SurfacePoint {
  Vec3 x;
  Vec3 n;   ///< unit normal of the geometry at x
  Sym3 s;   ///< shape operator at x (tangential)
  Index hint = kNone;
};

class SurfaceEmbeddingModel {
 public:
  using Point = SurfacePoint;
  static constexpr int kDim = 2;
  static constexpr int kAmbient = 3;
  static constexpr const char* kName = "surface embedding";

  /// `weight` = s·h_Γ, `length` = L.
  SurfaceEmbeddingModel(const SurfaceGeometry& geometry, double weight, double length)
      : geometry_(geometry), w_(weight), inv_l_(1.0 / length) {}

  Point point(Index v, const Vec3& x) const {
    const double* d = &data_[kStride * static_cast<size_t>(v)];
    return {x, Vec3::load(d), Sym3::load(d + 3), kNone};
  }
  Point make(const Vec3& x, const Point&) const {
    const SurfaceCurvature k = geometry_.curvature(x);
    Point p{x, k.normal, {}, kNone};
    for (int c = 0; c < 2; ++c)
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j <= i; ++j) p.s(i, j) += k.kappa[c] * k.dir[c][i] * k.dir[c][j];
    return p;
  }
  void store(Index v, const Point& p) {
    if (kStride * (static_cast<size_t>(v) + 1) > data_.size()) data_.resize(kStride * (static_cast<size_t>(v) + 1));
    p.n.store(&data_[kStride * static_cast<size_t>(v)]);
    p.s.store(&data_[kStride * static_cast<size_t>(v) + 3]);
  }

  /// |Φ(b) − Φ(a)|² / L².
  double chord2(const Point& a, const Point& b) const {
    const Vec3 dx = b.x - a.x, dn = b.n - a.n;
    return (dot(dx, dx) + w_ * w_ * dot(dn, dn)) * inv_l_ * inv_l_;
  }
  double length(const Point& a, const Point& b) const { return std::sqrt(chord2(a, b)); }
  double split_parameter(const Point&, const Point&, double fraction = 0.5) const { return fraction; }
  /// G = (I + w² S²) / L².
  Sym3 local_metric(const Point& p) const {
    Sym3 g;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j <= i; ++j) {
        double s2 = 0;
        for (int k = 0; k < 3; ++k) s2 += p.s(i, k) * p.s(k, j);
        g(i, j) = ((i == j ? 1.0 : 0.0) + w_ * w_ * s2) * inv_l_ * inv_l_;
      }
    return g;
  }
  double local_length(const Point& p, const Vec3& d) const { return std::sqrt(quad_form(local_metric(p), d)); }

  /// The Gram matrix (g00, g11, g01) of the lifted triangle's edges from p[0], in R⁶ (not over L).
  void lifted_gram(const Point* const* p, double& g00, double& g11, double& g01) const {
    double u[2][6];
    for (int k = 0; k < 2; ++k) {
      const Vec3 dx = p[k + 1]->x - p[0]->x, dn = p[k + 1]->n - p[0]->n;
      for (int c = 0; c < 3; ++c) u[k][c] = dx[c], u[k][3 + c] = w_ * dn[c];
    }
    g00 = g11 = g01 = 0;
    for (int c = 0; c < 6; ++c) g00 += u[0][c] * u[0][c], g11 += u[1][c] * u[1][c], g01 += u[0][c] * u[1][c];
  }
  /// The area of the lifted triangle in R⁶ (what the target length is made from).
  double lifted_area(const Point* const* p) const {
    double g00, g11, g01;
    lifted_gram(p, g00, g11, g01);
    return 0.5 * std::sqrt(std::fmax(0.0, g00 * g11 - g01 * g01));
  }
  /// The smaller of the mean ratio of the lifted triangle in R⁶ and of the triangle in the mean
  /// induced metric (unsigned: the surface's validity policy tells a fold).
  double quality(const Point* const* p) const {
    double g00, g11, g01;
    lifted_gram(p, g00, g11, g01);
    const double sum = g00 + g11 + (g00 + g11 - 2 * g01);
    const double q_lift = mean_ratio<2>(0.5 * std::sqrt(std::fmax(0.0, g00 * g11 - g01 * g01)), sum);
    const Sym3 g = (1.0 / 3.0) * (local_metric(*p[0]) + local_metric(*p[1]) + local_metric(*p[2]));
    const double q_g = metric_quality_surface_triangle(p[0]->x.v.data(), p[1]->x.v.data(), p[2]->x.v.data(), g);
    return std::fmin(q_lift, q_g);
  }
  Vec3 ideal_apex(const Point* const* facet, const Point& v) const {
    const Sym3 g = (1.0 / 3.0) * (local_metric(*facet[0]) + local_metric(*facet[1]) + local_metric(v));
    return regular_apex_in_plane(g, facet[0]->x, facet[1]->x, v.x);
  }
  void reserve(Index n) { data_.reserve(kStride * static_cast<size_t>(n)); }

 private:
  static constexpr size_t kStride = 9;  // n (3), S (6)
  const SurfaceGeometry& geometry_;
  double w_, inv_l_;
  std::vector<double> data_;
};

}  // namespace aniso
