#include "pipeline/transport_loop.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <type_traits>

#include "adapt/adapt_to_metric.hpp"
#include "core/error.hpp"
#include "core/predicates.hpp"
#include "core/timer.hpp"
#include "expr/expr.hpp"
#include "fem/characteristics.hpp"
#include "fem/level_set.hpp"
#include "fem/transfer.hpp"
#include "metric/eigen.hpp"
#include "metric/interface_metric.hpp"
#include "metric/intersect.hpp"
#include "metric/recovery.hpp"

namespace aniso {

namespace {

/// The planar or the tetrahedral point interpolator.
template <int D>
using PointInterpolator = std::conditional_t<D == 2, P1Interpolator, TetInterpolator>;

/// The largest side of the mesh's bounding box.
double box_extent(const Mesh& mesh) {
  double extent = 0;
  for (int k = 0; k < mesh.dim; ++k) {
    double lo = mesh.xyz[k], hi = lo;
    for (Index i = 0; i < mesh.n_vertices(); ++i) {
      lo = std::min(lo, mesh.point(i)[k]);
      hi = std::max(hi, mesh.point(i)[k]);
    }
    extent = std::max(extent, hi - lo);
  }
  return extent;
}

/// The largest speed at the vertices at time t.
double largest_speed(const Mesh& mesh, const TransportSpec& transport, double t) {
  const VelocityField v(transport.velocity);
  double speed = 0;
  for (Index i = 0; i < mesh.n_vertices(); ++i) {
    const auto w = v.at(mesh.point(i), t);
    speed = std::max(speed, std::hypot(w[0], w[1], w[2]));
  }
  return speed;
}

/// The interface spec with its defaults resolved for this domain and motion.
InterfaceSpec resolved(const InterfaceSpec& in, const Mesh& mesh, const TransportSpec& transport) {
  InterfaceSpec s = in;
  if (!(s.hmax > 0)) s.hmax = box_extent(mesh) / 10;
  if (!(s.band > 0)) {
    // the band must hold the distance the interface moves before the next re-initialisation or
    // remeshing (at the largest speed at the start)
    const double speed = largest_speed(mesh, transport, 0.0);
    const int steps = std::max({1, s.every, transport.reinit_every});
    s.band = std::max(12 * s.width, 6 * s.width + 2 * speed * steps * transport.dt);
  }
  return s;
}

/// The interface metric of the distance φ with its curvature term, at every vertex.
template <int D>
std::vector<double> level_set_metric(const Mesh& mesh, const std::vector<double>& phi, const InterfaceSpec& spec) {
  constexpr int stride = D * (D + 1) / 2;
  const RecoveredDerivatives d = recover_derivatives(mesh, phi);
  const Sym<D> m0 = Sym<D>::identity(1 / (spec.hmax * spec.hmax));
  const double largest = spec.hmin > 0 ? 1 / (spec.hmin * spec.hmin) : 1e300;
  InterfaceMetricOptions io;
  io.width = spec.width;
  io.layers = spec.layers;
  std::vector<double> metric(stride * static_cast<size_t>(mesh.n_vertices()));
  for (Index i = 0; i < mesh.n_vertices(); ++i) {
    Vec<D> g;
    for (int k = 0; k < D; ++k) g[k] = d.gradient[D * static_cast<size_t>(i) + k];
    Sym<D> m = interface_metric_at<D>(m0, phi[i], g, io);
    // The curvature term only near the interface: farther out φ has the kinks of a distance (the
    // medial axis, the cap at the band), whose Hessian says nothing about the interface.
    if (spec.curvature_error > 0 && std::fabs(phi[i]) < 4 * spec.width) {
      const Sym<D> h = Sym<D>::load(&d.hessian[stride * static_cast<size_t>(i)]);
      const Sym<D> c = sym_apply(h, [&](double l) {
        return std::clamp(std::fabs(l) / (8 * spec.curvature_error), m0(0, 0), largest);
      });
      m = intersect_metrics(m, c);
    }
    m = sym_apply(m, [&](double l) { return std::min(l, largest); });
    m.store(&metric[stride * static_cast<size_t>(i)]);
  }
  return metric;
}

template <int D>
Mesh adapt_to(const Mesh& mesh, std::vector<double> metric, const InterfaceSpec& spec) {
  AdaptToMetricOptions ao;
  ao.hmax = spec.hmax;
  ao.hmin = spec.hmin;
  ao.log.verbosity = 0;
  return std::move(adapt_to_metric<D>(mesh, std::move(metric), "level-set interface metric", ao).mesh);
}

std::vector<double> phi0_at_vertices(const Mesh& mesh, const Expression& phi0, double band) {
  std::vector<double> phi(mesh.n_vertices());
  for (Index i = 0; i < mesh.n_vertices(); ++i) phi[i] = phi0.value(mesh.point(i), mesh.dim);
  redistance(mesh, phi, band);
  return phi;
}

/// The moving-node step: vertices follow the flow from t to t + dt and keep their values (φ is
/// constant along trajectories: no interpolation); vertices on boundary edges stay and read φ by
/// characteristics. First every other vertex moves; when that would invert a triangle (a flow
/// that slides along a wall shears the first row of triangles there), the move is faded: whole
/// within `full` of the interface, fading linearly to nothing over `fade` beyond it and within
/// `fade` of the walls, so that the elements of the fade take up the shear; a vertex that moved
/// part of the way reads φ by characteristics from the mesh as it was. False (nothing changed)
/// when that inverts a triangle too, or when the fade would reach a vertex within `full` of the
/// interface (an interface near a wall).
template <int D>
bool move_with_flow(Mesh& mesh, std::vector<std::vector<double>>& phis, const VelocityField& velocity, double t,
                    double dt, int substeps, double full, double fade) {
  // the distance to the nearest interface, as far as the level sets know it
  std::vector<double> nearest(mesh.n_vertices(), 1e300);
  for (const std::vector<double>& phi : phis)
    for (Index i = 0; i < mesh.n_vertices(); ++i) nearest[i] = std::min(nearest[i], std::fabs(phi[i]));
  // the walls: the boundary edges in the plane, the boundary triangles in space
  const std::vector<Index>& wall_cells = D == 2 ? mesh.edges : mesh.triangles;
  std::vector<double> walls;
  for (Index v : wall_cells) walls.insert(walls.end(), mesh.point(v), mesh.point(v) + D);
  std::vector<double> moved_to(mesh.xyz.size());
  for (Index i = 0; i < mesh.n_vertices(); ++i) {
    const auto x = velocity.foot(mesh.point(i), t, -dt, substeps);  // forward: a negative step back
    for (int k = 0; k < D; ++k) moved_to[D * i + k] = x[k];
  }
  std::vector<char> on_wall(mesh.n_vertices(), 0);
  for (Index v : wall_cells) on_wall[v] = 1;
  const std::vector<Index>& cells = D == 2 ? mesh.triangles : mesh.tetrahedra;
  auto orientation = [&](const std::vector<double>& xyz, const Index* v) {
    return D == 2 ? orient2d(&xyz[2 * v[0]], &xyz[2 * v[1]], &xyz[2 * v[2]])
                  : orient3d(&xyz[3 * v[0]], &xyz[3 * v[1]], &xyz[3 * v[2]], &xyz[3 * v[3]]);
  };
  for (bool faded : {false, true}) {
    const std::vector<double> wall_distance = !faded  ? std::vector<double>()
                                              : D == 2 ? distances_to_segments(mesh, walls, fade)
                                                       : distances_to_triangles(mesh, walls, fade);
    std::vector<double> xyz = mesh.xyz, read_points;
    std::vector<Index> read_vertices;
    for (Index i = 0; i < mesh.n_vertices(); ++i) {
      double weight = on_wall[i] ? 0.0 : 1.0;
      if (faded)
        weight = std::min({weight, std::max(0.0, 1 - (nearest[i] - full) / fade), wall_distance[i] / fade});
      // the interface's own zone moves whole or not at all: a band that lags behind the interface
      // loses it (a rotation faded so, with the fade wider than the domain, had 30x the L1 error)
      if (faded && weight < 1 && nearest[i] <= full) {
        read_vertices.clear();
        xyz.clear();
        break;
      }
      for (int k = 0; k < D; ++k) xyz[D * i + k] += weight * (moved_to[D * i + k] - xyz[D * i + k]);
      if (weight < 1) {
        read_vertices.push_back(i);
        read_points.insert(read_points.end(), &xyz[D * i], &xyz[D * i] + D);
      }
    }
    // valid: every cell keeps its orientation (a mesh read from a file may have either)
    bool valid = !xyz.empty();
    for (size_t c = 0; c < cells.size() && valid; c += D + 1) {
      const double before = orientation(mesh.xyz, &cells[c]), after = orientation(xyz, &cells[c]);
      valid = before != 0 && (before > 0) == (after > 0) && after != 0;
    }
    if (!valid) continue;
    const PointInterpolator<D> old_mesh(mesh);
    for (std::vector<double>& phi : phis) {
      const std::vector<double> read = characteristics_step(old_mesh, phi, read_points, velocity, t, dt, substeps);
      for (size_t k = 0; k < read_vertices.size(); ++k) phi[read_vertices[k]] = read[k];
    }
    mesh.xyz = std::move(xyz);
    return true;
  }
  return false;
}

void check_specs(const Mesh& mesh, const TransportSpec& t, const InterfaceSpec& s) {
  const bool planar = mesh.dim == 2 && mesh.n_triangles() > 0 && mesh.n_tetrahedra() == 0;
  const bool volume = mesh.dim == 3 && mesh.n_tetrahedra() > 0;
  if (!planar && !volume) throw InputError("transport: works on planar triangle meshes and tetrahedral meshes");
  if (static_cast<int>(t.velocity.size()) != mesh.dim)
    throw InputError("transport.velocity: " + std::to_string(mesh.dim) + " components on this mesh, got " +
                     std::to_string(t.velocity.size()));
  if (t.phi.empty()) throw InputError("transport.phi: no level set");
  if (!t.exact.empty() && t.exact.size() != t.phi.size())
    throw InputError("transport.exact: one per level set (" + std::to_string(t.phi.size()) + "), or none");
  if (!(t.dt > 0) || !std::isfinite(t.dt)) throw InputError("transport.dt: must be a positive time step");
  if (!(t.t_end > 0) || !std::isfinite(t.t_end)) throw InputError("transport.t_end: must be a positive time");
  if (t.t_end / t.dt > 1e6) throw InputError("transport.dt: more than a million steps to t_end");
  if (t.substeps < 1 || t.substeps > 1000) throw InputError("transport.substeps: expected 1 to 1000");
  if (t.reinit_every < 0) throw InputError("transport.reinit_every: must be 0 (never) or a number of steps");
  if (s.every < 0) throw InputError("interface.every: must be 0 (fixed mesh) or a number of steps");
  if (!(s.width > 0)) throw InputError("interface.width: must be a positive length");
  if (!(s.layers > 0)) throw InputError("interface.layers: must be positive");
  if (s.hmax < 0 || s.hmin < 0 || s.curvature_error < 0 || s.band < 0)
    throw InputError("interface: hmax, hmin, curvature_error and band must not be negative");
  if (s.hmax > 0 && s.hmin >= s.hmax) throw InputError("interface.hmin: must be below hmax");
  if (s.initial_cycles < 0 || s.initial_cycles > 50) throw InputError("interface.initial_cycles: expected 0 to 50");
}

}  // namespace

namespace {
/// The window metric on the mesh of `here` (located once for the prediction and, in the loop,
/// for the step that follows), `spec` resolved.
template <int D>
std::vector<double> window_metric(const PointInterpolator<D>& here, const std::vector<std::vector<double>>& phis, double t,
                                  double dt, const TransportSpec& transport, const InterfaceSpec& spec,
                                  const VelocityField& v) {
  const Mesh& mesh = here.mesh();
  std::vector<double> window;
  // with moving nodes the refined band travels with the interface: one step ahead is enough
  const int ahead = spec.moving_nodes ? 1 : std::max(1, spec.every);
  for (const std::vector<double>& phi : phis)
    for (int j = 1; j <= ahead; ++j) {
      const std::vector<double> predicted =
          characteristics_step(here, phi, mesh.xyz, v, t, j * dt, transport.substeps * j);
      std::vector<double> m = level_set_metric<D>(mesh, predicted, spec);
      window = window.empty() ? std::move(m) : intersect_metric_fields(D, window, m);
    }
  return window;
}
}  // namespace

std::vector<double> transport_window_metric(const Mesh& mesh, const std::vector<std::vector<double>>& phis, double t, double dt,
                                            const TransportSpec& transport, const InterfaceSpec& interface) {
  check_specs(mesh, transport, interface);
  const VelocityField v(transport.velocity);
  const InterfaceSpec spec = resolved(interface, mesh, transport);
  if (mesh.dim == 3) return window_metric<3>(TetInterpolator(mesh), phis, t, dt, transport, spec, v);
  return window_metric<2>(P1Interpolator(mesh), phis, t, dt, transport, spec, v);
}

namespace {

template <int D>
TransportResult transport_in(const Mesh& start, const TransportSpec& transport, const InterfaceSpec& interface,
                             const TransportCallbacks& callbacks) {
  Stopwatch clock;
  TransportResult res;
  const int n_steps = std::max(1, static_cast<int>(std::ceil(transport.t_end / transport.dt - 1e-9)));
  TransportSpec tr = transport;
  tr.dt = transport.t_end / n_steps;
  res.dt = tr.dt;
  const InterfaceSpec spec = resolved(interface, start, tr);
  std::vector<Expression> phi0;
  for (const std::string& text : tr.phi) phi0.push_back(Expression::parse(text));
  const VelocityField velocity(tr.velocity);
  auto sample_all = [&](const Mesh& m) {
    std::vector<std::vector<double>> v;
    for (const Expression& e : phi0) v.push_back(phi0_at_vertices(m, e, spec.band));
    return v;
  };
  const size_t n_sets = phi0.size();

  Mesh mesh = start;
  if (spec.every > 0)
    for (int c = 0; c < spec.initial_cycles; ++c) {
      const std::vector<std::vector<double>> now = sample_all(mesh);
      std::vector<double> metric;
      for (const std::vector<double>& phi : now) {
        std::vector<double> m = level_set_metric<D>(mesh, phi, spec);
        metric = metric.empty() ? std::move(m) : intersect_metric_fields(D, metric, m);
      }
      mesh = adapt_to<D>(mesh, std::move(metric), spec);
    }
  std::vector<std::vector<double>> phi = sample_all(mesh);
  for (const std::vector<double>& f : phi) res.areas_start.push_back(enclosed_measure(mesh, f));

  auto record = [&](int step, double t, bool remeshed, bool moved, double shift) {
    TransportStep s;
    s.step = step;
    s.t = t;
    s.vertices = mesh.n_vertices();
    s.elements = mesh.n_cells();
    for (const std::vector<double>& f : phi) {
      s.areas.push_back(enclosed_measure(mesh, f));
      s.area += s.areas.back();
    }
    s.shift = shift;
    s.remeshed = remeshed;
    s.moved = moved;
    s.seconds = clock.seconds();
    res.history.push_back(s);
    if (callbacks.on_step) callbacks.on_step(s);
    if (callbacks.on_state) callbacks.on_state(s, mesh, phi);
  };
  record(0, 0.0, false, false, 0.0);

  // moving nodes, faded: over twice the distance moved in a window, at the start's largest speed
  const double fade = std::max(8 * spec.width, 2 * largest_speed(mesh, tr, 0.0) * std::max(1, spec.every) * tr.dt);
  double vertex_sum = 0;
  for (int n = 0; n < n_steps; ++n) {
    const double t = n * tr.dt;
    bool remesh = spec.every > 0 && n % spec.every == 0;
    bool moved = false;
    if (!remesh && spec.moving_nodes) {
      moved = move_with_flow<D>(mesh, phi, velocity, t, tr.dt, tr.substeps, 8 * spec.width, fade);
      res.moves += moved;
      if (!moved) {
        ++res.fallbacks;
        remesh = true;
      }
    }
    if (remesh) {
      const PointInterpolator<D> old_mesh(mesh);
      Mesh next = adapt_to<D>(mesh, window_metric<D>(old_mesh, phi, t, tr.dt, tr, spec, velocity), spec);
      for (std::vector<double>& f : phi) f = characteristics_step(old_mesh, f, next.xyz, velocity, t, tr.dt, tr.substeps);
      mesh = std::move(next);  // old_mesh refers to the old storage until here only
      ++res.remeshes;
    } else if (!moved) {
      const PointInterpolator<D> here(mesh);
      for (std::vector<double>& f : phi) f = characteristics_step(here, f, mesh.xyz, velocity, t, tr.dt, tr.substeps);
    }
    double shift = 0;
    for (size_t k = 0; k < n_sets; ++k) {
      if (tr.reinit_every > 0 && (n + 1) % tr.reinit_every == 0) redistance(mesh, phi[k], spec.band);
      if (tr.mass_correction) {
        const double c = shift_to_area(mesh, phi[k], res.areas_start[k], spec.band);
        if (std::fabs(c) > std::fabs(shift)) shift = c;
      }
    }
    record(n + 1, (n + 1) * tr.dt, remesh, moved, shift);
    vertex_sum += mesh.n_vertices();
    res.vertices_max = std::max(res.vertices_max, mesh.n_vertices());
  }
  res.steps = n_steps;
  res.vertices_mean = vertex_sum / n_steps;
  res.areas_end = res.history.back().areas;
  for (size_t k = 0; k < n_sets; ++k) {
    res.area_start += res.areas_start[k];
    res.area_end += res.areas_end[k];
    res.area_rel_error = std::max(res.area_rel_error, std::fabs(res.areas_end[k] - res.areas_start[k]) /
                                                          std::max(res.areas_start[k], 1e-300));
    const bool has_exact = k < tr.exact.size() && !tr.exact[k].empty();
    res.shape_errors.push_back(has_exact ? shape_error_l1(mesh, phi[k], Expression::parse(tr.exact[k])) : -1.0);
    if (has_exact) res.shape_error_l1 = std::max(res.shape_error_l1, 0.0) + res.shape_errors.back();
  }
  res.mesh = std::move(mesh);
  res.phi = std::move(phi);
  res.seconds = clock.seconds();
  return res;
}

}  // namespace

TransportResult run_transport(const Mesh& start, const TransportSpec& transport, const InterfaceSpec& interface,
                              const TransportCallbacks& callbacks) {
  check_specs(start, transport, interface);
  return start.dim == 3 ? transport_in<3>(start, transport, interface, callbacks)
                        : transport_in<2>(start, transport, interface, callbacks);
}

std::string transport_step_line(const TransportStep& s, double area_start) {
  char buf[200];
  std::snprintf(buf, sizeof buf, "step %5d  t %-9.4g %7lld vertices %7lld elements  area %.6g (%+.2e)%s  %.1fs", s.step,
                s.t, static_cast<long long>(s.vertices), static_cast<long long>(s.elements), s.area, area_start > 0 ? s.area / area_start - 1 : 0.0,
                s.remeshed ? "  remeshed" : s.moved ? "  moved" : "", s.seconds);
  return buf;
}

}  // namespace aniso
