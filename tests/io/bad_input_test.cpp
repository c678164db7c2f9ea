// Bad input: every reader refuses it with an InputError naming the file, the line (ASCII) or the
// entity / byte offset (binary), and the problem; it never crashes and never modifies the input.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "fixtures.hpp"
#include "io/medit.hpp"
#include "io/mesh_io.hpp"
#include "io_test_util.hpp"

namespace aniso {
namespace {

using testing::input_error_of;
using testing::MeshbEncoder;
using testing::read_text;
using testing::write_bytes;
using testing::write_text;

bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

const char* kHeader2D = "MeshVersionFormatted 2\nDimension 2\n";

class BadMedit : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = testing::temp_dir("bad-medit"); }
  std::string file(const std::string& name, const std::string& text) {
    const std::string p = dir_ + "/" + name;
    write_text(p, text);
    return p;
  }
  std::string mesh_error(const std::string& name, const std::string& text) {
    const std::string p = file(name, text);
    return input_error_of([&] { read_medit_mesh(p); });
  }
  std::string dir_;
};

TEST_F(BadMedit, MissingFileNamesThePath) {
  const std::string p = dir_ + "/nowhere.mesh";
  const std::string msg = input_error_of([&] { read_medit_mesh(p); });
  EXPECT_TRUE(has(msg, p)) << msg;
  EXPECT_TRUE(has(msg, "cannot open")) << msg;
}

TEST_F(BadMedit, UnknownExtension) {
  const std::string msg = input_error_of([&] { read_medit_mesh(dir_ + "/a.stl"); });
  EXPECT_TRUE(has(msg, "unknown extension '.stl'")) << msg;
}

TEST_F(BadMedit, TruncatedAsciiNamesLineAndWhatWasExpected) {
  // 3 vertices announced, the third one is cut in the middle of its coordinates.
  const std::string msg = mesh_error(
      "t.mesh", std::string(kHeader2D) + "Vertices\n3\n0 0 0\n1 0 0\n1                 \n");
  EXPECT_TRUE(has(msg, "t.mesh:")) << msg;
  EXPECT_TRUE(has(msg, "end of file")) << msg;
}

TEST_F(BadMedit, TruncatedBinaryIsRefused) {
  const std::string full = dir_ + "/full.meshb";
  write_medit_mesh(full, testing::two_triangles());
  const std::string bytes = read_text(full);
  for (std::size_t cut : {std::size_t(6), std::size_t(30), bytes.size() / 2, bytes.size() - 9}) {
    const std::string p = file("cut.meshb", bytes.substr(0, cut));
    const std::string msg = input_error_of([&] { read_medit_mesh(p); });
    EXPECT_TRUE(has(msg, "cut.meshb")) << cut << ": " << msg;
  }
}

TEST_F(BadMedit, NegativeCount) {
  const std::string msg = mesh_error("n.mesh", std::string(kHeader2D) + "Vertices\n-5\n");
  EXPECT_TRUE(has(msg, "n.mesh:4")) << msg;
  EXPECT_TRUE(has(msg, "negative count -5")) << msg;
}

TEST_F(BadMedit, AbsurdCountIsCappedByFileSizeBeforeAllocating) {
  const std::string msg =
      mesh_error("big.mesh", std::string(kHeader2D) + "Triangles\n900000000000\n1 2 3 0\n");
  EXPECT_TRUE(has(msg, "big.mesh:4")) << msg;
  EXPECT_TRUE(has(msg, "more than the rest of the file can hold")) << msg;
}

TEST_F(BadMedit, AbsurdBinaryCount) {
  MeshbEncoder e(2, false);
  e.keyword(3);
  e.i32(2);
  e.keyword(4);
  e.count(2000000000);
  e.real(0);
  const std::string p = dir_ + "/big.meshb";
  write_bytes(p, e.finish());
  const std::string msg = input_error_of([&] { read_medit_mesh(p); });
  EXPECT_TRUE(has(msg, "Vertices: count 2000000000")) << msg;
}

TEST_F(BadMedit, GarbledKeywordIsAnErrorWithItsLine) {
  const std::string msg = mesh_error(
      "g.mesh", std::string(kHeader2D) + "Vertices\n1\n0 0 0\nVert@xes\n1\n0 0 0\nEnd\n");
  EXPECT_TRUE(has(msg, "g.mesh:6")) << msg;
  EXPECT_TRUE(has(msg, "'Vert@xes' is not a Medit keyword")) << msg;
}

// Regression: BAMG's Medit output carries its own keywords (SubDomainFromMesh,
// VertexOnGeometricVertex, ...); they were refused, so BAMG meshes could not be read.
TEST_F(BadMedit, AnotherProgramsKeywordIsSkippedWithAWarning) {
  const std::string p = file("bamg.mesh", std::string(kHeader2D) +
                                              "Vertices\n3\n0 0 1\n1 0 1\n0 1 1\nTriangles\n1\n1 2 3 0\n"
                                              "SubDomainFromMesh\n1\n3 1 1 0\nVertexOnGeometricVertex\n0\nEnd\n");
  std::vector<std::string> warnings;
  const Mesh m = read_medit_mesh(p, &warnings);
  EXPECT_EQ(m.n_triangles(), 1);
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_TRUE(has(warnings[0], "unknown keyword SubDomainFromMesh (5 numbers) skipped")) << warnings[0];
  EXPECT_TRUE(has(warnings[0], "bamg.mesh:")) << warnings[0];
}

