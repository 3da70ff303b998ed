// Tables a reader can compare down a column: one unit per column (rows with their own unit get a
// table each), one number format per column, the spread of timings, and the machine and date.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include "config_test_util.h"
#include "csv.h"
#include "report.h"

using namespace voxlab::driver;
namespace fs = std::filesystem;

namespace {

/// The value cells of one Markdown column (1-based, after the row label) of the table under `heading`
/// (or of the first table when empty).
std::vector<std::string> columnCells(const std::string& md, const std::string& heading, size_t col) {
  std::istringstream in(md);
  std::string line;
  bool on = heading.empty();
  bool in_table = false;
  std::vector<std::string> out;
  while (std::getline(in, line)) {
    if (!heading.empty() && line == heading) on = true;
    if (!on) continue;
    if (line.rfind("| ", 0) == 0 && line.find("---") == std::string::npos) {
      if (!in_table) {  // the header row
        in_table = true;
        continue;
      }
      std::vector<std::string> cells;
      std::stringstream ss(line.substr(2));
      std::string c;
      while (std::getline(ss, c, '|'))
        cells.push_back(c.substr(c.find_first_not_of(' '), c.find_last_not_of(' ') - c.find_first_not_of(' ') + 1));
      if (col < cells.size()) out.push_back(cells[col]);
    } else if (in_table && line.rfind("|", 0) != 0) {
      break;
    }
  }
  return out;
}

/// Digits after the decimal point of a number cell ("0.067820 ± 0.000191" -> 6, "12" -> 0).
int decimals(const std::string& cell) {
  const std::string num = cell.substr(0, cell.find(' '));
  const auto dot = num.find('.');
  return dot == std::string::npos ? 0 : int(num.size() - dot - 1);
}

const char* kUnitsConfig = R"yaml(
experiment: tests/table_units
datasets:
  small: {stage: source.sphere, params: {dims: [12, 12, 12], radius: 3}}
  big: {stage: source.sphere, params: {dims: [40, 40, 40], radius: 15}}
steps:
  - {stage: iso.marching_cubes, label: mc, params: {threshold: 0}}
repeats: 3
outputs: {images: false}
tables:
  - name: mixed
    rows:
      - {label: "small · time", where: {dataset: small}, column: mc.extract_ms, published: 0.25, scale: 0.001, unit: s}
      - {label: "small · triangles", where: {dataset: small}, column: mc.triangles, published: 120, unit: count}
      - {label: "big · time", where: {dataset: big}, column: mc.extract_ms, published: 28.6, scale: 0.001, unit: s, baseline: "small · time"}
      - {label: "big · triangles", where: {dataset: big}, column: mc.triangles, published: 9000, unit: count}
)yaml";

}  // namespace

TEST(TableFormat, ColumnFormatIsOneForTheWholeColumn) {
  NumberFormat f = columnFormat({0.06782, 2.7e-4, 28.6});
  EXPECT_FALSE(f.scientific);
  EXPECT_EQ(f.decimals, 6);  // three significant figures on 0.00027
  EXPECT_EQ(f.format(0.06782), "0.067820");
  EXPECT_EQ(f.format(2.7e-4), "0.000270");
  EXPECT_EQ(f.format(28.6), "28.600000");
  EXPECT_EQ(columnFormat({120, 9000, std::nan("")}).format(9000), "9000");  // integers stay integers
  EXPECT_EQ(columnFormat({0.5, 3}).format(3), "3.000");
  EXPECT_TRUE(columnFormat({2e-9, 1.0}).scientific);  // more than 6 decimals: exponent form for all
  EXPECT_EQ(columnFormat({2e-9, 1.0}).format(1.0), "1.000e+00");
  EXPECT_TRUE(columnFormat({0.5, 1e8}).scientific);  // a span beyond 10^7
  EXPECT_EQ(columnFormat({}).format(std::nan("")), "–");
  // published values keep every digit they were given, in one format for the column
  const NumberFormat g = givenDigitsFormat({28.6, 0.75, 113.2, 69.18, std::nan("")});
  EXPECT_EQ(g.format(28.6), "28.60");
  EXPECT_EQ(g.format(69.18), "69.18");
  EXPECT_EQ(givenDigitsFormat({252, 3080}).format(252), "252");
  EXPECT_EQ(givenDigitsFormat({0.0000012}).decimals, 6);
}

