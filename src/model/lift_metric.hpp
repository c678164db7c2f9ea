#pragma once
/// The induced metric of a function lift, written once for the embedding model and the
/// lifted-area code of src/pipeline/hde.
///
/// The lift Φ(x) = (s_x x, s_f f(x), s_g ∇f(x)) ⊂ R^(2D+1) has first fundamental form
///   G = s_x² I + P,   P = s_f² ∇f ∇fᵀ + s_g² H²   (H the Hessian of f),
/// since dΦ = (s_x I, s_f ∇fᵀ, s_g H) dx.
#include "core/vec.hpp"

namespace aniso {

/// H² of a symmetric matrix.
template <int D>
inline Sym<D> sym_square(const Sym<D>& h) {
  Sym<D> r;
  for (int i = 0; i < D; ++i)
    for (int j = 0; j <= i; ++j) {
      double s = 0;
      for (int k = 0; k < D; ++k) s += h(i, k) * h(k, j);
      r(i, j) = s;
    }
  return r;
}

/// P = s_f² ∇f∇fᵀ + s_g² H², the lift's part of the induced metric (see above).
template <int D>
inline Sym<D> lift_metric_part(const Vec<D>& grad, const Sym<D>& hess, double s_f, double s_g) {
  const Sym<D> h2 = sym_square(hess);
  Sym<D> p;
  for (int i = 0; i < D; ++i)
    for (int j = 0; j <= i; ++j) p(i, j) = s_f * s_f * grad[i] * grad[j] + s_g * s_g * h2(i, j);
  return p;
}

}  // namespace aniso
