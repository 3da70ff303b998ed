// Relative file parameters resolve against the config file's folder (absolute ones stay), once,
// when the config is loaded: the stages, resolved.yaml and the CSV axis columns all see the
// resolved path. Runs without --out write to runs/<experiment>, never into results/.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include "config.h"
#include "html_report.h"
#include "config_test_util.h"

using namespace voxlab;
using namespace voxlab::driver;
namespace fs = std::filesystem;

namespace {

std::string text(const fs::path& p) { return readFile(p.string()); }

const std::string kRawConfig = R"(experiment: tests/config_paths
datasets:
  v: {stage: source.raw, params: {path: data/v.raw, dims: [4, 4, 4], type: uint8}}
steps:
  - {stage: iso.marching_cubes, label: mc, params: {threshold: 100}}
outputs: {images: false}
)";

/// <dir>/exp/c.yaml (kRawConfig) beside <dir>/exp/data/v.raw (a 4^3 ball of 200 in 0).
fs::path writeRawExperiment(const fs::path& dir) {
  fs::create_directories(dir / "exp" / "data");
  std::string vox(64, '\0');
  for (int z = 1; z < 3; ++z)
    for (int y = 1; y < 3; ++y)
      for (int x = 1; x < 3; ++x) vox[size_t(z * 16 + y * 4 + x)] = char(200);
  std::ofstream(dir / "exp" / "data" / "v.raw", std::ios::binary) << vox;
  std::ofstream(dir / "exp" / "c.yaml") << kRawConfig;
  return dir / "exp" / "c.yaml";
}

/// Runs with the working directory at `cwd` (restored afterwards).
int runIn(const fs::path& cwd, std::vector<std::string> args, std::string* err) {
  const fs::path saved = fs::current_path();
  fs::current_path(cwd);
  const int rc = testutil::runCli(std::move(args), err);
  fs::current_path(saved);
  return rc;
}

}  // namespace

TEST(ConfigPaths, RelativeInputResolvesAgainstTheConfigFolderNotTheWorkingDirectory) {
  const fs::path dir = testutil::freshDir("config_paths", "raw");
  const fs::path cfg = writeRawExperiment(dir);
  fs::create_directories(dir / "elsewhere");
  std::string err;
  // From a folder that has no data/v.raw: the config's own folder is where it is looked up.
  ASSERT_EQ(runIn(dir / "elsewhere", {"run", cfg.string(), "--no-progress", "--out", (dir / "out").string()}, &err), 0)
      << err;
  const auto runs = driver::readCsv((dir / "out" / "runs.csv").string());
  ASSERT_EQ(runs.rows.size(), 1u);
  EXPECT_EQ(runs.cell(0, "status"), "ok") << runs.cell(0, "message");
  EXPECT_GT(std::stod(runs.cell(0, "mc.triangles")), 0);
  // resolved.yaml records the path that was read; config.yaml keeps what the user wrote.
  const std::string resolved = text(dir / "out" / "resolved.yaml");
  EXPECT_NE(resolved.find("path: " + (dir / "exp" / "data" / "v.raw").string()), std::string::npos) << resolved;
  EXPECT_NE(text(dir / "out" / "config.yaml").find("path: data/v.raw"), std::string::npos);
  // Reloading the run folder (voxlab report, merge) resolves the paths as the run did.
  EXPECT_EQ(loadRunConfig((dir / "out").string()).dataset("v")->step.params.getString("path"),
            (dir / "exp" / "data" / "v.raw").string());
}

TEST(ConfigPaths, SetValuesAreRelativeToTheWorkingDirectoryAlsoWhenARunFolderIsReloaded) {
  const fs::path dir = testutil::freshDir("config_paths", "set");
  const fs::path cfg = writeRawExperiment(dir);
  std::string err;
  ASSERT_EQ(runIn(dir, {"run", cfg.string(), "--no-progress", "--set", "v.path=exp/data/v.raw", "--out", "out"}, &err),
            0)
      << err;
  const auto runs = driver::readCsv((dir / "out" / "runs.csv").string());
  ASSERT_EQ(runs.rows.size(), 1u);
  EXPECT_EQ(runs.cell(0, "status"), "ok") << runs.cell(0, "message");
  EXPECT_NE(text(dir / "out" / "resolved.yaml").find("path: exp/data/v.raw"), std::string::npos);
  const fs::path saved = fs::current_path();
  fs::current_path(dir);
  const std::string reloaded = loadRunConfig("out").dataset("v")->step.params.getString("path");
  fs::current_path(saved);
  EXPECT_EQ(reloaded, "exp/data/v.raw");
}

