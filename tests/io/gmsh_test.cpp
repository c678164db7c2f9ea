#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>

#include "core/vec.hpp"
#include "fixtures.hpp"
#include "io/gmsh.hpp"
#include "io_test_util.hpp"
#include "mesh/check.hpp"
#include "mesh/generate.hpp"

namespace aniso {
namespace {

using testing::input_error_of;
using testing::read_text;
using testing::write_bytes;
using testing::write_text;

bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

/// What Gmsh can carry: coordinates, connectivity, element refs, corners with their refs.
void expect_same_gmsh_content(const Mesh& a, const Mesh& b) {
  EXPECT_EQ(a.dim, b.dim);
  EXPECT_EQ(a.xyz, b.xyz);
  EXPECT_EQ(a.edges, b.edges);
  EXPECT_EQ(a.edge_ref, b.edge_ref);
  EXPECT_EQ(a.triangles, b.triangles);
  EXPECT_EQ(a.triangle_ref, b.triangle_ref);
  EXPECT_EQ(a.tetrahedra, b.tetrahedra);
  EXPECT_EQ(a.tetrahedron_ref, b.tetrahedron_ref);
  ASSERT_EQ(a.n_vertices(), b.n_vertices());
  for (Index v = 0; v < a.n_vertices(); ++v) {
    EXPECT_EQ(a.vertex_tags[v] & (kTagCorner | kTagBoundary),
              b.vertex_tags[v] & (kTagCorner | kTagBoundary))
        << v;
    if (a.vertex_tags[v] & kTagCorner) {
      EXPECT_EQ(a.vertex_ref[v], b.vertex_ref[v]) << v;
    }
  }
}

Mesh planar_with_refs() {
  Mesh m = square_grid(5, 3, -1.0, 0.0, std::sqrt(3.0), 2.0 / 3.0);
  for (Index t = 0; t < m.n_triangles(); ++t) m.triangle_ref[t] = t < 10 ? 0 : 7;
  for (Index v = 0; v < m.n_vertices(); ++v)
    if (m.vertex_tags[v] & kTagCorner) m.vertex_ref[v] = 20 + v;
  m.vertex_ref[0] = 0;  // a corner without ref
  return m;
}

Mesh volume_with_refs() {
  Mesh m = cube_grid(2, 2, 3);
  for (std::size_t i = 0; i < m.xyz.size(); ++i) m.xyz[i] = m.xyz[i] / 3.0 + 0.1;
  for (Index t = 0; t < m.n_tetrahedra(); ++t) m.tetrahedron_ref[t] = 1 + t % 4;
  return m;
}

class GmshRoundTrip : public ::testing::TestWithParam<int> {};

TEST_P(GmshRoundTrip, PlanarMesh) {
  const std::string dir = testing::temp_dir("gmsh-rt2");
  const Mesh m = planar_with_refs();
  write_gmsh(dir + "/a.msh", m, {}, GetParam());
  std::vector<std::string> warnings;
  const GmshFile g = read_gmsh(dir + "/a.msh", &warnings);
  EXPECT_TRUE(warnings.empty()) << warnings.front();
  expect_same_gmsh_content(m, g.mesh);
  EXPECT_TRUE(check_mesh(g.mesh).ok()) << check_mesh(g.mesh).summary();
}

TEST_P(GmshRoundTrip, VolumeMesh) {
  const std::string dir = testing::temp_dir("gmsh-rt3");
  const Mesh m = volume_with_refs();
  write_gmsh(dir + "/a.msh", m, {}, GetParam());
  const GmshFile g = read_gmsh(dir + "/a.msh");
  expect_same_gmsh_content(m, g.mesh);
}

TEST_P(GmshRoundTrip, AllRefsZeroStayZero) {
  const std::string dir = testing::temp_dir("gmsh-rt0");
  Mesh m = testing::two_triangles();
  std::fill(m.edge_ref.begin(), m.edge_ref.end(), 0);
  write_gmsh(dir + "/a.msh", m, {}, GetParam());
  const GmshFile g = read_gmsh(dir + "/a.msh");
  EXPECT_EQ(g.mesh.edge_ref, m.edge_ref);
  EXPECT_EQ(g.mesh.triangle_ref, m.triangle_ref);
}

std::vector<VertexField> fields_for(int dim, Index n) {
  std::vector<VertexField> fs;
  for (auto kind : {VertexField::kScalar, VertexField::kVector, VertexField::kTensor}) {
    VertexField f;
    f.kind = kind;
    f.ncomp = field_components(kind, dim);
    for (Index v = 0; v < n; ++v)
      for (int c = 0; c < f.ncomp; ++c) f.values.push_back(std::cos(0.3 * v + c) + 2 * kind);
    fs.push_back(f);
  }
  return fs;
}

TEST_P(GmshRoundTrip, FieldsInBothDimensions) {
  const std::string dir = testing::temp_dir("gmsh-fields");
  for (const Mesh& m : {planar_with_refs(), volume_with_refs()}) {
    const auto fields = fields_for(m.dim, m.n_vertices());
    write_gmsh(dir + "/f.msh", m, fields, GetParam(), {"u", "velocity"});
    const GmshFile g = read_gmsh(dir + "/f.msh");
    ASSERT_EQ(g.fields.size(), 3u);
    EXPECT_EQ(g.field_names, (std::vector<std::string>{"u", "velocity", "field2"}));
    for (int i = 0; i < 3; ++i) {
      EXPECT_EQ(g.fields[i].kind, fields[i].kind);
      EXPECT_EQ(g.fields[i].ncomp, fields[i].ncomp);
      EXPECT_EQ(g.fields[i].values, fields[i].values) << "field " << i << " dim " << m.dim;
    }
  }
}

TEST_P(GmshRoundTrip, PhysicalNamesComeBack) {
  const std::string dir = testing::temp_dir("gmsh-names");
  Mesh m = planar_with_refs();
  m.ref_names[{2, 7}] = "fluid region";  // a space inside: quoted
  for (int& r : m.edge_ref) r = r == 1 ? 0 : r;  // some edges of ref 0
  m.ref_names[{1, 2}] = "outer";
  write_gmsh(dir + "/n.msh", m, {}, GetParam());
  const GmshFile g = read_gmsh(dir + "/n.msh");
  expect_same_gmsh_content(m, g.mesh);  // ref 0 stays 0 although it has a group of its own
  EXPECT_EQ(g.mesh.ref_names.at({2, 7}), "fluid region");
  EXPECT_EQ(g.mesh.ref_names.at({1, 2}), "outer");
  EXPECT_EQ(g.mesh.ref_names.at({1, 3}), "ref3");  // unnamed: written as ref<N>
  for (const auto& [key, name] : g.mesh.ref_names) EXPECT_NE(name, kUnreferencedGroup);
}

TEST(Gmsh, EveryEntityHasAPhysicalTag) {
  // meshio refuses a file where only some element blocks have a physical tag ("Incompatible
  // cell data 'gmsh:physical'"): ref 0 elements and corners get one too
  const std::string dir = testing::temp_dir("gmsh-phys");
  write_gmsh(dir + "/p.msh", planar_with_refs(), {}, 41);
  const std::string text = read_text(dir + "/p.msh");
  const size_t a = text.find("$Entities\n"), b = text.find("$EndEntities");
  std::istringstream in(text.substr(a + 10, b - a - 10));
  int n[4];
  in >> n[0] >> n[1] >> n[2] >> n[3];
  for (int d = 0; d < 4; ++d)
    for (int e = 0; e < n[d]; ++e) {
      double x;
      int tag, nphys;
      in >> tag;
      for (int k = 0; k < (d == 0 ? 3 : 6); ++k) in >> x;
      in >> nphys;
      EXPECT_EQ(nphys, 1) << "dimension " << d << " entity " << tag;
      int phys;
      in >> phys;
      EXPECT_GT(phys, 0);
      if (d > 0) {
        int nbound;
        in >> nbound;
        for (int k = 0; k < nbound; ++k) in >> x;
      }
    }
}

INSTANTIATE_TEST_SUITE_P(Versions, GmshRoundTrip, ::testing::Values(41, 22));

TEST(Gmsh, Writes22WithPhysicalAndElementaryTags) {
  const std::string dir = testing::temp_dir("gmsh-22text");
  write_gmsh(dir + "/a.msh", testing::two_triangles(), {}, 22);
  const std::string text = read_text(dir + "/a.msh");
  EXPECT_EQ(text.rfind("$MeshFormat\n2.2 0 8\n$EndMeshFormat\n", 0), 0u);
  // A boundary edge of ref 3: type 1, two tags (physical 3, elementary entity >= 1).
  EXPECT_TRUE(has(text, " 1 2 3 3 ")) << text;
}

const char* kHand41 =
    "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n"
    "$Comments\nanything 1 2 3 $ here\n$EndComments\n"
    "$Entities\n0 2 2 0\n"
    "5 0 0 0 1 0 0 1 11 0\n"   // curve 5, physical 11
    "6 0 0 0 1 1 0 0 0\n"      // curve 6, no physical
    "1 0 0 0 1 1 0 1 3 0\n"    // surface 1, physical 3
    "2 0 0 0 1 1 0 1 4 0\n"    // surface 2, physical 4
    "$EndEntities\n"
    "$Nodes\n2 5 10 90\n"
    "2 1 0 4\n10\n20\n30\n40\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n"
    "1 5 1 1\n90\n0.5 0 0 0.5\n"  // parametric node on a curve: u follows
    "$EndNodes\n"
    "$Elements\n5 5 1 5\n"
    "2 1 2 1\n1 10 20 30\n"
    "2 2 2 1\n2 10 30 40\n"
    "2 2 3 1\n3 10 20 30 40\n"  // a quadrangle: skipped
    "1 5 1 1\n4 10 90\n"
    "1 6 1 1\n5 90 20\n"
    "$EndElements\n"
    "$NodeData\n1\n\"metric\"\n1\n0.0\n3\n0\n9\n5\n"
    "10 1 2 0 4 5 0 0 0 1\n20 1 0 0 0 1 0 0 0 1\n30 1 0 0 0 1 0 0 0 1\n"
    "40 1 0 0 0 1 0 0 0 1\n90 1 0 0 0 1 0 0 0 1\n"
    "$EndNodeData\n";

TEST(Gmsh, Reads41SparseTagsPhysicalsSkipsAndSymmetrizesMetric) {
  const std::string dir = testing::temp_dir("gmsh-hand41");
  write_text(dir + "/h.msh", kHand41);
  std::vector<std::string> warnings;
  const GmshFile g = read_gmsh(dir + "/h.msh", &warnings);
  const Mesh& m = g.mesh;
  EXPECT_EQ(m.dim, 2);
  EXPECT_EQ(m.n_vertices(), 5);
  EXPECT_EQ(m.xyz[8], 0.5);
  EXPECT_EQ(m.triangles, (std::vector<Index>{0, 1, 2, 0, 2, 3}));
  EXPECT_EQ(m.triangle_ref, (std::vector<int>{3, 4}));
  EXPECT_EQ(m.edges, (std::vector<Index>{0, 4, 4, 1}));
  EXPECT_EQ(m.edge_ref, (std::vector<int>{11, 0}));  // physical groups exist: no fallback
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_TRUE(has(warnings[0], "1 elements of type 3 skipped")) << warnings[0];
  ASSERT_EQ(g.fields.size(), 1u);
  EXPECT_EQ(g.field_names[0], "metric");
  EXPECT_EQ(g.fields[0].kind, VertexField::kTensor);
  const Sym2 M = Sym2::load(&g.fields[0].values[0]);
  EXPECT_EQ(M(0, 0), 1);
  EXPECT_EQ(M(1, 0), 3);  // (2 + 4) / 2
  EXPECT_EQ(M(1, 1), 5);
}

TEST(Gmsh, Reads22WithoutPhysicalsUsingElementaryTags) {
  const std::string dir = testing::temp_dir("gmsh-hand22");
  write_text(dir + "/h.msh",
             "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n"
             "$Nodes\n4\n7 0 0 0.5\n8 1 0 0\n9 0 1 0\n3 0 0 1\n$EndNodes\n"
             "$Elements\n3\n"
             "1 4 2 0 12 7 8 9 3\n"
             "2 2 2 0 5 7 9 8\n"
             "3 15 2 0 2 3\n"
             "$EndElements\n");
  const Mesh m = read_gmsh(dir + "/h.msh").mesh;
  EXPECT_EQ(m.dim, 3);
  EXPECT_EQ(m.tetrahedra, (std::vector<Index>{0, 1, 2, 3}));
  EXPECT_EQ(m.tetrahedron_ref, (std::vector<int>{12}));
  EXPECT_EQ(m.triangle_ref, (std::vector<int>{5}));
  EXPECT_EQ(m.vertex_tags[3], kTagCorner);
  EXPECT_EQ(m.vertex_ref[3], 2);
  EXPECT_EQ(m.vertex_tags[0], kTagBoundary);
}

/// Byte buffer for hand-encoded binary .msh files.
struct Bytes {
  std::vector<unsigned char> b;
  void text(const std::string& s) { b.insert(b.end(), s.begin(), s.end()); }
  template <class T>
  void put(T v) {
    const unsigned char* p = reinterpret_cast<const unsigned char*>(&v);
    b.insert(b.end(), p, p + sizeof v);
  }
};

TEST(Gmsh, ReadsBinary41) {
  Bytes f;
  f.text("$MeshFormat\n4.1 1 8\n");
  f.put<std::int32_t>(1);
  f.text("\n$EndMeshFormat\n$Entities\n");
  for (std::uint64_t c : {0, 0, 1, 0}) f.put(c);
  f.put<std::int32_t>(4);
  for (double c : {0, 0, 0, 1, 1, 0}) f.put(c);
  f.put<std::uint64_t>(1);
  f.put<std::int32_t>(17);
  f.put<std::uint64_t>(0);
  f.text("\n$EndEntities\n$Nodes\n");
  for (std::uint64_t c : {1, 3, 1, 3}) f.put(c);
  f.put<std::int32_t>(2);
  f.put<std::int32_t>(4);
  f.put<std::int32_t>(0);
  f.put<std::uint64_t>(3);
  for (std::uint64_t t : {3, 1, 2}) f.put(t);
  for (double c : {0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0}) f.put(c);
  f.text("\n$EndNodes\n$Elements\n");
  for (std::uint64_t c : {1, 1, 1, 1}) f.put(c);
  f.put<std::int32_t>(2);
  f.put<std::int32_t>(4);
  f.put<std::int32_t>(2);
  f.put<std::uint64_t>(1);
  for (std::uint64_t t : {1, 1, 2, 3}) f.put(t);
  f.text("\n$EndElements\n$NodeData\n1\n\"s\"\n1\n0\n3\n0\n1\n3\n");
  for (int t : {1, 2, 3}) {
    f.put<std::int32_t>(t);
    f.put<double>(10.0 * t);
  }
  f.text("\n$EndNodeData\n");
  const std::string dir = testing::temp_dir("gmsh-bin41");
  write_bytes(dir + "/b.msh", f.b);
  const GmshFile g = read_gmsh(dir + "/b.msh");
  EXPECT_EQ(g.mesh.dim, 2);
  EXPECT_EQ(g.mesh.xyz, (std::vector<double>{0, 1, 0, 0, 1, 0}));  // tags 3, 1, 2 in file order
  EXPECT_EQ(g.mesh.triangles, (std::vector<Index>{1, 2, 0}));
  EXPECT_EQ(g.mesh.triangle_ref, (std::vector<int>{17}));
  ASSERT_EQ(g.fields.size(), 1u);
  EXPECT_EQ(g.fields[0].values, (std::vector<double>{30, 10, 20}));
}

TEST(Gmsh, ReadsBinary22) {
  Bytes f;
  f.text("$MeshFormat\n2.2 1 8\n");
  f.put<std::int32_t>(1);
  f.text("\n$EndMeshFormat\n$Nodes\n3\n");
  const double xy[3][2] = {{0, 0}, {1, 0}, {0, 1}};
  for (int v = 0; v < 3; ++v) {
    f.put<std::int32_t>(v + 1);
    for (double c : {xy[v][0], xy[v][1], 0.0}) f.put(c);
  }
  f.text("\n$EndNodes\n$Elements\n2\n");
  for (std::int32_t w : {2, 1, 2, 1, 9, 4, 1, 2, 3}) f.put(w);  // one triangle, phys 9
  for (std::int32_t w : {1, 1, 2, 2, 5, 4, 1, 2}) f.put(w);     // one line, phys 5
  f.text("\n$EndElements\n");
  const std::string dir = testing::temp_dir("gmsh-bin22");
  write_bytes(dir + "/b.msh", f.b);
  const Mesh m = read_gmsh(dir + "/b.msh").mesh;
  EXPECT_EQ(m.triangles, (std::vector<Index>{0, 1, 2}));
  EXPECT_EQ(m.triangle_ref, (std::vector<int>{9}));
  EXPECT_EQ(m.edges, (std::vector<Index>{0, 1}));
  EXPECT_EQ(m.edge_ref, (std::vector<int>{5}));
}

// ---- bad input ----

class BadGmsh : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = testing::temp_dir("bad-gmsh"); }
  std::string error_of(const std::string& text) {
    const std::string p = dir_ + "/bad.msh";
    write_text(p, text);
    return input_error_of([&] { read_gmsh(p); });
  }
  std::string dir_;
};

