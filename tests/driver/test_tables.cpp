// Markdown tables: timings carry their spread (median ± MAD over the repetitions), counts do not.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include "config_test_util.h"
#include "csv.h"
#include "report.h"

using namespace voxlab::driver;
namespace fs = std::filesystem;

TEST(Tables, TimingsShowMedianAndMadCountsStayPlain) {
  const char* cfg = R"yaml(
experiment: tests/table_spread
datasets:
  sphere: {stage: source.sphere, params: {dims: [20, 20, 20], radius: 6}}
steps:
  - {stage: iso.marching_cubes, label: mc, params: {threshold: 0}}
repeats: 3
outputs: {images: false}
tables:
  - name: spread
    rows:
      - {label: "time", where: {dataset: sphere}, column: mc.extract_ms, published: 1, unit: ms}
      - {label: "triangles", where: {dataset: sphere}, column: mc.triangles, published: 1, unit: count}
  - name: matrix
    rows:
      - {label: "mc", where: {dataset: sphere}, step: mc}
    columns:
      - {header: "time (ms)", column: "$.extract_ms"}
      - {header: "triangles", column: "$.triangles"}
)yaml";
  const fs::path d = voxlab::testutil::freshDir("tables", "spread");
  std::ofstream(d / "c.yaml") << cfg;
  std::string err;
  ASSERT_EQ(
      voxlab::testutil::runCli({"run", (d / "c.yaml").string(), "--out", (d / "out").string(), "--no-progress"}, &err),
      0)
      << err;
  const CsvTable s = readCsv((d / "out/summary.csv").string());
  const std::string tri = s.cell(0, "mc.triangles");
  const std::string md = readFile((d / "out/spread.md").string());
  EXPECT_TRUE(std::regex_search(md, std::regex("\\| time \\| 1 \\| [0-9.]+ ± [0-9.e-]+ \\|"))) << md;
  EXPECT_NE(md.find("| triangles | 1 | " + tri + " |"), std::string::npos) << md;
  const std::string mx = readFile((d / "out/matrix.md").string());
  EXPECT_TRUE(std::regex_search(mx, std::regex("\\| mc \\| [0-9.]+ ± [0-9.e-]+ \\| " + tri + " \\|"))) << mx;
}

TEST(Tables, OneNumberFormat) {
  const std::vector<std::pair<double, std::string>> cases = {
      {0.06782, "0.06782"}, {2.7e-4, "0.00027"}, {6.9e-5, "0.000069"}, {0.817, "0.817"}, {28.6, "28.6"},
      {1.5, "1.5"},         {100, "100"},        {12345.6, "12346"},   {-0.5, "-0.5"},   {1e-12, "1.000e-12"}};
  for (const auto& [v, want] : cases) EXPECT_EQ(readableNumber(v), want) << v;
  EXPECT_EQ(readableNumber(std::nan("")), "–");
}
