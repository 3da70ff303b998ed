// `voxlab compare`: points matched by axes, drift on any counter/metric change, declared
// tolerances, timings as ratios, exit status.
#include <gtest/gtest.h>

#include <filesystem>

#include "compare.h"
#include "config_test_util.h"
#include "csv.h"

using namespace voxlab::driver;
namespace fs = std::filesystem;
using voxlab::testutil::freshDir;
using voxlab::testutil::runCli;

namespace {

/// One quick run of tests/configs/tiny.yaml shared by the tests (copied before editing).
const fs::path& tinyRun() {
  static const fs::path dir = [] {
    fs::path d = freshDir("compare", "base");
    EXPECT_EQ(runCli({"run", "tests/configs/tiny.yaml", "--quick", "--no-progress", "--out", d.string()}), 0);
    return d;
  }();
  return dir;
}

fs::path copyRun(const std::string& name) {
  fs::path d = freshDir("compare", name);
  fs::remove_all(d);
  fs::copy(tinyRun(), d, fs::copy_options::recursive);
  return d;
}

/// Rewrites one cell of summary.csv in run `dir` (row matched by dataset and mc.threshold).
void setCell(const fs::path& dir, const std::string& dataset, const std::string& threshold, const std::string& col,
             const std::string& value) {
  CsvTable t = readCsv((dir / "summary.csv").string());
  bool found = false;
  for (auto& r : t.rows)
    if (r[size_t(t.column("dataset"))] == dataset && r[size_t(t.column("mc.threshold"))] == threshold) {
      r[size_t(t.column(col))] = value;
      found = true;
    }
  ASSERT_TRUE(found);
  writeFileAtomic((dir / "summary.csv").string(), formatCsv(t));
}

int compareCli(const fs::path& a, const fs::path& b, std::string* out, std::vector<std::string> extra = {}) {
  std::vector<std::string> args = {"voxlab", "compare", a.string(), b.string()};
  for (auto& e : extra) args.push_back(e);
  std::vector<char*> argv;
  for (auto& s : args) argv.push_back(s.data());
  std::ostringstream o, e;
  const int rc = cliMain(int(argv.size()), argv.data(), o, e);
  *out = o.str() + e.str();
  return rc;
}

}  // namespace

TEST(Compare, TwoRunsOfOneConfigMatchAndReportTimingRatios) {
  fs::path b = freshDir("compare", "rerun");
  ASSERT_EQ(runCli({"run", "tests/configs/tiny.yaml", "--quick", "--no-progress", "--out", b.string()}), 0);
  auto r = compareRuns(tinyRun().string(), b.string());
  EXPECT_EQ(r.drifts, 0u) << r.markdown;
  EXPECT_EQ(r.matched, 6u);  // 2 datasets x 3 thresholds
  EXPECT_NE(r.markdown.find("**No drift**"), std::string::npos) << r.markdown;
  EXPECT_NE(r.markdown.find("| mc.extract_ms | 6 |"), std::string::npos) << r.markdown;
  size_t timing_rows = 0;
  for (const auto& row : r.csv.rows) timing_rows += row[0] == "timing" && row[2] == "mc.extract_ms";
  EXPECT_EQ(timing_rows, 6u);
  std::string out;
  EXPECT_EQ(compareCli(tinyRun(), b, &out), 0) << out;
}

TEST(Compare, PointsMatchByAxesNotByIndex) {
  fs::path b = copyRun("renumbered");
  CsvTable t = readCsv((b / "summary.csv").string());
  std::reverse(t.rows.begin(), t.rows.end());
  for (size_t i = 0; i < t.rows.size(); ++i) t.rows[i][0] = "p" + std::to_string(9000 + i);
  writeFileAtomic((b / "summary.csv").string(), formatCsv(t));
  auto r = compareRuns(tinyRun().string(), b.string());
  EXPECT_EQ(r.drifts, 0u) << r.markdown;
  EXPECT_EQ(r.matched, 6u);
}

