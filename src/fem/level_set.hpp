#pragma once
/// P1 level sets on planar triangle meshes and tetrahedral meshes: the region φ < 0, its area
/// (volume in 3D), re-initialisation to a signed distance, the mass correction, and the shape
/// error against an exact level set (issue 16).
///
/// Convention: the enclosed region is {φ < 0} (inside negative); a vertex with φ = 0 counts as
/// outside, so every triangle is either uncut, or cut with its zero set a segment between two of
/// its edges (a tetrahedron: a triangle, or a quadrilateral across four edges). Everything here
/// is exact for the P1 field (areas and volumes by clipping the linear function in each cell), so
/// areas and errors measure the discrete interface, not a sampling of it. "Area" in the names
/// below is the measure of the cells: the volume on a tetrahedral mesh.
#include <vector>

#include "expr/expr.hpp"
#include "mesh/mesh.hpp"

namespace aniso {

/// The fraction of a triangle where the linear function with vertex values (a, b, c) is < 0.
double negative_fraction(double a, double b, double c);

/// The fraction of a tetrahedron where the linear function with vertex values (a, b, c, d) is < 0.
double negative_fraction(double a, double b, double c, double d);

/// The measure of {φ < 0} of the P1 field φ (n_vertices values): its area on a planar triangle
/// mesh, its volume on a tetrahedral mesh.
double enclosed_measure(const Mesh& mesh, const std::vector<double>& phi);

/// The zero set of φ on a planar mesh: one segment (x0, y0, x1, y1) per cut triangle, stride 4.
std::vector<double> zero_segments(const Mesh& mesh, const std::vector<double>& phi);

/// The zero set of φ on a tetrahedral mesh: triangles (x0 y0 z0 x1 ... z2, stride 9), one per
/// tetrahedron cut off a corner, two per tetrahedron cut across (a quadrilateral).
std::vector<double> zero_triangles(const Mesh& mesh, const std::vector<double>& phi);

/// The distance from every vertex of `mesh` to the nearest of the segments (x0, y0, x1, y1;
/// stride 4), capped at `cap` (every vertex farther gets cap), by a bucket grid of cap-wide cells.
/// Throws InputError for cap ≤ 0.
std::vector<double> distances_to_segments(const Mesh& mesh, const std::vector<double>& segments, double cap);

/// The same in space: from every vertex of a 3D mesh to the nearest of the triangles (stride 9).
std::vector<double> distances_to_triangles(const Mesh& mesh, const std::vector<double>& triangles, double cap);

/// Re-initialisation: φ replaced by the signed distance to its own zero set (the segments of
/// zero_segments; in 3D the triangles of zero_triangles), capped at ±band (|φ| beyond band carries no information the interface metric
/// or the transport needs, and the cap keeps the search local). The sign of every vertex is kept.
/// Where the zero set is straight and φ linear across it, the new P1 zero set is the old one;
/// where it bends, a vertex of a cut triangle gets its distance to the bent polyline, which moves
/// the zero set by O(h²κ) — the mass correction (shift_to_area) restores the area after. Where
/// the zero set meets the domain's boundary, the vertices near its end get their distance to the
/// end point, which bends the zero set in the cut triangles there.
/// On a tetrahedral mesh the distances are propagated through the mesh from the cut cells (each
/// vertex tries its neighbours' closest triangles, in order of distance) rather than searched in a
/// grid, whose cost grows as the cube of the band in cells: a distance to a triangle of the zero
/// set, exact where a vertex's closest triangle is one of its neighbours'.
/// Returns the number of pieces of the zero set. Throws InputError for band ≤ 0 or a wrong size.
Index redistance(const Mesh& mesh, std::vector<double>& phi, double band);

/// The mass correction: φ ← φ + c with the constant c (found by bisection to 1e-12 of the area)
/// that makes enclosed_measure equal `area`. For a signed distance it moves the interface by −c
/// along its normal, uniformly: a global correction, not a local one. Returns c (0 when the area
/// already matches or no shift within ±band can reach it: then φ is left as it is).
double shift_to_area(const Mesh& mesh, std::vector<double>& phi, double area, double band);

struct ShapeErrorOptions {
  /// Sub-cell size of the integration near the interfaces (length): the exact level set is
  /// linearised on sub-triangles (sub-tetrahedra) of about this size. 0: 1/2000 (in 3D 1/400) of
  /// the bounding box's diagonal.
  double sample_size = 0.0;
  int max_subdivision = 64;  ///< sub-triangles per side of a triangle, at most
  int max_depth_3d = 3;      ///< midpoint refinements of a tetrahedron (8 children each), at most
};

/// The L1 shape error ∫ |H(φ_h) − H(φ_exact)|, H the indicator of the negative side: the area
/// of the symmetric difference of the discrete region {φ_h < 0} and the exact one
/// {exact(x, y) < 0}. Triangles away from both zero sets (|exact| at the centroid above twice
/// the triangle's size times |∇exact|, and φ_h of one sign) count whole; the others are
/// subdivided and, on each sub-triangle, both functions are linear (φ_h exactly, `exact`
/// linearised at the sub-vertices) and the two half-planes clipped.
double shape_error_l1(const Mesh& mesh, const std::vector<double>& phi, const Expression& exact,
                      const ShapeErrorOptions& options = {});

}  // namespace aniso
