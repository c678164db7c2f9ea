#pragma once
/// Code-built meshes for tests, with known topology.
#include <string>
#include <vector>

#include "mesh/generate.hpp"
#include "mesh/measure.hpp"  // planar_area
#include "mesh/mesh.hpp"

namespace aniso::testing {

/// The unit square split along its diagonal (0,0)-(1,1): 4 vertices, 2 triangles, 4 boundary
/// edges with refs 1..4, corners tagged.
Mesh two_triangles();

/// The isotropic metric of size h at every vertex (stride 3).
std::vector<double> isotropic_metric(const Mesh& mesh, double h);

/// The unit cube grid (n³ cubes of 6 tetrahedra) with its inner vertices moved at random by up
/// to a fifth of a cell: a valid mesh that is not Delaunay.
Mesh jiggled_cube(int n, unsigned seed);

/// A fresh temporary directory for a test, removed when the test binary exits normally.
std::string temp_dir(const std::string& name);

}  // namespace aniso::testing
