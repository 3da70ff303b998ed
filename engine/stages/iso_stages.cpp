// iso.* stages: isosurface extraction (thesis chapter 2).
#include <cmath>

#include "core/error.h"
#include "core/mesh.h"
#include "core/stage.h"
#include "isosurface/marching_cubes.h"

namespace voxlab {
namespace {

/// Threshold outside the data: a warning and an empty mesh, as the issue asks, not a failure.
void warnRange(StageContext& ctx, double tau) {
  auto [lo, hi] = rangeOf(ctx.volume());
  if (tau < lo || tau > hi) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "threshold %g is outside the data range [%g, %g]: the surface is empty", tau, lo, hi);
    ctx.warn(buf);
  }
}

class MarchingCubesStage : public Stage {
 public:
  static StageInfo info() {
    StageInfo i;
    i.name = "iso.marching_cubes";
    i.thesis = "§2.2";
    i.doc =
        "Marching cubes: brute-force traversal of every cell, case table derived from the 20 base cases of "
        "Table 2.3 by the rotations and transpositions of Tables 2.1-2.2; a sample is inside iff value >= "
        "threshold (eq. 2.5, 'inside or on'); one shared vertex per transverse edge; triangles counter-clockwise "
        "seen from outside; optional virtual shell of outside values so surfaces close at the border.";
    auto tau = pDoubleOpt("threshold", -1e30, 1e30, "data units", "iso-value tau; a sample >= tau is inside");
    tau.required = true;
    i.params = {tau, pBool("shell", false, "pad with a one-voxel shell below tau so surfaces touching the border close"),
                pEnum("normals", "gradient", {"gradient", "mesh"},
                      "vertex normals from the grey-level gradient (eq. 2.4, interpolated) or area-weighted from the mesh")};
    i.inputs = {{"volume", DataKind::Volume, false, "scalar volume"}};
    i.outputs = {{"mesh", DataKind::Mesh, false, "isosurface in world coordinates with unit vertex normals"}};
    i.timings = {{"extract_ms", "surface production time (traversal, vertices, normals, triangles)"}};
    i.counters = {{"cells_visited", "cells examined"},
                  {"transverse_cells", "cells with case neither 0 nor 255"},
                  {"triangles", "triangles produced"},
                  {"vertices", "vertices produced (one per transverse edge)"},
                  {"mesh_bytes", "bytes of positions, normals and indices"}};
    return i;
  }
  void run(StageContext& ctx) override {
    const double tau = ctx.params().getDouble("threshold");
    warnRange(ctx, tau);
    isosurface::McOptions o;
    o.shell = ctx.params().getBool("shell");
    o.normals = ctx.params().getString("normals") == "mesh" ? isosurface::McOptions::Normals::mesh
                                                             : isosurface::McOptions::Normals::gradient;
    isosurface::McStats st;
    Timer t;
    Mesh m = isosurface::marchingCubes(ctx.volume(), tau, o, &st);
    ctx.timing("extract_ms", t.ms());
    ctx.counter("cells_visited", double(st.cells_visited));
    ctx.counter("transverse_cells", double(st.transverse_cells));
    ctx.counter("triangles", double(st.triangles));
    ctx.counter("vertices", double(st.vertices));
    ctx.counter("mesh_bytes", double(m.bytes()));
    ctx.outputMesh("mesh", std::move(m), {{"threshold", tau}});
  }
};
VOXLAB_REGISTER_STAGE(MarchingCubesStage);

}  // namespace
}  // namespace voxlab
