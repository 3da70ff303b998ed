// The run loop end to end through the CLI: determinism across thread counts, failed points,
// resume, shards + merge, SIGINT, tables and charts.
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include "cli.h"
#include "columns.h"
#include "csv.h"
#include "driver/config_test_util.h"
#include "metrics/embree_render.h"
#include "report.h"

using namespace voxlab::driver;
namespace fs = std::filesystem;

namespace {

fs::path tempDir(const std::string& name) {
  fs::path p = fs::temp_directory_path() / ("voxlab_test_" + std::to_string(::getpid())) / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

int runVoxlab(std::vector<std::string> args, std::string* out_text = nullptr, std::string* err_text = nullptr) {
  args.insert(args.begin(), "voxlab");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  std::ostringstream out, err;
  int rc = cliMain(int(argv.size()), argv.data(), out, err);
  if (out_text) *out_text = out.str();
  if (err_text) *err_text = err.str();
  return rc;
}

std::string csvNoTimings(const fs::path& p) { return voxlab::testutil::stableCsv(p); }
std::string bytes(const fs::path& p) { return voxlab::testutil::fileBytes(p); }

}  // namespace

TEST(DriverRun, SameConfigGivesIdenticalResultsWhateverTheThreadCount) {
  auto a = tempDir("det_a"), b = tempDir("det_b"), c = tempDir("det_c");
  ASSERT_EQ(runVoxlab({"run", "tests/configs/tiny.yaml", "--threads", "1", "--out", a.string(), "--no-progress"}), 0);
  ASSERT_EQ(runVoxlab({"run", "tests/configs/tiny.yaml", "--threads", "2", "--out", b.string(), "--no-progress"}), 0);
  ASSERT_EQ(runVoxlab({"run", "tests/configs/tiny.yaml", "--threads", "2", "--out", c.string(), "--no-progress"}), 0);
  for (const char* f : {"runs.csv", "summary.csv"}) {
    EXPECT_EQ(csvNoTimings(a / f), csvNoTimings(b / f)) << f;
    EXPECT_EQ(csvNoTimings(b / f), csvNoTimings(c / f)) << f;
  }
  int images = 0;
  for (const auto& e : fs::directory_iterator(a / "images")) {
    EXPECT_EQ(bytes(e.path()), bytes(b / "images" / e.path().filename())) << e.path();
    ++images;
  }
  EXPECT_EQ(images, 6);  // 2 datasets x 3 thresholds, first repetition only
  CsvTable runs = readCsv((a / "runs.csv").string());
  EXPECT_EQ(runs.rows.size(), 12u);  // 6 points x 2 repeats
  EXPECT_TRUE(fs::exists(a / "resolved.yaml"));
  EXPECT_TRUE(fs::exists(a / "chart.dat"));
}

TEST(DriverRun, CountersMatchTheAnalyticGroundTruth) {
  auto d = tempDir("truth");
  ASSERT_EQ(runVoxlab({"run", "tests/configs/tiny.yaml", "--quick", "--out", d.string(), "--no-progress"}), 0);
  CsvTable s = readCsv((d / "summary.csv").string());
  ASSERT_EQ(s.rows.size(), 6u);
  for (size_t i = 0; i < s.rows.size(); ++i) {
    SCOPED_TRACE(s.cell(i, "point"));
    EXPECT_EQ(s.cell(i, "status"), "ok");
    EXPECT_EQ(s.cell(i, "topo.watertight"), "1");
    EXPECT_EQ(s.cell(i, "topo.components"), "1");
    EXPECT_EQ(s.cell(i, "topo.euler"), s.cell(i, "dataset") == "sphere" ? "2" : "0");
    EXPECT_LT(std::stod(s.cell(i, "err.max_voxels")), 0.1);
    EXPECT_EQ(s.cell(i, "img.rays"), std::to_string(48 * 40));
  }
}

TEST(DriverRun, FailingPointIsRecordedAndTheSweepGoesOn) {
  auto dir = tempDir("fail");
  fs::path cfg = dir / "cfg.yaml";
  std::ofstream(cfg) << R"(
experiment: tests/fail
datasets:
  missing:
    stage: source.raw
    params: {path: /nonexistent/x.raw, dims: [4, 4, 4], type: uint8}
  sphere: {stage: source.sphere, params: {dims: [16, 16, 16]}}
steps:
  - {stage: iso.marching_cubes, label: mc, params: {threshold: 0}}
)";
  std::string out, err;
  EXPECT_EQ(runVoxlab({"run", cfg.string(), "--out", (dir / "out").string(), "--no-progress"}, &out, &err), 1);
  CsvTable runs = readCsv((dir / "out/runs.csv").string());
  ASSERT_EQ(runs.rows.size(), 2u);
  EXPECT_EQ(runs.cell(0, "dataset"), "missing");
  EXPECT_EQ(runs.cell(0, "status"), "failed");
  EXPECT_EQ(runs.cell(0, "message"), "dataset 'missing': /nonexistent/x.raw: file not found");
  EXPECT_EQ(runs.cell(1, "status"), "ok");
  EXPECT_NE(err.find("failed: p0000"), std::string::npos) << err;
}

