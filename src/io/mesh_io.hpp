#pragma once
/// File-format dispatch by extension, and outputs that appear whole or not at all.
///
/// Extensions are matched case-insensitively. Every writer in src/io already writes to a
/// temporary file beside the destination and renames it at the end, so a single output is never
/// seen half written. OutputBatch extends that to several files: a command that writes
/// mesh + sol + vtu either leaves all of them or none.
///
/// This is the front door of src/io: it also brings the Medit solution API (write_medit_sol,
/// metric_field) and InputError, which every function here throws on bad input.
#include <string>
#include <utility>
#include <vector>

#include "core/error.hpp"
#include "io/medit.hpp"
#include "mesh/mesh.hpp"

namespace aniso {

/// .mesh / .meshb (Medit) or .msh (Gmsh; its $NodeData are ignored here, see read_fields).
/// Another extension: InputError naming the file.
Mesh read_mesh(const std::string& path, std::vector<std::string>* warnings = nullptr);

/// Vertex fields for `mesh`: .sol / .solb (Dimension and count checked against the mesh) or
/// .msh ($NodeData; the file's node count and dimension must match the mesh).
std::vector<VertexField> read_fields(const std::string& path, const Mesh& mesh,
                                     std::vector<std::string>* warnings = nullptr);

/// .mesh / .meshb (Medit), .msh (Gmsh 4.1 ASCII) or .vtu (VTK, cell refs only).
void write_mesh(const std::string& path, const Mesh& mesh);

/// The same, with the vertex metric (stride sym_size(mesh.dim)) inside when the format holds one
/// (.msh: a $NodeData "metric", which read_fields and `aniso adapt` read back); for the others
/// the mesh alone, the metric going to the .sol beside it.
void write_mesh_with_metric(const std::string& path, const Mesh& mesh, const std::vector<double>& metric);

/// MMG's rule for the metric of `in.mesh` (or .meshb / .msh): `in.solb` if it exists, else
/// `in.sol` if it exists, else "".
std::string default_metric_path(const std::string& mesh_path);

/// Throws InputError if `output` names the same file as `input` (so an input is never
/// overwritten, even through another spelling of its path or a link).
void check_output_is_not_input(const std::string& output, const std::string& input);

/// Several outputs written all or nothing.
///
///   OutputBatch batch;
///   write_medit_mesh(batch.add("out.mesh"), mesh);
///   write_medit_sol(batch.add("out.sol"), 2, fields);
///   batch.commit();   // renames both; without it (an exception) neither file appears
///
/// add() returns a temporary path in the destination's directory with the same extension, so the
/// writers' dispatch on the extension still works. The destructor removes the temporaries of an
/// uncommitted batch. commit() renames in the order of add(); a rename failing during commit
/// (permissions changed meanwhile) throws InputError and removes the remaining temporaries.
class OutputBatch {
 public:
  OutputBatch() = default;
  ~OutputBatch();
  OutputBatch(const OutputBatch&) = delete;
  OutputBatch& operator=(const OutputBatch&) = delete;

  /// Registers `final_path` and returns where to write it. The same path twice: InputError.
  std::string add(const std::string& final_path);
  /// Moves every output to its final path. Each registered output must have been written.
  void commit();

 private:
  std::vector<std::pair<std::string, std::string>> entries_;  ///< (final, temporary)
  std::vector<int> slots_;                                    ///< in the temporaries' registry
  bool committed_ = false;
};

/// Before any work: InputError (naming `path`) unless its directory exists and is writable,
/// `path` is not a directory, and (when `extensions` is not empty) it ends in one of them.
void check_output_path(const std::string& path, const std::vector<std::string>& extensions = {});

}  // namespace aniso
