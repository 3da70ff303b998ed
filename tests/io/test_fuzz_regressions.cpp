// Every input the fuzzers found (tests/fuzz/regressions/) stays an InputError: no crash, no hang,
// no other exception.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/error.h"
#include "core/mesh.h"
#include "io/nrrd_reader.h"
#include "io/vdb_io.h"

using namespace voxlab;
namespace fs = std::filesystem;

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
  try {
    io::readNrrd(p);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("line 7: NRRD field 'data file' given twice"), std::string::npos) << e.what();
  }
}

// Found by fuzz_mesh (the process aborted; minimised here): OpenMesh's OBJ reader asserts on a
// face line none of whose words it reads as a vertex ("f /3 2 1": a word that starts with '/'
// ends its scan of the line). OBJ is read by our own parser, which refuses the word on its line.
TEST(FuzzRegressions, ObjFaceOfCoordinatesIsRefusedOnItsLine) {
  const std::string p = std::string(VOXLAB_TEST_DIR) + "/fuzz/regressions/mesh_obj_face_without_vertices.obj";
  try {
    readMesh(p);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(":5: face 2: '/3' is not a vertex number"), std::string::npos) << e.what();
  }
}
