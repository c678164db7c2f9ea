// aniso.solve: `aniso solve` on a problem given as a dictionary (the problem file's JSON,
// docs/problems.md), optionally on a Mesh of the caller's: the steady solve → recover → adapt
// loop, the level-set transport, the wave and heat equations.
#include <nlohmann/json.hpp>

#include "aniso/report.hpp"
#include "bind.hpp"
#include "convert.hpp"
#include "core/error.hpp"
#include "pipeline/problem_file.hpp"
#include "pipeline/solve_loop.hpp"
#include "pipeline/transport_loop.hpp"
#include "pipeline/wave_loop.hpp"

namespace aniso::py {

namespace {

ProblemFile read_problem(pyb::handle problem, pyb::handle mesh) {
  if (pyb::isinstance<pyb::str>(problem)) {
    if (!mesh.is_none()) throw InputError("mesh", 0, "a problem file names its own mesh: give the problem as a dict to pass a Mesh");
    return read_problem_file(problem.cast<std::string>());
  }
  if (!pyb::isinstance<pyb::dict>(problem)) throw InputError("problem", 0, "expected a dict (the problem file's JSON) or a file name");
  nlohmann::json j = to_json(problem);
  if (mesh.is_none()) return read_problem_text(j.dump(), "problem");
  const Mesh& m = mesh.cast<const Mesh&>();
  if (j.contains("mesh")) throw InputError("mesh", 0, "given twice: in the problem and as mesh=");
  // checked as a grid of the same kind, then replaced by the caller's mesh, which the solvers
  // check themselves
  j["mesh"] = m.n_tetrahedra() > 0 ? nlohmann::json{{"cube", 1}} : nlohmann::json{{"square", 1}};
  ProblemFile pf = read_problem_text(j.dump(), "problem");
  pf.mesh = m;
  return pf;
}

pyb::array_t<double> values(std::vector<double> v) {
  const pyb::ssize_t n = static_cast<pyb::ssize_t>(v.size());
  return give(std::move(v), {n});
}

pyb::tuple solve(pyb::handle problem, pyb::handle mesh, const pyb::kwargs& kw) {
  ProblemFile pf = read_problem(problem, mesh);
  Options o(kw, "solve");
  pyb::object progress;
  o.callable("progress", &progress);
  o.number("target", pf.wave ? &pf.wave_adapt.target : &pf.loop.target);
  o.integer("cycles", &pf.loop.cycles);
  std::string method;
  o.text("method", &method, {"metric", "hde"});
  if (method == "metric") pf.loop.method = AdaptMethod::kMetric;
  if (method == "hde") pf.loop.method = AdaptMethod::kHde;
  o.flag("moving_nodes", &pf.interface.moving_nodes);
  o.integer("remesh_every", pf.wave ? &pf.wave_adapt.every : &pf.interface.every);
  o.finish();
  // progress(kind, record) with the GIL, after each cycle or step: a dict of that cycle's figures
  auto call = [&progress](const char* kind, nlohmann::json record) {
    pyb::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) throw pyb::error_already_set();
    if (progress) progress(kind, to_python(record));
  };
  if (pf.transport) {
    TransportCallbacks cb;
    cb.on_step = [&](const TransportStep& s) {
      call("step", {{"step", s.step}, {"t", s.t}, {"vertices", s.vertices}, {"area", s.area}, {"remeshed", s.remeshed}});
    };
    TransportResult r;
    {
      pyb::gil_scoped_release nogil;
      r = run_transport(pf.mesh, *pf.transport, pf.interface, cb);
    }
    pyb::object report = to_python(cli::transport_report_json(pf, r));
    pyb::list phis;
    for (std::vector<double>& phi : r.phi) phis.append(values(std::move(phi)));
    return pyb::make_tuple(std::move(r.mesh), phis.size() == 1 ? pyb::object(phis[0]) : pyb::object(phis), report);
  }
  if (pf.wave) {
    WaveCallbacks cb;
    cb.on_step = [&](const WaveStepStats& s) {
      call("step", {{"step", s.step}, {"t", s.t}, {"vertices", s.vertices}, {"energy", s.energy}, {"remeshed", s.remeshed}});
    };
    WaveResult r;
    double l2 = -1, reference_seconds = 0;
    {
      pyb::gil_scoped_release nogil;
      r = run_wave(pf.mesh, *pf.wave, pf.wave_adapt, cb);
      if (pf.reference) {
        WaveAdaptSpec fixed;
        fixed.every = 0;
        const WaveResult ref = run_wave(*pf.reference, *pf.wave, fixed);
        l2 = relative_l2_difference(r.mesh, r.state.u, ref.mesh, ref.state.u);
        reference_seconds = ref.seconds;
      }
    }
    pyb::object report = to_python(cli::wave_report_json(pf, r, l2, reference_seconds));
    return pyb::make_tuple(std::move(r.mesh), values(std::move(r.state.u)), report);
  }
  SolveLoopResult r;
  {
    pyb::gil_scoped_release nogil;
    r = solve_adapt_loop(pf, [&](const SolveCycle& c) {
      call("cycle", {{"cycle", c.cycle}, {"elements", c.elements}, {"vertices", c.vertices}, {"requested", c.requested}});
    });
  }
  pyb::object report = to_python(cli::solve_report_json(pf, r));
  return pyb::make_tuple(std::move(r.mesh), values(std::move(r.u)), report);
}

}  // namespace

void bind_solve(pyb::module_& m) {
  m.def("solve", &solve, pyb::arg("problem"), pyb::arg("mesh") = pyb::none(), R"(Solves a problem and adapts its mesh.

solve(problem, mesh=None, **overrides) -> (Mesh, u, report)

problem: a dict with the keys of a problem file (docs/problems.md) or a problem file's name;
mesh: the Mesh to start from instead of the problem's "mesh". Overrides, as `aniso solve`:
target, cycles, method ('metric', 'hde'), moving_nodes, remesh_every; progress(kind, record) is
called after every cycle or time step. Returns the final mesh, the solution at its vertices (a
transport: its level set, a list when there are several) and the report (the keys of
`aniso solve --json`).)");
}

}  // namespace aniso::py
