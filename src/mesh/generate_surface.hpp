#pragma once
/// Closed triangulated surfaces, consistently oriented with outward normals: the start meshes of
/// the surface tests and of `aniso generate torus|sphere|cylinder`.
#include "mesh/mesh.hpp"

namespace aniso {

/// The torus of radii R (centre circle) and r (tube) around the z axis: nu × nv vertices on the
/// parametric grid ((R + r cos v) cos u, (R + r cos v) sin u, r sin v), two triangles per cell.
Mesh torus_surface(double R, double r, int nu, int nv);
/// The sphere of radius `radius` at the origin: the cube's six faces, n × n squares each, two
/// triangles per square, projected radially (no pole, no sliver).
Mesh sphere_surface(double radius, int n);
/// The closed cylinder of radius `radius` around the z axis from z = 0 to z = height, with flat
/// caps: n_around vertices per ring, n_along rings on the side, n_radial rings on each cap
/// around its centre. Side triangles ref 1, bottom cap 2, top cap 3 (so the rims are ridges by
/// their refs, and by their angle).
Mesh cylinder_surface(double radius, double height, int n_around, int n_along, int n_radial);

}  // namespace aniso