const char* kFormat22 = "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n";

TEST_F(BadGmsh, MissingFile) {
  const std::string msg = input_error_of([&] { read_gmsh(dir_ + "/none.msh"); });
  EXPECT_TRUE(has(msg, "none.msh: cannot open")) << msg;
}

TEST_F(BadGmsh, Version40IsRefusedWithAHint) {
  const std::string msg = error_of("$MeshFormat\n4 0 8\n$EndMeshFormat\n");
  EXPECT_TRUE(has(msg, "bad.msh:2")) << msg;
  EXPECT_TRUE(has(msg, "-format msh41")) << msg;
}

TEST_F(BadGmsh, NotAGmshFile) {
  EXPECT_TRUE(has(error_of("solid cube\nfacet normal 0 0 1\n"), "expected a section header"));
  EXPECT_TRUE(has(error_of("$Nodes\n0\n$EndNodes\n"), "expected $MeshFormat first"));
}

TEST_F(BadGmsh, UndefinedNodeTagNamesElementAndLine) {
  const std::string msg = error_of(std::string(kFormat22) +
                                   "$Nodes\n3\n1 0 0 0\n2 1 0 0\n3 0 1 0\n$EndNodes\n"
                                   "$Elements\n2\n1 2 2 0 1 1 2 3\n2 2 2 0 1 1 3 44\n$EndElements\n");
  EXPECT_TRUE(has(msg, "bad.msh:13")) << msg;
  EXPECT_TRUE(has(msg, "triangle element 2: node tag 44 is not defined")) << msg;
}

