#include "adapt/adapt_parametric.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <vector>

#include "adapt/refine_deviation.hpp"
#include "adapt/run.hpp"
#include "core/error.hpp"
#include "expr/expr.hpp"
#include "mesh/generate.hpp"
#include "metric/curvature_metric.hpp"
#include "model/metric_field.hpp"
#include "model/metric_model.hpp"

namespace aniso {

namespace {

/// An expression of u and v, compiled as one of x and y (so that the compiler's exact
/// derivatives are those in u and v).
Expression parse_uv(const std::string& text, const char* which) {
  std::string out;
  for (size_t i = 0; i < text.size();) {
    if (std::isalpha(static_cast<unsigned char>(text[i])) || text[i] == '_') {
      size_t j = i;
      while (j < text.size() && (std::isalnum(static_cast<unsigned char>(text[j])) || text[j] == '_')) ++j;
      const std::string word = text.substr(i, j - i);
      if (word == "x" || word == "y" || word == "z")
        throw InputError("--parametric", 0, std::string(which) + " = '" + text + "' uses " + word + ": the parameters are u and v");
      out += word == "u" ? "x" : word == "v" ? "y" : word;
      i = j;
    } else {
      out += text[i++];
    }
  }
  try {
    return Expression::parse(out);
  } catch (const InputError& e) {
    throw InputError("--parametric", 0, std::string(which) + " = '" + text + "': " + e.what());
  }
}

struct Parametrisation {
  Expression c[3];
  /// X, X_u, X_v, X_uu, X_uv, X_vv at (u, v).
  void eval(double u, double v, Vec3* d) const {
    const double p[2] = {u, v};
    for (int k = 0; k < 3; ++k) {
      const Dual2 e = c[k].eval(p, 2);
      d[0][k] = e.value;
      d[1][k] = e.gradient[0];
      d[2][k] = e.gradient[1];
      d[3][k] = e.hessian[0];
      d[4][k] = e.hessian[1];
      d[5][k] = e.hessian[2];
    }
  }
  Vec3 point(double u, double v) const {
    const double p[2] = {u, v};
    return Vec3{{c[0].value(p, 2), c[1].value(p, 2), c[2].value(p, 2)}};
  }
};

Vec3 unit(const Vec3& v) {
  const double n = norm(v);
  return n > 0 ? (1.0 / n) * v : v;
}

/// The pulled-back metric at (u, v) (see the header).
Sym2 parameter_metric(const Parametrisation& x, double u, double v, const CurvatureMetricOptions& co) {
  Vec3 d[6];
  x.eval(u, v, d);
  const Vec3 n_raw = cross(d[1], d[2]);
  if (!(norm(n_raw) > 0))
    throw InputError("--parametric", 0, "the parametrisation is singular at (u, v) = (" + std::to_string(u) + ", " +
                                            std::to_string(v) + "): X_u x X_v = 0");
  SurfaceCurvature k;
  k.normal = unit(n_raw);
  const double E = dot(d[1], d[1]), F = dot(d[1], d[2]), G = dot(d[2], d[2]);
  const double L = dot(d[3], k.normal), M = dot(d[4], k.normal), N = dot(d[5], k.normal);
  // κ² (EG − F²) − κ (EN − 2FM + GL) + (LN − M²) = 0
  const double a = E * G - F * F, b = E * N - 2 * F * M + G * L, c = L * N - M * M;
  const double disc = std::sqrt(std::fmax(0.0, b * b - 4 * a * c));
  k.kappa[0] = (b + disc) / (2 * a);
  k.kappa[1] = (b - disc) / (2 * a);
  for (int i = 0; i < 2; ++i) {
    // (II − κ I) w = 0: a row's orthogonal, the larger of the two rows for stability
    const double r0a = L - k.kappa[i] * E, r0b = M - k.kappa[i] * F, r1a = M - k.kappa[i] * F, r1b = N - k.kappa[i] * G;
    double wu, wv;
    if (r0a * r0a + r0b * r0b >= r1a * r1a + r1b * r1b) wu = -r0b, wv = r0a;
    else wu = -r1b, wv = r1a;
    k.dir[i] = unit(wu * d[1] + wv * d[2]);
  }
  if (!(norm(k.dir[0]) > 0.5) || std::fabs(k.kappa[0] - k.kappa[1]) < 1e-12 * (1 + std::fabs(k.kappa[0]))) {
    k.dir[0] = unit(d[1]);  // umbilic (or flat): any orthonormal pair
    k.dir[1] = cross(k.normal, k.dir[0]);
  } else {
    k.dir[1] = unit(cross(k.normal, k.dir[0]));
  }
  const Sym3 m3 = curvature_metric(k, co);
  const Vec3 mu{{m3(0, 0) * d[1][0] + m3(0, 1) * d[1][1] + m3(0, 2) * d[1][2], m3(1, 0) * d[1][0] + m3(1, 1) * d[1][1] + m3(1, 2) * d[1][2],
                 m3(2, 0) * d[1][0] + m3(2, 1) * d[1][1] + m3(2, 2) * d[1][2]}};
  return Sym2{{dot(d[1], mu), bilinear(m3, d[1], d[2]), quad_form(m3, d[2])}};
}

/// The nearest point of the surface to p, by Gauss–Newton in (u, v) from `uv` (clamped to the
/// domain).
Vec3 nearest_on_surface(const Parametrisation& x, const ParametricOptions& o, double uv[2], const Vec3& p) {
  Vec3 d[6];
  for (int it = 0; it < 12; ++it) {
    x.eval(uv[0], uv[1], d);
    const Vec3 r = p - d[0];
    const double E = dot(d[1], d[1]), F = dot(d[1], d[2]), G = dot(d[2], d[2]);
    const double gu = dot(d[1], r), gv = dot(d[2], r), det = E * G - F * F;
    if (!(det > 0)) break;
    const double du = (G * gu - F * gv) / det, dv = (E * gv - F * gu) / det;
    uv[0] = std::clamp(uv[0] + du, o.u0, o.u1);
    uv[1] = std::clamp(uv[1] + dv, o.v0, o.v1);
    if (std::fabs(du) + std::fabs(dv) < 1e-15 * (1 + std::fabs(uv[0]) + std::fabs(uv[1]))) break;
  }
  return x.point(uv[0], uv[1]);
}

}  // namespace

void split_parametric(const std::string& text, ParametricOptions& o) {
  std::string part[3];
  int n = 0;
  for (char ch : text) {
    if (ch == ';') {
      if (++n > 2) throw InputError("--parametric", 0, "give three components \"X; Y; Z\" (found more)");
      continue;
    }
    part[n] += ch;
  }
  if (n != 2) throw InputError("--parametric", 0, "give three components \"X; Y; Z\", separated by ';'");
  o.x = part[0];
  o.y = part[1];
  o.z = part[2];
}

ParametricResult adapt_parametric(const ParametricOptions& o) {
  if (!(o.u1 > o.u0) || !(o.v1 > o.v0) || !std::isfinite(o.u0 + o.u1 + o.v0 + o.v1))
    throw InputError("--domain", 0, "give u0 < u1 and v0 < v1, finite");
  const Parametrisation x{{parse_uv(o.x, "X"), parse_uv(o.y, "Y"), parse_uv(o.z, "Z")}};
  ParametricResult res;
  const int n = std::max(2, o.start_cells);
  Mesh plane = square_grid(n, n, o.u0, o.v0, o.u1, o.v1);
  // the image's bounding box for the relative bound and hmax
  Vec3 lo{{1e300, 1e300, 1e300}}, hi{{-1e300, -1e300, -1e300}};
  for (Index v = 0; v < plane.n_vertices(); ++v) {
    const Vec3 p = x.point(plane.point(v)[0], plane.point(v)[1]);
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
  }
  const double diagonal = norm(hi - lo);
  res.hausd = o.hausd > 0 ? o.hausd : o.hausd_rel * diagonal;
  const CurvatureMetricOptions co = curvature_options(res.hausd, o.hmin, o.hmax, o.iso, diagonal);
  AnalyticMetric<2> field([&](const Vec2& p) { return parameter_metric(x, p[0], p[1], co); });
  PlanarMesh work = PlanarMesh::from_mesh(plane);
  MetricModel<2> model(field);
  BoundaryOptions bo;
  bo.detect_angles = false;  // the rectangle's corners are its corners; its sides are straight
  AdaptOptions<2> ao = driver_options<2>(bo, o.log, o.check_each_phase);
  ao.engine.split_length = o.split_length;
  ao.engine.collapse_length = 1.0 / o.split_length;
  ao.engine.collapse_max_new_length = std::min(ao.engine.collapse_max_new_length, o.split_length);
  EngineRun run = run_engine(
      work, model, [&](Index, const Vec2& p) { return model.make(p, MetricPoint<2>{}); }, ao, false);
  // how far the image of a parameter triangle strays: its points to their nearest points of the
  // surface, found from their parameter points (the distance to the image of the parameter point
  // itself counts the parametrisation's tangential stretching too, and split three times more)
  auto deviation = [&](Index c) {
    Vec2 uv[3];
    Vec3 p[3];
    for (int i = 0; i < 3; ++i) uv[i] = work.point(work.cell(c)[i]), p[i] = x.point(uv[i][0], uv[i][1]);
    return triangle_max([&](double l1, double l2) {
      const double l0 = 1.0 - l1 - l2;
      const Vec2 q = l0 * uv[0] + l1 * uv[1] + l2 * uv[2];
      const Vec3 y = l0 * p[0] + l1 * p[1] + l2 * p[2];
      double w[2] = {q[0], q[1]};
      return norm(y - nearest_on_surface(x, o, w, y));
    });
  };
  {
    Engine<2, MetricModel<2>> eng(work, model, ao.engine);
    auto edge_deviation = [&](Index a, Index b) {
      const Vec2 q = 0.5 * (work.point(a) + work.point(b));
      const Vec3 y = 0.5 * (x.point(work.point(a)[0], work.point(a)[1]) + x.point(work.point(b)[0], work.point(b)[1]));
      double w[2] = {q[0], q[1]};
      return norm(y - nearest_on_surface(x, o, w, y));
    };
    if (refine_to_deviation(eng, deviation, edge_deviation, res.hausd) > 0) run.mesh = work.to_mesh(&run.old_to_new);
  }
  res.after = summarize(work, model);
  res.engine = run.engine;
  res.plane = std::move(run.mesh);
  // the image in R³
  Mesh& m = res.mesh;
  m = res.plane;
  m.dim = 3;
  m.xyz.assign(3 * static_cast<size_t>(res.plane.n_vertices()), 0.0);
  for (Index v = 0; v < m.n_vertices(); ++v) x.point(res.plane.point(v)[0], res.plane.point(v)[1]).store(&m.xyz[3 * static_cast<size_t>(v)]);
  // its distance to the surface: samples of each image triangle to their nearest surface
  // points (Gauss–Newton from their parameter point), and the surface's points at the same
  // parameters back to the nearest of that triangle and its neighbours
  double sum = 0;
  long count = 0;
  std::vector<std::vector<Index>> around(m.n_vertices());
  for (Index t = 0; t < m.n_triangles(); ++t)
    for (int k = 0; k < 3; ++k) around[m.triangles[3 * t + k]].push_back(t);
  auto corner = [&](Index t, int k) { return Vec3::load(m.point(m.triangles[3 * t + k])); };
  for (Index t = 0; t < m.n_triangles(); ++t) {
    Vec2 uv[3];
    Vec3 p[3];
    for (int i = 0; i < 3; ++i) {
      const Index v = m.triangles[3 * t + i];
      uv[i] = Vec2::load(res.plane.point(v));
      p[i] = Vec3::load(m.point(v));
    }
    for (int i = 0; i <= 4; ++i)
      for (int j = 0; i + j <= 4; ++j) {
        const double l1 = i / 4.0, l2 = j / 4.0, l0 = 1 - l1 - l2;
        const Vec3 y = l0 * p[0] + l1 * p[1] + l2 * p[2];
        const Vec2 q = l0 * uv[0] + l1 * uv[1] + l2 * uv[2];
        double w[2] = {q[0], q[1]};
        const double dist = norm(y - nearest_on_surface(x, o, w, y));
        res.distance.to_surface_max = std::max(res.distance.to_surface_max, dist);
        sum += dist;
        ++count;
        const Vec3 sq = x.point(q[0], q[1]);
        double back = 1e300;
        for (int k = 0; k < 3; ++k)
          for (Index u : around[m.triangles[3 * t + k]]) back = std::min(back, point_triangle_distance(sq, corner(u, 0), corner(u, 1), corner(u, 2)));
        res.distance.to_mesh_max = std::max(res.distance.to_mesh_max, back);
      }
    Vec3 d[6];
    const Vec2 c = (1.0 / 3.0) * (uv[0] + uv[1] + uv[2]);
    x.eval(c[0], c[1], d);
    const Vec3 nt = cross(p[1] - p[0], p[2] - p[0]), ns = cross(d[1], d[2]);
    const double cosine = std::clamp(dot(nt, ns) / (norm(nt) * norm(ns)), -1.0, 1.0);
    res.distance.normal_angle_max_deg = std::max(res.distance.normal_angle_max_deg, std::acos(cosine) * 180.0 / 3.14159265358979323846);
  }
  res.distance.to_surface_mean = count ? sum / count : 0;
  if (!res.engine.converged) res.unmet = "the adaptation did not settle in " + std::to_string(res.engine.passes) + " passes";
  if (res.distance.hausdorff() > res.hausd) {
    if (!res.unmet.empty()) res.unmet += "; ";
    res.unmet += "measured distance " + std::to_string(res.distance.hausdorff()) + " above the bound " + std::to_string(res.hausd);
  }
  return res;
}

}  // namespace aniso
