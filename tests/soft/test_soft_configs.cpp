// The §5.2–5.3 experiment configs in their CI-sized (--quick) variants and the counter claims on
// their results: the droplets are two surfaces at the first frame and one at the last, soft
// objects are evaluated exactly at the voxels within their radius, the sampled field equals the
// direct evaluation, the particle system keeps its particles inside the border with its energy,
// and the results do not depend on the thread count.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>
#include <unistd.h>

#include "cli.h"
#include "csv.h"
#include "driver/config_test_util.h"
#include "soft/scenes.h"

using namespace voxlab;
using namespace voxlab::driver;
using namespace voxlab::testutil;
namespace fs = std::filesystem;

namespace {

/// Voxels of the droplet grid strictly within R of each primitive, summed (brute force).
double voxelsWithinRadius(const soft::DropletSpec& s, int frame) {
  uint64_t n = 0;
  for (const auto& q : soft::dropletPrimitives(s, frame))
    for (int64_t k = 0; k < s.n; ++k)
      for (int64_t j = 0; j < s.n; ++j)
        for (int64_t i = 0; i < s.n; ++i) {
          Vec3 d = Vec3(i * s.spacing, j * s.spacing, k * s.spacing) - q.centre;
          n += dot(d, d) < q.radius * q.radius ? 1 : 0;
        }
  return double(n);
}

}  // namespace

TEST(SoftConfigs, DropletsMergeAndTheFiniteRadiusSavesEvaluations) {
  const CsvTable t = runQuick("configs/thesis/soft_droplets.yaml", "droplets");
  ASSERT_EQ(t.rows.size(), 3u);  // frames 0, 50, 99
  soft::DropletSpec s;
  for (size_t i = 0; i < t.rows.size(); ++i) {
    SCOPED_TRACE(t.cell(i, "dataset.frame"));
    ASSERT_EQ(t.cell(i, "status"), "ok") << t.cell(i, "message");
    const int frame = std::stoi(t.cell(i, "dataset.frame"));
    EXPECT_EQ(num(t, i, "source.voxels"), 40 * 40 * 40);
    EXPECT_EQ(num(t, i, "source.primitives"), 2);
    EXPECT_EQ(num(t, i, "source.all_pairs_evaluations"), 2 * 40 * 40 * 40);
    EXPECT_EQ(num(t, i, "source.primitive_evaluations"), voxelsWithinRadius(s, frame));
    EXPECT_LT(num(t, i, "source.primitive_evaluations"), num(t, i, "source.all_pairs_evaluations"));
    EXPECT_EQ(num(t, i, "source.evaluations_saved"),
              num(t, i, "source.all_pairs_evaluations") - num(t, i, "source.primitive_evaluations"));
    EXPECT_EQ(num(t, i, "source.direct_max_abs_diff"), 0);
    EXPECT_EQ(num(t, i, "topo.components"), frame == 0 ? 2 : 1);
    EXPECT_EQ(num(t, i, "topo.boundary_edges"), 0);
    EXPECT_LT(num(t, i, "err.rms_voxels"), 0.05);  // vertices on the exact surface to 1/20 voxel
    EXPECT_GT(num(t, i, "render.hit_pixels"), 0);
  }
  EXPECT_NEAR(num(t, 0, "source.separation_world"), 55, 1e-9);
  EXPECT_EQ(num(t, 2, "source.separation_world"), 0);
}

