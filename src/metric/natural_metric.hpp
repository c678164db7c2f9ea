#pragma once
/// The natural metric of a mesh (Coupez 2011, "Metric construction by length distribution
/// tensor and edge based error"): the metric in which the mesh is already as unit as it can be.
///
/// At vertex i with neighbours j (the vertex graph) and edge vectors X_ij = x_j − x_i,
///   M_i = (|Γ(i)| / d) · (Σ_j X_ij ⊗ X_ij)⁻¹,
/// |Γ(i)| the number of neighbours, d the dimension. Then Σ_j X_ijᵀ M_i X_ij = tr(M_i Σ X⊗X) =
/// |Γ(i)|: the mean squared metric length of the edges at i is exactly 1, at every vertex. The
/// edge lengths are all 1 when the edge directions are "isotropic" for the metric: every
/// interior edge of an equilateral lattice or of the right-triangle grid of a square; not of the
/// Kuhn cube lattice, whose interior edges get squared lengths 7/8 and 7/6. (An edge length
/// uses both end metrics; in a uniform lattice's interior they are equal, and every formula, the
/// geometric model of length.hpp included, reduces to sqrt(eᵀMe).)
///
/// Boundary vertices use the same formula on their one-sided ring. X⊗X is even in X, so the
/// half ring still measures the edge directions present there, and the mean squared length stays
/// exactly 1; no special case (replacing the boundary metric by the interior neighbours' would
/// make boundary edges too long on graded meshes).
///
/// Thin parts (options.layers = N > 0). A vertex i is in a thin part when the boundary facets
/// at its patch (up to thin_rings rings) include two facets a, b with opposite outward normals
/// (n_a·n_b ≤ opposite_cos), material between them ((c_b − c_a)·n_a < 0 and
/// (c_a − c_b)·n_b < 0 for the centroids c: this rules out the two sides of a hole or slot), and
/// i between them along the thickness direction (so the rule does not spill over the patch
/// radius around a thin part). Facets, not vertices, because a facet's normal is exact while a
/// vertex normal at a corner is an average that pairs with anything. Each such pair gives a
/// thickness direction t = (n_a − n_b)/|n_a − n_b| and a thickness w = |(c_b − c_a)·t|, and the
/// metric gets, pair after pair,
///   M ← M + max(0, (1.25 N)²/w² − tᵀMt) t⊗t,
/// so the metric length across the part, w·sqrt(tᵀMt), is at least 1.25 N: N elements span the
/// thickness. Why the margin: a tetrahedron with unit edges in the metric spans up to one edge
/// across, and the engine's edges scatter in [0.71, 1.41]; with the length N exactly, a
/// 1 × 1 × 0.05 slab (one layer of tetrahedra) at N = 4 came out with a median tetrahedron
/// z-extent of 0.0131 (Gmsh start) and 0.0127 (Kuhn start) for the 0.0125 asked, N + ½ still
/// 0.0127 from the Kuhn start; 1.25 N gives 0.0098 (5156 tetrahedra) and under w/N for N = 1,
/// 2, 3, 6 and 0.03- and 0.1-thick slabs (tests/adapt/adapt_3d_test.cpp).
/// Why this and not "multiply the largest eigenvalue by N²": a part already meshed
/// with k ≥ 1.25 N layers is left alone (scaling would ask for k·N), the rule does not need t to be
/// an eigenvector, and it never touches thick parts, where the largest eigenvalue is no
/// thickness direction at all. The rank-one update keeps M SPD and leaves the length of every
/// vector orthogonal to t unchanged. Every pair is applied (not only the thinnest): a vertex where a thin
/// part meets a thick one sees both, and each update only raises M. Limitation: a wedge opening at less than
/// 60° (for opposite_cos = −0.5) is thin near its tip, where w → 0; bound the sizes afterwards (clip.hpp) as
/// for any metric.
#include <vector>

#include "mesh/mesh.hpp"

namespace aniso {

struct NaturalMetricOptions {
  double layers = 0;           ///< N: at least N elements across thin parts (metric length 1.25 N); 0 = none
  int thin_rings = 2;          ///< patch radius (rings) searched for opposite boundaries
  double opposite_cos = -0.5;  ///< two outward normals are opposite when n_a·n_b ≤ this
};

/// The natural metric at every vertex: n_vertices * sym_size(dim) values (Sym order,
/// 1/length²). Planar triangle meshes and tetrahedral meshes. Throws InputError for another kind
/// of mesh, a vertex in no cell, or a vertex whose edges do not span the space (degenerate
/// cells), naming the vertex 1-based.
std::vector<double> natural_metric(const Mesh& mesh, const NaturalMetricOptions& options = {});

}  // namespace aniso
