// Every input the fuzzers found (tests/fuzz/regressions/) stays an InputError: no crash, no hang,
// no other exception.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "core/error.h"
#include "core/mesh.h"
#include "core/volume.h"
#include "io/nrrd_reader.h"
#include "io/vdb_io.h"

using namespace voxlab;
namespace fs = std::filesystem;

namespace {

/// `read(path)` must refuse the file with an InputError whose message contains `text`.
template <class Read>
void expectRefused(Read&& read, const std::string& path, const std::string& text) {
  try {
    read(path);
    ADD_FAILURE() << path << ": accepted";
  } catch (const InputError& e) { EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what(); }
}
const auto kNrrd = [](const std::string& p) { io::readNrrd(p); };
const auto kMesh = [](const std::string& p) { readMesh(p); };
const auto kVdb = [](const std::string& p) { io::readVdb(p); };

}  // namespace

TEST(FuzzRegressions, EveryFoundInputIsRefusedWithAnInputError) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(std::string(VOXLAB_TEST_DIR) + "/fuzz/regressions")) {
    const std::string p = e.path().string(), ext = e.path().extension().string();
    SCOPED_TRACE(p);
    ++n;
    if (ext == ".nrrd") EXPECT_THROW(io::readNrrd(p), InputError);
    else if (ext == ".ply" || ext == ".off" || ext == ".obj") EXPECT_THROW(readMesh(p), InputError);
    else if (ext == ".vdb") EXPECT_THROW(io::readVdb(p), InputError);
    else ADD_FAILURE() << "no reader for " << p;
  }
  EXPECT_GE(n, 4);
}

// Found by fuzz_nrrd (>10 s under ASan): 'data file' given again and again, each a list of
// 100,000 generated names. A repeated field is refused on its line, before any list is expanded.
TEST(FuzzRegressions, NrrdFieldGivenTwiceIsRefusedOnItsLine) {
  const std::string p = std::string(VOXLAB_TEST_DIR) + "/fuzz/regressions/nrrd_data_file_repeated.nrrd";
  expectRefused(kNrrd, p, "line 7: NRRD field 'data file' given twice");
}

// Found by fuzz_mesh (the process aborted; minimised here): OpenMesh's OBJ reader asserts on a
// face line none of whose words it reads as a vertex ("f /3 2 1": a word that starts with '/'
// ends its scan of the line). OBJ is read by our own parser, which refuses the word on its line.
TEST(FuzzRegressions, ObjFaceOfCoordinatesIsRefusedOnItsLine) {
  const std::string p = std::string(VOXLAB_TEST_DIR) + "/fuzz/regressions/mesh_obj_face_without_vertices.obj";
  expectRefused(kMesh, p, ":5: face 2: '/3' is not a vertex number");
}

// Found by fuzz_vdb (out of memory: OpenVDB's grid metadata reader built a 1.6 GB string from a
// corrupt length, twice, before failing): the lengths at the head of every grid's section
// (compression flags, metadata entries, transform type) are walked first, so the file is
// refused before OpenVDB allocates anything it claims.
TEST(FuzzRegressions, VdbGridMetadataIsCheckedBeforeOpenVdbReadsIt) {
  const std::string p = std::string(VOXLAB_TEST_DIR) + "/fuzz/regressions/vdb_grid_metadata_count.vdb";
  expectRefused(kVdb, p, "grid metadata count 1768318529 is not plausible");
}

// Found by fuzz_vdb (out of memory in the file's metadata): OpenVDB reads a typed value (here a
// vec4i) in its type's size whatever byte count the entry claims, so a wrong count moved it off
// the layout the length check had walked. A typed entry must claim its type's size.
TEST(FuzzRegressions, VdbTypedMetadataMustClaimItsTypesSize) {
  const std::string p = std::string(VOXLAB_TEST_DIR) + "/fuzz/regressions/vdb_typed_metadata_size.vdb";
  expectRefused(kVdb, p, "metadata of type vec4i claims 12 bytes, its type has 16");
}

// The delayed-load metadata OpenVDB writes with every grid holds arrays of a count it reads
// and allocates: a count beyond the file is refused before OpenVDB sees it.
TEST(FuzzRegressions, VdbDelayedLoadCountIsCheckedBeforeOpenVdbAllocatesIt) {
  Volume<float> v(12, 10, 9);
  for (int64_t k = 0; k < v.nz(); ++k)
    for (int64_t j = 0; j < v.ny(); ++j)
      for (int64_t i = 0; i < v.nx(); ++i) v.at(i, j, k) = float(i + j - k);
  const std::string p =
      (fs::temp_directory_path() / ("voxlab_delayed_" + std::to_string(::getpid()) + ".vdb")).string();
  io::writeVdb(v, p);
  EXPECT_NO_THROW(io::readVdb(p));
  std::string bytes;
  {
    std::ifstream in(p, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  const std::string type = "__delayedload";
  const size_t at = bytes.find(type);
  ASSERT_NE(at, std::string::npos) << "OpenVDB wrote no delayed-load metadata";
  const uint32_t huge = 0x40000000;  // the count, after the entry's byte count
  std::memcpy(&bytes[at + type.size() + 4], &huge, 4);
  {
    std::ofstream out(p, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), std::streamsize(bytes.size()));
  }
  expectRefused(kVdb, p, "delayed-load count 1073741824 is not plausible");
  fs::remove(p);
}
