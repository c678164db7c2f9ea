#pragma once
/// FreeFEM's (and BAMG's) own .msh format, as `savemesh(Th, "x.msh")` writes it: a header line
/// "nv nt nbe", then nv lines "x y label", nt lines "i j k label" (triangles, 1-based), nbe lines
/// "i j label" (boundary edges). Read only: planar triangle meshes, labels as refs. A .msh file
/// that does not start with "$MeshFormat" is read as this format (read_mesh).
#include <string>

#include "mesh/mesh.hpp"

namespace aniso {

/// True when `path` looks like a FreeFEM .msh (its first token is a number, not "$MeshFormat").
bool is_freefem_msh(const std::string& path);

/// Reads a FreeFEM .msh. Throws InputError naming the file, the line and the problem.
Mesh read_freefem_msh(const std::string& path);

}  // namespace aniso