TEST(DriverRun, ThresholdOutsideTheDataIsAWarningAndAnEmptyMesh) {
  auto d = tempDir("range");
  ASSERT_EQ(runVoxlab({"run", "tests/configs/tiny.yaml", "--quick", "--set", "mc.threshold=1000", "--out", d.string(),
                       "--no-progress"}),
            0);
  CsvTable runs = readCsv((d / "runs.csv").string());
  ASSERT_EQ(runs.rows.size(), 2u);
  EXPECT_EQ(runs.cell(0, "mc.triangles"), "0");
  EXPECT_NE(runs.cell(0, "message").find("threshold 1000 is outside the data range"), std::string::npos);
}

TEST(DriverRun, ResumeSkipsRecordedPointsAndGivesTheSameResult) {
  auto full = tempDir("res_full"), part = tempDir("res_part");
  ASSERT_EQ(runVoxlab({"run", "tests/configs/tiny.yaml", "--out", full.string(), "--no-progress"}), 0);
  ASSERT_EQ(runVoxlab({"run", "tests/configs/tiny.yaml", "--out", part.string(), "--no-progress"}), 0);
  CsvTable t = readCsv((part / "runs.csv").string());
  t.rows.resize(5);  // as if interrupted after 2.5 points
  writeFileAtomic((part / "runs.csv").string(), formatCsv(t));
  std::string out;
  ASSERT_EQ(runVoxlab({"run", "tests/configs/tiny.yaml", "--out", part.string(), "--resume", "--no-progress"}, &out),
            0);
  EXPECT_NE(out.find("(5 already done)"), std::string::npos) << out;
  EXPECT_EQ(csvNoTimings(full / "runs.csv"), csvNoTimings(part / "runs.csv"));
  EXPECT_EQ(csvNoTimings(full / "summary.csv"), csvNoTimings(part / "summary.csv"));
}

TEST(DriverRun, ResumeRefusesAChangedConfig) {
  auto d = tempDir("res_changed");
  ASSERT_EQ(runVoxlab({"run", "tests/configs/tiny.yaml", "--quick", "--out", d.string(), "--no-progress"}), 0);
  std::string err;
  EXPECT_EQ(runVoxlab({"run", "tests/configs/tiny.yaml", "--quick", "--set", "img.width=10", "--out", d.string(),
                       "--resume", "--no-progress"},
                      nullptr, &err),
            2);
  EXPECT_NE(err.find("cannot resume: the config changed"), std::string::npos) << err;
}

TEST(DriverRun, ShardsMergeIntoTheSingleRun) {
  auto single = tempDir("sh_single"), s0 = tempDir("sh_0"), s1 = tempDir("sh_1"), merged = tempDir("sh_merged");
  ASSERT_EQ(runVoxlab({"run", "tests/configs/tiny.yaml", "--out", single.string(), "--no-progress"}), 0);
  ASSERT_EQ(runVoxlab({"run", "tests/configs/tiny.yaml", "--shard", "0/2", "--out", s0.string(), "--no-progress"}), 0);
  ASSERT_EQ(runVoxlab({"run", "tests/configs/tiny.yaml", "--shard", "1/2", "--out", s1.string(), "--no-progress"}), 0);
  EXPECT_EQ(readCsv((s0 / "runs.csv").string()).rows.size(), 6u);
  ASSERT_EQ(runVoxlab({"merge", s0.string(), s1.string(), "--out", merged.string()}), 0);
  EXPECT_EQ(csvNoTimings(single / "runs.csv"), csvNoTimings(merged / "runs.csv"));
  EXPECT_EQ(csvNoTimings(single / "summary.csv"), csvNoTimings(merged / "summary.csv"));
  EXPECT_EQ(voxlab::testutil::stableTable(single / "tiny_table.md"),
            voxlab::testutil::stableTable(merged / "tiny_table.md"));
  EXPECT_EQ(runVoxlab({"merge", s0.string(), s0.string(), "--out", tempDir("sh_dup").string()}),
            2);  // overlapping shards
}

