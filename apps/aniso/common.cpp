#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "adapt/adapt_surface.hpp"
#include "adapt/adapt_to_metric.hpp"
#include "cli.hpp"
#include "core/error.hpp"
#include "io/mesh_io.hpp"

namespace aniso::cli {

std::string number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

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

SurfaceAdaptOptions surface_adapt_options(const AdaptToMetricOptions& opt, const std::string& surface, bool hausd_given,
                                          double hausd_rel, bool hgrad_given, bool iso) {
  SurfaceAdaptOptions so;
  so.surface = surface;
  so.hausd = hausd_given ? opt.hausd : 0;
  so.hausd_rel = hausd_rel;
  so.hmin = opt.hmin;
  so.hmax = opt.hmax;
  so.iso = iso;
  so.angle_deg = opt.angle_deg;
  so.split_length = opt.split_length;
  so.max_aspect = opt.max_aspect;
  if (hgrad_given) so.hgrad = opt.hgrad;
  so.detect_angles = opt.detect_angles;
  so.check_each_phase = opt.check_each_phase;
  so.mesh_source = opt.mesh_source;
  so.log = opt.log;
  return so;
}

std::string sibling_sol_path(const std::string& mesh_path) {
  const std::filesystem::path p(mesh_path);
  const std::string ext = p.extension().string();
  if (ext == ".mesh") return std::filesystem::path(p).replace_extension(".sol").string();
  if (ext == ".meshb") return std::filesystem::path(p).replace_extension(".solb").string();
  return "";
}

FlatMesh flatten_if_planar(const Mesh& mesh) {
  FlatMesh f;
  if (mesh.dim != 3 || mesh.n_tetrahedra() > 0 || mesh.n_triangles() == 0) return f;
  const double z = mesh.point(0)[2];
  for (Index v = 1; v < mesh.n_vertices(); ++v)
    if (mesh.point(v)[2] != z) return f;
  f.flat = true;
  f.z = z;
  f.mesh = mesh;
  f.mesh.dim = 2;
  f.mesh.xyz.clear();
  for (Index v = 0; v < mesh.n_vertices(); ++v) f.mesh.xyz.insert(f.mesh.xyz.end(), mesh.point(v), mesh.point(v) + 2);
  // seen from +z or from -z: the plane's triangles all turn one way; planar meshes turn
  // counter-clockwise
  const Index* t = &mesh.triangles[0];
  const double* a = f.mesh.point(t[0]);
  const double *b = f.mesh.point(t[1]), *c = f.mesh.point(t[2]);
  f.flipped = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]) < 0;
  if (f.flipped)
    for (Index k = 0; k < f.mesh.n_triangles(); ++k) std::swap(f.mesh.triangles[3 * k + 1], f.mesh.triangles[3 * k + 2]);
  return f;
}

Mesh unflatten(const FlatMesh& f, const Mesh& planar) {
  Mesh m = planar;
  m.dim = 3;
  m.xyz.clear();
  for (Index v = 0; v < planar.n_vertices(); ++v) {
    const double* p = planar.point(v);
    m.xyz.insert(m.xyz.end(), {p[0], p[1], f.z});
  }
  if (f.flipped)
    for (Index k = 0; k < m.n_triangles(); ++k) std::swap(m.triangles[3 * k + 1], m.triangles[3 * k + 2]);
  return m;
}

std::vector<double> planar_block(const std::vector<double>& m6) {
  std::vector<double> m3;
  m3.reserve(m6.size() / 2);
  for (size_t v = 0; v + 5 < m6.size(); v += 6) m3.insert(m3.end(), {m6[v], m6[v + 1], m6[v + 2]});
  return m3;
}

std::vector<double> with_normal_size(const std::vector<double>& m3) {
  // the 2x2 block, and along z (where the mesh has no extent) the larger of its diagonal entries
  std::vector<double> m6;
  m6.reserve(2 * m3.size());
  for (size_t v = 0; v + 2 < m3.size(); v += 3)
    m6.insert(m6.end(), {m3[v], m3[v + 1], m3[v + 2], 0.0, 0.0, std::max(m3[v], m3[v + 2])});
  return m6;
}

}  // namespace aniso::cli
