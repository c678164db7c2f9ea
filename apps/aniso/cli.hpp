#pragma once
/// Shared pieces of the `aniso` command line: exit codes, MMG spellings, reading inputs,
/// printing summaries.
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/log.hpp"
#include "mesh/mesh.hpp"

namespace aniso {
struct AdaptToMetricOptions;  // adapt/adapt_to_metric.hpp
struct SurfaceAdaptOptions;   // adapt/adapt_surface.hpp
}  // namespace aniso

namespace aniso::cli {

/// Exit codes, documented in the README.
enum ExitCode : int {
  kDone = 0,        ///< done
  kUnmet = 1,       ///< outputs written, but the targets were not fully met (reason printed)
  kBadInput = 2,    ///< bad input or usage: nothing written
  kInternal = 3,    ///< internal failure: nothing written
};

/// Rewrites MMG's single-dash options into Aniso's (-sol/-met → --metric, -out → -o, -in → the
/// input, -hmin/-hmax/-hsiz/-hgrad/-hausd → --..., -ar → --angle, -nr → --no-angle, -noinsert,
/// -optim, …), so that an mmg2d_O3/mmg3d_O3 command line works after `aniso adapt`. Options that
/// match what Aniso always does are dropped; the others are refused by name (InputError), as is
/// any other single-dash word, which the parser would otherwise read as bundled one-letter flags.
std::vector<std::string> translate_mmg_arguments(const std::vector<std::string>& args);

/// A command: its subcommand in the CLI11 app and what runs it once parsed.
struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

Command add_adapt(CLI::App& root);
Command add_stats(CLI::App& root);
Command add_convert(CLI::App& root);
Command add_render(CLI::App& root);
Command add_demo(CLI::App& root);
Command add_generate(CLI::App& root);
Command add_metric(CLI::App& root);
Command add_error(CLI::App& root);
Command add_hde(CLI::App& root);
Command add_solve(CLI::App& root);
Command add_compare(CLI::App& root);

/// x as %g: how options and sizes are quoted back to the user.
std::string number(double x);

/// Prints a reader's warnings about `path`, naming the file once.
void warn_about(const Log& log, const std::string& path, const std::vector<std::string>& warnings);

/// Reads a mesh by extension, printing reader warnings to stderr at verbosity ≥ 1.
Mesh load_mesh(const std::string& path, const Log& log);

/// The metric for `mesh`: from `metric_path`, or the file MMG would pick (in.solb, then in.sol)
/// when it is empty. Returns stride sym_size(dim) values; `used_path` gets the file read, or "".
/// With no file at all, an isotropic metric of size `fallback_h` when it is finite, else
/// InputError. With `no_file`, no file is read: the isotropic metric of size `fallback_h`.
std::vector<double> load_metric(const Mesh& mesh, const std::string& mesh_path, const std::string& metric_path,
                                double fallback_h, const Log& log, std::string* used_path, bool no_file = false);

/// A triangle mesh of Dimension 3 whose vertices all lie in one plane z = c (Gmsh writes a 2D
/// geometry so in .mesh): the planar mesh it is, to adapt as one and write back in 3D.
struct FlatMesh {
  bool flat = false;
  double z = 0;
  bool flipped = false;  ///< its triangles turned clockwise in the xy plane (seen from -z)
  Mesh mesh;             ///< the planar mesh (dim 2, counter-clockwise), when flat
};
FlatMesh flatten_if_planar(const Mesh& mesh);
/// A planar mesh back in the plane z = f.z, its triangles turned as the original's.
Mesh unflatten(const FlatMesh& f, const Mesh& planar);
/// 3D tensors (m11 m12 m22 m13 m23 m33) → their xy block (m11 m12 m22), per vertex.
std::vector<double> planar_block(const std::vector<double>& m6);
/// 2D tensors → 3D ones with the larger in-plane entry along z (a size no edge uses).
std::vector<double> with_normal_size(const std::vector<double>& m3);

/// The options of a surface's adaptation from adapt's (`aniso adapt SURF.mesh`, Python's adapt
/// on a surface): the Hausdorff bound absolute when given (else hausd_rel times the bounding-box
/// diagonal), the gradation only when given (else the surface's own default).
SurfaceAdaptOptions surface_adapt_options(const AdaptToMetricOptions& opt, const std::string& surface, bool hausd_given,
                                          double hausd_rel, bool hgrad_given, bool iso);

/// `out.mesh` → `out.sol` (and `.meshb` → `.solb`, `.msh` → "": the metric goes inside).
std::string sibling_sol_path(const std::string& mesh_path);

}  // namespace aniso::cli
