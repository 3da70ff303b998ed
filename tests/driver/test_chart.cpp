// Charts as figures: labels with units from the schemas, one Pareto front per comparable group,
// facets, error bars, values <= 0 on log axes kept and noted, several charts per config.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "chart.h"
#include "config_test_util.h"
#include "csv.h"

using namespace voxlab::driver;
namespace fs = std::filesystem;
using voxlab::testutil::freshDir;
using voxlab::testutil::runCli;

namespace {

const char* kConfig = R"(
experiment: tests/chart_figure
datasets:
  sphere: {stage: source.sphere, params: {dims: [16, 16, 16], radius: 5}}
  torus: {stage: source.torus, params: {dims: [20, 20, 16], major_radius: 5, minor_radius: 2}}
steps:
  - {stage: iso.marching_cubes, label: mc, params: {threshold: 0}}
  - {stage: metric.mesh_topology, label: topo}
  - {stage: metric.mesh_vs_analytic, label: err}
sweep:
  grid:
    dataset.dims: [[16, 16, 16], [20, 20, 18]]
    mc.threshold: [-0.5, 0, 0.5]
repeats: 2
outputs:
  images: false
  charts:
    - {name: speed, x: mc.extract_ms, y: err.rms_voxels, series: mc.threshold, facet: dataset}
    - {name: zeros, x: mc.extract_ms, y: topo.boundary_edges, series: dataset, logy: true, error_bars: mad}
    - {name: bydataset, x: mc.extract_ms, y: err.rms_voxels, series: dataset, pareto_by: dataset}
)";

const fs::path& chartRun() {
  static const fs::path dir = [] {
    fs::path d = freshDir("chart", "run");
    std::ofstream(d / "c.yaml") << kConfig;
    EXPECT_EQ(runCli({"run", (d / "c.yaml").string(), "--out", (d / "out").string(), "--no-progress"}), 0);
    return d / "out";
  }();
  return dir;
}

/// Blocks of a chart's .dat file by their "# ..." heading.
std::map<std::string, std::vector<std::vector<std::string>>> blocks(const fs::path& dat) {
  std::map<std::string, std::vector<std::vector<std::string>>> out;
  std::ifstream in(dat);
  std::string line, head;
  std::getline(in, line);  // column names
  while (std::getline(in, line)) {
    if (line.rfind("# ", 0) == 0) {
      head = line.substr(2);
      out[head];
    } else if (!line.empty()) {
      std::istringstream ss(line);
      std::vector<std::string> f;
      for (std::string w; ss >> w;) f.push_back(w);
      out[head].push_back(f);
    }
  }
  return out;
}

}  // namespace

TEST(Chart, ParetoFrontNeverJoinsDatasetsOrSizes) {
  const auto b = blocks(chartRun() / "speed.dat");
  const CsvTable s = readCsv((chartRun() / "summary.csv").string());
  size_t fronts = 0;
  for (const auto& [head, rows] : b) {
    const size_t at = head.find("pareto front of ");
    if (at == std::string::npos) continue;
    ++fronts;
    const std::string group = head.substr(at + 16);
    ASSERT_FALSE(rows.empty()) << head;
    for (const auto& r : rows) {  // the point's own dataset and size are the front's group
      size_t i = 0;
      while (i < s.rows.size() && s.cell(i, "point") != r.back()) ++i;
      ASSERT_LT(i, s.rows.size());
      EXPECT_EQ(s.cell(i, "dataset") + ", " + s.cell(i, "dataset.dims"), group) << head;
    }
  }
  // One front per (dataset, size) group whose front has two or more points.
  auto expected = [&](bool with_size) {
    std::map<std::string, std::vector<ChartPoint>> groups;
    for (size_t i = 0; i < s.rows.size(); ++i)
      groups[s.cell(i, "dataset") + (with_size ? s.cell(i, "dataset.dims") : "")].push_back(
          {std::stod(s.cell(i, "mc.extract_median_ms")), std::stod(s.cell(i, "err.rms_voxels")), "", ""});
    size_t n = 0;
    for (const auto& [g, pts] : groups) n += paretoFront(pts).size() >= 2;
    return n;
  };
  EXPECT_GE(fronts, 1u);
  EXPECT_EQ(fronts, expected(true));
  size_t by_dataset = 0;
  for (const auto& [head, rows] : blocks(chartRun() / "bydataset.dat"))
    by_dataset += head.find("pareto front of ") != std::string::npos;
  EXPECT_EQ(by_dataset, expected(false));  // pareto_by: dataset
  EXPECT_GE(by_dataset, 1u);
}

TEST(Chart, LabelsCarryUnitsAndFacetsMakePanels) {
  const std::string gp = readFile((chartRun() / "speed.gp").string());
  EXPECT_NE(gp.find("set xlabel \"mc: surface production time (ms), log scale\""), std::string::npos) << gp;
  EXPECT_NE(gp.find("set ylabel \"err: root-mean-square vertex distance (voxels)\""), std::string::npos) << gp;
  EXPECT_NE(gp.find("set multiplot layout 1,2"), std::string::npos) << gp;
  EXPECT_NE(gp.find("set title \"dataset = torus\""), std::string::npos) << gp;
  EXPECT_EQ(gp.find("mc.extract_median_ms"), std::string::npos) << "raw column names as labels";
  // three thresholds: three colours, three markers
  for (const char* want : {"lc rgb '#332288' pt 7", "lc rgb '#CC6677' pt 5", "lc rgb '#117733' pt 9"})
    EXPECT_NE(gp.find(want), std::string::npos) << want;
  EXPECT_TRUE(fs::exists(chartRun() / "speed.png"));
  EXPECT_TRUE(fs::exists(chartRun() / "speed.svg"));
}

TEST(Chart, ErrorBarsSpanTheRepeats) {
  const CsvTable s = readCsv((chartRun() / "summary.csv").string());
  for (const auto& [head, rows] : blocks(chartRun() / "bydataset.dat")) {
    if (head.find("series") == std::string::npos) continue;
    for (const auto& r : rows) {
      ASSERT_EQ(r.size(), 7u);
      size_t i = 0;
      while (s.cell(i, "point") != r[6]) ++i;
      EXPECT_NEAR(std::stod(r[2]), std::stod(s.cell(i, "mc.extract_min_ms")), 1e-9);
      EXPECT_NEAR(std::stod(r[3]), std::stod(s.cell(i, "mc.extract_max_ms")), 1e-9);
    }
  }
}

TEST(Chart, ZerosOnALogAxisAreDrawnAndNoted) {
  const std::string gp = readFile((chartRun() / "zeros.gp").string());
  // every mesh is closed: 12 points with boundary_edges = 0 on a log y axis
  EXPECT_NE(gp.find("12 point(s) with y <= 0 drawn at the bottom (log axis), ringed"), std::string::npos) << gp;
  size_t drawn = 0;
  for (const auto& [head, rows] : blocks(chartRun() / "zeros.dat"))
    if (head.find("series") != std::string::npos) drawn += rows.size();
  EXPECT_EQ(drawn, 12u);
}

TEST(Chart, PaletteHasTwelveDistinctColours) {
  const auto& c = seriesColours();
  EXPECT_GE(c.size(), 12u);
  EXPECT_EQ(std::set<std::string>(c.begin(), c.end()).size(), c.size());
}
