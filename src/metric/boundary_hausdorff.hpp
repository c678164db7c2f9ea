#pragma once
/// Sizes along a curved boundary from the Hausdorff bound, as MMG's -hausd: a chord of length
/// h of a curve of curvature κ strays h²κ/8 from it; the unit size is h = √(2.4ε/κ), so that the
/// longest edges kept (√2 in the metric) stay within 0.6ε of the curve, the rest being left for
/// the error of the boundary's reconstruction on which new vertices go. That reconstruction is
/// the input's: a curve given by too few vertices (a circle by 16, at ε = 1e-4 of its radius 0.3)
/// is itself farther than ε from the true one, which only exact geometry can fix.
/// The curvature is the discrete boundary's own, at each of its smooth vertices:
///   2D: the circle through a vertex and its two boundary neighbours (Menger curvature);
///   3D: the largest normal curvature towards its boundary neighbours, 2 |n·(u − v)| / |u − v|²,
///       with n the vertex normal (area-weighted face normals).
///   3D ridges (edges whose faces turn by more than the ridge angle or change ref): the circle
///       through a ridge vertex and its two ridge neighbours, along the ridge.
/// Corners (the boundary or a ridge turns there by more than the ridge angle, or its refs
/// change) and straight or flat parts get no size. The size holds along the boundary only
/// (along the curve in 2D, in the tangent plane or along the ridge in 3D): across it the tensor
/// asks for nothing smaller than the mesh's extent, so its intersection with a field keeps the
/// field's normal sizes. Pure function of the mesh.
#include <vector>

#include "mesh/mesh.hpp"

namespace aniso {

struct BoundaryHausdorffOptions {
  double hausd = 0.01;       ///< ε, the largest distance of a chord from the curve
  double angle_deg = 45.0;   ///< ridge angle
  bool detect_angles = true;
};

/// Per vertex (stride sym_size(dim)) the tensor of the size above, or zeros where there is none.
/// For planar triangle meshes (dim 2) and tetrahedral meshes (dim 3, from the listed boundary
/// triangles).
std::vector<double> boundary_hausdorff_metric(const Mesh& mesh, const BoundaryHausdorffOptions& options);

/// `metric` ∩ the tensors of boundary_hausdorff_metric, in place, where there are some. Returns
/// how many vertices it shrank.
int intersect_boundary_hausdorff(const Mesh& mesh, std::vector<double>& metric, const BoundaryHausdorffOptions& options);

}  // namespace aniso
