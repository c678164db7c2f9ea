#pragma once
/// Problem files of `aniso solve`: a JSON description of a steady convection–diffusion–reaction
/// problem on a planar triangle mesh or a tetrahedral mesh and of the adaptation loop around it
/// (docs/problems.md).
///
///   {
///     "name": "two boundary layers",
///     "mesh": {"square": 20}                      // or {"box": [x0, y0, x1, y1], "n": [nx, ny]},
///                                                 // {"cube": 10}, {"box": [6 numbers], "n": [3]}
///                                                 // or "start.mesh" (relative to this file)
///     "equation": {"mu": 1e-3, "beta": [1, 1], "sigma": 0, "f": "..."},   // numbers or expressions
///     "boundary": [{"ref": 1, "dirichlet": 0}, {"ref": 2, "neumann": 0}, ...],
///     "supg": "auto",                             // "on", "off"
///     "adapt": {"method": "metric", "target": 4400, "cycles": 8, "norm": 2, "hgrad": 1.3,
///               "hmin": 0, "hmax": 0.25, "area_ratio": 4},        // method "hde" for HDE
///     "exact": "..."                              // optional: e_tot is measured against it
///   }
///
/// A transport problem has "transport", "interface" and "output" sections in place of
/// "equation", "boundary", "supg", "adapt" and "exact":
///
///   "transport": {"phi": "sqrt((x-50)^2+(y-75)^2)-15", "velocity": ["...", "..."], "dt": 7.85,
///                 "t_end": 628, "substeps": 4, "reinit_every": 1, "mass_correction": true,
///                 "exact": "..."},                 // φ at t_end, optional
///   "interface": {"every": 1, "width": 0.5, "layers": 4, "hmax": 5, "hmin": 0,
///                 "curvature_error": 0.002, "band": 0, "initial_cycles": 4,
///                 "moving_nodes": false},
///   "output": {"save_every": 10}
///
/// A wave problem has "wave", "adapt" (the windows), "reference" and "output":
///
///   "wave": {"c": 1, "f": "...", "dt": 0.005, "t_end": 1, "source_resolution": 0.005},
///   "adapt": {"every": 5, "target": 8000, "norm": 2, "hmin": 0, "hmax": 0.05, "hgrad": 1.5,
///             "predict_every": 1},
///   "reference": {"square": 512}                // a fixed mesh, solved alongside
///
/// Unknown keys are errors (a misspelt key would otherwise silently do nothing).
#include <optional>
#include <string>

#include "fem/problem.hpp"
#include "mesh/mesh.hpp"
#include "pipeline/transport_loop.hpp"
#include "pipeline/wave_loop.hpp"

namespace aniso {

enum class AdaptMethod { kMetric, kHde };

struct LoopSpec {
  AdaptMethod method = AdaptMethod::kMetric;
  double target = 4000;   ///< elements
  int cycles = 8;
  double norm = 2.0;      ///< L^p of the Hessian metric
  double hgrad = 1.3;
  double hmin = 0.0;
  double hmax = 0.0;      ///< 0: the bounding box's extent
  double strength = 0.05;  ///< HDE's s0 when area_ratio is 0 (giving "strength" sets it so)
  double area_ratio = 4;   ///< HDE's κ: s0 chosen so that the lifted area is κ |Ω|
  double scale = 0.0;     ///< HDE's s (> 0 overrides the normalised strength)
};

struct ProblemFile {
  std::string path, name;
  Mesh mesh;
  Problem problem;
  LoopSpec loop;
  std::optional<std::string> exact;  ///< the exact solution's expression text
  /// A time-dependent level-set transport (the "transport" section) instead of the steady
  /// problem: then `problem`, `loop` and `exact` are unused and `interface` says how the mesh
  /// follows the interface.
  std::optional<TransportSpec> transport;
  InterfaceSpec interface;
  int save_every = 0;  ///< "output": {"save_every": k}: a time-series frame every k steps (0: none)
  /// The wave equation (the "wave" section) with its windows ("adapt" read as WaveAdaptSpec) and
  /// an optional fixed reference mesh ("reference", a mesh spec) for the relative L2 difference.
  std::optional<WaveSpec> wave;
  WaveAdaptSpec wave_adapt;
  std::optional<Mesh> reference;
};

/// Reads and validates a problem file. Throws InputError naming the file and the key.
ProblemFile read_problem_file(const std::string& path);
/// The same from the file's text (the Python module's dictionaries): `path` names it in
/// messages and its folder is where relative mesh paths start ("" or a bare name: the current
/// folder).
ProblemFile read_problem_text(const std::string& text, const std::string& path);

}  // namespace aniso
