// shade.*: the voxel shading methods (thesis §4.2–4.3, engine/dsr/voxel_shading.h).
#include <string>

#include "core/counters.h"

#include "stages/threshold_range.h"
#include "stages/dsr_stages_internal.h"

namespace voxlab {
namespace {
using namespace dsr_stages_internal;

// --- shade.* -------------------------------------------------------------------------------

struct ShadeChoice {
  const char* name;
  const char* thesis;
  const char* doc;
  dsr::VoxelNormal normal;
};

template <class Derived>
class ShadeStage : public BuildingStage<FloatVolume> {
 public:
  static StageInfo info() {
    const ShadeChoice c = Derived::choice();
    StageInfo i;
    i.name = c.name;
    i.thesis = c.thesis;
    i.doc = std::string(
                "Ray casting to the first voxel above the threshold (cast: voxel - Hohne et al., every voxel "
                "the ray passes, cuberille voxels, depth at the entered face; cast: sample - Tuy & Tuy, samples "
                "every `step` voxels, nearest voxel), then ") +
            c.doc + " Same shading (eqs. 4.5-4.6) and outputs as dsr.render.";
    i.builds = true;
    i.params = surfaceViewParams();
    i.params.push_back(thresholdParam());
    i.params.push_back(
        query(pEnum("cast", dsr::VoxelCast::voxel, castNames(), "first-voxel search: every voxel, or samples")));
    i.params.push_back(query(pDouble("step", 0.5, 0.01, 10, "voxels", "sample interval for cast: sample")));
    if (c.normal == dsr::VoxelNormal::zgradient)
      i.params.push_back(
          query(pEnum("difference", dsr::ZDiff::central, differenceNames(),
                      "Z-buffer differences (eqs. 4.8-4.10); a missing neighbour falls back to the other side")));
    for (auto& p : shadingParams()) i.params.push_back(p);
    i.inputs = {{"volume", DataKind::Volume, false, "scalar volume"}};
    i.outputs = {{"geometry", DataKind::Image, false, "normal (RGB, zero for depth shading), hit (A), depth (Z)"},
                 {"image", DataKind::Image, false, "shaded RGBA + depth"}};
    i.timings = {{"render_ms", "ray casting and shading"}};
    i.counters = counters().columns();
    return i;
  }
  static const EnumNames<dsr::VoxelCast>& castNames() {
    static const EnumNames<dsr::VoxelCast> n = {{"voxel", dsr::VoxelCast::voxel}, {"sample", dsr::VoxelCast::sample}};
    return n;
  }
  static const EnumNames<dsr::ZDiff>& differenceNames() {
    using Z = dsr::ZDiff;
    static const EnumNames<Z> n = {{"central", Z::central}, {"forward", Z::forward}, {"backward", Z::backward}};
    return n;
  }
  static const CounterTable<dsr::VoxelStats>& counters() {
    using S = dsr::VoxelStats;
    static const CounterTable<S> t = {{"rays", "rays cast", &S::rays},
                                      {"voxels_visited", "voxels (or samples) examined", &S::voxels_visited},
                                      {"hit_pixels", "pixels showing the surface", &S::hit_pixels},
                                      {"normals", "normals computed", &S::normals}};
    return t;
  }
  std::shared_ptr<const FloatVolume> buildOnce(StageContext& ctx) override { return buildFloat(ctx); }
  void runWith(StageContext& ctx, const FloatVolume& fv) override {
    const ShadeChoice c = Derived::choice();
    const Params& p = ctx.params();
    const View v = viewOf(p, fv.vol.worldMin(), fv.vol.worldMax());
    dsr::VoxelOptions o;
    o.threshold = p.getDouble("threshold");
    warnThresholdRange(ctx, o.threshold, fv.lo, fv.hi, "no voxel is hit");
    o.normal = c.normal;
    o.cast = p.getEnum("cast", castNames());
    o.step = p.getDouble("step");
    if (c.normal == dsr::VoxelNormal::zgradient) o.zdiff = p.getEnum("difference", differenceNames());
    o.shading = shadingOf(p);
    dsr::VoxelStats st;
    Timer t;
    dsr::RenderResult r = dsr::renderVoxels(fv.vol, v.cam, o, &st);
    ctx.timing("render_ms", t.ms());
    counters().report(ctx, st);
    outputRender(ctx, std::move(r), viewAttrs(v, o.threshold, minSpacing(fv.vol), c.normal != dsr::VoxelNormal::depth));
  }
};

#define VOXLAB_SHADE_STAGE(Class, ...)                               \
  class Class : public ShadeStage<Class> {                           \
   public:                                                           \
    static ShadeChoice choice() { return ShadeChoice{__VA_ARGS__}; } \
  };                                                                 \
  VOXLAB_REGISTER_STAGE(Class)

VOXLAB_SHADE_STAGE(ShadeDepthStage, "shade.depth", "§4.3.2",
                   "distance-only (Z-buffer) shading: cos theta = cos^n alpha = 1, only depth cueing varies.",
                   dsr::VoxelNormal::depth);
VOXLAB_SHADE_STAGE(ShadeZGradientStage, "shade.zgradient", "§4.3.3",
                   "gradient shading: the normal from the Z-buffer (the hit points of neighbouring pixels) by central, "
                   "forward or backward differences (eqs. 4.7-4.10).",
                   dsr::VoxelNormal::zgradient);
VOXLAB_SHADE_STAGE(ShadeConstantStage, "shade.constant", "§4.3.4",
                   "constant shading: the normal of the voxel face the ray entered (6 orientations).",
                   dsr::VoxelNormal::constant);
VOXLAB_SHADE_STAGE(ShadeContextualStage, "shade.contextual", "§4.3.5",
                   "normal-based contextual shading: the entered face's normal tilted by the orientation of the four "
                   "neighbouring faces across its edges (25 orientations).",
                   dsr::VoxelNormal::contextual);
VOXLAB_SHADE_STAGE(ShadeGrey6Stage, "shade.grey6", "§4.3.6",
                   "grey-level gradient shading from the 6 neighbours of the hit voxel (eq. 4.11).",
                   dsr::VoxelNormal::grey6);
VOXLAB_SHADE_STAGE(ShadeGrey26Stage, "shade.grey26", "§4.3.6",
                   "grey-level gradient shading from all 26 neighbours of the hit voxel (eq. 4.12).",
                   dsr::VoxelNormal::grey26);
VOXLAB_SHADE_STAGE(
    ShadeAdaptiveStage, "shade.adaptive", "§4.3.6",
    "adaptive grey-level gradient for thin objects: per axis the central difference, or, when both "
    "neighbours are smaller (larger) than the voxel, the one-sided difference towards the lower (higher) one.",
    dsr::VoxelNormal::adaptive);

}  // namespace
}  // namespace voxlab
