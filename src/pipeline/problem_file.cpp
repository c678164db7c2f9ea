#include "pipeline/problem_file.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <limits>
#include <cmath>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "expr/expr.hpp"
#include "io/mesh_io.hpp"
#include "mesh/generate.hpp"

namespace aniso {

namespace {

using nlohmann::json;

/// The first line of a message (expression errors add a caret line under the expression).
std::string first_line(const std::string& s) { return s.substr(0, s.find('\n')); }

class Reader {
 public:
  Reader(std::string path) : path_(std::move(path)) {}
  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw InputError(path_, 0, "\"" + key + "\": " + what);
  }
  void only_keys(const json& j, const std::string& where, const std::set<std::string>& allowed) const {
    for (auto it = j.begin(); it != j.end(); ++it)
      if (!allowed.count(it.key())) fail(where.empty() ? it.key() : where + "." + it.key(), "unknown key");
  }
  double number(const json& j, const std::string& key) const {
    if (!j.is_number()) fail(key, "expected a number");
    return j.get<double>();
  }
  /// A number that must be an integer in [lo, hi]: checked before the conversion (a double
  /// outside int's range converts to nothing defined; fuzzing found ref 1.3e62).
  int integer(const json& j, const std::string& key, double lo, double hi) const {
    const double v = number(j, key);
    if (!(v >= lo && v <= hi) || v != std::floor(v))
      fail(key, "expected an integer in [" + std::to_string(static_cast<long long>(lo)) + ", " +
                    std::to_string(static_cast<long long>(hi)) + "]");
    return static_cast<int>(v);
  }
  Coefficient coefficient(const json& j, const std::string& key) const {
    if (j.is_number()) return Coefficient(j.get<double>());
    if (j.is_string()) {
      try {
        return Coefficient::parse(j.get<std::string>(), key);
      } catch (const InputError& e) {
        fail(key, first_line(e.what()));
      }
    }
    fail(key, "expected a number or an expression string");
  }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

Mesh read_mesh_spec(const Reader& r, const json& j) {
  if (j.is_string()) {
    std::filesystem::path p(j.get<std::string>());
    if (p.is_relative()) p = std::filesystem::path(r.path()).parent_path() / p;
    return read_mesh(p.string());
  }
  if (!j.is_object())
    r.fail("mesh", "expected a file name or {\"square\": N}, {\"cube\": N} or {\"box\": [...], \"n\": [...]}");
  r.only_keys(j, "mesh", {"square", "cube", "box", "n"});
  for (const char* key : {"square", "cube"}) {
    if (!j.contains(key)) continue;
    const std::string name = std::string("mesh.") + key;
    const double n = r.number(j[key], name);
    const int most = key[0] == 's' ? 4000 : 200;
    if (n < 1 || n > most || n != static_cast<int>(n))
      r.fail(name, "expected an integer in [1, " + std::to_string(most) + "]");
    const int k = static_cast<int>(n);
    return key[0] == 's' ? square_grid(k, k) : cube_grid(k, k, k);
  }
  // a box [x0, y0, x1, y1] with n [nx, ny] (triangles), or [x0, y0, z0, x1, y1, z1] with
  // [nx, ny, nz] (the Kuhn split into tetrahedra)
  if (!j.contains("box") || !j["box"].is_array() || (j["box"].size() != 4 && j["box"].size() != 6))
    r.fail("mesh.box", "expected [x0, y0, x1, y1] or [x0, y0, z0, x1, y1, z1]");
  const int d = static_cast<int>(j["box"].size()) / 2;
  if (!j.contains("n") || !j["n"].is_array() || static_cast<int>(j["n"].size()) != d)
    r.fail("mesh.n", d == 2 ? "expected [nx, ny]" : "expected [nx, ny, nz]");
  double lo[3], hi[3];
  int n[3];
  for (int k = 0; k < d; ++k) {
    lo[k] = r.number(j["box"][k], "mesh.box");
    hi[k] = r.number(j["box"][k + d], "mesh.box");
    if (!(hi[k] > lo[k])) r.fail("mesh.box", "needs every upper bound above its lower bound");
    const double nk = r.number(j["n"][k], "mesh.n");
    if (nk < 1 || nk > (d == 2 ? 4000 : 200) || nk != static_cast<int>(nk))
      r.fail("mesh.n", d == 2 ? "expected integers in [1, 4000]" : "expected integers in [1, 200]");
    n[k] = static_cast<int>(nk);
  }
  return d == 2 ? square_grid(n[0], n[1], lo[0], lo[1], hi[0], hi[1]) : cube_grid(n[0], n[1], n[2], lo, hi);
}

void read_equation(const Reader& r, const json& j, int dim, Problem& p) {
  if (!j.is_object()) r.fail("equation", "expected an object");
  r.only_keys(j, "equation", {"mu", "beta", "sigma", "f"});
  if (j.contains("mu")) p.mu = r.coefficient(j["mu"], "equation.mu");
  if (j.contains("sigma")) p.sigma = r.coefficient(j["sigma"], "equation.sigma");
  if (j.contains("f")) p.f = r.coefficient(j["f"], "equation.f");
  if (j.contains("beta")) {
    if (!j["beta"].is_array() || static_cast<int>(j["beta"].size()) != dim)
      r.fail("equation.beta", dim == 2 ? "expected [bx, by] on a planar mesh" : "expected [bx, by, bz] on a tetrahedral mesh");
    p.beta.components.clear();
    for (int k = 0; k < dim; ++k)
      p.beta.components.push_back(r.coefficient(j["beta"][k], "equation.beta[" + std::to_string(k) + "]"));
  }
}

void read_boundary(const Reader& r, const json& j, Problem& p) {
  if (!j.is_array()) r.fail("boundary", "expected a list of {\"ref\": R, \"dirichlet\": g} or {..., \"neumann\": h}");
  for (size_t k = 0; k < j.size(); ++k) {
    const json& b = j[k];
    const std::string where = "boundary[" + std::to_string(k) + "]";
    if (!b.is_object() || !b.contains("ref")) r.fail(where, "expected {\"ref\": R, \"dirichlet\" or \"neumann\": value}");
    r.only_keys(b, where, {"ref", "dirichlet", "neumann"});
    const int ref = r.integer(b["ref"], where + ".ref", std::numeric_limits<int>::min(), std::numeric_limits<int>::max());
    if (b.contains("dirichlet") == b.contains("neumann")) r.fail(where, "give exactly one of dirichlet and neumann");
    if (b.contains("dirichlet"))
      p.bcs.push_back(BoundaryCondition::dirichlet(ref, r.coefficient(b["dirichlet"], where + ".dirichlet")));
    else
      p.bcs.push_back(BoundaryCondition::neumann(ref, r.coefficient(b["neumann"], where + ".neumann")));
  }
}

void read_loop(const Reader& r, const json& j, LoopSpec& s) {
  if (!j.is_object()) r.fail("adapt", "expected an object");
  r.only_keys(j, "adapt", {"method", "target", "cycles", "norm", "hgrad", "hmin", "hmax", "strength", "area_ratio", "scale"});
  if (j.contains("method")) {
    const std::string m = j["method"].is_string() ? j["method"].get<std::string>() : "";
    if (m == "metric") s.method = AdaptMethod::kMetric;
    else if (m == "hde") s.method = AdaptMethod::kHde;
    else r.fail("adapt.method", "expected \"metric\" or \"hde\"");
  }
  if (j.contains("target")) s.target = r.number(j["target"], "adapt.target");
  if (j.contains("cycles")) s.cycles = r.integer(j["cycles"], "adapt.cycles", 0, 100);
  if (j.contains("norm")) s.norm = r.number(j["norm"], "adapt.norm");
  if (j.contains("hgrad")) s.hgrad = r.number(j["hgrad"], "adapt.hgrad");
  if (j.contains("hmin")) s.hmin = r.number(j["hmin"], "adapt.hmin");
  if (j.contains("hmax")) s.hmax = r.number(j["hmax"], "adapt.hmax");
  if (j.contains("strength") && j.contains("area_ratio"))
    r.fail("adapt.area_ratio", "give strength (a fixed s0) or area_ratio (s0 from the lifted area), not both");
  if (j.contains("strength")) {
    s.strength = r.number(j["strength"], "adapt.strength");
    s.area_ratio = 0;  // a fixed strength replaces the area rule
  }
  if (j.contains("area_ratio")) s.area_ratio = r.number(j["area_ratio"], "adapt.area_ratio");
  if (j.contains("scale")) s.scale = r.number(j["scale"], "adapt.scale");
  if (!(s.target >= 3)) r.fail("adapt.target", "must be at least 3 elements");
  if (s.cycles < 0 || s.cycles > 100) r.fail("adapt.cycles", "expected 0 to 100");
  if (!(s.norm > 0)) r.fail("adapt.norm", "must be positive");
  if (s.hmin < 0 || s.hmax < 0) r.fail("adapt.hmin", "sizes must be positive");
  if (!(s.strength > 0) || s.scale < 0) r.fail("adapt.strength", "must be positive");
  if (s.area_ratio != 0 && !(s.area_ratio > 1)) r.fail("adapt.area_ratio", "must be larger than 1");
}

std::string expression_text(const Reader& r, const json& j, const std::string& key,
                            const std::vector<std::string>& parameters = {}) {
  if (!j.is_string()) r.fail(key, "expected an expression string");
  const std::string text = j.get<std::string>();
  try {
    (void)Expression::parse(text, parameters);
  } catch (const InputError& e) {
    r.fail(key, first_line(e.what()));
  }
  return text;
}

TransportSpec read_transport(const Reader& r, const json& j, int dim) {
  if (!j.is_object()) r.fail("transport", "expected an object");
  r.only_keys(j, "transport", {"phi", "velocity", "dt", "t_end", "substeps", "reinit_every", "mass_correction", "exact"});
  TransportSpec t;
  for (const char* key : {"phi", "velocity", "dt", "t_end"})
    if (!j.contains(key)) r.fail(std::string("transport.") + key, "missing");
  // one level set, or a list of them (a multidomain problem); "exact" likewise (null: none)
  auto texts = [&](const json& v, const std::string& key, bool nulls) {
    std::vector<std::string> out;
    if (!v.is_array()) {
      out.push_back(expression_text(r, v, key));
      return out;
    }
    if (v.empty()) r.fail(key, "expected an expression or a non-empty list of expressions");
    for (size_t k = 0; k < v.size(); ++k) {
      if (nulls && v[k].is_null()) {
        out.emplace_back();
        continue;
      }
      out.push_back(expression_text(r, v[k], key + "[" + std::to_string(k) + "]"));
    }
    return out;
  };
  t.phi = texts(j["phi"], "transport.phi", false);
  if (!j["velocity"].is_array() || static_cast<int>(j["velocity"].size()) != dim)
    r.fail("transport.velocity", dim == 2 ? "expected [vx, vy], expressions of x, y and t, on a planar mesh"
                                          : "expected [vx, vy, vz], expressions of x, y, z and t, on a tetrahedral mesh");
  for (int k = 0; k < dim; ++k)
    t.velocity.push_back(
        expression_text(r, j["velocity"][k], "transport.velocity[" + std::to_string(k) + "]", {"t"}));
  t.dt = r.number(j["dt"], "transport.dt");
  t.t_end = r.number(j["t_end"], "transport.t_end");
  if (!(t.dt > 0)) r.fail("transport.dt", "must be positive");
  if (!(t.t_end > 0)) r.fail("transport.t_end", "must be positive");
  if (t.t_end / t.dt > 1e6) r.fail("transport.dt", "more than a million steps to t_end");
  if (j.contains("substeps")) t.substeps = r.integer(j["substeps"], "transport.substeps", 1, 1000);
  if (j.contains("reinit_every")) t.reinit_every = r.integer(j["reinit_every"], "transport.reinit_every", 0, 1e6);
  if (j.contains("mass_correction")) {
    if (!j["mass_correction"].is_boolean()) r.fail("transport.mass_correction", "expected true or false");
    t.mass_correction = j["mass_correction"].get<bool>();
  }
  if (j.contains("exact")) {
    t.exact = texts(j["exact"], "transport.exact", true);
    if (t.exact.size() != t.phi.size()) r.fail("transport.exact", "expected one per level set of transport.phi");
  }
  return t;
}

InterfaceSpec read_interface(const Reader& r, const json& j) {
  if (!j.is_object()) r.fail("interface", "expected an object");
  r.only_keys(j, "interface", {"every", "width", "layers", "hmax", "hmin", "curvature_error", "band", "initial_cycles", "moving_nodes"});
  InterfaceSpec s;
  if (!j.contains("width")) r.fail("interface.width", "missing (the interface layer's half width, a length)");
  if (j.contains("moving_nodes")) {
    if (!j["moving_nodes"].is_boolean()) r.fail("interface.moving_nodes", "expected true or false");
    s.moving_nodes = j["moving_nodes"].get<bool>();
  }
  if (j.contains("every")) s.every = r.integer(j["every"], "interface.every", 0, 1e6);
  if (j.contains("initial_cycles")) s.initial_cycles = r.integer(j["initial_cycles"], "interface.initial_cycles", 0, 50);
  const std::pair<const char*, double*> numbers[] = {{"width", &s.width}, {"layers", &s.layers}, {"hmax", &s.hmax},
                                                      {"hmin", &s.hmin}, {"curvature_error", &s.curvature_error},
                                                      {"band", &s.band}};
  for (const auto& [key, value] : numbers) {
    if (!j.contains(key)) continue;
    *value = r.number(j[key], std::string("interface.") + key);
    if (*value < 0 || !std::isfinite(*value)) r.fail(std::string("interface.") + key, "must be a non-negative number");
  }
  if (!(s.width > 0)) r.fail("interface.width", "must be positive");
  if (!(s.layers > 0)) r.fail("interface.layers", "must be positive");
  if (s.hmax > 0 && s.hmin >= s.hmax) r.fail("interface.hmin", "must be below hmax");
  return s;
}

/// The transport problem's sections (the mesh is read already).
void read_transport_problem(const Reader& r, const json& j, ProblemFile& pf) {
  r.only_keys(j, "", {"name", "mesh", "transport", "interface", "output"});
  const bool planar = pf.mesh.dim == 2 && pf.mesh.n_triangles() > 0 && pf.mesh.n_tetrahedra() == 0;
  const bool volume = pf.mesh.dim == 3 && pf.mesh.n_tetrahedra() > 0;
  if (!planar && !volume) r.fail("mesh", "transport works on planar triangle meshes and tetrahedral meshes");
  pf.transport = read_transport(r, j["transport"], pf.mesh.dim);
  if (!j.contains("interface")) r.fail("interface", "missing (how the mesh follows the interface)");
  pf.interface = read_interface(r, j["interface"]);
  if (j.contains("output")) {
    if (!j["output"].is_object()) r.fail("output", "expected an object");
    r.only_keys(j["output"], "output", {"save_every"});
    if (j["output"].contains("save_every"))
      pf.save_every = r.integer(j["output"]["save_every"], "output.save_every", 0, 1e6);
  }
}

/// The wave problem's sections (the mesh is read already).
void read_wave_problem(const Reader& r, const json& j, ProblemFile& pf) {
  const bool heat = j.contains("heat");
  const std::string section = heat ? "heat" : "wave";
  r.only_keys(j, "", {"name", "mesh", section, "adapt", "reference", "output"});
  if (pf.mesh.dim != 2 || pf.mesh.n_tetrahedra() > 0)
    r.fail("mesh", "the " + section + " equation works on planar triangle meshes");
  const json& w = j[section];
  if (!w.is_object()) r.fail(section, "expected an object");
  if (heat) r.only_keys(w, section, {"mu", "theta", "f", "dt", "t_end", "source_resolution"});
  else r.only_keys(w, section, {"c", "f", "dt", "t_end", "source_resolution"});
  for (const char* key : {"f", "dt", "t_end"})
    if (!w.contains(key)) r.fail(section + "." + key, "missing");
  WaveSpec spec;
  spec.solver.equation = heat ? TimeEquation::kHeat : TimeEquation::kWave;
  spec.f = expression_text(r, w["f"], section + ".f", {"t"});
  spec.solver.dt = r.number(w["dt"], section + ".dt");
  spec.t_end = r.number(w["t_end"], section + ".t_end");
  if (w.contains("c")) spec.solver.c = r.number(w["c"], "wave.c");
  if (w.contains("mu")) spec.solver.mu = r.number(w["mu"], "heat.mu");
  if (w.contains("theta")) spec.solver.theta = r.number(w["theta"], "heat.theta");
  if (w.contains("source_resolution"))
    spec.solver.source_resolution = r.number(w["source_resolution"], section + ".source_resolution");
  if (!(spec.solver.dt > 0)) r.fail(section + ".dt", "must be positive");
  if (!(spec.t_end > 0)) r.fail(section + ".t_end", "must be positive");
  if (spec.t_end / spec.solver.dt > 1e6) r.fail(section + ".dt", "more than a million steps to t_end");
  if (!(spec.solver.c > 0)) r.fail("wave.c", "must be positive");
  if (!(spec.solver.mu > 0)) r.fail("heat.mu", "must be positive");
  if (!(spec.solver.theta >= 0.5 && spec.solver.theta <= 1)) r.fail("heat.theta", "expected a number in [0.5, 1]");
  if (spec.solver.source_resolution < 0) r.fail(section + ".source_resolution", "must not be negative");
  pf.wave = spec;
  WaveAdaptSpec& a = pf.wave_adapt;
  if (j.contains("adapt")) {
    const json& ad = j["adapt"];
    if (!ad.is_object()) r.fail("adapt", "expected an object");
    r.only_keys(ad, "adapt", {"every", "target", "norm", "hmin", "hmax", "hgrad", "predict_every", "transfer"});
    if (ad.contains("transfer")) {
      const std::string t = ad["transfer"].is_string() ? ad["transfer"].get<std::string>() : "";
      if (t == "linear") a.transfer = WaveTransfer::kLinear;
      else if (t == "quadratic") a.transfer = WaveTransfer::kQuadratic;
      else r.fail("adapt.transfer", "expected \"linear\" or \"quadratic\"");
    }
    if (ad.contains("every")) a.every = r.integer(ad["every"], "adapt.every", 0, 1e6);
    if (ad.contains("predict_every")) a.predict_every = r.integer(ad["predict_every"], "adapt.predict_every", 1, 1e6);
    if (ad.contains("target")) a.target = r.number(ad["target"], "adapt.target");
    if (ad.contains("norm")) a.norm = r.number(ad["norm"], "adapt.norm");
    if (ad.contains("hmin")) a.hmin = r.number(ad["hmin"], "adapt.hmin");
    if (ad.contains("hmax")) a.hmax = r.number(ad["hmax"], "adapt.hmax");
    if (ad.contains("hgrad")) a.hgrad = r.number(ad["hgrad"], "adapt.hgrad");
  } else {
    a.every = 0;  // no adapt section: the mesh stays fixed
  }
  if (!(a.target >= 3)) r.fail("adapt.target", "must be at least 3 triangles");
  if (!(a.norm > 0)) r.fail("adapt.norm", "must be positive");
  if (a.hmin < 0 || a.hmax < 0) r.fail("adapt.hmin", "sizes must be positive");
  if (j.contains("reference")) {
    pf.reference = read_mesh_spec(r, j["reference"]);
    if (pf.reference->dim != 2 || pf.reference->n_tetrahedra() > 0) r.fail("reference", "expected a planar mesh");
  }
  if (j.contains("output")) {
    if (!j["output"].is_object()) r.fail("output", "expected an object");
    r.only_keys(j["output"], "output", {"save_every"});
    if (j["output"].contains("save_every"))
      pf.save_every = r.integer(j["output"]["save_every"], "output.save_every", 0, 1e6);
  }
}

}  // namespace

ProblemFile read_problem_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "cannot open the problem file");
  std::stringstream text;
  text << in.rdbuf();
  return read_problem_text(text.str(), path);
}

