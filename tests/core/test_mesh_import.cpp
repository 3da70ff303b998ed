// Checked mesh import: header counts against the file size, finite vertices, valid face indices.
#include <gtest/gtest.h>

#include <fstream>
#include <limits>

#include "core/error.h"
#include "core/mesh.h"
#include "io/io_test_util.h"

using namespace voxlab;
using voxlab::iotest::TempDir;
using voxlab::iotest::writeBytes;

namespace {
std::string meshError(const std::string& path) {
  try {
    readMesh(path);
  } catch (const InputError& e) { return e.what(); }
  return "(no error)";
}
const std::string kTetOff = "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
}  // namespace

TEST(MeshImport, AGoodMeshStillLoads) {
  TempDir tmp;
  writeBytes(tmp.file("t.off"), kTetOff);
  const Mesh m = readMesh(tmp.file("t.off"));
  EXPECT_EQ(m.numVertices(), 4u);
  EXPECT_EQ(m.numTriangles(), 4u);
}

TEST(MeshImport, NonFiniteVerticesAreErrorsNamingTheVertex) {
  TempDir tmp;
  for (const char* v : {"nan", "inf", "-inf"}) {
    std::string off = kTetOff;
    off.replace(off.find("0 1 0\n"), 5, std::string("0 ") + v + " 0");
    writeBytes(tmp.file("n.off"), off);
    const std::string m = meshError(tmp.file("n.off"));
    // OpenMesh's text readers cannot parse these; the scan before them names the line.
    EXPECT_NE(m.find("n.off:5: '" + std::string(v) + "' is not a finite number"), std::string::npos) << m;
  }
}

TEST(MeshImport, NonFiniteBinaryVerticesAreErrorsNamingTheVertex) {
  TempDir tmp;
  std::string ply =
      "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  const float v[9] = {0, 0, 0, 1, 0, 0, 0, std::numeric_limits<float>::infinity(), 0};
  ply.append(reinterpret_cast<const char*>(v), sizeof v);
  const unsigned char n = 3;
  const int32_t f[3] = {0, 1, 2};
  ply.append(reinterpret_cast<const char*>(&n), 1);
  ply.append(reinterpret_cast<const char*>(f), sizeof f);
  writeBytes(tmp.file("b.ply"), ply);
  const std::string m = meshError(tmp.file("b.ply"));
  EXPECT_NE(m.find("b.ply: vertex 2 is (0, inf, 0), expected finite coordinates"), std::string::npos) << m;
}

TEST(MeshImport, AFaceNamingAMissingVertexIsAnError) {
  TempDir tmp;
  std::string off = kTetOff;
  off.replace(off.find("3 1 2 3"), 7, "3 1 2 9");
  writeBytes(tmp.file("f.off"), off);
  const std::string m = meshError(tmp.file("f.off"));
  EXPECT_NE(m.find(": face 3 refers to vertex 9, but the file has 4 vertices (0..3)"), std::string::npos) << m;
}

TEST(MeshImport, HeaderCountsBeyondTheFileAreRefusedBeforeReserving) {
  TempDir tmp;
  writeBytes(tmp.file("big.off"), "OFF\n2000000000 2000000000 0\n0 0 0\n");
  std::string m = meshError(tmp.file("big.off"));
  EXPECT_NE(m.find("the header declares 2000000000 vertices and 2000000000 faces, more than the"), std::string::npos)
      << m;
  writeBytes(tmp.file("big.ply"),
             "ply\nformat binary_little_endian 1.0\nelement vertex 1500000000\nproperty float x\nproperty float y\n"
             "property float z\nelement face 1500000000\nproperty list uchar int vertex_indices\nend_header\n" +
                 std::string(64, '\0'));
  m = meshError(tmp.file("big.ply"));
  EXPECT_NE(m.find("the header declares 1500000000 vertices"), std::string::npos) << m;
}

