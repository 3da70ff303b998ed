// Every stage knows the file that registers it, and `voxlab describe` prints it, so a stage
// name leads to its adapter (and from there to the method it calls).
#include <gtest/gtest.h>

#include <filesystem>

#include "cli.h"
#include "core/stage.h"

using namespace voxlab;

TEST(StageSource, RepoRelativeFromBuildFolderOrAbsolutePaths) {
  EXPECT_EQ(repoRelativeSource("../engine/stages/dsr_stages.cpp"), "engine/stages/dsr_stages.cpp");
  EXPECT_EQ(repoRelativeSource("/home/x/tests/voxlab/engine/stages/cut_stages.cpp"), "engine/stages/cut_stages.cpp");
  EXPECT_EQ(repoRelativeSource("/work/wt-tests/tests/driver/test_x.cpp"), "tests/driver/test_x.cpp");
  EXPECT_EQ(repoRelativeSource("engine/stages/a.cpp"), "engine/stages/a.cpp");
  EXPECT_EQ(repoRelativeSource("elsewhere/a.cpp"), "elsewhere/a.cpp");  // nothing to cut: kept as given
}

TEST(StageSource, EveryStageNamesAnExistingFileThatRegistersIt) {
  const std::filesystem::path root = VOXLAB_SOURCE_DIR;
  for (const auto* s : Registry::all()) {
    SCOPED_TRACE(s->name);
    ASSERT_FALSE(s->source.empty());
    EXPECT_EQ(s->source.rfind("engine/stages/", 0), 0u) << s->source;
    EXPECT_TRUE(std::filesystem::exists(root / s->source)) << s->source;
    EXPECT_NE(driver::describeStage(s->name).find("source: " + s->source + "\n"), std::string::npos);
  }
}

TEST(StageSource, FamiliesLeadToTheirAdapterFiles) {
  const std::pair<const char*, const char*> expect[] = {
      {"dsr.render", "engine/stages/dsr_stages.cpp"},
      {"shade.grey6", "engine/stages/shade_stages.cpp"},
      {"shade.adaptive", "engine/stages/shade_stages.cpp"},
      {"cut.buffer", "engine/stages/cut_stages.cpp"},
      {"cut.planes", "engine/stages/cut_stages.cpp"},
      {"metric.surface_image", "engine/stages/metric_stages.cpp"},
      {"iso.marching_cubes", "engine/stages/iso_stages.cpp"},
  };
  for (const auto& [name, file] : expect) {
    const StageInfo* s = Registry::find(name);
    ASSERT_NE(s, nullptr) << name;
    EXPECT_EQ(s->source, file) << name;
  }
}
