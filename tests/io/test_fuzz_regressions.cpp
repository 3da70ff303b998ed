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
    else if (ext == ".ply" || ext == ".off") EXPECT_THROW(readMesh(p), InputError);
    else if (ext == ".vdb") EXPECT_THROW(io::readVdb(p), InputError);
    else ADD_FAILURE() << "no reader for " << p;
  }
  EXPECT_GE(n, 4);
}
