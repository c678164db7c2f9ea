// Gmsh MSH writer, ASCII 4.1 or 2.2.
//
// Entities are made from the refs: one elementary entity per (dimension, ref) for lines,
// triangles and tetrahedra, one point entity per corner. Their physical tag is the ref (ref 0:
// a free tag in a group named kUnreferencedGroup, since meshio needs a physical tag on every
// block once one has it), so that read_gmsh(write_gmsh(m)) gives the same refs back.
#include <algorithm>
#include <map>

#include "core/error.hpp"
#include "io/gmsh.hpp"
#include "io/output.hpp"

namespace aniso {

namespace {

using io_detail::OutputFile;

constexpr int kGmshType[4] = {15, 1, 2, 4};  // point, line, triangle, tetrahedron
constexpr int kNodesOf[4] = {1, 2, 3, 4};

struct Entity {
  int ref = 0;
  double lo[3] = {1e300, 1e300, 1e300};
  double hi[3] = {-1e300, -1e300, -1e300};
};

/// The elements of one kind (0 points = corners, 1 lines, 2 triangles, 3 tetrahedra).
struct KindView {
  std::vector<Index> nodes;  ///< kNodesOf[kind] per element
  std::vector<int> refs;
};

class GmshWriter {
 public:
  GmshWriter(const Mesh& m, OutputFile& out) : m_(m), out_(out) { build(); }
  void write(int version, const std::vector<VertexField>& fields,
             const std::vector<std::string>& names);

 private:
  void build();
  void point3(Index v, double* p) const {
    for (int k = 0; k < 3; ++k) p[k] = k < m_.dim ? m_.point(v)[k] : 0.0;
  }
  void coords(Index v) {
    double p[3];
    point3(v, p);
    for (int k = 0; k < 3; ++k) {
      if (k) out_.put(' ');
      out_.put_real(p[k]);
    }
  }
  void physical_names();
  void entities41();
  void nodes41();
  void elements41();
  void nodes22();
  void elements22();
  void node_data(const VertexField& f, const std::string& name);

  /// The physical tag of `ref` for entities of dimension `kind`: ref itself, and for ref 0 a
  /// free tag (unreferenced_).
  int physical(int kind, int ref) const { return ref != 0 ? ref : unreferenced_[kind]; }