TEST_F(BadMedit, MoreEntriesThanAnnouncedIsAnError) {
  const std::string msg =
      mesh_error("x.mesh", std::string(kHeader2D) + "Vertices\n1\n0 0 0\n1 1 0\nEnd\n");
  EXPECT_TRUE(has(msg, "x.mesh:6")) << msg;
  EXPECT_TRUE(has(msg, "expected a keyword, found '1'")) << msg;
}

TEST_F(BadMedit, KnownButUnsupportedKeywordIsOnlyAWarning) {
  const std::string p = file("w.mesh", std::string(kHeader2D) +
                                           "Vertices\n1\n0 0 0\nHexahedra\n0\nEnd\n");
  std::vector<std::string> warnings;
  EXPECT_NO_THROW(read_medit_mesh(p, &warnings));
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_TRUE(has(warnings[0], "Hexahedra")) << warnings[0];
}

TEST_F(BadMedit, GarbledBinaryKeywordCode) {
  MeshbEncoder e(2, false);
  e.keyword(3);
  e.i32(2);
  e.keyword(123456);
  const std::string p = dir_ + "/code.meshb";
  write_bytes(p, e.finish());
  const std::string msg = input_error_of([&] { read_medit_mesh(p); });
  EXPECT_TRUE(has(msg, "garbled keyword code 123456")) << msg;
}

TEST_F(BadMedit, VertexIndexOutOfRangeNamesElementAndIndex) {
  const std::string msg = mesh_error(
      "r.mesh", std::string(kHeader2D) +
                    "Vertices\n3\n0 0 0\n1 0 0\n0 1 0\nTriangles\n2\n1 2 3 0\n1 3 9 0\nEnd\n");
  EXPECT_TRUE(has(msg, "r.mesh:11")) << msg;
  EXPECT_TRUE(has(msg, "Triangles entry 2: vertex index 9 is out of range 1..3")) << msg;
}

TEST_F(BadMedit, VertexIndexOutOfRangeInBinary) {
  MeshbEncoder e(2, false);
  e.keyword(3);
  e.i32(2);
  e.keyword(4);
  e.count(1);
  for (double v : {0.0, 0.0}) e.real(v);
  e.integer(0);
  e.keyword(5);
  e.count(1);
  for (long long v : {1, 0, 3}) e.integer(v);
  const std::string p = dir_ + "/r.meshb";
  write_bytes(p, e.finish());
  const std::string msg = input_error_of([&] { read_medit_mesh(p); });
  EXPECT_TRUE(has(msg, "Edges entry 1: vertex index 0 is out of range 1..1")) << msg;
}

TEST_F(BadMedit, TagListIndexOutOfRange) {
  const std::string msg = mesh_error(
      "c.mesh", std::string(kHeader2D) + "Vertices\n1\n0 0 0\nRidges\n1\n4\nEnd\n");
  EXPECT_TRUE(has(msg, "Ridges entry 1: edge index 4 is out of range")) << msg;
}

TEST_F(BadMedit, NanAndInfCoordinates) {
  for (const char* bad : {"nan", "inf", "-inf", "1e999"}) {
    const std::string msg = mesh_error(
        "nan.mesh", std::string(kHeader2D) + "Vertices\n2\n0 0 0\n1 " + bad + " 0\nEnd\n");
    EXPECT_TRUE(has(msg, "nan.mesh:6")) << bad << ": " << msg;
    EXPECT_TRUE(has(msg, "vertex 2: coordinate 2 is not finite")) << bad << ": " << msg;
  }
}

TEST_F(BadMedit, NotANumber) {
  const std::string msg =
      mesh_error("w.mesh", std::string(kHeader2D) + "Vertices\n1\n0 zero 0\nEnd\n");
  EXPECT_TRUE(has(msg, "w.mesh:5")) << msg;
  EXPECT_TRUE(has(msg, "expected a real number (vertex coordinate), found 'zero'")) << msg;
}

TEST_F(BadMedit, BadDimensionAndMissingDimension) {
  EXPECT_TRUE(has(mesh_error("d.mesh", "MeshVersionFormatted 2\nDimension 4\n"),
                  "Dimension 4 is not 2 or 3"));
  EXPECT_TRUE(has(mesh_error("e.mesh", ""), "no Dimension keyword"));
  EXPECT_TRUE(has(mesh_error("f.mesh", "Vertices\n0\n"), "comes before Dimension"));
}

TEST_F(BadMedit, BinaryBadHeader) {
  const std::string p = file("h.meshb", std::string("MeshVersionFormatted 2\nDimension 2\n"));
  const std::string msg = input_error_of([&] { read_medit_mesh(p); });
  EXPECT_TRUE(has(msg, "h.meshb")) << msg;
  EXPECT_TRUE(has(msg, "bad header")) << msg;
  MeshbEncoder e(7, false);
  const std::string q = dir_ + "/v.meshb";
  write_bytes(q, e.finish());
  EXPECT_TRUE(has(input_error_of([&] { read_medit_mesh(q); }), "version 7 is not 1..4"));
}