TEST_F(BadGmsh, TruncatedNodes) {
  const std::string msg = error_of(std::string(kFormat22) + "$Nodes\n3\n1 0.000000 0.000000 0.000000\n2 1.000000 0.000000 0.000000\n3 0.000000 1.000000");
  EXPECT_TRUE(has(msg, "end of file")) << msg;
}

TEST_F(BadGmsh, AbsurdCount) {
  const std::string msg = error_of(std::string(kFormat22) + "$Nodes\n99999999999\n1 0 0 0\n$EndNodes\n");
  EXPECT_TRUE(has(msg, "bad.msh:5")) << msg;
  EXPECT_TRUE(has(msg, "more than the rest of the file can hold")) << msg;
}

TEST_F(BadGmsh, NanCoordinate) {
  const std::string msg = error_of(std::string(kFormat22) + "$Nodes\n1\n1 0 nan 0\n$EndNodes\n");
  EXPECT_TRUE(has(msg, "node 1: coordinate 2 is not finite")) << msg;
}

TEST_F(BadGmsh, SectionLongerThanAnnounced) {
  const std::string msg =
      error_of(std::string(kFormat22) + "$Nodes\n1\n1 0 0 0\n2 1 0 0\n$EndNodes\n");
  EXPECT_TRUE(has(msg, "expected $EndNodes, found '2'")) << msg;
}

