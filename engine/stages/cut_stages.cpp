// cut.buffer / cut.planes: cutting with the intersection buffer (thesis §4.5.3, engine/dsr/cutting.h).
#include <algorithm>
#include <cmath>

#include "core/counters.h"
#include "core/error.h"
#include "stages/threshold_range.h"
#include "stages/dsr_stages_internal.h"

namespace voxlab {
namespace {
using namespace dsr_stages_internal;

// --- cut.buffer / cut.planes ---------------------------------------------------------------

std::vector<ParamSpec> bufferParams(bool query_view) {
  std::vector<ParamSpec> ps = surfaceViewParams();
  ps.push_back(pDoubleList("thresholds", {}, "data units", "one or several iso-values; every surface is stored"));
  ps.push_back(
      pEnum("intersection", dsr::Intersection::linear, intersectionNames(), "surface point rule (as dsr.render)"));
  for (auto& p : shadingParams()) ps.push_back(p);
  for (auto& p : ps)
    if (!query_view && p.name != "colour") p.query = false;
  return ps;
}

dsr::BufferOptions bufferOptionsOf(const Params& p, const std::string& what) {
  dsr::BufferOptions o;
  o.thresholds = p.getDoubleList("thresholds");
  if (o.thresholds.empty()) throw InputError(what + ": thresholds must list at least one iso-value");
  o.intersection = p.getEnum("intersection", intersectionNames());
  o.shading = shadingOf(p);
  return o;
}

std::vector<Vec3> coloursOf(const std::vector<double>& flat, size_t n, Vec3 first, const std::string& what) {
  if (flat.size() % 3) throw InputError(what + ": colours needs 3 numbers per surface");
  static const Vec3 palette[] = {{1, 1, 1}, {1, 0.6, 0.4}, {0.5, 0.8, 1}, {0.6, 1, 0.5}, {1, 0.9, 0.4}};
  std::vector<Vec3> out;
  for (size_t k = 0; k < n; ++k) {
    if (3 * k + 2 < flat.size()) out.push_back({flat[3 * k], flat[3 * k + 1], flat[3 * k + 2]});
    else out.push_back(k == 0 ? first : palette[k % 5]);
  }
  return out;
}

/// An intersection buffer and the stats of the cast that filled it.
struct BufferReport {
  const dsr::IntersectionBuffer& b;
  const dsr::DsrStats& st;
};

uint32_t maxEntries(const dsr::IntersectionBuffer& b) {
  uint32_t mx = 0;
  for (size_t i = 0; i + 1 < b.offsets.size(); ++i) mx = std::max(mx, b.offsets[i + 1] - b.offsets[i]);
  return mx;
}

const CounterTable<BufferReport>& bufferCounters() {
  using R = const BufferReport&;
  static const CounterTable<BufferReport> t = {
      {"rays", "rays cast", [](R r) { return double(r.st.rays); }},
      {"cells_visited", "cells traversed", [](R r) { return double(r.st.cells_visited); }},
      {"transverse_tested", "transverse cells tested", [](R r) { return double(r.st.transverse_tested); }},
      {"entries", "intersections stored", [](R r) { return double(r.b.entries.size()); }},
      {"max_entries", "most intersections of one ray", [](R r) { return double(maxEntries(r.b)); }},
      {"hit_pixels", "pixels with at least one intersection", [](R r) { return double(r.st.hit_pixels); }},
      {"buffer_bytes",
       "intersection buffer: 4-byte offsets per pixel + 16 bytes per entry (depth, intensity, normal, surface)",
       [](R r) { return double(r.b.bytes()); }},
      {"thesis_buffer_bytes",
       "the same entries in the thesis layout (Figure 4.14): k per pixel + depth and intensity (4 + 4 bytes)",
       [](R r) { return double(r.b.offsets.size() - 1) * 4 + double(r.b.entries.size()) * 8; }},
      {"slot_table_bytes", "sparse input: size of the table of 8^3 leaf slots over the box (0 for dense)",
       [](R r) { return double(r.st.slot_table_bytes); }},
      {"leaf_slots", "sparse input: slots holding a leaf (the others read one tile or background value)",
       [](R r) { return double(r.st.leaf_slots); }},
      {"bit_blocks_examined", "sparse input: 8^3 blocks of cells the bit volume build tested",
       [](R r) { return double(r.st.bit_blocks_examined); }}};
  return t;
}

/// What extracting one cut image did.
struct CutReport : dsr::ExtractStats {
  uint64_t plane_count = 0;
};

const CounterTable<CutReport>& cutCounters() {
  using S = dsr::ExtractStats;
  static const CounterTable<CutReport> t = {{"comparisons", "depth comparisons against Dnear / Dfar", &S::comparisons},
                                            {"drawn_pixels", "pixels with a valid intersection", &S::drawn_pixels},
                                            {"plane_count", "cutting planes in the set", &CutReport::plane_count}};
  return t;
}

class CutBufferStage : public BuildingStage<FloatVolume> {
 public:
  static StageInfo info() {
    StageInfo i;
    i.name = "cut.buffer";
    i.thesis = "§4.5.3";
    i.doc =
        "Casts every ray once and stores all its surface intersections - depth, shaded intensity, normal and which "
        "threshold - for one or several thresholds (the intersection buffer of Figure 4.14); outputs the uncut image "
        "(first intersection). cut.planes builds the same buffer once and extracts cut images from it. A sparse volume "
        "is read from its tree (as dsr.render: no dense copy, the same buffer as the densified box).";
    i.builds = true;
    i.params = bufferParams(true);
    i.params.push_back(
        query(pDoubleList("colours", {}, "", "surface colours, 3 per threshold (default: colour, then a palette)")));
    i.inputs = {stored(Storage::either, {"volume", DataKind::Volume, false, "scalar volume"})};
    i.outputs = {{"image", DataKind::Image, false, "uncut RGBA + depth"}};
    i.timings = {{"cast_buffer_ms", "casting every ray to its exit and filling the buffer (bit volume included)"}};
    i.counters = bufferCounters().columns();
    return i;
  }
  std::shared_ptr<const FloatVolume> buildOnce(StageContext& ctx) override { return buildFloatOrSparse(ctx); }
  void runWith(StageContext& ctx, const FloatVolume& fv) override {
    const Params& p = ctx.params();
    const dsr::CellFrame frame = fv.frame();
    const View v = viewOf(p, frame.worldMin(), frame.worldMax());
    const dsr::BufferOptions o = bufferOptionsOf(p, "cut.buffer");
    dsr::DsrStats st;
    Timer t;
    const dsr::IntersectionBuffer b =
        fv.sparse ? dsr::castBuffer(*fv.sparse, v.cam, o, &st) : dsr::castBuffer(fv.vol, v.cam, o, &st);
    ctx.timing("cast_buffer_ms", t.ms());
    bufferCounters().report(ctx, {b, st});
    ctx.outputImage("image", dsr::extractImage(b, v.cam, {},
                                               coloursOf(p.getDoubleList("colours"), o.thresholds.size(),
                                                         o.shading.colour, "cut.buffer")));
  }
};
VOXLAB_REGISTER_STAGE(CutBufferStage);

struct BuiltBuffer {
  dsr::IntersectionBuffer buf;
  View view;
  double zmax = 0;
  double cast_ms = 0;
  dsr::DsrStats st;
};

class CutPlanesStage : public BuildingStage<BuiltBuffer> {
 public:
  static StageInfo info() {
    StageInfo i;
    i.name = "cut.planes";
    i.thesis = "§4.5.3";
    i.doc =
        "Real-time cutting: the intersection buffer (as cut.buffer) is built once per view and thresholds; for each "
        "set of cutting planes (a query parameter) the near and far depth buffers are built by eq. 4.15 and its rules "
        "and the image is extracted by comparisons only: the first stored intersection with Dnear <= depth <= Dfar. "
        "Pixel-identical to dsr.render with the same planes (single threshold). A sparse volume is read from its "
        "tree (no dense copy).";
    i.builds = true;
    i.params = bufferParams(false);
    i.params.push_back(planesParam());
    i.params.push_back(
        query(pDoubleList("colours", {}, "", "surface colours, 3 per threshold (default: colour, then a palette)")));
    i.params.push_back(
        query(pVec3("light", {0, 0, 0}, "",
                    "moving light: direction towards a parallel light (world); the drawn intersections are "
                    "re-shaded from their stored normals. (0, 0, 0) = the stored headlight intensities")));
    i.inputs = {stored(Storage::either, {"volume", DataKind::Volume, false, "scalar volume"})};
    i.outputs = {{"image", DataKind::Image, false, "cut RGBA + depth"}};
    i.timings = {
        {"cast_buffer_ms", "building the buffer (once per build; repeated on every row that used it)"},
        {"depth_buffers_ms", "scan-converting the planes into Dnear / Dfar (eq. 4.15)"},
        {"extract_ms", "extracting the image from the buffer by comparisons (and re-shading with a moved light)"}};
    i.counters = bufferCounters().columns();
    cutCounters().appendTo(i.counters);
    return i;
  }
  std::shared_ptr<const BuiltBuffer> buildOnce(StageContext& ctx) override {
    const Params& p = ctx.params();
    auto b = std::make_shared<BuiltBuffer>();
    // The input is read once for the buffer: a sparse one through its slot table (no dense copy).
    const std::shared_ptr<const FloatVolume> fv = buildFloatOrSparse(ctx);
    const dsr::CellFrame frame = fv->frame();
    b->view = viewOf(p, frame.worldMin(), frame.worldMax());
    b->zmax = dsr::maxDepth(b->view.cam, frame.worldMin(), frame.worldMax());
    const dsr::BufferOptions o = bufferOptionsOf(p, "cut.planes");
    Timer t;
    b->buf = fv->sparse ? dsr::castBuffer(*fv->sparse, b->view.cam, o, &b->st)
                        : dsr::castBuffer(fv->vol, b->view.cam, o, &b->st);
    b->cast_ms = t.ms();
    return b;
  }
  void runWith(StageContext& ctx, const BuiltBuffer& b) override {
    const Params& p = ctx.params();
    const auto planes = planesOf(p.getDoubleList("planes"), b.view.lo, b.view.hi, "cut.planes");
    const auto colours =
        coloursOf(p.getDoubleList("colours"), b.buf.thresholds.size(), p.getVec3("colour"), "cut.planes");
    Timer t;
    const auto nf = dsr::depthBuffers(b.view.cam, planes, b.zmax);
    ctx.timing("depth_buffers_ms", t.ms());
    CutReport es;
    es.plane_count = planes.size();
    t.reset();
    Image img;
    const Vec3 light = p.getVec3("light");
    if (light == Vec3{0, 0, 0}) {
      img = dsr::extractImage(b.buf, b.view.cam, planes, colours, &es, &nf);
    } else {
      img = Image(b.buf.width, b.buf.height, true);
      dsr::extractRelit(b.buf, b.view.cam, planes.empty() ? nullptr : &nf, colours, light, img, &es);
    }
    ctx.timing("extract_ms", t.ms());
    ctx.timing("cast_buffer_ms", b.cast_ms);
    bufferCounters().report(ctx, {b.buf, b.st});
    cutCounters().report(ctx, es);
    ctx.outputImage("image", std::move(img));
  }
};
VOXLAB_REGISTER_STAGE(CutPlanesStage);

}  // namespace
}  // namespace voxlab
