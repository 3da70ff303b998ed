// `voxlab check` checks the files a config reads without running it: missing files, bad NIfTI
// and NRRD headers, oblique orientations, absurd raw slice patterns and unknown RT Structure Set
// ROIs are errors at the config key that names the file (the `path` entry, or the sweep axis
// that sets it); good inputs pass, and a run records their headers and orientation in
// resolved.yaml and their geometry in the source's columns.
#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "driver/config_test_util.h"

using namespace voxlab;
using voxlab::testutil::freshDir;
using voxlab::testutil::runCli;

namespace {

namespace fs = std::filesystem;

/// Writes the config and runs `voxlab check` on it; returns the exit status, stderr in `err`.
int check(const fs::path& dir, const std::string& yaml, std::string& err, fs::path* cfg_out = nullptr) {
  const fs::path cfg = dir / "c.yaml";
  std::ofstream(cfg) << yaml;
  if (cfg_out) *cfg_out = cfg;
  return runCli({"check", cfg.string()}, &err);
}

void writeFile(const fs::path& p, const std::string& bytes) { std::ofstream(p, std::ios::binary) << bytes; }

/// A 2 x 2 x 2 uchar NRRD with the given space directions.
std::string nrrd(const std::string& directions) {
  return "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 2 2\nspace: right-anterior-superior\nspace directions: " +
         directions + "\nspace origin: (10,20,30)\nencoding: raw\n\n" + std::string("\1\2\3\4\5\6\7\10", 8);
}

}  // namespace

TEST(CheckInputs, MissingFilesAndBadHeadersAreErrorsAtTheirPathKeys) {
  const fs::path d = freshDir("check_inputs", "missing");
  std::string nifti(352, '\0');  // sizeof_hdr 348 and nothing else: dim[0] is 0
  nifti[0] = char(348 & 0xff), nifti[1] = char(348 >> 8);
  nifti.replace(344, 4, std::string("n+1\0", 4));
  writeFile(d / "bad.nii", nifti);
  std::string err;
  fs::path cfg;
  const int rc = check(d,
                       "experiment: check_inputs\n"
                       "datasets:\n"
                       "  gone:\n"
                       "    stage: source.nrrd\n"
                       "    params:\n"
                       "      path: " +
                           (d / "gone.nrrd").string() +
                           "\n"
                           "  bad:\n"
                           "    stage: source.nifti\n"
                           "    params: {path: " +
                           (d / "bad.nii").string() + "}\n",
                       err, &cfg);
  EXPECT_EQ(rc, 2) << err;
  EXPECT_NE(
      err.find(cfg.string() + ":6:13: error: 'gone' (source.nrrd): " + (d / "gone.nrrd").string() + ": file not found"),
      std::string::npos)
      << err;
  EXPECT_NE(err.find(cfg.string() + ":9:20: error: 'bad' (source.nifti): " + (d / "bad.nii").string() +
                     ": NIfTI dim[0] is 0, expected 3 (a 3D volume)"),
            std::string::npos)
      << err;
}

TEST(CheckInputs, AbsurdRawSlicePatternIsRefusedAtCheckTime) {
  const fs::path d = freshDir("check_inputs", "pattern");
  std::string err;
  fs::path cfg;
  const int rc = check(d,
                       "experiment: check_inputs\n"
                       "datasets:\n"
                       "  stack: {stage: source.raw, params: {path: " +
                           (d / "x.%0999999999d").string() + ", dims: [2, 2, 2]}}\n",
                       err, &cfg);
  EXPECT_EQ(rc, 2) << err;
  EXPECT_NE(err.find(cfg.string() + ":3:45: error: 'stack' (source.raw): "), std::string::npos) << err;
  EXPECT_NE(err.find("slice pattern field width '999999999' is too large (at most 32)"), std::string::npos) << err;
}

TEST(CheckInputs, ObliqueOrientationAndASweptMissingFileAreLocated) {
  const fs::path d = freshDir("check_inputs", "oblique");
  writeFile(d / "ok.nrrd", nrrd("(-1,0,0) (0,0,2) (0,-3,0)"));
  writeFile(d / "oblique.nrrd", nrrd("(0.8,0.6,0) (-0.6,0.8,0) (0,0,1)"));
  std::string err;
  fs::path cfg;
  const int rc = check(d,
                       "experiment: check_inputs\n"
                       "datasets:\n"
                       "  turned: {stage: source.nrrd, params: {path: " +
                           (d / "oblique.nrrd").string() +
                           "}}\n"
                           "  swept: {stage: source.nrrd, params: {path: " +
                           (d / "ok.nrrd").string() +
                           "}}\n"
                           "sweep:\n"
                           "  grid:\n"
                           "    swept.path: [" +
                           (d / "ok.nrrd").string() + ", " + (d / "nowhere.nrrd").string() + "]\n",
                       err, &cfg);
  EXPECT_EQ(rc, 2) << err;
  EXPECT_NE(
      err.find(cfg.string() + ":3:47: error: 'turned' (source.nrrd): " + (d / "oblique.nrrd").string() +
               ": oblique orientation (index-to-world [[-0.8,0.6,0,-10],[-0.6,-0.8,0,-20],[0,0,1,30],[0,0,0,1]]): "
               "axis 0 is 36.9° off the nearest world axis"),
      std::string::npos)
      << err;
  EXPECT_NE(err.find(cfg.string() + ":7:5: error: 'swept' (source.nrrd): " + (d / "nowhere.nrrd").string() +
                     ": file not found"),
            std::string::npos)
      << err;
  EXPECT_EQ(err.find("ok.nrrd:"), std::string::npos) << err;  // the axis-aligned file passes
}

