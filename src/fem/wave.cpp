#include "fem/wave.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include "core/error.hpp"
#include "fem/quadrature.hpp"
#include "mesh/measure.hpp"

namespace aniso {

struct WaveSolver::Impl {
  Eigen::SparseMatrix<double> mass, stiffness;       // n × n
  std::vector<Index> dof;                            // vertex → free unknown, or kNone
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> factor;  // M + c² dt²/4 K on the free unknowns
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> mass_factor;  // M on the free unknowns
  mutable Expression source;
  QuadratureRule rule;
  std::vector<char> subdivided;  // per triangle: the adaptive rule
  Index n_free = 0;
};

namespace {

void check_state(const WaveState& s, Index n) {
  if (s.u.size() != static_cast<size_t>(n) || s.v.size() != s.u.size() || s.a.size() != s.u.size())
    throw InputError("wave: the state has " + std::to_string(s.u.size()) + " values for " + std::to_string(n) + " vertices");
}

}  // namespace

WaveSolver::WaveSolver(const Mesh& mesh, const std::string& source, const WaveOptions& options)
    : mesh_(mesh), options_(options), impl_(std::make_unique<Impl>()) {
  if (mesh.dim != 2 || mesh.n_triangles() == 0 || mesh.n_tetrahedra() > 0)
    throw InputError("wave: works on planar triangle meshes");
  if (!(options.dt > 0) || !std::isfinite(options.dt)) throw InputError("wave.dt: must be a positive time step");
  if (!(options.c > 0) || !std::isfinite(options.c)) throw InputError("wave.c: must be a positive speed");
  if (!(options.mu > 0) || !std::isfinite(options.mu)) throw InputError("heat.mu: must be a positive diffusivity");
  if (!(options.theta >= 0.5 && options.theta <= 1)) throw InputError("heat.theta: must be in [0.5, 1]");
  try {
    impl_->source = Expression::parse(source, {"t"});
  } catch (const InputError& e) {
    throw InputError(std::string("wave.f: ") + e.what());
  }
  const Index n = mesh.n_vertices();
  std::vector<Eigen::Triplet<double>> m, k, a, mf;
  impl_->dof.assign(n, 0);
  for (Index v : mesh.edges) impl_->dof[v] = kNone;
  for (Index i = 0; i < n; ++i)
    if (impl_->dof[i] != kNone) impl_->dof[i] = impl_->n_free++;
  // the stiffness weight of the matrix factored: Newmark's c² dt²/4, the θ-scheme's θ dt μ
  const double weight = options.equation == TimeEquation::kWave ? options.c * options.c * options.dt * options.dt / 4
                                                                : options.theta * options.dt * options.mu;
  impl_->subdivided.assign(mesh.n_triangles(), 0);
  impl_->rule = simplex_rule(2, 5);
  for (Index t = 0; t < mesh.n_triangles(); ++t) {
    const Index* v = &mesh.triangles[3 * static_cast<size_t>(t)];
    const double* p[3] = {mesh.point(v[0]), mesh.point(v[1]), mesh.point(v[2])};
    const double area2 = (p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) - (p[1][1] - p[0][1]) * (p[2][0] - p[0][0]);
    if (!(std::fabs(area2) > 0)) throw InputError("wave: triangle " + std::to_string(t + 1) + " is degenerate");
    // ∇λ_i = perp(p_{i+2} − p_{i+1}) / (2 area), oriented by the sign of area2
    double g[3][2];
    for (int i = 0; i < 3; ++i) {
      const double* q = p[(i + 1) % 3];
      const double* r = p[(i + 2) % 3];
      g[i][0] = (q[1] - r[1]) / area2;
      g[i][1] = (r[0] - q[0]) / area2;
    }
    const double area = 0.5 * std::fabs(area2);
    double longest = 0;
    for (int i = 0; i < 3; ++i)
      longest = std::max(longest, std::hypot(p[(i + 1) % 3][0] - p[i][0], p[(i + 1) % 3][1] - p[i][1]));
    impl_->subdivided[t] = options.source_resolution > 0 && longest > options.source_resolution;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        const double mij = area / 12 * (i == j ? 2 : 1);
        const double kij = area * (g[i][0] * g[j][0] + g[i][1] * g[j][1]);
        m.emplace_back(v[i], v[j], mij);
        k.emplace_back(v[i], v[j], kij);
        const Index fi = impl_->dof[v[i]], fj = impl_->dof[v[j]];
        if (fi != kNone && fj != kNone) {
          a.emplace_back(fi, fj, mij + weight * kij);
          mf.emplace_back(fi, fj, mij);
        }
      }
  }
  impl_->mass.resize(n, n);
  impl_->mass.setFromTriplets(m.begin(), m.end());
  impl_->stiffness.resize(n, n);
  impl_->stiffness.setFromTriplets(k.begin(), k.end());
  Eigen::SparseMatrix<double> system(impl_->n_free, impl_->n_free);
  system.setFromTriplets(a.begin(), a.end());
  impl_->factor.compute(system);
  if (impl_->factor.info() != Eigen::Success) throw InputError("wave: the Newmark matrix could not be factored");
  Eigen::SparseMatrix<double> mass_free(impl_->n_free, impl_->n_free);
  mass_free.setFromTriplets(mf.begin(), mf.end());
  impl_->mass_factor.compute(mass_free);
  if (impl_->mass_factor.info() != Eigen::Success) throw InputError("wave: the mass matrix could not be factored");
}

