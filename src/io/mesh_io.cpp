#include "io/mesh_io.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "core/error.hpp"
#include "io/freefem.hpp"
#include "io/gmsh.hpp"
#include "io/medit.hpp"
#include "io/output.hpp"
#include "io/reader.hpp"
#include "io/stl.hpp"
#include "io/temporaries.hpp"
#include "io/vtu.hpp"

namespace aniso {

namespace fs = std::filesystem;

Mesh read_mesh(const std::string& path, std::vector<std::string>* warnings) {
  const std::string ext = io_detail::extension_of(path);
  if (ext == ".mesh" || ext == ".meshb") return read_medit_mesh(path, warnings);
  if (ext == ".msh") return is_freefem_msh(path) ? read_freefem_msh(path) : read_gmsh(path, warnings).mesh;
  if (ext == ".stl") return read_stl(path);
  throw InputError(path, 0,
                   "unknown mesh file extension '" + ext + "' (expected .mesh, .meshb, .msh or .stl)");
}

std::vector<VertexField> read_fields(const std::string& path, const Mesh& mesh,
                                     std::vector<std::string>* warnings) {
  const std::string ext = io_detail::extension_of(path);
  if (ext == ".sol" || ext == ".solb") return read_medit_sol(path, mesh.dim, mesh.n_vertices(), warnings);
  if (ext == ".msh") {
    if (is_freefem_msh(path)) return {};  // FreeFEM's format holds no fields
    GmshFile g = read_gmsh(path, warnings);
    if (g.mesh.n_vertices() != mesh.n_vertices())
      throw InputError(path, 0, "has " + std::to_string(g.mesh.n_vertices()) +
                                    " nodes but the mesh has " +
                                    std::to_string(mesh.n_vertices()) + " vertices");
    if (g.mesh.dim != mesh.dim)
      throw InputError(path, 0, "is a " + std::to_string(g.mesh.dim) + "D mesh, the mesh is " +
                                    std::to_string(mesh.dim) + "D");
    return std::move(g.fields);
  }
  throw InputError(path, 0,
                   "unknown field file extension '" + ext + "' (expected .sol, .solb or .msh)");
}

void write_mesh(const std::string& path, const Mesh& mesh) {
  const std::string ext = io_detail::extension_of(path);
  if (ext == ".mesh" || ext == ".meshb") return write_medit_mesh(path, mesh);
  if (ext == ".msh") return write_gmsh(path, mesh, {}, 41);
  if (ext == ".vtu") return write_vtu(path, mesh);
  throw InputError(path, 0,
                   "unknown output extension '" + ext + "' (expected .mesh, .meshb, .msh or .vtu)");
}

void write_mesh_with_metric(const std::string& path, const Mesh& mesh, const std::vector<double>& metric) {
  if (io_detail::extension_of(path) != ".msh") return write_mesh(path, mesh);
  VertexField f;
  f.kind = VertexField::kTensor;
  f.ncomp = field_components(VertexField::kTensor, mesh.dim);
  f.values = metric;
  write_gmsh(path, mesh, {f}, 41, {"metric"});
}

std::string default_metric_path(const std::string& mesh_path) {
  const std::string ext = io_detail::extension_of(mesh_path);
  if (ext != ".mesh" && ext != ".meshb" && ext != ".msh") return "";
  const std::string stem = mesh_path.substr(0, mesh_path.size() - ext.size());
  for (const char* candidate : {".solb", ".sol"}) {
    std::error_code ec;
    if (fs::is_regular_file(stem + candidate, ec)) return stem + candidate;
  }
  return "";
}

void check_output_is_not_input(const std::string& output, const std::string& input) {
  std::error_code ec;
  const bool same = fs::exists(output, ec) && fs::equivalent(output, input, ec);
  if (same && !ec)
    throw InputError(output, 0, "output would overwrite the input " + input);
}

OutputBatch::~OutputBatch() {
  for (int s : slots_) unregister_temporary(s);
  if (committed_) return;
  for (const auto& e : entries_) std::remove(e.second.c_str());
}

std::string OutputBatch::add(const std::string& final_path) {
  ANISO_CHECK(!committed_, "OutputBatch::add after commit");
  for (const auto& e : entries_)
    if (e.first == final_path) throw InputError(final_path, 0, "the same output is given twice");
  check_output_path(final_path);
  entries_.emplace_back(final_path, io_detail::temporary_path_for(final_path));
  slots_.push_back(register_temporary(entries_.back().second, final_path));
  return entries_.back().second;
}

void check_output_path(const std::string& path, const std::vector<std::string>& extensions) {
  if (path.empty()) throw InputError("output", 0, "empty file name");
  if (!extensions.empty()) {
    const std::string ext = io_detail::extension_of(path);
    bool known = false;
    std::string list;
    for (const std::string& e : extensions) {
      known = known || e == ext;
      list += (list.empty() ? "" : ", ") + e;
    }
    if (!known)
      throw InputError(path, 0, (ext.empty() ? std::string("no file extension") : "unknown extension '" + ext + "'") +
                                    " (expected " + list + ")");
  }
  const fs::path dir = fs::path(path).parent_path();
  const std::string d = dir.empty() ? "." : dir.string();
  std::error_code ec;
  if (!fs::is_directory(d, ec)) throw InputError(path, 0, "the directory " + d + " does not exist");
  if (access(d.c_str(), W_OK) != 0) throw InputError(path, 0, "the directory " + d + " is not writable");
  if (fs::is_directory(path, ec)) throw InputError(path, 0, "is a directory");
}

void OutputBatch::commit() {
  ANISO_CHECK(!committed_, "OutputBatch::commit twice");
  for (const auto& e : entries_) {
    std::error_code ec;
    ANISO_CHECK(fs::exists(e.second, ec), "OutputBatch: " + e.first + " was never written");
  }
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    if (std::rename(entries_[i].second.c_str(), entries_[i].first.c_str()) != 0) {
      const std::string why = std::strerror(errno);
      for (std::size_t j = i; j < entries_.size(); ++j) std::remove(entries_[j].second.c_str());
      committed_ = true;
      throw InputError(entries_[i].first, 0, "cannot move the finished output into place: " + why);
    }
  }
  committed_ = true;
}

}  // namespace aniso
