// metric.contour_fidelity says where its worst error is (slice, contour), gives a percentile,
// and counts the contours too small for the reconstruction's grid cell.
#include <gtest/gtest.h>

#include <fstream>

#include "driver/config_test_util.h"

using namespace voxlab;

TEST(ContourFidelity, ReportsWhereTheWorstErrorIsAndContoursBelowACell) {
  const auto dir = testutil::freshDir("fidelity", "worst");
  // Three slices of an 8 x 8 square, the middle one shifted by 1 in x, and in the last slice a
  // 0.2-wide square no grid of 1-unit cells can hold: the worst error is at that square.
  {
    std::ofstream f(dir / "stack.contours");
    f << "voxlab-contours 1\n"
         "slice 0\ncontour\n0 0\n8 0\n8 8\n0 8\nend\n"
         "slice 4\ncontour\n1 0\n9 0\n9 8\n1 8\nend\n"
         "slice 8\ncontour\n0 0\n8 0\n8 8\n0 8\nend\ncontour tiny\n20.3 20.3\n20.5 20.3\n20.5 20.5\n20.3 20.5\nend\n";
  }
  const std::string yaml = "experiment: tests/fidelity\ndatasets:\n  stack: {stage: contour.file, params: {path: " +
                           (dir / "stack.contours").string() +
                           "}}\nsteps:\n  - {stage: contour.field, label: field, params: {cell_size: 1}}\n"
                           "  - {stage: iso.marching_cubes, label: mc, params: {threshold: 0}}\n"
                           "  - {stage: metric.contour_fidelity, label: fid, inputs: {mesh: mc, contours: dataset}, "
                           "params: {cell: 1}}\n";
  const auto runs = testutil::runYaml(yaml, "fidelity", "run", "runs.csv");
  ASSERT_EQ(runs.rows.size(), 1u);
  ASSERT_EQ(runs.cell(0, "status"), "ok") << runs.cell(0, "message");
  using testutil::num;
  EXPECT_EQ(num(runs, 0, "fid.worst_slice"), 2);
  EXPECT_EQ(num(runs, 0, "fid.worst_z"), 8);
  EXPECT_EQ(num(runs, 0, "fid.worst_contour"), 1);
  EXPECT_EQ(num(runs, 0, "fid.contours_below_cell"), 1);
  EXPECT_GT(num(runs, 0, "fid.max"), 10);  // the tiny square is far from any cut
  EXPECT_LE(num(runs, 0, "fid.p95"), num(runs, 0, "fid.max"));
  EXPECT_GT(num(runs, 0, "fid.p95"), 0);
}
