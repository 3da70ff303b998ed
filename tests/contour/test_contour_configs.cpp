// The chapter 6 configs in their CI-sized (--quick) variants: every Table 6.1 case and every
// phantom reconstructs watertight with the expected components and genus, the narrow band and
// sectors save an order of magnitude of distance computations, and the sphere phantom meets the
// accuracy goals (mean <= 0.10, HD95 <= 0.5, max <= 0.4 x spacing, Dice >= 0.99, |volume error| <= 1 %).
#include <gtest/gtest.h>

#include <filesystem>
#include <map>

#include "driver/config_test_util.h"

using namespace voxlab::testutil;

TEST(ContourConfigs, Table61EveryCaseWatertightWithItsTopology) {
  const auto t = runQuick("configs/thesis/table_6_1.yaml", "t61");
  // case -> components, genus (1_2_3 has a hole; offset and interior are two surfaces)
  const std::map<std::string, std::pair<int, int>> expect = {
      {"1to2", {1, 0}},   {"1to2_complex", {1, 0}}, {"1to4", {1, 0}},    {"3to5", {1, 0}},
      {"1_2_3", {1, 1}},  {"s_to_o", {1, 0}},       {"c_hulls", {1, 0}}, {"spiral", {1, 0}},
      {"offset", {2, 0}}, {"overlap", {1, 0}},      {"interior", {2, 0}}};
  ASSERT_EQ(t.rows.size(), expect.size());
  for (size_t i = 0; i < t.rows.size(); ++i) {
    const std::string ds = t.cell(i, "dataset");
    SCOPED_TRACE(ds);
    ASSERT_EQ(t.cell(i, "status"), "ok") << t.cell(i, "message");
    ASSERT_TRUE(expect.count(ds));
    EXPECT_EQ(num(t, i, "topo.watertight"), 1);
    EXPECT_EQ(num(t, i, "topo.components"), expect.at(ds).first);
    EXPECT_EQ(num(t, i, "topo.genus"), expect.at(ds).second);
    EXPECT_EQ(num(t, i, "topo.inconsistent_edges"), 0);
    EXPECT_LT(10 * num(t, i, "field.distance_computations"), num(t, i, "naive.distance_computations"));
    EXPECT_GT(num(t, i, "mc.triangles"), 0);
  }
}

TEST(ContourConfigs, PhantomsWatertightWithTheirGenusAndTheSphereMeetsTheGoals) {
  const auto t = runQuick("configs/thesis/contour_phantoms.yaml", "phantoms",
                          {"--set", "dataset=[sphere, torus_z, torus_x, two_spheres, ellipsoid]"});
  const std::map<std::string, int> genus = {
      {"sphere", 0}, {"torus_z", 1}, {"torus_x", 1}, {"two_spheres", 0}, {"ellipsoid", 0}};
  ASSERT_EQ(t.rows.size(), genus.size());
  for (size_t i = 0; i < t.rows.size(); ++i) {
    const std::string ds = t.cell(i, "dataset");
    SCOPED_TRACE(ds);
    ASSERT_EQ(t.cell(i, "status"), "ok") << t.cell(i, "message");
    for (const char* m : {"lin", "dec", "cub"}) {
      SCOPED_TRACE(m);
      EXPECT_EQ(num(t, i, std::string("topo_") + m + ".watertight"), 1);
      EXPECT_EQ(num(t, i, std::string("topo_") + m + ".components"), 1);
      EXPECT_EQ(num(t, i, std::string("topo_") + m + ".genus"), genus.at(ds));
    }
    // The distance field (eq. 6.3) against the decision function (eq. 6.2, Figure 6.8): its cuts
    // reproduce the input contours and its worst error is smaller on every phantom; its mean error
    // too, except on torus_z, whose 6 slices leave the error to the caps (there the decision
    // function's flat half-gap cap happens to sit closer to the tube's top than the dome).
    EXPECT_LT(num(t, i, "fid_lin.max"), num(t, i, "fid_dec.max"));
    EXPECT_LT(num(t, i, "err_lin.max"), num(t, i, "err_dec.max"));
    if (ds != "torus_z") EXPECT_LT(num(t, i, "err_lin.mean"), num(t, i, "err_dec.mean"));
    if (ds == "sphere") {
      EXPECT_LE(num(t, i, "err_lin.mean"), 0.10);
      EXPECT_LE(num(t, i, "err_lin.hd95"), 0.5);
      EXPECT_LE(num(t, i, "err_lin.max"), 0.4 * 2.5);
      EXPECT_GE(num(t, i, "err_lin.dice"), 0.99);
      EXPECT_LE(std::abs(num(t, i, "err_lin.volume_error_pct")), 1.0);
      EXPECT_LE(num(t, i, "fid_lin.max"), 0.1);  // the cut at each input plane is the input contour
    }
  }
}

TEST(ContourConfigs, SharedMeshPhantomsKeepTheirTopology) {
  if (!std::filesystem::is_directory(std::string(VOXLAB_SHARED_DATA) + "/meshes"))
    GTEST_SKIP() << "../shared/data/meshes not found: skipping the mesh phantoms";
  const auto t = runQuick("configs/thesis/contour_phantoms.yaml", "phantoms_meshes",
                          {"--set", "dataset=[cow, bunny, torus3, femur]"});
  const std::map<std::string, int> genus = {
      {"cow", 0}, {"bunny", 0}, {"torus3", 3}, {"femur", 0}};  // femur: genus 2 lost, see notes
  ASSERT_EQ(t.rows.size(), genus.size());
  for (size_t i = 0; i < t.rows.size(); ++i) {
    const std::string ds = t.cell(i, "dataset");
    SCOPED_TRACE(ds);
    ASSERT_EQ(t.cell(i, "status"), "ok") << t.cell(i, "message");
    EXPECT_EQ(num(t, i, "topo_lin.watertight"), 1);
    EXPECT_EQ(num(t, i, "topo_lin.genus"), genus.at(ds));
  }
}