TEST(TableFormat, RowsOfDifferentUnitsGetATableEachWithOneFormatAndTheMachineAndDate) {
  const fs::path d = voxlab::testutil::freshDir("table_format", "units");
  std::ofstream(d / "c.yaml") << kUnitsConfig;
  std::string err;
  ASSERT_EQ(
      voxlab::testutil::runCli({"run", (d / "c.yaml").string(), "--out", (d / "out").string(), "--no-progress"}, &err),
      0)
      << err;
  const std::string md = readFile((d / "out/mixed.md").string());
  EXPECT_EQ(md.find(" or "), std::string::npos) << md;
  EXPECT_NE(md.find("## s\n"), std::string::npos) << md;
  EXPECT_NE(md.find("## count\n"), std::string::npos) << md;
  EXPECT_NE(md.find("| row | published (s) | ours (s) | published ratio | our ratio |"), std::string::npos) << md;
  EXPECT_NE(md.find("| row | published (count) | ours (count) |"), std::string::npos) << md;
  // the s table: published 0.25 and 28.60, ours with MAD, one number of decimals per column
  const auto pub = columnCells(md, "## s", 1), ours = columnCells(md, "## s", 2);
  ASSERT_EQ(pub.size(), 2u) << md;
  ASSERT_EQ(ours.size(), 2u) << md;
  EXPECT_EQ(pub[0], "0.25");  // published values as given, in one format
  EXPECT_EQ(pub[1], "28.60");
  EXPECT_EQ(decimals(ours[0]), decimals(ours[1])) << ours[0] << " / " << ours[1];
  for (const auto& o : ours) EXPECT_TRUE(std::regex_match(o, std::regex("[0-9]+\\.[0-9]+( ± [0-9]+\\.[0-9]+)?"))) << o;
  const auto ratio = columnCells(md, "## s", 3);
  EXPECT_EQ(ratio[1], "114.400");  // 28.6 / 0.25, published to published
  // counts are integers
  for (const auto& c : columnCells(md, "## count", 2)) EXPECT_TRUE(std::regex_match(c, std::regex("[0-9]+"))) << c;
  // where and when: the CPU of resolved.yaml and the dates of runs.csv
  const CsvTable runs = readCsv((d / "out/runs.csv").string());
  EXPECT_TRUE(
      std::regex_search(md, std::regex("Measured on [^\\n]+, [0-9]+ threads, " + runs.cell(0, "started").substr(0, 10) +
                                       "T[0-9:]+Z – [^;]+Z; revision ")))
      << md;
  // `voxlab report` re-renders the same table from runs.csv
  ASSERT_EQ(voxlab::testutil::runCli({"report", (d / "out").string()}, &err), 0) << err;
  EXPECT_EQ(readFile((d / "out/mixed.md").string()), md);
}

TEST(TableFormat, ABaselineInAnotherUnitIsAConfigError) {
  std::string yaml = kUnitsConfig;
  // big · triangles takes its ratio to a row in seconds
  yaml = std::regex_replace(yaml, std::regex("published: 9000, unit: count\\}"),
                            "published: 9000, unit: count, baseline: \"small · time\"}");
  Diagnostics diags;
  EXPECT_FALSE(loadConfigText(yaml, "units.yaml", {}, diags));
  EXPECT_NE(
      diags.str().find("units.yaml:16:9: error: table 'mixed': row 'big · triangles' (count) has its ratio taken to "
                       "'small · time' (s): a baseline must be in the row's unit"),
      std::string::npos)
      << diags.str();
}