WaveSolver::~WaveSolver() = default;

double WaveSolver::integrate_source(const Index* v, const double (*corner)[3], double area, int depth,
                                    double tolerance, double* moments) const {
  // ∫ f λ_i over the sub-triangle with barycentric corners `corner` of the triangle v, by the
  // 7-point rule; with depth left, also on its 4 halves, which are kept (and refined further)
  // unless both agree: a source narrower than the triangle is found by the halves' points
  auto rule_on = [&](const double (*c)[3], double a, double* m) {
    double total = 0;
    for (int q = 0; q < impl_->rule.size(); ++q) {
      const double* b = impl_->rule.point(q);
      double lambda[3] = {0, 0, 0}, x[2] = {0, 0};
      for (int k = 0; k < 3; ++k)
        for (int i = 0; i < 3; ++i) lambda[i] += b[k] * c[k][i];
      for (int i = 0; i < 3; ++i)
        for (int d = 0; d < 2; ++d) x[d] += lambda[i] * mesh_.point(v[i])[d];
      const double f = impl_->source.value(x, 2) * a * impl_->rule.weight[q];
      total += f;
      for (int i = 0; i < 3; ++i) m[i] += f * lambda[i];
    }
    return total;
  };
  double coarse[3] = {0, 0, 0};
  const double whole = rule_on(corner, area, coarse);
  if (depth == 0) {
    for (int i = 0; i < 3; ++i) moments[i] += coarse[i];
    return whole;
  }
  double mid[3][3];
  for (int k = 0; k < 3; ++k)
    for (int i = 0; i < 3; ++i) mid[k][i] = 0.5 * (corner[k][i] + corner[(k + 1) % 3][i]);
  const double halves[4][3][3] = {{{corner[0][0], corner[0][1], corner[0][2]}, {mid[0][0], mid[0][1], mid[0][2]}, {mid[2][0], mid[2][1], mid[2][2]}},
                                  {{mid[0][0], mid[0][1], mid[0][2]}, {corner[1][0], corner[1][1], corner[1][2]}, {mid[1][0], mid[1][1], mid[1][2]}},
                                  {{mid[2][0], mid[2][1], mid[2][2]}, {mid[1][0], mid[1][1], mid[1][2]}, {corner[2][0], corner[2][1], corner[2][2]}},
                                  {{mid[0][0], mid[0][1], mid[0][2]}, {mid[1][0], mid[1][1], mid[1][2]}, {mid[2][0], mid[2][1], mid[2][2]}}};
  double fine[3] = {0, 0, 0}, fine_total = 0;
  double magnitude = std::fabs(whole);
  for (const auto& h : halves) {
    double m[3] = {0, 0, 0};
    const double part = rule_on(h, area / 4, m);
    fine_total += part;
    magnitude += std::fabs(part);
    for (int i = 0; i < 3; ++i) fine[i] += m[i];
  }
  // agreement to 1e-6 of what the pieces hold, or within the absolute tolerance
  if (std::fabs(fine_total - whole) <= std::max(1e-6 * magnitude, tolerance)) {
    for (int i = 0; i < 3; ++i) moments[i] += fine[i];
    return fine_total;
  }
  double total = 0;
  for (const auto& h : halves) total += integrate_source(v, h, area / 4, depth - 1, tolerance / 4, moments);
  return total;
}

WaveState WaveSolver::rest(double t) const {
  WaveState s;
  s.t = t;
  s.u.assign(mesh_.n_vertices(), 0.0);
  s.v = s.u;
  s.a = s.u;
  return s;
}

