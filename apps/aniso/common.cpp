#include <cmath>
#include <cstdio>
#include <filesystem>

#include "cli.hpp"
#include "core/error.hpp"
#include "io/mesh_io.hpp"

namespace aniso::cli {

void warn_about(const Log& log, const std::string& path, const std::vector<std::string>& warnings) {
  // the readers' warnings name the file (and line) already: not twice
  for (const auto& w : warnings) log.warn(w.rfind(path, 0) == 0 ? w : path + ": " + w);
}

Mesh load_mesh(const std::string& path, const Log& log) {
  std::vector<std::string> warnings;
  Mesh m = read_mesh(path, &warnings);
  warn_about(log, path, warnings);
  return m;
}

std::vector<double> load_metric(const Mesh& mesh, const std::string& mesh_path, const std::string& metric_path,
                                double fallback_h, const Log& log, std::string* used_path, bool no_file) {
  const int d = mesh.dim;
  const size_t stride = static_cast<size_t>(d * (d + 1) / 2);
  std::string path = no_file ? std::string() : metric_path.empty() ? default_metric_path(mesh_path) : metric_path;
  // a .msh may carry its metric inside ($NodeData with 9 components, as adapt -o x.msh writes it)
  if (path.empty() && !no_file && metric_path.empty() && std::filesystem::path(mesh_path).extension() == ".msh") {
    std::vector<std::string> ignored;
    for (const VertexField& f : read_fields(mesh_path, mesh, &ignored))
      if (f.kind == VertexField::kTensor) {
        if (used_path) *used_path = mesh_path + " ($NodeData)";
        return f.values;
      }
  }
  if (path.empty()) {
    if (!std::isfinite(fallback_h) || !(fallback_h > 0))
      throw InputError(mesh_path, 0, "no metric: give --metric FILE (or IN.sol beside the mesh), or --hmax H");
    std::vector<double> m(stride * mesh.n_vertices(), 0.0);
    for (Index v = 0; v < mesh.n_vertices(); ++v)
      for (int i = 0; i < d; ++i) m[stride * v + (i * (i + 3)) / 2] = 1.0 / (fallback_h * fallback_h);
    if (used_path) used_path->clear();
    return m;
  }
  std::vector<std::string> warnings;
  std::vector<VertexField> fields = read_fields(path, mesh, &warnings);
  warn_about(log, path, warnings);
  if (used_path) *used_path = path;
  for (const VertexField& f : fields) {
    if (f.kind == VertexField::kTensor) return f.values;
    if (f.kind == VertexField::kScalar) {
      // an isotropic size map, as MMG reads a scalar .sol
      std::vector<double> m(stride * mesh.n_vertices(), 0.0);
      for (Index v = 0; v < mesh.n_vertices(); ++v) {
        const double h = f.values[v];
        if (!(h > 0) || !std::isfinite(h))
          throw InputError(path, 0, "vertex " + std::to_string(v + 1) + ": value " + std::to_string(h) +
                                        " is not a size (a scalar .sol is read as sizes, as MMG does: is it a solution "
                                        "field? give the metric with --metric, or --hmax)");
        for (int i = 0; i < d; ++i) m[stride * v + (i * (i + 3)) / 2] = 1.0 / (h * h);
      }
      return m;
    }
  }
  throw InputError(path, 0, "holds no scalar size or tensor metric field");
}

std::string sibling_sol_path(const std::string& mesh_path) {
  const std::filesystem::path p(mesh_path);
  const std::string ext = p.extension().string();
  if (ext == ".mesh") return std::filesystem::path(p).replace_extension(".sol").string();
  if (ext == ".meshb") return std::filesystem::path(p).replace_extension(".solb").string();
  return "";
}

}  // namespace aniso::cli
