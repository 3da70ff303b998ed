// Config diagnostics: every tests/configs/bad_*.yaml gives exactly the messages in its
// .expected file (file:line:col: error: ...), all reported before anything runs.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "config.h"
#include "sweep.h"

using namespace voxlab;
using namespace voxlab::driver;
namespace fs = std::filesystem;

namespace {
std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
}  // namespace

TEST(ConfigDiagnostics, EveryBadConfigGivesItsExpectedMessages) {
  // Paths relative to the source tree, as a user would type them (ctest runs there).
  int checked = 0;
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator("tests/configs"))
    if (e.path().filename().string().rfind("bad_", 0) == 0 && e.path().extension() == ".yaml")
      files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    SCOPED_TRACE(f.string());
    fs::path expected = f;
    expected.replace_extension(".expected");
    ASSERT_TRUE(fs::exists(expected)) << "missing " << expected;
    Diagnostics d;
    auto c = loadConfig(f.string(), {}, d);
    EXPECT_FALSE(c.has_value());
    EXPECT_EQ(d.str(), slurp(expected));
    ++checked;
  }
  EXPECT_GE(checked, 9);
}

TEST(ConfigDiagnostics, ManyErrorsAreAllReported) {
  Diagnostics d;
  EXPECT_FALSE(loadConfig("tests/configs/bad_many.yaml", {}, d));
  EXPECT_EQ(d.errorCount(), 6u);
}

TEST(ConfigDiagnostics, CommandLineOverrideIsValidatedLikeTheFile) {
  Diagnostics d;
  LoadOptions o;
  o.sets = {"mc.threshold=abc"};
  EXPECT_FALSE(loadConfig("tests/configs/tiny.yaml", o, d));
  EXPECT_EQ(d.str(),
            "--set mc.threshold=abc: error: stage 'iso.marching_cubes': 'threshold': expected a number, found 'abc'\n");
}

TEST(Config, DefaultsAreFilledAndOverridesApply) {
  Diagnostics d;
  LoadOptions o;
  o.sets = {"repeats=5", "img.width=20", "sphere.radius=6"};
  auto c = loadConfig("tests/configs/tiny.yaml", o, d);
  ASSERT_TRUE(c) << d.str();
  EXPECT_EQ(c->repeats, 5);
  EXPECT_EQ(c->step("img")->params.getInt("width"), 20);
  EXPECT_EQ(c->step("mc")->params.getBool("shell"), false);           // default
  EXPECT_EQ(c->step("mc")->params.getString("normals"), "gradient");  // default
  EXPECT_DOUBLE_EQ(c->dataset("sphere")->step.params.getDouble("radius"), 6);
}

TEST(Config, QuickAndSetOnASweptKeyPinIt) {
  Diagnostics d;
  LoadOptions o;
  o.quick = true;
  o.sets = {"mc.threshold=0.5"};
  auto c = loadConfig("tests/configs/tiny.yaml", o, d);
  ASSERT_TRUE(c) << d.str();
  EXPECT_EQ(c->repeats, 1);  // from quick:
  auto pts = expandSweep(*c);
  ASSERT_EQ(pts.size(), 2u);  // two datasets x the pinned threshold
  EXPECT_EQ(formatValue(*pts[0].value("mc.threshold")), "0.5");
}

TEST(Sweep, GridIsCartesianAndZipIsParallel) {
  const char* text = R"(
experiment: t
datasets:
  a: {stage: source.sphere}
  b: {stage: source.torus}
steps:
  - {stage: iso.marching_cubes, label: mc, params: {threshold: 0}}
sweep:
  grid:
    mc.shell: [false, true]
  zip:
    mc.threshold: [1, 2, 3]
    mc.normals: [gradient, mesh, gradient]
)";
  Diagnostics d;
  auto c = loadConfigText(text, "inline.yaml", {}, d);
  ASSERT_TRUE(c) << d.str();
  auto pts = expandSweep(*c);
  ASSERT_EQ(pts.size(), 2u * 2u * 3u);
  EXPECT_EQ(pts[0].dataset, "a");
  EXPECT_EQ(pts[6].dataset, "b");
  EXPECT_EQ(formatValue(*pts[4].value("mc.shell")), "true");
  EXPECT_EQ(formatValue(*pts[4].value("mc.threshold")), "2");
  EXPECT_EQ(formatValue(*pts[4].value("mc.normals")), "mesh");
  EXPECT_EQ(pts[11].id(), "p0011");
}

TEST(Sweep, ZipListsMustHaveEqualLengths) {
  const char* text = R"(
experiment: t
datasets:
  a: {stage: source.sphere}
steps:
  - {stage: iso.marching_cubes, label: mc, params: {threshold: 0}}
sweep:
  zip:
    mc.threshold: [1, 2, 3]
    mc.normals: [gradient, mesh]
)";
  Diagnostics d;
  EXPECT_FALSE(loadConfigText(text, "z.yaml", {}, d));
  EXPECT_EQ(d.str(), "z.yaml:10:5: error: sweep.zip.mc.normals has 2 values but the other zipped lists have 3\n");
}

TEST(Sweep, SeveralZipGroupsAndTheCurrentDatasetAxis) {
  const char* text = R"(
experiment: t
datasets:
  a: {stage: source.sphere}
  b: {stage: source.torus}
steps:
  - {stage: iso.marching_cubes, label: mc, params: {threshold: 0}}
sweep:
  zip:
    - dataset: [a, b]
      mc.threshold: [1, 2]
    - dataset.dims: [[8, 8, 8], [16, 16, 16], [32, 32, 32]]
      dataset.spacing: [[4, 4, 4], [2, 2, 2], [1, 1, 1]]
)";
  Diagnostics d;
  auto c = loadConfigText(text, "z.yaml", {}, d);
  ASSERT_TRUE(c) << d.str();
  auto pts = expandSweep(*c);
  ASSERT_EQ(pts.size(), 6u);
  EXPECT_EQ(pts[4].dataset, "b");
  EXPECT_EQ(formatValue(*pts[4].value("mc.threshold")), "2");
  EXPECT_EQ(formatValue(*pts[4].value("dataset.dims")), "[16, 16, 16]");
  LoadOptions o;
  o.sets = {"dataset=b"};  // keeps b's own tuple (threshold 2)
  Diagnostics d2;
  auto c2 = loadConfigText(text, "z.yaml", o, d2);
  ASSERT_TRUE(c2) << d2.str();
  auto p2 = expandSweep(*c2);
  ASSERT_EQ(p2.size(), 3u);
  EXPECT_EQ(p2[0].dataset, "b");
  EXPECT_EQ(formatValue(*p2[0].value("mc.threshold")), "2");
}

TEST(Sweep, CurrentDatasetAxisNeedsTheParameterOnEveryDataset) {
  const char* text = R"(
experiment: t
datasets:
  a: {stage: source.sphere}
  m: {stage: source.marschner_lobb}
sweep:
  grid:
    dataset.radius: [3, 4]
)";
  Diagnostics d;
  EXPECT_FALSE(loadConfigText(text, "r.yaml", {}, d));
  EXPECT_EQ(d.str(),
            "r.yaml:8:5: error: sweep key 'dataset.radius': stage 'source.marschner_lobb' has no parameter 'radius'\n");
}