std::vector<double> WaveSolver::load(double time) const {
  std::vector<double> load(mesh_.n_vertices(), 0.0);
  impl_->source.set("t", time);
  // the 7-point rule on every triangle first: the source's scale ∫|f|, of which the adaptive
  // rule's tolerance is a fraction (so that the far field, where f is 1e-174 and of no account,
  // is not refined), and the load of the triangles that need no more
  const double corners[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  double scale = 0;
  std::vector<Index> refine;
  for (Index t = 0; t < mesh_.n_triangles(); ++t) {
    const Index* v = &mesh_.triangles[3 * static_cast<size_t>(t)];
    double m[3] = {0, 0, 0};
    scale += std::fabs(integrate_source(v, corners, triangle_area(mesh_, t), 0, 0, m));
    if (impl_->subdivided[t])
      refine.push_back(t);
    else
      for (int i = 0; i < 3; ++i) load[v[i]] += m[i];
  }
  const double tolerance = 1e-7 * scale / mesh_.n_triangles();
  for (Index t : refine) {
    const Index* v = &mesh_.triangles[3 * static_cast<size_t>(t)];
    double moments[3] = {0, 0, 0};
    integrate_source(v, corners, triangle_area(mesh_, t), kMaxSourceDepth, tolerance, moments);
    for (int i = 0; i < 3; ++i) load[v[i]] += moments[i];
  }
  return load;
}

void WaveSolver::step(WaveState& s) const {
  const Index n = mesh_.n_vertices();
  check_state(s, n);
  if (options_.equation == TimeEquation::kHeat) {
    step_heat(s);
    return;
  }
  const double dt = options_.dt, c2 = options_.c * options_.c;
  Eigen::VectorXd predicted(n);
  for (Index i = 0; i < n; ++i) predicted[i] = s.u[i] + dt * s.v[i] + dt * dt / 4 * s.a[i];
  const double t1 = s.t + dt;
  const std::vector<double> f = load(t1);
  const Eigen::Map<const Eigen::VectorXd> load_vector(f.data(), n);
  const Eigen::VectorXd rhs_full = load_vector - c2 * (impl_->stiffness * predicted);
  Eigen::VectorXd rhs(impl_->n_free);
  for (Index i = 0; i < n; ++i)
    if (impl_->dof[i] != kNone) rhs[impl_->dof[i]] = rhs_full[i];
  const Eigen::VectorXd a = impl_->factor.solve(rhs);
  for (Index i = 0; i < n; ++i) {
    const double ai = impl_->dof[i] != kNone ? a[impl_->dof[i]] : 0.0;
    const double ui = impl_->dof[i] != kNone ? predicted[i] + dt * dt / 4 * ai : 0.0;
    s.v[i] = impl_->dof[i] != kNone ? s.v[i] + dt / 2 * (s.a[i] + ai) : 0.0;
    s.u[i] = ui;
    s.a[i] = ai;
  }
  s.t = t1;
}

void WaveSolver::step_heat(WaveState& s) const {
  const Index n = mesh_.n_vertices();
  const double dt = options_.dt, theta = options_.theta, mu = options_.mu;
  const std::vector<double> f0 = theta < 1 ? load(s.t) : std::vector<double>(n, 0.0), f1 = load(s.t + dt);
  const Eigen::Map<const Eigen::VectorXd> u(s.u.data(), n), load0(f0.data(), n), load1(f1.data(), n);
  const Eigen::VectorXd rhs_full =
      impl_->mass * u - (1 - theta) * dt * mu * (impl_->stiffness * u) + dt * (theta * load1 + (1 - theta) * load0);
  Eigen::VectorXd rhs(impl_->n_free);
  for (Index i = 0; i < n; ++i)
    if (impl_->dof[i] != kNone) rhs[impl_->dof[i]] = rhs_full[i];
  const Eigen::VectorXd next = impl_->factor.solve(rhs);
  for (Index i = 0; i < n; ++i) s.u[i] = impl_->dof[i] != kNone ? next[impl_->dof[i]] : 0.0;
  s.t += dt;
}

void WaveSolver::equilibrate(WaveState& s) const {
  const Index n = mesh_.n_vertices();
  check_state(s, n);
  if (options_.equation == TimeEquation::kHeat) return;  // first order in time: u is the state
  const std::vector<double> f = load(s.t);
  const Eigen::Map<const Eigen::VectorXd> u(s.u.data(), n), load_vector(f.data(), n);
  const Eigen::VectorXd rhs_full = load_vector - options_.c * options_.c * (impl_->stiffness * u);
  Eigen::VectorXd rhs(impl_->n_free);
  for (Index i = 0; i < n; ++i)
    if (impl_->dof[i] != kNone) rhs[impl_->dof[i]] = rhs_full[i];
  const Eigen::VectorXd a = impl_->mass_factor.solve(rhs);
  for (Index i = 0; i < n; ++i) s.a[i] = impl_->dof[i] != kNone ? a[impl_->dof[i]] : 0.0;
}

double WaveSolver::mass_norm2(const std::vector<double>& w) const {
  const Eigen::Map<const Eigen::VectorXd> x(w.data(), static_cast<Eigen::Index>(w.size()));
  return x.dot(impl_->mass * x);
}

double WaveSolver::energy(const WaveState& s) const {
  check_state(s, mesh_.n_vertices());
  if (options_.equation == TimeEquation::kHeat) return 0.5 * mass_norm2(s.u);
  const Eigen::Map<const Eigen::VectorXd> u(s.u.data(), static_cast<Eigen::Index>(s.u.size()));
  return 0.5 * mass_norm2(s.v) + 0.5 * options_.c * options_.c * u.dot(impl_->stiffness * u);
}

}  // namespace aniso
