// Open meshes: volumes and Dice are not defined for an open surface, so metric.mesh_distance
// reports them as NaN with a warning; metric.surface_image warns when its truth mesh is open.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "driver/config_test_util.h"
#include "metrics/defect_meshes.h"

using namespace voxlab;

namespace {

/// A closed unit cube scaled by 4, and the same cube with its two top triangles removed.
std::pair<std::string, std::string> writeCubes(const std::filesystem::path& dir) {
  Mesh closed;
  testmesh::addCube(closed, {0, 0, 0});
  for (auto& p : closed.positions) p *= 4;
  Mesh open = closed;
  std::vector<uint32_t> kept;
  for (size_t t = 0; t < open.numTriangles(); ++t) {
    bool top = true;
    for (int c = 0; c < 3; ++c) top = top && open.vertex(open.triangles[3 * t + c]).z == 4;
    if (!top)
      for (int c = 0; c < 3; ++c) kept.push_back(open.triangles[3 * t + c]);
  }
  open.triangles.assign(kept.begin(), kept.end());
  const std::string a = (dir / "closed.ply").string(), b = (dir / "open.ply").string();
  writeMesh(closed, a);
  writeMesh(open, b);
  return {a, b};
}

}  // namespace

TEST(OpenMeshes, DiceAndVolumeAreNanAgainstAnOpenReference) {
  const auto dir = testutil::freshDir("open", "meshes");
  const auto [closed, open] = writeCubes(dir);
  const std::string yaml =
      "experiment: tests/open\ndatasets:\n  closed: {stage: source.mesh, params: {path: " + closed +
      "}}\n  open: {stage: source.mesh, params: {path: " + open +
      "}}\nsteps:\n  - {stage: metric.mesh_distance, label: err, inputs: {mesh: closed, reference: open}}\n"
      "  - {stage: metric.mesh_distance, label: self, inputs: {mesh: closed, reference: closed}}\n"
      "sweep:\n  grid:\n    dataset: [closed]\n";
  const auto runs = testutil::runYaml(yaml, "open", "distance", "runs.csv");
  ASSERT_EQ(runs.rows.size(), 1u);
  EXPECT_EQ(runs.cell(0, "err.dice"), "nan");
  EXPECT_EQ(runs.cell(0, "err.reference_volume"), "nan");
  EXPECT_EQ(runs.cell(0, "err.volume_error_pct"), "nan");
  EXPECT_NEAR(testutil::num(runs, 0, "err.volume"), 64, 1e-9);                  // the closed mesh's volume stands
  EXPECT_TRUE(std::isfinite(testutil::num(runs, 0, "err.mean_to_reference")));  // distances are defined either way
  EXPECT_NEAR(testutil::num(runs, 0, "err.mean_from_reference"), 0, 1e-9);      // the open cube lies on the closed one
  EXPECT_NE(runs.cell(0, "message").find("err: the reference mesh is not closed"), std::string::npos)
      << runs.cell(0, "message");
  EXPECT_NEAR(testutil::num(runs, 0, "self.dice"), 1, 1e-12);
  EXPECT_EQ(runs.cell(0, "message").find("self:"), std::string::npos);
}

TEST(OpenMeshes, SurfaceImageWarnsWhenItsTruthMeshIsOpen) {
  const auto dir = testutil::freshDir("open", "image_meshes");
  const auto [closed, open] = writeCubes(dir);
  const std::string yaml =
      "experiment: tests/open\ndatasets:\n  s: {stage: source.cube, params: {dims: [16, 16, 16]}}\n"
      "  open: {stage: source.mesh, params: {path: " +
      open +
      "}}\nsteps:\n  - {stage: dsr.render, label: dsr, params: {threshold: 0, width: 12, height: 12}}\n"
      "  - {stage: metric.surface_image, label: err, inputs: {geometry: dsr.geometry, mesh: open}, "
      "params: {truth: mesh}}\nsweep:\n  grid:\n    dataset: [s]\n";
  const auto runs = testutil::runYaml(yaml, "open", "image", "runs.csv");
  ASSERT_EQ(runs.rows.size(), 1u);
  EXPECT_NE(runs.cell(0, "message").find("err: the truth mesh is not closed (4 boundary"), std::string::npos)
      << runs.cell(0, "message");
}
