#pragma once
/// The length-model interface: everything the engine asks of "what a good mesh is".
///
/// The engine (src/adapt) never knows whether it meshes to a metric field (MetricModel) or to a
/// higher-dimensional embedding (EmbeddingModel); it asks its model, through this interface, for:
///
///   kDim, kAmbient               the simplex dimension D and the dimension A of the positions
///   using Point                  the per-vertex data: `x` (a Vec<A>, the position in the
///                                mesh's ambient space) plus the model's own (a metric and its
///                                logarithm, or the lifted values), and a `hint` for the next
///                                field query near it
///   point(v, x)                  the stored data of vertex v at position x
///   make(x, near)                a new point at x (sampled from the model's field, starting the
///                                search from `near`'s hint)
///   store(v, p)                  keeps p as vertex v's data
///   length(a, b)                 the length of edge ab in the model's unit (1 = the ideal edge)
///   local_length(p, d)           the length of a small displacement d at p
///   local_metric(p)              the metric of the model at p (a Sym<A>): principal directions
///                                for the compass search, the metric of the Delaunay swap test
///   split_parameter(a, b, f)     the parameter t ∈ (0, 1) along a → b where the length from a
///                                is the fraction f of the edge's (f = ½: the model's midpoint)
///   quality(p)                   the signed mean-ratio quality of the simplex of the D + 1
///                                points p[0..D] (an array of pointers): 1 for the regular unit
///                                simplex, ≤ 0 when inverted
///   ideal_apex(facet, v)         the position making (facet[0..D−1], apex) the regular unit
///                                simplex of the model, positively oriented; v is the vertex it
///                                would replace (its data enter the mean metric)
///
/// Models are checked against this list at compile time (is_length_model) where the engine is
/// instantiated, so a model that misses a piece fails to compile with the piece named.
#include <type_traits>
#include <utility>

#include "core/types.hpp"
#include "core/vec.hpp"

namespace aniso {

namespace detail {
template <class, template <class...> class Op, class... Args>
struct detect : std::false_type {};
template <template <class...> class Op, class... Args>
struct detect<std::void_t<Op<Args...>>, Op, Args...> : std::true_type {};
template <template <class...> class Op, class... Args>
inline constexpr bool detected = detect<void, Op, Args...>::value;

template <class M>
using point_x_t = decltype(std::declval<typename M::Point&>().x);
template <class M>
using point_t = decltype(std::declval<const M&>().point(Index{}, std::declval<point_x_t<M>>()));
template <class M>
using make_t = decltype(std::declval<const M&>().make(std::declval<point_x_t<M>>(), std::declval<const typename M::Point&>()));
template <class M>
using store_t = decltype(std::declval<M&>().store(Index{}, std::declval<const typename M::Point&>()));
template <class M>
using length_t = decltype(std::declval<const M&>().length(std::declval<const typename M::Point&>(),
                                                          std::declval<const typename M::Point&>()));
template <class M>
using local_length_t = decltype(std::declval<const M&>().local_length(std::declval<const typename M::Point&>(),
                                                                      std::declval<point_x_t<M>>()));
template <class M>
using local_metric_t = decltype(std::declval<const M&>().local_metric(std::declval<const typename M::Point&>()));
template <class M>
using split_parameter_t = decltype(std::declval<const M&>().split_parameter(
    std::declval<const typename M::Point&>(), std::declval<const typename M::Point&>(), 0.5));
template <class M>
using quality_t = decltype(std::declval<const M&>().quality(std::declval<const typename M::Point* const*>()));
template <class M>
using ideal_apex_t = decltype(std::declval<const M&>().ideal_apex(std::declval<const typename M::Point* const*>(),
                                                                  std::declval<const typename M::Point&>()));
}  // namespace detail

/// Compile-time check of the interface above for a model of simplices of dimension D; each
/// missing piece is named by its own static_assert.
template <class M, int D>
constexpr bool is_length_model() {
  static_assert(detail::detected<detail::point_x_t, M>, "length model: Point has no position x");
  static_assert(detail::detected<detail::point_t, M>, "length model: point(v, x) missing");
  static_assert(detail::detected<detail::make_t, M>, "length model: make(x, near) missing");
  static_assert(detail::detected<detail::store_t, M>, "length model: store(v, p) missing");
  static_assert(std::is_convertible_v<detail::length_t<M>, double>, "length model: length(a, b) -> double");
  static_assert(std::is_convertible_v<detail::local_length_t<M>, double>, "length model: local_length(p, d)");
  static_assert(detail::detected<detail::local_metric_t, M>, "length model: local_metric(p) missing");
  static_assert(std::is_convertible_v<detail::split_parameter_t<M>, double>, "length model: split_parameter(a, b, f)");
  static_assert(std::is_convertible_v<detail::quality_t<M>, double>, "length model: quality(p[D + 1])");
  static_assert(std::is_same_v<std::decay_t<detail::ideal_apex_t<M>>, std::decay_t<detail::point_x_t<M>>>,
                "length model: ideal_apex(facet, v) -> a position");
  static_assert(M::kDim == D, "length model: made for another simplex dimension");
  return true;
}

}  // namespace aniso