TEST(SoftConfigs, ParticlesStayInsideConserveEnergyAndIgnoreTheThreadCount) {
  const CsvTable a = runQuick("configs/thesis/soft_particles.yaml", "particles1", {"--threads", "1"});
  const CsvTable b = runQuick("configs/thesis/soft_particles.yaml", "particles2", {"--threads", "2"});
  ASSERT_EQ(a.rows.size(), 3u);  // frames 0, 80, 159
  for (size_t i = 0; i < a.rows.size(); ++i) {
    SCOPED_TRACE(a.cell(i, "dataset.frame"));
    ASSERT_EQ(a.cell(i, "status"), "ok") << a.cell(i, "message");
    EXPECT_EQ(num(a, i, "source.particles"), 15);
    EXPECT_EQ(num(a, i, "source.steps"), 160);
    EXPECT_EQ(num(a, i, "source.particles_outside"), 0);
    EXPECT_GE(num(a, i, "source.min_wall_clearance"), 0);
    EXPECT_LT(num(a, i, "source.energy_drift_max"), 1e-12);
    EXPECT_EQ(num(a, i, "source.primitives"), 15);
    EXPECT_LT(num(a, i, "source.primitive_evaluations"), num(a, i, "source.all_pairs_evaluations"));
    EXPECT_EQ(num(a, i, "source.direct_max_abs_diff"), 0);
    EXPECT_GT(num(a, i, "mc.triangles"), 0);
  }
  EXPECT_EQ(num(a, 0, "source.bounces"), 0);
  EXPECT_EQ(num(a, 0, "topo.components"), 1);  // all 15 blobs at the centre of the base
  EXPECT_GT(num(a, 1, "source.bounces"), 0);
  EXPECT_LE(num(a, 2, "source.bounces"), num(a, 2, "source.bounces_total"));  // frame 159 of 0 ... 160
  // Thread count: every column but the timings is identical.
  ASSERT_EQ(a.header, b.header);
  for (size_t i = 0; i < a.rows.size(); ++i)
    for (size_t c = 0; c < a.header.size(); ++c) {
      const std::string& h = a.header[c];
      if (h.size() > 3 && h.compare(h.size() - 3, 3, "_ms") == 0) continue;
      EXPECT_EQ(a.rows[i][c], b.rows[i][c]) << h;
    }
}

TEST(SoftConfigs, BlobParametersFigure52) {
  const CsvTable t = runQuick("configs/thesis/soft_blob_params.yaml", "params");
  ASSERT_EQ(t.rows.size(), 9u);
  for (size_t i = 0; i < t.rows.size(); ++i) {
    SCOPED_TRACE(t.cell(i, "point"));
    ASSERT_EQ(t.cell(i, "status"), "ok") << t.cell(i, "message");
    EXPECT_EQ(num(t, i, "source.direct_max_abs_diff"), 0);
  }
  // A lower iso-value joins what a higher one separates; a larger R joins too (same frame).
  for (size_t r = 0; r < 3; ++r)
    for (size_t c = 0; c + 1 < 3; ++c)
      EXPECT_LE(num(t, 3 * r + c, "topo.components"), num(t, 3 * r + c + 1, "topo.components"));
  for (size_t c = 0; c < 3; ++c)
    for (size_t r = 0; r + 1 < 3; ++r)
      EXPECT_GE(num(t, 3 * r + c, "topo.components"), num(t, 3 * (r + 1) + c, "topo.components"));
  EXPECT_EQ(num(t, 0, "topo.components"), 1);  // R = 24, tau = 0.3
  EXPECT_EQ(num(t, 2, "topo.components"), 2);  // R = 24, tau = 0.7
  EXPECT_EQ(num(t, 8, "topo.components"), 1);  // R = 36, tau = 0.7
  // Evaluations grow with R^3 (the finite radius saving shrinks).
  EXPECT_LT(num(t, 0, "source.primitive_evaluations"), num(t, 3, "source.primitive_evaluations"));
  EXPECT_LT(num(t, 3, "source.primitive_evaluations"), num(t, 6, "source.primitive_evaluations"));
}

TEST(SoftConfigs, FieldKindsOnlySoftObjectsSaveEvaluations) {
  const CsvTable t = runQuick("configs/thesis/soft_field.yaml", "field");
  ASSERT_EQ(t.rows.size(), 6u);
  for (size_t i = 0; i < t.rows.size(); ++i) {
    const std::string ds = t.cell(i, "dataset");
    SCOPED_TRACE(ds);
    ASSERT_EQ(t.cell(i, "status"), "ok") << t.cell(i, "message");
    EXPECT_EQ(num(t, i, "source.direct_max_abs_diff"), 0);
    const double n = num(t, i, "source.primitives"), all = num(t, i, "source.all_pairs_evaluations");
    EXPECT_EQ(all, n * 64 * 64 * 64);
    if (ds.rfind("soft_", 0) == 0) {
      // Every centre lies at least R = 12 inside the grid: each soft object is evaluated at the
      // voxels of its ball, 4/3 pi 12^3 = 7238 up to the lattice.
      EXPECT_NEAR(num(t, i, "source.primitive_evaluations") / n, 4.0 / 3 * M_PI * 12 * 12 * 12, 40);
      EXPECT_GT(num(t, i, "source.saved_fraction"), 0.97);
    } else {
      EXPECT_EQ(num(t, i, "source.primitive_evaluations"), all);
      EXPECT_EQ(num(t, i, "source.evaluations_saved"), 0);
    }
    EXPECT_LT(num(t, i, "err.rms_voxels"), 0.05);
  }
}
