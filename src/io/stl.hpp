#pragma once
/// STL files (read): ASCII ("solid ... facet normal ... outer loop vertex x y z ... endsolid") and
/// binary (80-byte header, a 32-bit count, 50 bytes per triangle). Vertices with exactly the same
/// coordinates are merged (STL lists each triangle's three corners on their own); the facet
/// normals are ignored (the triangles' order gives the orientation). Each `solid` of an ASCII
/// file gets its own ref (1, 2, ...); a binary file is ref 1. The result is a triangle mesh of
/// dimension 3 (a surface). Bad input throws InputError naming the file, the line (ASCII) or byte
/// offset (binary) and the problem.
#include <string>

#include "mesh/mesh.hpp"

namespace aniso {

Mesh read_stl(const std::string& path);

}  // namespace aniso
