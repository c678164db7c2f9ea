#pragma once
/// What a surface mesh must be before the engine takes it: an orientable 2-manifold, closed or
/// open, consistently oriented, without duplicate or degenerate triangles (throws InputError
/// naming `source`, the triangle (1-based, as in the file) and what is wrong).
#include <string>

#include "mesh/mesh.hpp"

namespace aniso {

void validate_surface(const Mesh& mesh, const std::string& source);

/// True when every edge of the triangles is shared by exactly two of them.
bool is_closed_surface(const Mesh& mesh);

}  // namespace aniso