TEST_F(BadGmsh, NodeDataMissingValues) {
  const std::string msg = error_of(std::string(kFormat22) +
                                   "$Nodes\n2\n1 0 0 0\n2 1 0 0\n$EndNodes\n"
                                   "$NodeData\n1\n\"h\"\n1\n0\n3\n0\n1\n1\n1 0.5\n$EndNodeData\n");
  EXPECT_TRUE(has(msg, "$NodeData 'h': 1 of 2 nodes have no value")) << msg;
}

TEST_F(BadGmsh, NanInNodeData) {
  const std::string msg = error_of(std::string(kFormat22) +
                                   "$Nodes\n1\n1 0 0 0\n$EndNodes\n"
                                   "$NodeData\n1\n\"h\"\n1\n0\n3\n0\n1\n1\n1 nan\n$EndNodeData\n");
  EXPECT_TRUE(has(msg, "value 1 of node 1 is not finite")) << msg;
}

TEST_F(BadGmsh, BadBinaryEndiannessWord) {
  Bytes f;
  f.text("$MeshFormat\n4.1 1 8\n");
  f.put<std::int32_t>(77);
  f.text("\n$EndMeshFormat\n");
  write_bytes(dir_ + "/e.msh", f.b);
  const std::string msg = input_error_of([&] { read_gmsh(dir_ + "/e.msh"); });
  EXPECT_TRUE(has(msg, "bad binary header")) << msg;
}

TEST_F(BadGmsh, RandomCorruptionNeverCrashes) {
  std::mt19937 rng(777);
  write_gmsh(dir_ + "/good.msh", volume_with_refs(), fields_for(3, volume_with_refs().n_vertices()), 41);
  const std::string good = read_text(dir_ + "/good.msh");
  for (int trial = 0; trial < 300; ++trial) {
    std::string b = good;
    for (int k = 0; k < 3; ++k) {
      const std::size_t at = rng() % b.size();
      if (rng() % 2)
        b[at] = "0123456789-$ \n\""[rng() % 15];
      else
        b.erase(at, 1 + rng() % 8);
    }
    write_text(dir_ + "/c.msh", b);
    try {
      read_gmsh(dir_ + "/c.msh");
    } catch (const InputError&) {
    }
  }
}

}  // namespace
}  // namespace aniso
