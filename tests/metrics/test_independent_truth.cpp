// The metrics (Embree ray casting and closest points, analytic fields, reference renders) are
// the ground truth the methods are measured against: a method that called them would be graded
// by its own helper. No engine file outside engine/metrics and the stage adapters includes them.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace fs = std::filesystem;

TEST(IndependentTruth, NoMethodIncludesTheMetrics) {
  const fs::path engine = fs::path(VOXLAB_TEST_DIR).parent_path() / "engine";
  ASSERT_TRUE(fs::is_directory(engine)) << engine;
  int files = 0;
  for (const auto& e : fs::recursive_directory_iterator(engine)) {
    if (!e.is_regular_file()) continue;
    const std::string rel = fs::relative(e.path(), engine).generic_string();
    if (rel.rfind("metrics/", 0) == 0 || rel.rfind("stages/", 0) == 0) continue;
    ++files;
    std::ifstream in(e.path());
    int line_no = 0;
    for (std::string line; std::getline(in, line);) {
      ++line_no;
      EXPECT_EQ(line.find("#include \"metrics/"), std::string::npos)
          << "engine/" << rel << ":" << line_no << ": " << line;
    }
  }
  EXPECT_GT(files, 50);
}