TEST_F(BadMedit, SolCountDifferentFromMeshVertices) {
  const std::string p = file("m.sol", std::string(kHeader2D) +
                                          "SolAtVertices\n2\n1 1\n0.5\n0.25\nEnd\n");
  const std::string msg = input_error_of([&] { read_medit_sol(p, 2, 3); });
  EXPECT_TRUE(has(msg, "m.sol:4")) << msg;
  EXPECT_TRUE(has(msg, "SolAtVertices has 2 entries but the mesh has 3 vertices")) << msg;
}

TEST_F(BadMedit, SolCountInBinary) {
  VertexField f;
  f.values = {1, 2};
  const std::string p = dir_ + "/m.solb";
  write_medit_sol(p, 3, {f});
  const std::string msg = input_error_of([&] { read_medit_sol(p, 3, 5); });
  EXPECT_TRUE(has(msg, "m.solb")) << msg;
  EXPECT_TRUE(has(msg, "has 2 entries but the mesh has 5 vertices")) << msg;
}

TEST_F(BadMedit, SolDimensionDifferentFromMesh) {
  const std::string p =
      file("d.sol", "MeshVersionFormatted 2\nDimension 3\nSolAtVertices\n1\n1 1\n1\nEnd\n");
  const std::string msg = input_error_of([&] { read_medit_sol(p, 2, 1); });
  EXPECT_TRUE(has(msg, "d.sol:2")) << msg;
  EXPECT_TRUE(has(msg, "Dimension 3 does not match the mesh dimension 2")) << msg;
}

TEST_F(BadMedit, NanInSolField) {
  const std::string p = file("nan.sol", std::string(kHeader2D) +
                                            "SolAtVertices\n2\n1 3\n1 0 1\n1 nan 1\nEnd\n");
  const std::string msg = input_error_of([&] { read_medit_sol(p, 2, 2); });
  EXPECT_TRUE(has(msg, "nan.sol:7")) << msg;
  EXPECT_TRUE(has(msg, "SolAtVertices entry 2, value 2 is not finite")) << msg;
}

TEST_F(BadMedit, BadSolType) {
  const std::string p =
      file("t.sol", std::string(kHeader2D) + "SolAtVertices\n1\n1 7\n1\nEnd\n");
  EXPECT_TRUE(has(input_error_of([&] { read_medit_sol(p, 2, 1); }), "solution type 7"));
}

/// Random corruptions of valid files: each read either succeeds or throws InputError.
TEST_F(BadMedit, RandomCorruptionNeverCrashes) {
  std::mt19937 rng(12345);
  const Mesh m = cube_grid(2, 2, 2);
  for (const char* ext : {".mesh", ".meshb"}) {
    const std::string good = dir_ + "/good" + ext;
    write_medit_mesh(good, m);
    const std::string bytes = read_text(good);
    for (int trial = 0; trial < 300; ++trial) {
      std::string b = bytes;
      const int edits = 1 + static_cast<int>(rng() % 4);
      for (int k = 0; k < edits; ++k) {
        const std::size_t at = rng() % b.size();
        switch (rng() % 3) {
          case 0: b[at] = static_cast<char>(rng()); break;
          case 1: b.erase(at, 1 + rng() % 16); break;
          default: b.insert(at, 1, "0123456789-. \nE#"[rng() % 16]); break;
        }
      }
      const std::string p = file(std::string("bad") + ext, b);
      try {
        read_medit_mesh(p);
      } catch (const InputError&) {
      }
    }
  }
}

TEST_F(BadMedit, InputIsNeverModified) {
  const std::string p = file("keep.mesh", std::string(kHeader2D) +
                                              "Vertices\n1\n0 0 0\nTriangles\n1\n1 2 3 0\nEnd\n");
  const std::string before = read_text(p);
  const auto mtime = std::filesystem::last_write_time(p);
  input_error_of([&] { read_medit_mesh(p); });
  EXPECT_EQ(read_text(p), before);
  EXPECT_EQ(std::filesystem::last_write_time(p), mtime);
}

}  // namespace
}  // namespace aniso

namespace aniso {
namespace {

// Every input the fuzzers (tests/fuzz, `make fuzz`) found a problem with, kept as a file in
// tests/fuzz/regressions: read by extension, each must be refused with an InputError (or read),
// promptly and without a sanitizer report. A timeout here shows as the test's own timeout.
TEST(FuzzRegressions, EveryFoundInputIsRefusedCleanly) {
  const std::filesystem::path dir = std::filesystem::path(ANISO_SOURCE_DIR) / "tests/fuzz/regressions";
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string path = entry.path().string();
    ++files;
    try {
      (void)read_mesh(path);
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(entry.path().filename().string()), std::string::npos) << e.what();
    }
  }
  EXPECT_GT(files, 0);
}

}  // namespace
}  // namespace aniso