ProblemFile read_problem_text(const std::string& text, const std::string& path) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    // nlohmann reports the byte offset; give the line as the other readers do
    const size_t at = std::min<size_t>(e.byte, text.size());
    const long line = 1 + static_cast<long>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
    throw InputError(path, line, "not valid JSON");
  } catch (const json::exception& e) {
    // the parser's other refusal: a number beyond double (4e400, found by fuzzing), which
    // nlohmann reports as out_of_range, without an offset
    const std::string what = e.what();
    throw InputError(path, 0, "not valid JSON: " + what.substr(what.find(']') + 2));
  }
  const Reader r(path);
  if (!j.is_object()) r.fail("(top)", "expected a JSON object");
  const bool transport = j.contains("transport"), wave = j.contains("wave") || j.contains("heat");
  if (transport && wave) r.fail("wave", "a problem is a transport or a wave equation, not both");
  if (j.contains("wave") && j.contains("heat")) r.fail("heat", "a problem is a wave or a heat equation, not both");
  if (!transport && !wave) r.only_keys(j, "", {"name", "mesh", "equation", "boundary", "supg", "adapt", "exact"});
  ProblemFile pf;
  pf.path = path;
  if (j.contains("name") && j["name"].is_string()) pf.name = j["name"].get<std::string>();
  if (!j.contains("mesh")) r.fail("mesh", "missing");
  pf.mesh = read_mesh_spec(r, j["mesh"]);
  if (transport) {
    read_transport_problem(r, j, pf);
    return pf;
  }
  if (wave) {
    read_wave_problem(r, j, pf);
    return pf;
  }
  const bool planar = pf.mesh.dim == 2 && pf.mesh.n_triangles() > 0 && pf.mesh.n_tetrahedra() == 0;
  const bool volume = pf.mesh.dim == 3 && pf.mesh.n_tetrahedra() > 0;
  if (!planar && !volume) r.fail("mesh", "aniso solve works on planar triangle meshes and tetrahedral meshes");
  if (j.contains("equation")) read_equation(r, j["equation"], pf.mesh.dim, pf.problem);
  if (!j.contains("boundary")) r.fail("boundary", "missing");
  read_boundary(r, j["boundary"], pf.problem);
  {
    // a mistyped ref would otherwise be found only by the first solve, in a message that cannot
    // name this file
    const std::vector<int>& refs = volume ? pf.mesh.triangle_ref : pf.mesh.edge_ref;
    const std::set<int> present(refs.begin(), refs.end());
    for (size_t k = 0; k < pf.problem.bcs.size(); ++k)
      if (!present.count(pf.problem.bcs[k].ref))
        r.fail("boundary[" + std::to_string(k) + "].ref",
               "no boundary " + std::string(volume ? "triangle" : "edge") + " of the mesh has ref " +
                   std::to_string(pf.problem.bcs[k].ref));
  }
  if (j.contains("supg")) {
    const std::string s = j["supg"].is_string() ? j["supg"].get<std::string>() : "";
    if (s == "auto") pf.problem.supg = SupgMode::kAuto;
    else if (s == "on") pf.problem.supg = SupgMode::kOn;
    else if (s == "off") pf.problem.supg = SupgMode::kOff;
    else r.fail("supg", "expected \"auto\", \"on\" or \"off\"");
  }
  if (j.contains("adapt")) read_loop(r, j["adapt"], pf.loop);
  if (j.contains("exact")) {
    if (!j["exact"].is_string()) r.fail("exact", "expected an expression string");
    pf.exact = j["exact"].get<std::string>();
    try {
      (void)Expression::parse(*pf.exact);
    } catch (const InputError& e) {
      r.fail("exact", first_line(e.what()));
    }
  }
  return pf;
}

}  // namespace aniso