TEST(CheckInputs, UnknownRtStructRoiIsAnErrorKnownOnesPass) {
  const std::string rt = std::string(VOXLAB_SHARED_DATA) + "/contours/rtstruct_small.dcm";
  if (!fs::exists(rt)) GTEST_SKIP() << "shared data not found: " << rt;
  const fs::path d = freshDir("check_inputs", "roi");
  std::string err;
  fs::path cfg;
  auto config = [&](const std::string& roi) {
    return "experiment: check_inputs\ndatasets:\n  rois: {stage: contour.rtstruct, params: {path: " + rt +
           ", roi: " + roi + "}}\n";
  };
  EXPECT_EQ(check(d, config("NoSuchRoi"), err, &cfg), 2) << err;
  EXPECT_NE(err.find("'rois' (contour.rtstruct): " + rt + ": no ROI 'NoSuchRoi' (by number or name); available: 1 '"),
            std::string::npos)
      << err;
  EXPECT_EQ(check(d, config("1"), err), 0) << err;
}

TEST(CheckInputs, GoodFilesPassAndTheRunRecordsTheirOrientation) {
  const fs::path d = freshDir("check_inputs", "good");
  // RAS directions (-1,0,0) (0,0,2) (0,-3,0) are LPS (1,0,0) (0,0,2) (0,3,0): axis 1 runs
  // along z and axis 2 along y, so the canonical volume swaps them.
  writeFile(d / "turned.nrrd", nrrd("(-1,0,0) (0,0,2) (0,-3,0)"));
  const std::string yaml =
      "experiment: check_inputs\n"
      "datasets:\n"
      "  turned: {stage: source.nrrd, params: {path: " +
      (d / "turned.nrrd").string() +
      "}}\n"
      "steps:\n"
      "  - {stage: iso.marching_cubes, params: {threshold: 4.5}}\n";
  std::string err;
  EXPECT_EQ(check(d, yaml, err), 0) << err;
  EXPECT_EQ(runCli({"run", (d / "c.yaml").string(), "--no-progress", "--out", (d / "out").string()}, &err), 0) << err;
  const YAML::Node r = YAML::LoadFile((d / "out" / "resolved.yaml").string());
  const YAML::Node f = r["inputs"]["turned"][0];
  ASSERT_TRUE(f.IsMap()) << "resolved.yaml has no inputs.turned";
  EXPECT_EQ(f["dims"].as<std::string>(), "2 2 2");
  EXPECT_EQ(f["type"].as<std::string>(), "uint8");
  EXPECT_EQ(f["index_to_world"].as<std::string>(), "[[1,0,0,-10],[0,0,3,-20],[0,2,0,30],[0,0,0,1]]");
  EXPECT_EQ(f["canonical_index_to_world"].as<std::string>(), "[[1,0,0,-10],[0,3,0,-20],[0,0,2,30],[0,0,0,1]]");
  const auto t = driver::readCsv((d / "out" / "summary.csv").string());
  EXPECT_EQ(testutil::num(t, 0, "source.origin_x"), -10);
  EXPECT_EQ(testutil::num(t, 0, "source.origin_y"), -20);
  EXPECT_EQ(testutil::num(t, 0, "source.origin_z"), 30);
  EXPECT_EQ(testutil::num(t, 0, "source.spacing_y"), 3);
  EXPECT_EQ(testutil::num(t, 0, "source.spacing_z"), 2);
}

TEST(CheckInputs, MeshFilesGetTheImportersPreReadChecks) {
  const fs::path d = freshDir("check_inputs", "mesh");
  writeFile(d / "bad.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4 0 1 2\n");
  std::string err;
  fs::path cfg;
  const int rc = check(d,
                       "experiment: check_inputs\ndatasets:\n  m: {stage: source.mesh, params: {path: " +
                           (d / "bad.off").string() + "}}\n",
                       err, &cfg);
  EXPECT_EQ(rc, 2) << err;
  EXPECT_NE(err.find(cfg.string() + ":3:42: error: 'm' (source.mesh): " + (d / "bad.off").string() +
                     ":6: face 0 lists 4 vertices, but only 3 numbers follow in the file"),
            std::string::npos)
      << err;
}