  const Mesh& m_;
  OutputFile& out_;
  int unreferenced_[4] = {1, 1, 1, 1};
  KindView kinds_[4];
  std::vector<Entity> entities_[4];  ///< entity tag = position + 1
  std::vector<int> entity_of_[4];    ///< element -> entity position
};

void GmshWriter::build() {
  for (Index v = 0; v < m_.n_vertices(); ++v)
    if (m_.vertex_tags[v] & kTagCorner) {
      kinds_[0].nodes.push_back(v);
      kinds_[0].refs.push_back(m_.vertex_ref[v]);
    }
  kinds_[1] = {m_.edges, m_.edge_ref};
  kinds_[2] = {m_.triangles, m_.triangle_ref};
  kinds_[3] = {m_.tetrahedra, m_.tetrahedron_ref};
  for (int kind = 0; kind < 4; ++kind) {
    const KindView& kv = kinds_[kind];
    std::map<int, int> by_ref;
    entity_of_[kind].resize(kv.refs.size());
    for (std::size_t e = 0; e < kv.refs.size(); ++e) {
      // Points: one entity each (a Gmsh point entity is a single point).
      int pos;
      if (kind == 0) {
        pos = static_cast<int>(entities_[0].size());
        entities_[0].emplace_back();
      } else {
        const auto [it, fresh] = by_ref.emplace(kv.refs[e], static_cast<int>(entities_[kind].size()));
        if (fresh) entities_[kind].emplace_back();
        pos = it->second;
      }
      Entity& ent = entities_[kind][pos];
      ent.ref = kv.refs[e];
      entity_of_[kind][e] = pos;
      for (int j = 0; j < kNodesOf[kind]; ++j) {
        double p[3];
        point3(kv.nodes[e * kNodesOf[kind] + j], p);
        for (int k = 0; k < 3; ++k) {
          ent.lo[k] = std::min(ent.lo[k], p[k]);
          ent.hi[k] = std::max(ent.hi[k], p[k]);
        }
      }
    }
  }
  for (int kind = 0; kind < 4; ++kind) {
    int top = 0;
    for (int r : kinds_[kind].refs) top = std::max(top, r);
    unreferenced_[kind] = top + 1;
  }
  bool any = false;
  for (const auto& e : entities_) any = any || !e.empty();
  if (!any) {
    // Nodes must sit on some entity: a point entity at the origin holds them.
    Entity origin;
    for (int k = 0; k < 3; ++k) origin.lo[k] = origin.hi[k] = 0;
    entities_[0].push_back(origin);
  }
}

void GmshWriter::physical_names() {
  std::vector<std::pair<int, int>> names;  // (dim, physical)
  for (int kind = 0; kind < 4; ++kind)
    for (const Entity& e : entities_[kind]) names.emplace_back(kind, physical(kind, e.ref));
  std::sort(names.begin(), names.end());
  names.erase(std::unique(names.begin(), names.end()), names.end());
  out_.put("$PhysicalNames\n");
  out_.put_int(static_cast<long long>(names.size()));
  out_.put('\n');
  for (const auto& [dim, phys] : names) {
    out_.put_int(dim);
    out_.put(' ');
    out_.put_int(phys);
    out_.put(" \"");
    if (phys == unreferenced_[dim]) {
      out_.put(kUnreferencedGroup);
    } else {
      const auto it = m_.ref_names.find({dim, phys});
      if (it != m_.ref_names.end()) {
        out_.put(it->second);
      } else {
        out_.put("ref");
        out_.put_int(phys);
      }
    }
    out_.put("\"\n");
  }
  out_.put("$EndPhysicalNames\n");
}

void GmshWriter::entities41() {
  out_.put("$Entities\n");
  for (int kind = 0; kind < 4; ++kind) {
    if (kind) out_.put(' ');
    out_.put_int(static_cast<long long>(entities_[kind].size()));
  }
  out_.put('\n');
  for (int kind = 0; kind < 4; ++kind)
    for (std::size_t t = 0; t < entities_[kind].size(); ++t) {
      const Entity& e = entities_[kind][t];
      out_.put_int(static_cast<long long>(t) + 1);
      for (int k = 0; k < 3; ++k) {
        out_.put(' ');
        out_.put_real(e.lo[k]);
      }
      if (kind > 0)
        for (int k = 0; k < 3; ++k) {
          out_.put(' ');
          out_.put_real(e.hi[k]);
        }
      out_.put(" 1 ");
      out_.put_int(physical(kind, e.ref));
      out_.put(kind > 0 ? " 0\n" : "\n");  // no bounding entities
    }
  out_.put("$EndEntities\n");
}

void GmshWriter::nodes41() {
  const Index nv = m_.n_vertices();
  int dim = 3;
  while (dim > 0 && entities_[dim].empty()) --dim;
  out_.put("$Nodes\n1 ");
  out_.put_int(nv);
  out_.put(" 1 ");
  out_.put_int(nv);
  out_.put('\n');
  out_.put_int(dim);
  out_.put(" 1 0 ");
  out_.put_int(nv);
  out_.put('\n');
  for (Index v = 0; v < nv; ++v) {
    out_.put_int(static_cast<long long>(v) + 1);
    out_.put('\n');
  }
  for (Index v = 0; v < nv; ++v) {
    coords(v);
    out_.put('\n');
  }
  out_.put("$EndNodes\n");
}

void GmshWriter::elements41() {
  // Blocks are runs of consecutive elements on the same entity, so the element order of the
  // mesh is kept exactly (one block per entity when the elements are grouped by ref).
  long long total = 0, blocks = 0;
  for (int kind = 0; kind < 4; ++kind) {
    const std::vector<int>& ent = entity_of_[kind];
    total += static_cast<long long>(ent.size());
    for (std::size_t e = 0; e < ent.size(); ++e) blocks += (e == 0 || ent[e] != ent[e - 1]) ? 1 : 0;
  }
  out_.put("$Elements\n");
  const long long header[4] = {blocks, total, total > 0 ? 1 : 0, total};
  for (int i = 0; i < 4; ++i) {
    out_.put_int(header[i]);
    out_.put(i < 3 ? ' ' : '\n');
  }
  long long tag = 0;
  for (int kind = 0; kind < 4; ++kind) {
    const std::vector<int>& ent = entity_of_[kind];
    for (std::size_t begin = 0; begin < ent.size();) {
      std::size_t end = begin + 1;
      while (end < ent.size() && ent[end] == ent[begin]) ++end;
      out_.put_int(kind);
      out_.put(' ');
      out_.put_int(ent[begin] + 1);
      out_.put(' ');
      out_.put_int(kGmshType[kind]);
      out_.put(' ');
      out_.put_int(static_cast<long long>(end - begin));
      out_.put('\n');
      for (std::size_t e = begin; e < end; ++e) {
        out_.put_int(++tag);
        for (int j = 0; j < kNodesOf[kind]; ++j) {
          out_.put(' ');
          out_.put_int(static_cast<long long>(kinds_[kind].nodes[e * kNodesOf[kind] + j]) + 1);
        }
        out_.put('\n');
      }
      begin = end;
    }
  }
  out_.put("$EndElements\n");
}

void GmshWriter::nodes22() {
  out_.put("$Nodes\n");
  out_.put_int(m_.n_vertices());
  out_.put('\n');
  for (Index v = 0; v < m_.n_vertices(); ++v) {
    out_.put_int(static_cast<long long>(v) + 1);
    out_.put(' ');
    coords(v);
    out_.put('\n');
  }
  out_.put("$EndNodes\n");
}

void GmshWriter::elements22() {
  long long total = 0;
  for (const KindView& kv : kinds_) total += static_cast<long long>(kv.refs.size());
  out_.put("$Elements\n");
  out_.put_int(total);
  out_.put('\n');
  long long tag = 0;
  for (int kind = 0; kind < 4; ++kind) {
    const KindView& kv = kinds_[kind];
    for (std::size_t e = 0; e < kv.refs.size(); ++e) {
      out_.put_int(++tag);
      out_.put(' ');
      out_.put_int(kGmshType[kind]);
      out_.put(" 2 ");
      out_.put_int(physical(kind, kv.refs[e]));
      out_.put(' ');
      out_.put_int(entity_of_[kind][e] + 1);
      for (int j = 0; j < kNodesOf[kind]; ++j) {
        out_.put(' ');
        out_.put_int(static_cast<long long>(kv.nodes[e * kNodesOf[kind] + j]) + 1);
      }
      out_.put('\n');
    }
  }
  out_.put("$EndElements\n");
}

void GmshWriter::node_data(const VertexField& f, const std::string& name) {
  const int d = m_.dim;
  const int ncomp = f.kind == VertexField::kScalar ? 1 : f.kind == VertexField::kVector ? 3 : 9;
  out_.put("$NodeData\n1\n\"");
  out_.put(name);
  out_.put("\"\n1\n0\n3\n0\n");
  out_.put_int(ncomp);
  out_.put('\n');
  out_.put_int(f.size());
  out_.put('\n');
  double full[9];
  for (Index v = 0; v < f.size(); ++v) {
    const double* a = &f.values[static_cast<std::size_t>(v) * f.ncomp];
    std::fill(full, full + 9, 0.0);
    if (f.kind == VertexField::kTensor) {
      int k = 0;  // lower triangle row by row -> symmetric row-major 3x3
      for (int r = 0; r < d; ++r)
        for (int c = 0; c <= r; ++c, ++k) full[3 * r + c] = full[3 * c + r] = a[k];
    } else {
      std::copy(a, a + f.ncomp, full);
    }
    out_.put_int(static_cast<long long>(v) + 1);
    for (int c = 0; c < ncomp; ++c) {
      out_.put(' ');
      out_.put_real(full[c]);
    }
    out_.put('\n');
  }
  out_.put("$EndNodeData\n");
}

void GmshWriter::write(int version, const std::vector<VertexField>& fields,
                       const std::vector<std::string>& names) {
  out_.put(version == 41 ? "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n"
                         : "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n");
  physical_names();
  if (version == 41) {
    entities41();
    nodes41();
    elements41();
  } else {
    nodes22();
    elements22();
  }
  for (std::size_t i = 0; i < fields.size(); ++i)
    node_data(fields[i], i < names.size() ? names[i] : "field" + std::to_string(i));
}

}  // namespace

void write_gmsh(const std::string& path, const Mesh& mesh, const std::vector<VertexField>& fields,
                int version, const std::vector<std::string>& field_names) {
  ANISO_CHECK(version == 41 || version == 22, "write_gmsh: version must be 41 or 22");
  for (const VertexField& f : fields) {
    ANISO_CHECK(f.ncomp == field_components(f.kind, mesh.dim),
                "write_gmsh: field ncomp does not match its kind");
    ANISO_CHECK(f.size() == mesh.n_vertices(), "write_gmsh: field size differs from the mesh");
  }
  OutputFile out(path);
  GmshWriter(mesh, out).write(version, fields, field_names);
  out.commit();
}

}  // namespace aniso
