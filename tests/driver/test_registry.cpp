// The registry holds exactly the stages this build ships (an OBJECT library keeps every
// static registration), and every stage is documented by its schema.
#include <gtest/gtest.h>

#include "cli.h"
#include "core/stage.h"

using namespace voxlab;

TEST(Registry, HoldsExactlyTheExpectedStages) {
  std::vector<std::string> names;
  for (const auto* s : Registry::all()) names.push_back(s->name);
  // One name per line, sorted (merges of branches adding stages then touch separate lines).
  const std::vector<std::string> expected = {
      "contour.field",
      "contour.file",
      "contour.rtstruct",
      "contour.slice_mesh",
      "contour.synthetic",
      "cut.buffer",
      "cut.planes",
      "dsr.render",
      "iso.chain_of_cubes",
      "iso.fast",
      "iso.index",
      "iso.marching_cubes",
      "iso.marching_tetrahedra",
      "iso.mc33",
      "iso.octree",
      "metric.contour_fidelity",
      "metric.image",
      "metric.mesh_distance",
      "metric.mesh_render",
      "metric.mesh_topology",
      "metric.mesh_vs_analytic",
      "metric.sdf_vs_mesh",
      "metric.surface_image",
      "shade.adaptive",
      "shade.constant",
      "shade.contextual",
      "shade.depth",
      "shade.grey26",
      "shade.grey6",
      "shade.zgradient",
      "soft.droplets",
      "soft.field",
      "soft.particles",
      "source.blobs",
      "source.cube",
      "source.hydrogen",
      "source.marschner_lobb",
      "source.mesh",
      "source.nifti",
      "source.noise",
      "source.nrrd",
      "source.phantom",
      "source.polyhedron",
      "source.quantise",
      "source.raw",
      "source.sphere",
      "source.torus",
      "source.vdb",
      "vox.composite",
      "vox.distance",
      "vr.adaptive",
      "vr.depth_cue",
      "vr.depth_mip",
      "vr.fast",
      "vr.levoy",
      "vr.mip",
      "vr.sabella",
      "vr.template",
      "vr.unshaded",
      "vr.xray",
  };
  EXPECT_EQ(names, expected);
}

TEST(Registry, EveryStageIsDocumentedAndWellFormed) {
  const std::vector<std::string> families = {"source", "iso",  "vr",  "dsr",     "shade",
                                             "cut",    "soft", "vox", "contour", "metric"};
  for (const auto* s : Registry::all()) {
    SCOPED_TRACE(s->name);
    EXPECT_NE(std::find(families.begin(), families.end(), s->family()), families.end());
    EXPECT_FALSE(s->doc.empty());
    for (const auto& p : s->params) EXPECT_FALSE(p.doc.empty()) << p.name;
    for (const auto& t : s->timings)
      EXPECT_TRUE(t.name.size() > 3 && t.name.substr(t.name.size() - 3) == "_ms") << t.name;
    std::string d = driver::describeStage(s->name);
    for (const auto& p : s->params) EXPECT_NE(d.find(p.name), std::string::npos);
    EXPECT_NE(driver::stagesListing().find(s->name), std::string::npos);
  }
}

TEST(Registry, DescribeMarchingCubesDocumentsEveryParameter) {
  std::string d = driver::describeStage("iso.marching_cubes");
  for (const char* s :
       {"threshold (double) required", "shell (bool) = false", "normals (enum) = gradient  in {gradient, mesh}",
        "<label>.extract_ms", "<label>.transverse_cells", "§2.2"})
    EXPECT_NE(d.find(s), std::string::npos) << s << "\n" << d;
}
