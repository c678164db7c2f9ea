#pragma once
/// Gmsh .msh files: read MSH 4.1 and 2.2 (ASCII and binary), write MSH 4.1 or 2.2 (ASCII).
///
/// Elements kept: points (type 15, their nodes are tagged kTagCorner and get the point's ref as
/// vertex ref), lines (1), triangles (2), tetrahedra (4). Other element types are skipped with one
/// warning per type. Refs are the physical tags; when the file has no physical group at all
/// (neither a $PhysicalNames section nor a physical tag on any entity / element) they are the
/// elementary entity tags. Node tags may be sparse or unordered: they are mapped to 0-based
/// indices in the order of the file. A mesh whose z coordinates are all 0 and that has no
/// tetrahedra is read as 2D.
///
/// $NodeData blocks become VertexFields: 1 component -> scalar; 3 -> vector (x y in 2D); 9 -> a
/// tensor (metric), symmetrized ((a_ij + a_ji) / 2) and stored as the lower triangle of
/// core/vec.hpp (2D: the upper-left 2x2 block). Other component counts are skipped with a
/// warning. Every vertex must have a value.
///
/// MSH 4.0 and 3.0 are refused with a message saying how to convert. Bad input throws
/// InputError naming the file, the line (ASCII) or byte offset (binary) and the problem.
#include <string>
#include <vector>

#include "mesh/mesh.hpp"

namespace aniso {

/// The physical group write_gmsh puts the elements of ref 0 in (readers such as meshio need a
/// physical tag on every element block once there is one); read back as ref 0.
inline constexpr const char* kUnreferencedGroup = "aniso:ref0";

struct GmshFile {
  Mesh mesh;
  std::vector<VertexField> fields;       ///< one per $NodeData block, in file order
  std::vector<std::string> field_names;  ///< the first string tag of each block ("" if none)
};

GmshFile read_gmsh(const std::string& path, std::vector<std::string>* warnings = nullptr);

/// Writes ASCII MSH `version` 41 (4.1) or 22 (2.2, the version MMG reads), whole (temporary file
/// + rename). One elementary entity per (dimension, ref), with physical tag = ref, named by
/// mesh.ref_names (else "ref<N>"); the elements of ref 0 in a group of their own named
/// kUnreferencedGroup (a free tag); corners as point elements. Physical names are read back
/// into mesh.ref_names. Vertex refs other than corners' are not representable and are
/// dropped. Fields: scalar -> 1 component, vector -> 3 (z = 0 in 2D), tensor -> 9 (full
/// symmetric 3x3, zero-padded in 2D); `field_names` may be shorter than `fields`
/// (default names "field<i>").
void write_gmsh(const std::string& path, const Mesh& mesh,
                const std::vector<VertexField>& fields = {}, int version = 41,
                const std::vector<std::string>& field_names = {});

}  // namespace aniso
