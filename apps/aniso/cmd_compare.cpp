// aniso compare: the error of a P1 solution (mesh + scalar vertex field) against an exact
// solution or a P1 reference solution on another mesh, measured the same way for every tool
// (fem/norms.hpp): e_tot = ∫ (u_h − u)² dx, its root, the H1 semi-norm error (against an exact
// solution), and σmax.
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli.hpp"
#include "core/error.hpp"
#include "core/timer.hpp"
#include "expr/expr.hpp"
#include "fem/norms.hpp"
#include "io/mesh_io.hpp"
#include "mesh/measure.hpp"
#include "metric_options.hpp"

namespace aniso::cli {

namespace {

struct CompareArgs {
  std::string mesh, sol, exact;
  std::vector<std::string> reference;  ///< REF.mesh REF.sol
  ErrorOptions opt{8, 4};
  bool json = false;
  int verbose = 1;
};

/// A P1 field: the planar triangle mesh (or, against an exact solution, the tetrahedral mesh) and
/// its values at the vertices.
struct P1Field {
  Mesh mesh;
  std::vector<double> u;
};

nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

/// Reads MESH (planar triangles) and the first scalar field of SOL, all values finite.
P1Field load_p1_field(const std::string& mesh_path, const std::string& sol_path, const Log& log) {
  P1Field f;
  f.mesh = load_mesh(mesh_path, log);
  const bool volume = f.mesh.dim == 3 && f.mesh.n_tetrahedra() > 0;
  if (!volume && (f.mesh.dim != 2 || f.mesh.n_triangles() == 0))
    throw InputError(mesh_path, 0, "aniso compare measures P1 fields on planar triangle meshes and tetrahedral meshes");
  std::vector<std::string> warnings;
  std::vector<VertexField> fields = read_fields(sol_path, f.mesh, &warnings);
  warn_about(log, sol_path, warnings);
  for (VertexField& field : fields)
    if (field.kind == VertexField::kScalar) {
      f.u = std::move(field.values);
      break;
    }
  if (f.u.empty()) throw InputError(sol_path, 0, "holds no scalar field (SolAtVertices of type 1)");
  for (size_t v = 0; v < f.u.size(); ++v)
    if (!std::isfinite(f.u[v]))
      throw InputError(sol_path, 0, "vertex " + std::to_string(v + 1) + ": value is not finite");
  return f;
}

/// One of --exact and --reference, checked here so that the message is one line.
void check_reference_choice(const CompareArgs& a) {
  if (a.exact.empty() == a.reference.empty())
    throw InputError("aniso compare: give exactly one of --exact EXPR and --reference REF.mesh REF.sol");
}

/// The --exact expression, checked before any file is read (z: once the mesh is known).
Expression parse_exact(const std::string& text) { return parse_function_option(text, "--exact"); }

/// The errors against the exact solution or, without one, the P1 reference of the arguments;
/// `what` describes it for the report.
ErrorNorms measure(const CompareArgs& a, const std::optional<Expression>& exact, const P1Field& uh, const Log& log,
                   std::string& what) {
  const bool volume = uh.mesh.dim == 3;
  if (exact) {
    what = exact->text();
    if (!volume && exact->depends_on(2)) throw InputError("--exact", 0, "'" + exact->text() + "' uses z on a planar mesh");
    ErrorOptions o = a.opt;
    if (volume) o.subdivisions = 1;  // the tetrahedral rule (125 points) has no subdivision
    return p1_error(uh.mesh, uh.u, *exact, o);
  }
  const P1Field ref = load_p1_field(a.reference[0], a.reference[1], log);
  if ((ref.mesh.dim == 3) != volume)
    throw InputError(a.reference[0], 0, std::string("the reference must be a ") +
                                            (volume ? "tetrahedral mesh, as " : "planar triangle mesh, as ") + a.mesh + " is");
  const double area = volume ? tetrahedra_volume(uh.mesh) : planar_area(uh.mesh);
  const double ref_area = volume ? tetrahedra_volume(ref.mesh) : planar_area(ref.mesh);
  if (std::fabs(area - ref_area) > 1e-6 * ref_area)
    log.warn(std::string("the domains differ: ") + (volume ? "volume " : "area ") + std::to_string(area) +
             " against the reference's " + std::to_string(ref_area) +
             " (points outside the reference take its value at the closest point)");
  what = a.reference[0];
  ErrorOptions o = a.opt;
  if (volume) o.subdivisions = 1;  // as with --exact: the tetrahedral rule has no subdivision
  ErrorNorms e = p1_error_vs_p1(uh.mesh, uh.u, ref.mesh, ref.u, o);
  // The H1 error is reported against exact solutions only: a P1 reference's gradient is piecewise
  // constant, its own error O(h_ref) (unbounded near a singularity like the jump of the
  // convection–diffusion benchmark's Dirichlet data, where u is not in H1).
  e.h1_semi_squared = e.h1_semi = std::numeric_limits<double>::quiet_NaN();
  return e;
}

void print_json(const CompareArgs& a, const P1Field& uh, const ErrorNorms& e, const StretchingStats& st,
                const std::string& what, double seconds) {
  nlohmann::json j;
  j["mesh"] = a.mesh;
  j["sol"] = a.sol;
  j[a.exact.empty() ? "reference" : "exact"] = what;
  j["elements"] = uh.mesh.dim == 3 ? uh.mesh.n_tetrahedra() : uh.mesh.n_triangles();
  j["vertices"] = uh.mesh.n_vertices();
  j["e_tot"] = number(e.l2_squared);
  j["l2"] = number(e.l2);
  j["h1_semi"] = number(e.h1_semi);
  j["max_point_error"] = number(e.max_point_error);
  j["measure"] = e.measure;
  j["sigma_max"] = number(st.max);
  j["sigma_mean"] = number(st.mean);
  j["degree"] = a.opt.degree;
  j["subdivisions"] = a.opt.subdivisions;
  j["seconds"] = seconds;
  std::printf("%s\n", j.dump().c_str());
}

void print_text(const CompareArgs& a, const P1Field& uh, const ErrorNorms& e, const StretchingStats& st,
                const std::string& what, double seconds) {
  const bool volume = uh.mesh.dim == 3;
  if (volume)
    std::printf("%s + %s: %ld tetrahedra, %ld vertices\n", a.mesh.c_str(), a.sol.c_str(),
                static_cast<long>(uh.mesh.n_tetrahedra()), static_cast<long>(uh.mesh.n_vertices()));
  else
    std::printf("%s + %s: %ld triangles, %ld vertices, sigma_max %.4g (mean %.4g)\n", a.mesh.c_str(), a.sol.c_str(),
                static_cast<long>(uh.mesh.n_triangles()), static_cast<long>(uh.mesh.n_vertices()), st.max, st.mean);
  if (a.exact.empty())
    std::printf("  against the P1 reference %s (its value located at each quadrature point)\n", what.c_str());
  else
    std::printf("  against the exact solution '%s'\n", what.c_str());
  std::printf("    e_tot    %.6e   (integral of (u_h - u)^2)\n", e.l2_squared);
  std::printf("    L2       %.6e\n", e.l2);
  if (!a.exact.empty()) std::printf("    H1 semi  %.6e\n", e.h1_semi);
  std::printf("    max |u_h - u| at the quadrature points %.4e\n", e.max_point_error);
  if (volume) std::printf("  the tetrahedral rule (125 points) on every element; %.3fs\n", seconds);
  else
    std::printf("  degree-%d rule on %d sub-triangles per element; %.3fs\n", a.opt.degree, a.opt.subdivisions * a.opt.subdivisions,
                seconds);
}

int run_compare(const CompareArgs& a) {
  Log log;
  log.verbosity = a.verbose;
  check_reference_choice(a);
  std::optional<Expression> exact;
  if (!a.exact.empty()) exact = parse_exact(a.exact);
  Stopwatch sw;
  const P1Field uh = load_p1_field(a.mesh, a.sol, log);
  std::string what;
  const ErrorNorms e = measure(a, exact, uh, log, what);
  const StretchingStats st = uh.mesh.dim == 3 ? StretchingStats{} : stretching_stats(uh.mesh);  // (σ: triangles)
  const double seconds = sw.seconds();
  if (a.json)
    print_json(a, uh, e, st, what, seconds);
  else
    print_text(a, uh, e, st, what, seconds);
  return kDone;
}

}  // namespace

Command add_compare(CLI::App& root) {
  auto a = std::make_shared<CompareArgs>();
  CLI::App* app = root.add_subcommand(
      "compare", "error of a P1 solution against an exact solution or a P1 reference (e_tot, L2, H1 semi, sigma_max)");
  app->add_option("mesh", a->mesh, "mesh of the solution (.mesh, .meshb, .msh)")->required();
  app->add_option("sol", a->sol, "its scalar vertex field (.sol, .solb, .msh)")->required();
  app->add_option("--exact", a->exact, "the exact solution, an expression of x, y (z on tetrahedra)");
  app->add_option("--reference", a->reference, "a P1 reference solution: REF.mesh REF.sol")->expected(2);
  app->add_option("--degree", a->opt.degree, "quadrature degree per sub-triangle (default 8)")->check(CLI::Range(0, 60));
  app->add_option("--subdivisions", a->opt.subdivisions, "sub-triangles per element side (default 4)")
      ->check(CLI::Range(1, 64));
  app->add_flag("--json", a->json, "print one JSON object");
  app->add_option("-v,--verbose", a->verbose, "verbosity: -1 only the result, 0 and up also warnings");
  return {app, [a] { return run_compare(*a); }};
}

}  // namespace aniso::cli
