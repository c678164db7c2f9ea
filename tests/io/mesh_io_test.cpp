#include <gtest/gtest.h>

#include <filesystem>

#include "fixtures.hpp"
#include "io/gmsh.hpp"
#include "io/medit.hpp"
#include "io/mesh_io.hpp"
#include "io_test_util.hpp"
#include "mesh/generate.hpp"

namespace aniso {
namespace {

namespace fs = std::filesystem;
using testing::input_error_of;
using testing::read_text;
using testing::write_text;

bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

std::vector<std::string> files_in(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

/// The InputError message of reading a mesh file holding `text`.
std::string read_error(const std::string& path, const std::string& text) {
  write_text(path, text);
  return input_error_of([&] { read_mesh(path); });
}

TEST(MeshIo, DispatchesByExtensionBothWays) {
  const std::string dir = testing::temp_dir("dispatch");
  const Mesh m = square_grid(3, 3);
  for (const char* ext : {".mesh", ".meshb", ".msh", ".MESH"}) {
    const std::string p = dir + "/a" + ext;
    write_mesh(p, m);
    const Mesh r = read_mesh(p);
    EXPECT_EQ(r.triangles, m.triangles) << ext;
    EXPECT_EQ(r.xyz, m.xyz) << ext;
    EXPECT_EQ(r.edge_ref, m.edge_ref) << ext;
  }
  write_mesh(dir + "/a.vtu", m);
  EXPECT_TRUE(has(read_text(dir + "/a.vtu"), "<VTKFile type=\"UnstructuredGrid\""));
}

TEST(MeshIo, UnknownExtensionsAreInputErrors) {
  const std::string dir = testing::temp_dir("dispatch-bad");
  const Mesh m = testing::two_triangles();
  EXPECT_TRUE(has(input_error_of([&] { write_mesh(dir + "/a.stl", m); }),
                  "unknown output extension '.stl'"));
  EXPECT_TRUE(has(input_error_of([&] { read_mesh(dir + "/a"); }), "unknown mesh file extension ''"));
  EXPECT_TRUE(has(input_error_of([&] { read_fields(dir + "/a.txt", m); }),
                  "unknown field file extension '.txt'"));
  EXPECT_TRUE(files_in(dir).empty());
}

TEST(MeshIo, ReadFieldsFromSolAndMsh) {
  const std::string dir = testing::temp_dir("fields");
  const Mesh m = square_grid(2, 2);
  VertexField h;
  for (Index v = 0; v < m.n_vertices(); ++v) h.values.push_back(0.1 * v);
  write_medit_sol(dir + "/m.solb", 2, {h});
  EXPECT_EQ(read_fields(dir + "/m.solb", m).at(0).values, h.values);
  write_gmsh(dir + "/m.msh", m, {h}, 22);
  EXPECT_EQ(read_fields(dir + "/m.msh", m).at(0).values, h.values);
  const Mesh other = square_grid(3, 2);
  EXPECT_TRUE(has(input_error_of([&] { read_fields(dir + "/m.msh", other); }),
                  "has 9 nodes but the mesh has 12 vertices"));
  EXPECT_TRUE(has(input_error_of([&] { read_fields(dir + "/m.solb", other); }),
                  "has 9 entries but the mesh has 12 vertices"));
}

TEST(MeshIo, DefaultMetricPathFollowsMmg) {
  const std::string dir = testing::temp_dir("defsol");
  const std::string mesh = dir + "/in.mesh";
  EXPECT_EQ(default_metric_path(mesh), "");
  write_text(dir + "/in.sol", "x");
  EXPECT_EQ(default_metric_path(mesh), dir + "/in.sol");
  write_text(dir + "/in.solb", "x");
  EXPECT_EQ(default_metric_path(mesh), dir + "/in.solb");
  EXPECT_EQ(default_metric_path(dir + "/in.meshb"), dir + "/in.solb");
  EXPECT_EQ(default_metric_path(dir + "/other.mesh"), "");
  EXPECT_EQ(default_metric_path(dir + "/in.vtu"), "");
}

TEST(MeshIo, OutputOverInputIsRefused) {
  const std::string dir = testing::temp_dir("overwrite");
  write_mesh(dir + "/in.mesh", testing::two_triangles());
  EXPECT_TRUE(has(input_error_of([&] {
                    check_output_is_not_input(dir + "/./in.mesh", dir + "/in.mesh");
                  }),
                  "would overwrite the input"));
  EXPECT_NO_THROW(check_output_is_not_input(dir + "/out.mesh", dir + "/in.mesh"));
}

TEST(OutputBatch, CommitMovesEveryOutputAndLeavesNoTemporary) {
  const std::string dir = testing::temp_dir("batch-ok");
  const Mesh m = testing::two_triangles();
  VertexField h;
  h.values.assign(m.n_vertices(), 0.5);
  {
    OutputBatch batch;
    const std::string tmp = batch.add(dir + "/out.meshb");
    EXPECT_EQ(tmp.substr(tmp.size() - 6), ".meshb");  // the extension drives the writer
    write_mesh(tmp, m);
    write_medit_sol(batch.add(dir + "/out.sol"), 2, {h});
    write_mesh(batch.add(dir + "/out.vtu"), m);
    EXPECT_EQ(files_in(dir).size(), 3u);
    EXPECT_FALSE(fs::exists(dir + "/out.meshb"));  // not before commit
    batch.commit();
  }
  EXPECT_EQ(files_in(dir), (std::vector<std::string>{"out.meshb", "out.sol", "out.vtu"}));
  EXPECT_EQ(read_mesh(dir + "/out.meshb").triangles, m.triangles);
}

TEST(OutputBatch, FailureBeforeCommitLeavesNothing) {
  const std::string dir = testing::temp_dir("batch-fail");
  const Mesh m = testing::two_triangles();
  write_text(dir + "/out.mesh", "previous content");
  try {
    OutputBatch batch;
    write_mesh(batch.add(dir + "/out.mesh"), m);
    write_mesh(batch.add(dir + "/out.stl"), m);  // throws: unknown extension
    batch.commit();
    FAIL() << "expected an exception";
  } catch (const InputError&) {
  }
  EXPECT_EQ(files_in(dir), (std::vector<std::string>{"out.mesh"}));
  EXPECT_EQ(read_text(dir + "/out.mesh"), "previous content");  // untouched
}

TEST(OutputBatch, SameOutputTwiceIsRefused) {
  OutputBatch batch;
  batch.add("/tmp/x.mesh");
  EXPECT_TRUE(has(input_error_of([&] { batch.add("/tmp/x.mesh"); }), "given twice"));
}

TEST(OutputFile, UnwritableDestinationIsAnInputErrorAndLeavesNoTemporary) {
  const std::string dir = testing::temp_dir("unwritable");
  const std::string msg =
      input_error_of([&] { write_mesh(dir + "/no/such/dir/a.mesh", testing::two_triangles()); });
  EXPECT_TRUE(has(msg, "cannot create output file")) << msg;
  EXPECT_TRUE(files_in(dir).empty());
}

TEST(OutputBatch, ErrorsNameTheUsersFileNotTheTemporary) {
  const std::string dir = testing::temp_dir("batch-name");
  OutputBatch batch;
  const std::string tmp = batch.add(dir + "/out.mesh");
  fs::create_directory(tmp);  // the temporary cannot be created as a file now
  const std::string msg = input_error_of([&] { write_mesh(tmp, testing::two_triangles()); });
  EXPECT_TRUE(has(msg, dir + "/out.mesh")) << msg;
  EXPECT_FALSE(has(msg, ".tmp-")) << msg;
  fs::remove(tmp);
}

TEST(OutputPath, CheckedBeforeTheWork) {
  const std::string dir = testing::temp_dir("outpath");
  EXPECT_NO_THROW(check_output_path(dir + "/a.mesh", {".mesh", ".msh"}));
  EXPECT_TRUE(has(input_error_of([&] { check_output_path(dir + "/no/a.mesh"); }), "does not exist"));
  EXPECT_TRUE(has(input_error_of([&] { check_output_path(dir + "/a.stl", {".mesh"}); }), "unknown extension '.stl'"));
  EXPECT_TRUE(has(input_error_of([&] { check_output_path(dir + "/result", {".mesh"}); }), "no file extension"));
  EXPECT_TRUE(has(input_error_of([&] { check_output_path(dir, {}); }), "is a directory"));
}

TEST(FreeFemMsh, ReadsSavemeshOutputAndTellsItFromGmsh) {
  const std::string dir = testing::temp_dir("freefem");
  // FreeFEM's savemesh: "nv nt nbe", vertices with labels, triangles, boundary edges
  write_text(dir + "/sq.msh",
             "4 2 4\n0 0 1\n1 0 2\n1 1 2\n0 1 1\n1 2 3 0\n1 3 4 0\n1 2 1\n2 3 2\n3 4 3\n4 1 4\n");
  const Mesh m = read_mesh(dir + "/sq.msh");
  EXPECT_EQ(m.dim, 2);
  EXPECT_EQ(m.n_vertices(), 4);
  EXPECT_EQ(m.triangles, (std::vector<Index>{0, 1, 2, 0, 2, 3}));
  EXPECT_EQ(m.edge_ref, (std::vector<int>{1, 2, 3, 4}));
  EXPECT_EQ(m.vertex_ref[1], 2);
  EXPECT_TRUE(read_fields(dir + "/sq.msh", m).empty());
  // a Gmsh file of the same name is still Gmsh
  write_gmsh(dir + "/g.msh", m);
  EXPECT_EQ(read_mesh(dir + "/g.msh").triangles, m.triangles);
  // broken files name the file and the line
  const std::string msg =
      read_error(dir + "/bad.msh", "4 2 4\n0 0 1\n1 0 2\n1 1 2\n0 1 1\n1 2 9 0\n1 3 4 0\n1 2 1\n2 3 2\n3 4 3\n4 1 4\n");
  EXPECT_TRUE(has(msg, "bad.msh:6")) << msg;
  EXPECT_TRUE(has(msg, "9 is not a vertex")) << msg;
  EXPECT_TRUE(has(read_error(dir + "/short.msh", "400 200 4\n0 0 1\n"), "bad header"));
}

TEST(Stl, AsciiAndBinaryGiveOneMergedSurface) {
  const std::string dir = testing::temp_dir("stl");
  // a tetrahedron's four faces, each corner listed per face: 12 corners, 4 vertices
  const double P[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const int F[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  std::string ascii = "solid tet\n";
  for (const auto& f : F) {
    ascii += " facet normal 0 0 0\n  outer loop\n";
    for (int c : f) ascii += "   vertex " + std::to_string(P[c][0]) + " " + std::to_string(P[c][1]) + " " + std::to_string(P[c][2]) + "\n";
    ascii += "  endloop\n endfacet\n";
  }
  ascii += "endsolid tet\n";
  write_text(dir + "/a.stl", ascii);
  std::string bin(80, 'x');
  bin.replace(0, 5, "solid");  // binary files may start with "solid" too: the size tells them apart
  const std::uint32_t n = 4;
  bin.append(reinterpret_cast<const char*>(&n), 4);
  for (const auto& f : F) {
    const float normal[3] = {0, 0, 0};
    bin.append(reinterpret_cast<const char*>(normal), 12);
    for (int c : f)
      for (int d = 0; d < 3; ++d) {
        const float x = static_cast<float>(P[c][d]);
        bin.append(reinterpret_cast<const char*>(&x), 4);
      }
    bin.append(2, '\0');
  }
  write_text(dir + "/b.stl", bin);
  for (const char* name : {"/a.stl", "/b.stl"}) {
    const Mesh m = read_mesh(dir + name);
    EXPECT_EQ(m.dim, 3) << name;
    EXPECT_EQ(m.n_vertices(), 4) << name;
    ASSERT_EQ(m.n_triangles(), 4) << name;
    for (int t = 0; t < 4; ++t)
      for (int c = 0; c < 3; ++c)
        for (int d = 0; d < 3; ++d) EXPECT_EQ(m.point(m.triangles[3 * t + c])[d], P[F[t][c]][d]) << name;
    EXPECT_EQ(m.triangle_ref, (std::vector<int>(4, 1))) << name;
  }
  // errors name the file and the line
  const std::string msg =
      read_error(dir + "/bad.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nverte 0 1 0\n");
  EXPECT_TRUE(has(msg, "bad.stl:6")) << msg;
  EXPECT_TRUE(has(msg, "expected 'vertex'")) << msg;
  EXPECT_TRUE(has(read_error(dir + "/junk.stl", "hello"), "not an STL file"));
}

}  // namespace
}  // namespace aniso
