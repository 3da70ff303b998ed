// dsr.render: direct surface rendering (thesis §4.4, engine/dsr/direct.h).
#include <algorithm>
#include <cmath>

#include "core/counters.h"
#include "core/error.h"
#include "stages/threshold_range.h"
#include "stages/dsr_stages_internal.h"

namespace voxlab {
namespace {
using namespace dsr_stages_internal;

class DsrRenderStage : public BuildingStage<FloatVolume> {
 public:
  static StageInfo info() {
    StageInfo i;
    i.name = "dsr.render";
    i.thesis = "§4.4";
    i.doc =
        "Direct surface rendering: Amanatides-Woo traversal of cells, a bit volume of transverse cells (eq. 4.13), "
        "entry/exit values by bilinear interpolation on the cell faces and the surface point by eq. 4.14 "
        "(intersection: linear), or the exact first root of the trilinear interpolant (a cubic) along the ray in "
        "each transverse cell (intersection: exact, beyond the thesis); normals trilinearly interpolated from the "
        "eight central-difference gradients; Phong headlight and depth cueing (eqs. 4.5-4.6). Optional cutting "
        "planes make it the full re-render that cut.planes must equal; partial mirrors on the box faces and "
        "texture mapping of a second volume (§4.4.3); traversal: blocks is the octree option as a two-level "
        "hierarchy. The float copy of the volume is built once; the bit volume once per threshold (kept for the "
        "last four). A sparse volume is read from its tree (a table of its 8^3 leaves and tiles over the active "
        "box, no dense copy): the same image and counters as the densified box.";
    i.builds = true;
    i.params = surfaceViewParams();
    i.params.push_back(thresholdParam());
    i.params.push_back(
        query(pEnum("intersection", dsr::Intersection::linear, intersectionNames(),
                    "surface point: eq. 4.14 on the bilinear entry/exit values, or the exact cubic root")));
    i.params.push_back(
        query(pEnum("traversal", dsr::Traversal::plain, traversalNames(),
                    "cell traversal: every cell (the thesis), or the octree option as a two-level hierarchy "
                    "(empty 8^3 blocks skipped in one step)")));
    for (auto& p : shadingParams()) i.params.push_back(p);
    i.params.push_back(planesParam());
    i.params.push_back(
        query(pStringList("mirrors", {}, "partial mirrors on box faces (§4.4.3): any of -x +x -y +y -z +z")));
    i.params.push_back(query(pDoubleList("mirror_colours", {}, "", "mirror colours, 3 per mirror (default white)")));
    i.params.push_back(query(pDouble("reflectivity", 0.7, 0, 1, "", "mirror reflectivity")));
    i.params.push_back(query(pInt("mirror_bounces", 2, 1, 16, "", "reflections followed per pixel")));
    i.params.push_back(query(
        pBool("texture", false, "map the `texture` input's values onto the surface through colour_map (§4.4.3)")));
    i.params.push_back(query(pDoubleList("texture_range", {}, "data units",
                                         "texture values mapped to 0 and 1 (empty: the texture's range)")));
    i.params.push_back(query(
        pEnum("colour_map", dsr::ColourMap::rainbow, colourMapNames(), "texture colour map (rainbow: blue to red)")));
    i.inputs = {stored(Storage::either, {"volume", DataKind::Volume, false, "scalar volume"}),
                {"texture", DataKind::Volume, true,
                 "second volume for texture: true (same world frame); connect it explicitly", false, "texture=true"}};
    i.outputs = {{"geometry", DataKind::Image, false, "normal (RGB), hit (A), depth (Z), with the view as attributes"},
                 {"image", DataKind::Image, false, "shaded RGBA + depth"}};
    i.timings = {{"render_ms", "ray casting and shading (bit volume excluded)"},
                 {"bits_ms", "building the transverse-cell bit volume for this threshold (when first needed)"}};
    i.counters = counters().columns();
    return i;
  }
  static const EnumNames<dsr::Traversal>& traversalNames() {
    static const EnumNames<dsr::Traversal> n = {{"plain", dsr::Traversal::plain}, {"blocks", dsr::Traversal::blocks}};
    return n;
  }
  static const EnumNames<dsr::ColourMap>& colourMapNames() {
    static const EnumNames<dsr::ColourMap> n = {{"rainbow", dsr::ColourMap::rainbow}, {"grey", dsr::ColourMap::grey}};
    return n;
  }
  static const CounterTable<dsr::DsrStats>& counters() {
    using S = dsr::DsrStats;
    static const CounterTable<S> t = {
        {"rays", "rays cast (one per pixel)", &S::rays},
        {"rays_in_box", "rays meeting the volume's box", &S::rays_in_box},
        {"cells_visited", "cells traversed", &S::cells_visited},
        {"transverse_tested", "cells with the transverse bit set (span tested)", &S::transverse_tested},
        {"face_values", "bilinear face interpolations (ray entry/exit values)", &S::face_values},
        {"intersections", "surface points computed", &S::intersections},
        {"normals", "surface normals computed (8 interpolated gradients each)", &S::normals},
        {"hit_pixels", "pixels showing the surface", &S::hit_pixels},
        {"transverse_cells", "cells set in the bit volume", &S::transverse_cells},
        {"bit_volume_bytes", "size of the bit volume", &S::bit_volume_bytes},
        {"blocks_visited", "8^3 blocks traversed (traversal: blocks)", &S::blocks_visited},
        {"reflected_rays", "rays reflected by mirrors", &S::reflected_rays},
        {"texture_samples", "texture values sampled", &S::texture_samples},
        {"slot_table_bytes", "sparse input: size of the table of 8^3 leaf slots over the box (0 for dense)",
         &S::slot_table_bytes},
        {"leaf_slots", "sparse input: slots holding a leaf (the others read one tile or background value)",
         &S::leaf_slots},
        {"bit_blocks_examined",
         "sparse input: 8^3 blocks of cells the bit volume build tested (the others cannot "
         "hold a crossing)",
         &S::bit_blocks_examined}};
    return t;
  }
  std::shared_ptr<const FloatVolume> buildOnce(StageContext& ctx) override { return buildFloatOrSparse(ctx); }
  void runWith(StageContext& ctx, const FloatVolume& fv) override {
    const Params& p = ctx.params();
    const dsr::CellFrame frame = fv.frame();
    const View v = viewOf(p, frame.worldMin(), frame.worldMax());
    dsr::DsrOptions o;
    o.threshold = p.getDouble("threshold");
    warnThresholdRange(ctx, o.threshold, fv.lo, fv.hi, "no surface is drawn");
    o.intersection = p.getEnum("intersection", intersectionNames());
    o.traversal = p.getEnum("traversal", traversalNames());
    o.shading = shadingOf(p);
    o.planes = planesOf(p.getDoubleList("planes"), v.lo, v.hi, "dsr.render");
    const auto faces = p.getStringList("mirrors");
    const auto mcol = p.getDoubleList("mirror_colours");
    if (mcol.size() % 3 || mcol.size() / 3 > faces.size())
      throw InputError("dsr.render: mirror_colours needs 3 numbers per mirror (" + std::to_string(faces.size()) +
                       " mirrors)");
    for (size_t k = 0; k < faces.size(); ++k) {
      const std::string& f = faces[k];
      if (f.size() != 2 || (f[0] != '-' && f[0] != '+') || f[1] < 'x' || f[1] > 'z')
        throw InputError("dsr.render: mirror '" + f + "' is not one of -x +x -y +y -z +z");
      dsr::Mirror m;
      m.axis = f[1] - 'x';
      m.side = f[0] == '+' ? 1 : -1;
      if (3 * k + 2 < mcol.size()) m.colour = {mcol[3 * k], mcol[3 * k + 1], mcol[3 * k + 2]};
      m.reflectivity = p.getDouble("reflectivity");
      o.mirrors.push_back(m);
    }
    o.mirror_bounces = int(p.getInt("mirror_bounces"));
    Volume<float> tex;
    if (p.getBool("texture")) {
      if (!ctx.hasInput("texture")) throw InputError("dsr.render: texture: true needs a texture input volume");
      tex = toFloat(ctx.volume("texture"));
      const auto range = p.getDoubleList("texture_range");
      if (!range.empty() && range.size() != 2) throw InputError("dsr.render: texture_range needs two numbers (lo, hi)");
      if (range.size() == 2) {
        o.texture_lo = range[0];
        o.texture_hi = range[1];
      } else {
        auto mm = tex.range();
        o.texture_lo = mm.first;
        o.texture_hi = mm.second;
      }
      o.texture = &tex;
      o.colour_map = p.getEnum("colour_map", colourMapNames());
    }
    auto [bits, bits_ms] = fv.bitsFor(o.threshold, o.traversal);
    dsr::DsrStats st;
    Timer t;
    dsr::RenderResult r =
        fv.sparse ? dsr::render(*fv.sparse, *bits, v.cam, o, &st) : dsr::render(fv.vol, *bits, v.cam, o, &st);
    ctx.timing("render_ms", t.ms());
    ctx.timing("bits_ms", bits_ms);
    counters().report(ctx, st);
    outputRender(ctx, std::move(r), viewAttrs(v, o.threshold, minSpacing(frame), true));
  }
};
VOXLAB_REGISTER_STAGE(DsrRenderStage);

}  // namespace
}  // namespace voxlab