TEST(DriverRun, TableShowsPublishedBesideOursWithRatios) {
  auto d = tempDir("table");
  ASSERT_EQ(runVoxlab({"run", "tests/configs/tiny.yaml", "--quick", "--out", d.string(), "--no-progress"}), 0);
  CsvTable s = readCsv((d / "summary.csv").string());
  std::string sphere, torus;
  for (size_t i = 0; i < s.rows.size(); ++i)
    if (s.cell(i, "mc.threshold") == "0")
      (s.cell(i, "dataset") == "sphere" ? sphere : torus) = s.cell(i, "mc.triangles");
  std::string md = bytes(d / "tiny_table.md");
  char ratio[32];
  std::snprintf(ratio, sizeof ratio, "%.3f", std::stod(torus) / std::stod(sphere));
  EXPECT_NE(md.find("| sphere tau 0 | 100 | " + sphere + " | 1.000 | 1.000 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| torus tau 0 | 150 | " + torus + " | 1.500 | " + ratio + " |"), std::string::npos) << md;
}

TEST(DriverRun, SigintKeepsCompletedRowsAndResumeFinishes) {
  auto d = tempDir("sigint");
  // Enough points that the run is still going when the signal arrives.
  const pid_t pid = voxlab::testutil::spawnVoxlab(
      {"run", "tests/configs/tiny.yaml", "--set", "repeats=40", "--out", d.string(), "--threads", "1"});
  ASSERT_GT(pid, 0);
  // Wait for the first point's rows to be appended, then interrupt.
  auto rowsSoFar = [&] { return fs::exists(d / "runs.csv") ? readCsv((d / "runs.csv").string()).rows.size() : 0; };
  for (int i = 0; i < 600 && rowsSoFar() < 40; ++i) ::usleep(20000);
  ASSERT_GE(rowsSoFar(), 40u);
  ::kill(pid, SIGINT);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  CsvTable t = readCsv((d / "runs.csv").string());
  ASSERT_GT(t.rows.size(), 0u);
  EXPECT_LT(t.rows.size(), 240u);
  EXPECT_EQ(t.rows.size() % 40, 0u);  // whole points only
  for (const auto& r : t.rows) {
    EXPECT_EQ(r.size(), t.header.size());
    EXPECT_EQ(r[2], "ok");
  }
  std::string out;
  ASSERT_EQ(runVoxlab({"run", "tests/configs/tiny.yaml", "--set", "repeats=40", "--out", d.string(), "--resume",
                       "--threads", "1", "--no-progress"},
                      &out),
            0);
  EXPECT_EQ(readCsv((d / "runs.csv").string()).rows.size(), 240u);
}

TEST(Report, ParetoFrontMinimisesBoth) {
  std::vector<ChartPoint> pts = {
      {1, 5, "a", "p0"}, {2, 3, "a", "p1"}, {3, 4, "b", "p2"}, {4, 1, "b", "p3"}, {0.5, 9, "a", "p4"}};
  auto f = paretoFront(pts);
  std::vector<size_t> want = {4, 0, 1, 3};
  EXPECT_EQ(f, want);
}

TEST(Csv, RoundTripsQuotesCommasAndNewlines) {
  CsvTable t{{"a", "b"}, {{"x,y", "say \"hi\""}, {"line\nbreak", ""}}};
  CsvTable u = parseCsv(formatCsv(t));
  EXPECT_EQ(u.header, t.header);
  EXPECT_EQ(u.rows, t.rows);
}

TEST(DriverRun, BuildIsCachedAcrossQueryPoints) {
  // metric.mesh_render builds its BVH once per mesh; view is a query parameter.
  const char* cfg = R"(
experiment: tests/build_query
datasets:
  sphere: {stage: source.sphere, params: {dims: [16, 16, 16]}}
steps:
  - {stage: iso.marching_cubes, label: mc, params: {threshold: 0}}
  - {stage: metric.mesh_render, label: img, params: {width: 16, height: 16}}
sweep:
  grid:
    mc.shell: [false, true]
    img.view: [[0, 0, 0], [90, 0, 0], [0, 90, 0]]
repeats: 2
)";
  auto d = tempDir("build_query");
  std::ofstream(d / "c.yaml") << cfg;
  const uint64_t before = voxlab::metrics::EmbreeScene::scenesBuilt();
  ASSERT_EQ(runVoxlab({"run", (d / "c.yaml").string(), "--out", (d / "out").string(), "--no-progress"}), 0);
  // 2 meshes (shell off / on) -> 2 builds, not 2 x 3 views x 2 repeats = 12.
  EXPECT_EQ(voxlab::metrics::EmbreeScene::scenesBuilt() - before, 2u);
  CsvTable runs = readCsv((d / "out/runs.csv").string());
  ASSERT_EQ(runs.rows.size(), 12u);
  for (size_t i = 0; i < runs.rows.size(); ++i) EXPECT_FALSE(runs.cell(i, "img.build_ms").empty());
}
