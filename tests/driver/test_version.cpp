// `voxlab --version`: version, the revision compiled in, compiler and libraries.
#include <gtest/gtest.h>

#include <regex>

#include "config_test_util.h"
#include "version.h"

TEST(Version, PrintsVersionBuiltRevisionCompilerAndLibraries) {
  std::vector<std::string> args = {"voxlab", "--version"};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  std::ostringstream out, err;
  EXPECT_EQ(voxlab::driver::cliMain(int(argv.size()), argv.data(), out, err), 0) << err.str();
  const std::string v = out.str();
  EXPECT_TRUE(std::regex_search(v, std::regex("^voxlab [0-9]+\\.[0-9]+\\.[0-9]+\n"))) << v;
  EXPECT_TRUE(std::regex_match(voxlab::driver::builtRevision(), std::regex("[0-9a-f]{12}(-dirty)?|unknown")))
      << voxlab::driver::builtRevision();
  EXPECT_NE(v.find("revision  " + voxlab::driver::builtRevision() + " (at build time)"), std::string::npos) << v;
  for (const char* lib : {"compiler  ", "Embree 3.", "OpenVDB 10.", "OpenMesh 9.", "OpenImageIO 2.", "oneTBB",
                          "yaml-cpp 0.", "fmt ", "CLI11 "})
    EXPECT_NE(v.find(lib), std::string::npos) << lib << " in\n" << v;
}