TEST(MeshImport, APlyHeaderThatNeverEndsIsAnErrorNotAHang) {
  // Found by fuzz_mesh: OpenMesh's PLY reader spun for ever at the end of such a file.
  TempDir tmp;
  writeBytes(tmp.file("h.ply"), "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n");
  EXPECT_NE(meshError(tmp.file("h.ply")).find("h.ply: PLY header has no 'end_header' line"), std::string::npos);
  writeBytes(tmp.file("h.ply"), "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nend_hea\n0\n");
  EXPECT_NE(meshError(tmp.file("h.ply")).find("h.ply:5: unknown keyword 'end_hea' in the PLY header"),
            std::string::npos);
  // Found by fuzz_mesh (timeouts): a format line OpenMesh cannot parse, and "\tply", which it
  // also takes for the magic word.
  writeBytes(tmp.file("u.ply"), "PLY\nformat ascii 1.0\nelement vertex 1\nproperty float x\nend_headr\n0\n");
  EXPECT_NE(meshError(tmp.file("u.ply")).find("u.ply:5: unknown keyword 'end_headr'"), std::string::npos)
      << meshError(tmp.file("u.ply"));
  writeBytes(tmp.file("x.ply"), "plx\nformat ascii 1.0\n");
  EXPECT_NE(meshError(tmp.file("x.ply")).find("not a PLY file (its first word is 'plx', not 'ply')"),
            std::string::npos);
  writeBytes(tmp.file("e.ply"),
             "ply\nformat ascii 1.0\nelement vertex 11111111111111111118\nproperty float x\nend_header\n0\n");
  EXPECT_NE(meshError(tmp.file("e.ply")).find("e.ply:3: element count 11111111111111111118 over 2^32"),
            std::string::npos)
      << meshError(tmp.file("e.ply"));
  writeBytes(tmp.file("f.ply"), "ply\nformat ascii |||at z\nelement vertex 1\nproperty float x\nend_header\n0\n");
  EXPECT_NE(meshError(tmp.file("f.ply")).find("f.ply:2: malformed format line"), std::string::npos)
      << meshError(tmp.file("f.ply"));
  writeBytes(tmp.file("t.ply"), "\tply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nend_headeo\n0\n");
  EXPECT_NE(meshError(tmp.file("t.ply")).find("t.ply:5: unknown keyword 'end_headeo' in the PLY header"),
            std::string::npos)
      << meshError(tmp.file("t.ply"));
}

TEST(MeshImport, AMalformedPlyHeaderIsAnErrorNotACrash) {
  // Found by fuzz_mesh: a property with no element before it crashed OpenMesh's PLY reader.
  TempDir tmp;
  writeBytes(tmp.file("p.ply"), "ply\nformat ascii 1.0\nelemdnt vertex 1\nproperty float x\nend_header\n0\n");
  EXPECT_NE(meshError(tmp.file("p.ply")).find("p.ply:3: unknown keyword 'elemdnt' in the PLY header"),
            std::string::npos);
  writeBytes(tmp.file("q.ply"), "ply\nformat ascii 1.0\nproperty float x\nelement vertex 1\nend_header\n0\n");
  EXPECT_NE(meshError(tmp.file("q.ply")).find("q.ply:3: a property before any element in the PLY header"),
            std::string::npos);
}

TEST(MeshImport, AnOffFaceClaimingMoreVerticesThanItsLineHoldsIsAnError) {
  // Found by fuzz_mesh: OpenMesh's OFF reader read on for the claimed count.
  TempDir tmp;
  std::string off = kTetOff;
  off.replace(off.find("3 0 3 2"), 7, "999999999 0 3 2");
  writeBytes(tmp.file("c.off"), off);
  EXPECT_NE(meshError(tmp.file("c.off")).find("c.off:9: face 2 lists 999999999 vertices, but only 7 numbers follow"),
            std::string::npos)
      << meshError(tmp.file("c.off"));
}

TEST(MeshImport, OffFacesAreCheckedAsOpenMeshReadsThemAcrossLines) {
  // Found by fuzz_mesh (out of memory): OpenMesh reads OFF faces as one stream of numbers, so
  // the face " 0 1" (no vertices, and a stray 1) shifts every later face by one number and
  // "-2" becomes a count of four billion indices.
  TempDir tmp;
  writeBytes(tmp.file("s.off"), "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n 0 1\n3 0 -2 1\n3 0 1 3\n3 0 3 2\n");
  EXPECT_NE(meshError(tmp.file("s.off")).find("s.off:8: face 3 lists -2 vertices"), std::string::npos)
      << meshError(tmp.file("s.off"));
  // Found by fuzz_mesh (out of memory): counts split over two lines ("4" then "004 0 0") that
  // OpenMesh reads as one stream; the layout where lines and numbers agree is required.
  writeBytes(tmp.file("c.off"), "OFF\n4 \n 004 0 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n");
  EXPECT_NE(meshError(tmp.file("c.off")).find("c.off:2: expected the three counts 'nv nf ne'"), std::string::npos)
      << meshError(tmp.file("c.off"));
  writeBytes(tmp.file("v.off"), "OFF\n4 1 0\n0 0 0\n1 0\n0 1 0\n0 0 1\n3 0 1 2\n");
  EXPECT_NE(meshError(tmp.file("v.off")).find("v.off:4: vertex 1 has 2 numbers, not 3"), std::string::npos)
      << meshError(tmp.file("v.off"));
  // Faces that span lines are what OpenMesh reads, and are read.
  writeBytes(tmp.file("w.off"), "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1\n2 3 0 1 3\n");
  EXPECT_EQ(readMesh(tmp.file("w.off")).numTriangles(), 2u);
}