TEST(ConfigPaths, LoaderStoresTheResolvedPathOnceForParamsAndAxes) {
  const std::string yaml = R"(experiment: tests/config_paths
datasets:
  a: {stage: source.nrrd, params: {path: ../../../shared/data/volumes/hydrogen.nrrd}}
  b: {stage: source.nrrd, params: {path: /abs/x.nrrd}}
  m: {stage: source.mesh, params: {path: ./meshes/../meshes/bunny.ply}}
steps:
  - {stage: contour.slice_mesh, label: cut, inputs: {mesh: m}, params: {save_path: out/cut.contours}}
sweep:
  grid:
    a.path: [x.nrrd, /y.nrrd]
)";
  Diagnostics d;
  auto c = loadConfigText(yaml, "configs/thesis/c.yaml", {}, d);
  ASSERT_TRUE(c) << d.str();
  EXPECT_EQ(c->dataset("a")->step.params.getString("path"), "../shared/data/volumes/hydrogen.nrrd");
  EXPECT_EQ(c->dataset("b")->step.params.getString("path"), "/abs/x.nrrd");
  EXPECT_EQ(c->dataset("m")->step.params.getString("path"), "configs/thesis/meshes/bunny.ply");
  EXPECT_EQ(c->step("cut")->params.getString("save_path"), "configs/thesis/out/cut.contours");
  ASSERT_EQ(c->grid.size(), 1u);
  EXPECT_EQ(std::get<std::string>(c->grid[0].values[0]), "configs/thesis/x.nrrd");
  EXPECT_EQ(std::get<std::string>(c->grid[0].values[1]), "/y.nrrd");
  // Not a file parameter: untouched.
  auto c2 =
      loadConfigText("experiment: t\ndatasets:\n  r: {stage: contour.rtstruct, params: {path: a.dcm, roi: x/y}}\n",
                     "configs/c.yaml", {}, d);
  ASSERT_TRUE(c2) << d.str();
  EXPECT_EQ(c2->dataset("r")->step.params.getString("path"), "configs/a.dcm");
  EXPECT_EQ(c2->dataset("r")->step.params.getString("roi"), "x/y");
  // A config in the working directory, and an explicit base folder (a run folder's config.yaml
  // names the config it came from).
  auto c3 = loadConfigText(yaml, "c.yaml", {}, d);
  EXPECT_EQ(c3->dataset("a")->step.params.getString("path"), "../../../shared/data/volumes/hydrogen.nrrd");
  LoadOptions lo;
  lo.base_dir = "/data/cfg";
  auto c4 = loadConfigText(yaml, "runs/x/config.yaml", lo, d);
  EXPECT_EQ(c4->dataset("m")->step.params.getString("path"), "/data/cfg/meshes/bunny.ply");
  // --set values were typed in a shell: relative to the working directory, as given
  LoadOptions set;
  set.sets = {"m.path=build/x.ply", "cut.save_path=build/cut.contours", "a.path=build/a.nrrd"};
  auto c5 = loadConfigText(yaml, "configs/thesis/c.yaml", set, d);
  ASSERT_TRUE(c5) << d.str();
  EXPECT_EQ(c5->dataset("m")->step.params.getString("path"), "build/x.ply");
  EXPECT_EQ(c5->step("cut")->params.getString("save_path"), "build/cut.contours");
  EXPECT_EQ(c5->dataset("b")->step.params.getString("path"), "/abs/x.nrrd");
}

TEST(ConfigPaths, EveryShippedConfigFindsItsDataFromAnyWorkingDirectory) {
  const fs::path data = VOXLAB_SHARED_DATA;
  if (!fs::is_directory(data / "volumes")) GTEST_SKIP() << "../shared/data not found: " << data;
  int files = 0;
  for (const auto& sub : fs::directory_iterator(fs::path(VOXLAB_SOURCE_DIR) / "configs"))
    for (const auto& e : fs::directory_iterator(sub.path())) {
      if (e.path().extension() != ".yaml") continue;
      SCOPED_TRACE(e.path().string());
      Diagnostics d;
      auto c = loadConfig(fs::absolute(e.path()).string(), {}, d);
      ASSERT_TRUE(c) << d.str();
      std::vector<const StepConfig*> steps;
      for (const auto& ds : c->datasets) steps.push_back(&ds.step);
      for (const auto& s : c->steps) steps.push_back(&s);
      for (const auto* s : steps)
        for (const auto& spec : s->info->params) {
          if (!spec.is_file || spec.name != "path") continue;
          const std::string p = s->params.getString(spec.name);
          if (p.find("shared/data") == std::string::npos) continue;
          ++files;
          EXPECT_TRUE(fs::path(p).is_absolute()) << p;
          // a slice pattern names its first slice
          const std::string first = std::regex_replace(p, std::regex("%d"), "1");
          EXPECT_TRUE(fs::exists(first)) << p;
        }
    }
  EXPECT_GT(files, 30);
}

TEST(RunFolders, RunWithoutOutWritesToTheUntrackedRunsFolder) {
  const fs::path dir = testutil::freshDir("config_paths", "default_out");
  const fs::path cfg = writeRawExperiment(dir);
  std::string err;
  ASSERT_EQ(runIn(dir, {"run", cfg.string(), "--no-progress"}, &err), 0) << err;
  EXPECT_TRUE(fs::exists(dir / "runs" / "tests" / "config_paths" / "runs.csv"));
  EXPECT_FALSE(fs::exists(dir / "results"));
  // and git ignores it
  EXPECT_NE(text(fs::path(VOXLAB_SOURCE_DIR) / ".gitignore").find("\n/runs/\n"), std::string::npos);
}

TEST(RunFolders, ScriptsThatWriteCommittedResultsNameTheirOutputFolder) {
  // Every `voxlab run` in a script names --out: without it a run lands in runs/ (untracked),
  // and a script regenerating results/ would silently commit nothing new.
  int runs = 0;
  for (const char* d : {"scripts", "experiments"})
    for (const auto& e : fs::recursive_directory_iterator(fs::path(VOXLAB_SOURCE_DIR) / d)) {
      if (e.path().extension() != ".sh") continue;
      std::ifstream in(e.path());
      std::string line;
      for (int n = 1; std::getline(in, line); ++n) {
        const auto hash = line.find('#');
        const std::string code = line.substr(0, hash);
        if (!std::regex_search(code, std::regex("voxlab[\"']? run "))) continue;
        ++runs;
        EXPECT_NE(code.find("--out"), std::string::npos) << e.path().string() << ":" << n << ": " << line;
      }
    }
  EXPECT_GE(runs, 5);
  EXPECT_NE(text(fs::path(VOXLAB_SOURCE_DIR) / "scripts" / "regenerate-thesis.sh").find("--out \"results/thesis/$n\""),
            std::string::npos);
}
