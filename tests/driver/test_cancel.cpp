// SIGINT during a long stage: the stage's loops see the cancellation request, the point ends as
// failed ("interrupted") within moments, and runs.csv holds it.
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <fstream>

#include <sys/wait.h>
#include <unistd.h>

#include "config_test_util.h"
#include "csv.h"

namespace fs = std::filesystem;

TEST(Cancel, SigintEndsALongStageAsAnInterruptedPoint) {
  const fs::path d = voxlab::testutil::freshDir("cancel", "vox");
  // Brute-force distances (every triangle for every band voxel): minutes of work for one point.
  std::ofstream(d / "c.yaml") << R"(experiment: tests/cancel
datasets:
  s: {stage: source.sphere, params: {dims: [96, 96, 96], radius: 40}}
steps:
  - {stage: iso.marching_cubes, label: mc, params: {threshold: 0}}
  - {stage: vox.distance, label: vox, inputs: {mesh: mc}, params: {resolution: 160, triangles: all, cull: false}}
)";
  const pid_t pid = voxlab::testutil::spawnVoxlab(
      {"run", (d / "c.yaml").string(), "--out", (d / "out").string(), "--threads", "2", "--no-progress"});
  ASSERT_GT(pid, 0);
  // resolved.yaml is written after the run installs its SIGINT handler; a second later the
  // point is in marching cubes or the distances (marching cubes finishes, vox.distance stops).
  for (int i = 0; i < 600 && !fs::exists(d / "out" / "resolved.yaml"); ++i) ::usleep(50 * 1000);
  ASSERT_TRUE(fs::exists(d / "out" / "resolved.yaml"));
  ::usleep(1000 * 1000);
  ::kill(pid, SIGINT);
  int status = 0;
  bool exited = false;
  for (int i = 0; i < 600 && !exited; ++i) {  // up to 60 s: the unchecked loop would take minutes
    if (::waitpid(pid, &status, WNOHANG) == pid) exited = true;
    else ::usleep(100 * 1000);
  }
  if (!exited) {
    ::kill(pid, SIGKILL);
    ::waitpid(pid, &status, 0);
  }
  ASSERT_TRUE(exited) << "voxlab did not stop after SIGINT";
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  const auto runs = voxlab::driver::readCsv((d / "out" / "runs.csv").string());
  ASSERT_EQ(runs.rows.size(), 1u);
  EXPECT_EQ(runs.cell(0, "status"), "failed");
  EXPECT_EQ(runs.cell(0, "message"), "step 'vox' (vox.distance): interrupted");
}

TEST(LongStages, DefaultDistanceModeIsTheFastExactOne) {
  // triangles: binned by default: the same distances as the thesis's loop over every triangle,
  // for a fraction of the pairs.
  const char* yaml = R"(experiment: tests/cancel
datasets:
  s: {stage: source.sphere, params: {dims: [24, 24, 24], radius: 8}}
steps:
  - {stage: iso.marching_cubes, label: mc, params: {threshold: 0}}
  - {stage: vox.distance, label: fast, inputs: {mesh: mc}, params: {resolution: 32, distance: exact}}
  - {stage: metric.sdf_vs_mesh, label: err_fast, inputs: {volume: fast.volume, band: fast.band, mesh: mc}}
  - {stage: vox.distance, label: all, inputs: {mesh: mc}, params: {resolution: 32, distance: exact, triangles: all}}
  - {stage: metric.sdf_vs_mesh, label: err_all, inputs: {volume: all.volume, band: all.band, mesh: mc}}
)";
  const auto runs = voxlab::testutil::runYaml(yaml, "cancel", "defaults", "runs.csv");
  ASSERT_EQ(runs.rows.size(), 1u);
  using voxlab::testutil::num;
  EXPECT_NEAR(num(runs, 0, "err_fast.max_abs_error_voxels"), num(runs, 0, "err_all.max_abs_error_voxels"), 1e-12);
  EXPECT_EQ(num(runs, 0, "err_fast.sign_errors"), 0);
  EXPECT_LT(num(runs, 0, "fast.closest_part_computations") * 5, num(runs, 0, "all.closest_part_computations"));
}