TEST(Compare, ChangedCounterIsDriftWithExitOneAndAReadableLine) {
  fs::path b = copyRun("counter");
  setCell(b, "torus", "1.5", "mc.triangles", "12345");
  std::string out;
  EXPECT_EQ(compareCli(tinyRun(), b, &out, {"--csv", (b / "cmp.csv").string(), "--md", (b / "cmp.md").string()}), 1);
  EXPECT_NE(out.find("**DRIFT: 1 difference**"), std::string::npos) << out;
  EXPECT_NE(out.find("| dataset=torus mc.threshold=1.5 | mc.triangles |"), std::string::npos) << out;
  EXPECT_NE(out.find("| 12345 | differs |"), std::string::npos) << out;
  CsvTable csv = readCsv((b / "cmp.csv").string());
  size_t value_rows = 0;
  for (size_t i = 0; i < csv.rows.size(); ++i)
    if (csv.cell(i, "kind") == "value") {
      ++value_rows;
      EXPECT_EQ(csv.cell(i, "column"), "mc.triangles");
      EXPECT_EQ(csv.cell(i, "b"), "12345");
    }
  EXPECT_EQ(value_rows, 1u);
  EXPECT_EQ(readFile((b / "cmp.md").string()), out);
}

TEST(Compare, ToleranceAcceptsSmallRelativeDifferencesOnly) {
  fs::path b = copyRun("tolerance");
  CsvTable t = readCsv((tinyRun() / "summary.csv").string());
  size_t row = 0;
  while (t.cell(row, "dataset") != "sphere" || t.cell(row, "mc.threshold") != "0") ++row;
  const double rms = std::stod(t.cell(row, "err.rms_voxels"));
  ASSERT_GT(rms, 0);
  char moved[64];
  std::snprintf(moved, sizeof moved, "%.17g", rms * (1 + 1e-7));
  setCell(b, "sphere", "0", "err.rms_voxels", moved);
  EXPECT_EQ(compareRuns(tinyRun().string(), b.string()).drifts, 1u);
  CompareOptions loose;
  loose.tolerances["err.rms_voxels"] = 1e-5;
  auto r = compareRuns(tinyRun().string(), b.string(), loose);
  EXPECT_EQ(r.drifts, 0u) << r.markdown;
  EXPECT_NE(r.markdown.find("1 within a declared tolerance"), std::string::npos) << r.markdown;
  CompareOptions tight;
  tight.tolerances["err.rms_voxels"] = 1e-9;
  EXPECT_EQ(compareRuns(tinyRun().string(), b.string(), tight).drifts, 1u);
  std::string out;
  EXPECT_EQ(compareCli(tinyRun(), b, &out, {"--tolerance", "err.rms_voxels=1e-5"}), 0) << out;
  EXPECT_EQ(compareCli(tinyRun(), b, &out, {"--tolerance", "err.rms_voxels"}), 2) << out;
  EXPECT_TRUE(withinTolerance(100, 100.5, 0.01));
  EXPECT_FALSE(withinTolerance(100, 102, 0.01));
  EXPECT_FALSE(withinTolerance(0, 1e-30, 0.5));
}

TEST(Compare, MissingPointFailedPointAndRemovedColumnAreDrift) {
  fs::path b = copyRun("missing");
  CsvTable t = readCsv((b / "summary.csv").string());
  t.rows.pop_back();
  const int col = t.column("topo.components");
  ASSERT_GE(col, 0);
  t.header.erase(t.header.begin() + col);
  for (auto& r : t.rows) r.erase(r.begin() + col);
  t.rows[0][size_t(t.column("status"))] = "failed";
  writeFileAtomic((b / "summary.csv").string(), formatCsv(t));
  auto r = compareRuns(tinyRun().string(), b.string());
  EXPECT_EQ(r.matched, 5u);
  EXPECT_EQ(r.drifts, 3u) << r.markdown;  // the point, the column, the status
  EXPECT_NE(r.markdown.find("only in A"), std::string::npos) << r.markdown;
  EXPECT_NE(r.markdown.find("| topo.components | present | absent |"), std::string::npos) << r.markdown;
  EXPECT_NE(r.markdown.find("| status | ok | failed |"), std::string::npos) << r.markdown;
}

TEST(Compare, NotARunDirectoryIsAUsageError) {
  std::string out;
  fs::path empty = freshDir("compare", "empty");
  EXPECT_EQ(compareCli(tinyRun(), empty, &out), 2);
  EXPECT_NE(out.find("not a run directory"), std::string::npos) << out;
}
