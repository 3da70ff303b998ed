// dsr.*, shade.*, cut.* stages (thesis chapter 4, engine/dsr) and metric.surface_image, the
// per-pixel depth / normal accuracy of a surface render against analytic or Embree ground truth.
//
// Every renderer outputs `image` (RGBA + Z) and `geometry` (RGB = unit outward normal, A = hit,
// Z = depth) and attaches its camera, box and threshold to `geometry` as item attributes, so the
// metric needs no copy of the view parameters.
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <memory>
#include <mutex>

#include "core/camera.h"
#include "core/error.h"
#include "core/image.h"
#include "core/mesh.h"
#include "core/keyed_cache.h"
#include "core/stage.h"
#include "dsr/dsr.h"
#include "metrics/embree_render.h"
#include "metrics/mesh_topology.h"
#include "stages/threshold_range.h"

namespace voxlab {
namespace {

// --- shared parameters ---------------------------------------------------------------------

std::vector<ParamSpec> viewParams(int64_t size = 300) {
  return {query(pVec3("view", {90, 0, 0}, "deg", "rotation angles about x, y, z (thesis convention, see README)")),
          query(pInt("width", size, 1, 8192, "pixels", "image width")),
          query(pInt("height", size, 1, 8192, "pixels", "image height")),
          query(pEnum("projection", "orthographic", {"orthographic", "perspective"}, "projection")),
          query(pDouble("fov", 30, 1, 179, "deg", "vertical field of view (perspective)")),
          query(pDouble("zoom", 1, 0.01, 100, "", "magnification; 1 fits the volume's bounding sphere"))};
}
std::vector<ParamSpec> shadingParams() {
  return {query(pBool("depth_cue", true, "eq. 4.5 depth cueing towards Idc")),
          query(pDouble("idc", 0, 0, 1, "", "depth cue intensity Idc (eq. 4.5)")),
          query(pDouble("ka", 0.2, 0, 1, "", "ambient coefficient (Ia = 1)")),
          query(pDouble("kd", 0.7, 0, 1, "", "diffuse coefficient (Ip = 1)")),
          query(pDouble("ks", 0.3, 0, 1, "", "specular coefficient")),
          query(pDouble("shininess", 20, 0, 1e4, "", "specular exponent n")),
          query(pVec3("colour", {1, 1, 1}, "", "surface colour (pixel = I x colour)"))};
}
ParamSpec thresholdParam() {
  auto p = pDoubleOpt("threshold", -1e30, 1e30, "data units", "iso-value tau; a voxel >= tau is inside (as for iso.*)");
  p.required = true;
  return query(p);
}

struct View {
  Camera cam;
  Vec3 angles, lo, hi;
  bool perspective;
  double fov, zoom;
};

View viewOf(const Params& p, Vec3 lo, Vec3 hi) {
  View v{Camera(), p.getVec3("view"), lo, hi, p.getString("projection") == "perspective", p.getDouble("fov"),
         p.getDouble("zoom")};
  v.cam = Camera::fromAngles(v.angles, lo, hi, int(p.getInt("width")), int(p.getInt("height")),
                             v.perspective ? Projection::Perspective : Projection::Orthographic, v.fov, v.zoom);
  return v;
}

dsr::Shading shadingOf(const Params& p) {
  dsr::Shading s;
  s.depth_cue = p.getBool("depth_cue");
  s.Idc = p.getDouble("idc");
  s.light.ka = p.getDouble("ka");
  s.light.kd = p.getDouble("kd");
  s.light.ks = p.getDouble("ks");
  s.light.n = p.getDouble("shininess");
  s.colour = p.getVec3("colour");
  return s;
}

/// Attributes that let metric.surface_image rebuild the camera.
std::map<std::string, double> viewAttrs(const View& v, double tau, double voxel, bool has_normals) {
  return {{"view_x", v.angles.x}, {"view_y", v.angles.y}, {"view_z", v.angles.z},
          {"width", double(v.cam.width())}, {"height", double(v.cam.height())},
          {"perspective", v.perspective ? 1.0 : 0.0}, {"fov", v.fov}, {"zoom", v.zoom},
          {"lo_x", v.lo.x}, {"lo_y", v.lo.y}, {"lo_z", v.lo.z}, {"hi_x", v.hi.x}, {"hi_y", v.hi.y}, {"hi_z", v.hi.z},
          {"threshold", tau}, {"voxel", voxel}, {"has_normals", has_normals ? 1.0 : 0.0}};
}

void outputRender(StageContext& ctx, dsr::RenderResult r, const std::map<std::string, double>& attrs) {
  Item g;
  g.kind = DataKind::Image;
  g.image = std::make_shared<const Image>(std::move(r.geometry));
  g.attrs = attrs;
  ctx.output("geometry", std::move(g));
  ctx.outputImage("image", std::move(r.image));
}

/// The float copy of the volume every renderer builds once.
struct FloatVolume {
  Volume<float> vol;
  float lo = 0, hi = 0;  ///< value range, for the threshold-range warning
  // Bit volumes by threshold (the last few), with the time they took.
  mutable std::mutex mu;
  mutable std::deque<std::tuple<double, std::shared_ptr<const dsr::TransverseBits>, double>> bits;

  std::pair<std::shared_ptr<const dsr::TransverseBits>, double> bitsFor(double tau) const {
    {
      std::lock_guard<std::mutex> l(mu);
      for (const auto& [t, b, ms] : bits)
        if (t == tau) return {b, ms};
    }
    Timer t;
    auto b = std::make_shared<const dsr::TransverseBits>(vol, std::vector<double>{tau});
    const double ms = t.ms();
    std::lock_guard<std::mutex> l(mu);
    bits.emplace_back(tau, b, ms);
    if (bits.size() > 4) bits.pop_front();
    return {b, ms};
  }
};

std::shared_ptr<const void> buildFloat(StageContext& ctx) {
  auto f = std::make_shared<FloatVolume>();
  f->vol = toFloat(ctx.volume());
  std::tie(f->lo, f->hi) = f->vol.range();
  if (f->vol.nx() < 2 || f->vol.ny() < 2 || f->vol.nz() < 2)
    throw InputError("surface rendering needs at least 2 voxels along every axis");
  return f;
}

double minSpacing(const Volume<float>& v) { return std::min({v.spacing().x, v.spacing().y, v.spacing().z}); }

/// Planes given as flattened (nx, ny, nz, offset) in box terms: the plane through
/// centre + offset·r·n̂ (r = half the box diagonal) with the side n̂ points to cut away.
std::vector<dsr::Plane> planesOf(const std::vector<double>& flat, Vec3 lo, Vec3 hi, const std::string& what) {
  if (flat.size() % 4) throw InputError(what + ": planes needs 4 numbers per plane (nx, ny, nz, offset), got " +
                                        std::to_string(flat.size()));
  const Vec3 c = (lo + hi) * 0.5;
  const double r = 0.5 * length(hi - lo);
  std::vector<dsr::Plane> out;
  for (size_t k = 0; k < flat.size(); k += 4) {
    const Vec3 n = normalize(Vec3{flat[k], flat[k + 1], flat[k + 2]});
    if (n == Vec3{0, 0, 0}) throw InputError(what + ": plane " + std::to_string(k / 4) + " has a zero normal");
    out.push_back({-n, flat[k + 3] * r + dot(n, c)});
  }
  return out;
}
ParamSpec planesParam() {
  return query(pDoubleList("planes", {}, "",
                           "cutting planes, flattened (nx, ny, nz, offset): the plane through centre + offset x r x n "
                           "(r = half the box diagonal) cuts away the side n points to (§4.5.3); empty = no cut"));
}

// --- dsr.render ----------------------------------------------------------------------------

class DsrRenderStage : public Stage {
 public:
  static StageInfo info() {
    StageInfo i;
    i.name = "dsr.render";
    i.thesis = "§4.4";
    i.doc = "Direct surface rendering: Amanatides-Woo traversal of cells, a bit volume of transverse cells (eq. 4.13), "
            "entry/exit values by bilinear interpolation on the cell faces and the surface point by eq. 4.14 "
            "(intersection: linear), or the exact first root of the trilinear interpolant (a cubic) along the ray in "
            "each transverse cell (intersection: exact, beyond the thesis); normals trilinearly interpolated from the "
            "eight central-difference gradients; Phong headlight and depth cueing (eqs. 4.5-4.6). Optional cutting "
            "planes make it the full re-render that cut.planes must equal; partial mirrors on the box faces and "
            "texture mapping of a second volume (§4.4.3); traversal: blocks is the octree option as a two-level "
            "hierarchy. The float copy of the volume is built once; the bit volume once per threshold (kept for the "
            "last four).";
    i.builds = true;
    i.params = viewParams();
    i.params.push_back(thresholdParam());
    i.params.push_back(query(pEnum("intersection", "linear", {"linear", "exact"},
                                   "surface point: eq. 4.14 on the bilinear entry/exit values, or the exact cubic root")));
    i.params.push_back(query(pEnum("traversal", "plain", {"plain", "blocks"},
                                   "cell traversal: every cell (the thesis), or the octree option as a two-level hierarchy "
                                   "(empty 8^3 blocks skipped in one step)")));
    for (auto& p : shadingParams()) i.params.push_back(p);
    i.params.push_back(planesParam());
    i.params.push_back(query(pStringList("mirrors", {}, "partial mirrors on box faces (§4.4.3): any of -x +x -y +y -z +z")));
    i.params.push_back(query(pDoubleList("mirror_colours", {}, "", "mirror colours, 3 per mirror (default white)")));
    i.params.push_back(query(pDouble("reflectivity", 0.7, 0, 1, "", "mirror reflectivity")));
    i.params.push_back(query(pInt("mirror_bounces", 2, 1, 16, "", "reflections followed per pixel")));
    i.params.push_back(query(pBool("texture", false, "map the `texture` input's values onto the surface through colour_map (§4.4.3)")));
    i.params.push_back(query(pDoubleList("texture_range", {}, "data units", "texture values mapped to 0 and 1 (empty: the texture's range)")));
    i.params.push_back(query(pEnum("colour_map", "rainbow", {"rainbow", "grey"}, "texture colour map (rainbow: blue to red)")));
    i.inputs = {{"volume", DataKind::Volume, false, "scalar volume"},
                {"texture", DataKind::Volume, true, "second volume for texture: true (same world frame); connect it explicitly", false, "texture=true"}};
    i.outputs = {{"geometry", DataKind::Image, false, "normal (RGB), hit (A), depth (Z), with the view as attributes"},
                 {"image", DataKind::Image, false, "shaded RGBA + depth"}};
    i.timings = {{"render_ms", "ray casting and shading (bit volume excluded)"},
                 {"bits_ms", "building the transverse-cell bit volume for this threshold (when first needed)"}};
    i.counters = {{"rays", "rays cast (one per pixel)"},
                  {"rays_in_box", "rays meeting the volume's box"},
                  {"cells_visited", "cells traversed"},
                  {"transverse_tested", "cells with the transverse bit set (span tested)"},
                  {"face_values", "bilinear face interpolations (ray entry/exit values)"},
                  {"intersections", "surface points computed"},
                  {"normals", "surface normals computed (8 interpolated gradients each)"},
                  {"hit_pixels", "pixels showing the surface"},
                  {"transverse_cells", "cells set in the bit volume"},
                  {"bit_volume_bytes", "size of the bit volume"},
                  {"blocks_visited", "8^3 blocks traversed (traversal: blocks)"},
                  {"reflected_rays", "rays reflected by mirrors"},
                  {"texture_samples", "texture values sampled"}};
    return i;
  }
  std::shared_ptr<const void> build(StageContext& ctx) override { return buildFloat(ctx); }
  void run(StageContext& ctx) override {
    const Params& p = ctx.params();
    const auto& fv = *static_cast<const FloatVolume*>(ctx.built().get());
    const View v = viewOf(p, fv.vol.worldMin(), fv.vol.worldMax());
    dsr::DsrOptions o;
    o.threshold = p.getDouble("threshold");
    warnThresholdRange(ctx, o.threshold, fv.lo, fv.hi, "no surface is drawn");
    o.intersection = p.getString("intersection") == "exact" ? dsr::Intersection::exact : dsr::Intersection::linear;
    o.traversal = p.getString("traversal") == "blocks" ? dsr::Traversal::blocks : dsr::Traversal::plain;
    o.shading = shadingOf(p);
    o.planes = planesOf(p.getDoubleList("planes"), v.lo, v.hi, "dsr.render");
    const auto faces = p.getStringList("mirrors");
    const auto mcol = p.getDoubleList("mirror_colours");
    if (mcol.size() % 3 || mcol.size() / 3 > faces.size())
      throw InputError("dsr.render: mirror_colours needs 3 numbers per mirror (" + std::to_string(faces.size()) + " mirrors)");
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
      if (range.size() == 2) { o.texture_lo = range[0]; o.texture_hi = range[1]; }
      else { auto mm = tex.range(); o.texture_lo = mm.first; o.texture_hi = mm.second; }
      o.texture = &tex;
      o.colour_map = p.getString("colour_map") == "grey" ? dsr::ColourMap::grey : dsr::ColourMap::rainbow;
    }
    auto [bits, bits_ms] = fv.bitsFor(o.threshold);
    dsr::DsrStats st;
    Timer t;
    dsr::RenderResult r = dsr::render(fv.vol, *bits, v.cam, o, &st);
    ctx.timing("render_ms", t.ms());
    ctx.timing("bits_ms", bits_ms);
    ctx.counter("rays", double(st.rays));
    ctx.counter("rays_in_box", double(st.rays_in_box));
    ctx.counter("cells_visited", double(st.cells_visited));
    ctx.counter("transverse_tested", double(st.transverse_tested));
    ctx.counter("face_values", double(st.face_values));
    ctx.counter("intersections", double(st.intersections));
    ctx.counter("normals", double(st.normals));
    ctx.counter("hit_pixels", double(st.hit_pixels));
    ctx.counter("transverse_cells", double(st.transverse_cells));
    ctx.counter("bit_volume_bytes", double(st.bit_volume_bytes));
    ctx.counter("blocks_visited", double(st.blocks_visited));
    ctx.counter("reflected_rays", double(st.reflected_rays));
    ctx.counter("texture_samples", double(st.texture_samples));
    outputRender(ctx, std::move(r), viewAttrs(v, o.threshold, minSpacing(fv.vol), true));
  }
};
VOXLAB_REGISTER_STAGE(DsrRenderStage);

// --- shade.* -------------------------------------------------------------------------------

struct ShadeChoice {
  const char* name;
  const char* thesis;
  const char* doc;
  dsr::VoxelNormal normal;
};

template <class Derived>
class ShadeStage : public Stage {
 public:
  static StageInfo info() {
    const ShadeChoice c = Derived::choice();
    StageInfo i;
    i.name = c.name;
    i.thesis = c.thesis;
    i.doc = std::string("Ray casting to the first voxel above the threshold (cast: voxel - Hohne et al., every voxel "
                        "the ray passes, cuberille voxels, depth at the entered face; cast: sample - Tuy & Tuy, samples "
                        "every `step` voxels, nearest voxel), then ") + c.doc +
            " Same shading (eqs. 4.5-4.6) and outputs as dsr.render.";
    i.builds = true;
    i.params = viewParams();
    i.params.push_back(thresholdParam());
    i.params.push_back(query(pEnum("cast", "voxel", {"voxel", "sample"}, "first-voxel search: every voxel, or samples")));
    i.params.push_back(query(pDouble("step", 0.5, 0.01, 10, "voxels", "sample interval for cast: sample")));
    if (c.normal == dsr::VoxelNormal::zgradient)
      i.params.push_back(query(pEnum("difference", "central", {"central", "forward", "backward"},
                                     "Z-buffer differences (eqs. 4.8-4.10); a missing neighbour falls back to the other side")));
    for (auto& p : shadingParams()) i.params.push_back(p);
    i.inputs = {{"volume", DataKind::Volume, false, "scalar volume"}};
    i.outputs = {{"geometry", DataKind::Image, false, "normal (RGB, zero for depth shading), hit (A), depth (Z)"},
                 {"image", DataKind::Image, false, "shaded RGBA + depth"}};
    i.timings = {{"render_ms", "ray casting and shading"}};
    i.counters = {{"rays", "rays cast"},
                  {"voxels_visited", "voxels (or samples) examined"},
                  {"hit_pixels", "pixels showing the surface"},
                  {"normals", "normals computed"}};
    return i;
  }
  std::shared_ptr<const void> build(StageContext& ctx) override { return buildFloat(ctx); }
  void run(StageContext& ctx) override {
    const ShadeChoice c = Derived::choice();
    const Params& p = ctx.params();
    const auto& fv = *static_cast<const FloatVolume*>(ctx.built().get());
    const View v = viewOf(p, fv.vol.worldMin(), fv.vol.worldMax());
    dsr::VoxelOptions o;
    o.threshold = p.getDouble("threshold");
    warnThresholdRange(ctx, o.threshold, fv.lo, fv.hi, "no voxel is hit");
    o.normal = c.normal;
    o.cast = p.getString("cast") == "sample" ? dsr::VoxelCast::sample : dsr::VoxelCast::voxel;
    o.step = p.getDouble("step");
    if (c.normal == dsr::VoxelNormal::zgradient) {
      const std::string d = p.getString("difference");
      o.zdiff = d == "forward" ? dsr::ZDiff::forward : (d == "backward" ? dsr::ZDiff::backward : dsr::ZDiff::central);
    }
    o.shading = shadingOf(p);
    dsr::VoxelStats st;
    Timer t;
    dsr::RenderResult r = dsr::renderVoxels(fv.vol, v.cam, o, &st);
    ctx.timing("render_ms", t.ms());
    ctx.counter("rays", double(st.rays));
    ctx.counter("voxels_visited", double(st.voxels_visited));
    ctx.counter("hit_pixels", double(st.hit_pixels));
    ctx.counter("normals", double(st.normals));
    outputRender(ctx, std::move(r), viewAttrs(v, o.threshold, minSpacing(fv.vol), c.normal != dsr::VoxelNormal::depth));
  }
};

#define VOXLAB_SHADE_STAGE(Class, ...)                                   \
  class Class : public ShadeStage<Class> {                               \
   public:                                                               \
    static ShadeChoice choice() { return ShadeChoice{__VA_ARGS__}; }     \
  };                                                                     \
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
VOXLAB_SHADE_STAGE(ShadeAdaptiveStage, "shade.adaptive", "§4.3.6",
                   "adaptive grey-level gradient for thin objects: per axis the central difference, or, when both "
                   "neighbours are smaller (larger) than the voxel, the one-sided difference towards the lower (higher) one.",
                   dsr::VoxelNormal::adaptive);

// --- cut.buffer / cut.planes ---------------------------------------------------------------

std::vector<ParamSpec> bufferParams(bool query_view) {
  std::vector<ParamSpec> ps = viewParams();
  ps.push_back(pDoubleList("thresholds", {}, "data units", "one or several iso-values; every surface is stored"));
  ps.push_back(pEnum("intersection", "linear", {"linear", "exact"}, "surface point rule (as dsr.render)"));
  for (auto& p : shadingParams()) ps.push_back(p);
  for (auto& p : ps)
    if (!query_view && p.name != "colour") p.query = false;
  return ps;
}

dsr::BufferOptions bufferOptionsOf(const Params& p, const std::string& what) {
  dsr::BufferOptions o;
  o.thresholds = p.getDoubleList("thresholds");
  if (o.thresholds.empty()) throw InputError(what + ": thresholds must list at least one iso-value");
  o.intersection = p.getString("intersection") == "exact" ? dsr::Intersection::exact : dsr::Intersection::linear;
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

void bufferCounters(StageContext& ctx, const dsr::IntersectionBuffer& b, const dsr::DsrStats& st) {
  uint32_t mx = 0;
  for (size_t i = 0; i + 1 < b.offsets.size(); ++i) mx = std::max(mx, b.offsets[i + 1] - b.offsets[i]);
  ctx.counter("rays", double(st.rays));
  ctx.counter("cells_visited", double(st.cells_visited));
  ctx.counter("transverse_tested", double(st.transverse_tested));
  ctx.counter("entries", double(b.entries.size()));
  ctx.counter("max_entries", double(mx));
  ctx.counter("hit_pixels", double(st.hit_pixels));
  ctx.counter("buffer_bytes", double(b.bytes()));
  ctx.counter("thesis_buffer_bytes", double(b.offsets.size() - 1) * 4 + double(b.entries.size()) * 8);
}
std::vector<ColumnSpec> bufferCounterSpecs() {
  return {{"rays", "rays cast"},
          {"cells_visited", "cells traversed"},
          {"transverse_tested", "transverse cells tested"},
          {"entries", "intersections stored"},
          {"max_entries", "most intersections of one ray"},
          {"hit_pixels", "pixels with at least one intersection"},
          {"buffer_bytes", "intersection buffer: 4-byte offsets per pixel + 16 bytes per entry (depth, intensity, normal, surface)"},
          {"thesis_buffer_bytes", "the same entries in the thesis layout (Figure 4.14): k per pixel + depth and intensity (4 + 4 bytes)"}};
}

class CutBufferStage : public Stage {
 public:
  static StageInfo info() {
    StageInfo i;
    i.name = "cut.buffer";
    i.thesis = "§4.5.3";
    i.doc = "Casts every ray once and stores all its surface intersections - depth, shaded intensity, normal and which "
            "threshold - for one or several thresholds (the intersection buffer of Figure 4.14); outputs the uncut image "
            "(first intersection). cut.planes builds the same buffer once and extracts cut images from it.";
    i.builds = true;
    i.params = bufferParams(true);
    i.params.push_back(query(pDoubleList("colours", {}, "", "surface colours, 3 per threshold (default: colour, then a palette)")));
    i.inputs = {{"volume", DataKind::Volume, false, "scalar volume"}};
    i.outputs = {{"image", DataKind::Image, false, "uncut RGBA + depth"}};
    i.timings = {{"cast_buffer_ms", "casting every ray to its exit and filling the buffer (bit volume included)"}};
    i.counters = bufferCounterSpecs();
    return i;
  }
  std::shared_ptr<const void> build(StageContext& ctx) override { return buildFloat(ctx); }
  void run(StageContext& ctx) override {
    const Params& p = ctx.params();
    const auto& fv = *static_cast<const FloatVolume*>(ctx.built().get());
    const View v = viewOf(p, fv.vol.worldMin(), fv.vol.worldMax());
    const dsr::BufferOptions o = bufferOptionsOf(p, "cut.buffer");
    dsr::DsrStats st;
    Timer t;
    const dsr::IntersectionBuffer b = dsr::castBuffer(fv.vol, v.cam, o, &st);
    ctx.timing("cast_buffer_ms", t.ms());
    bufferCounters(ctx, b, st);
    ctx.outputImage("image", dsr::extractImage(b, v.cam, {}, coloursOf(p.getDoubleList("colours"), o.thresholds.size(),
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

class CutPlanesStage : public Stage {
 public:
  static StageInfo info() {
    StageInfo i;
    i.name = "cut.planes";
    i.thesis = "§4.5.3";
    i.doc = "Real-time cutting: the intersection buffer (as cut.buffer) is built once per view and thresholds; for each "
            "set of cutting planes (a query parameter) the near and far depth buffers are built by eq. 4.15 and its rules "
            "and the image is extracted by comparisons only: the first stored intersection with Dnear <= depth <= Dfar. "
            "Pixel-identical to dsr.render with the same planes (single threshold).";
    i.builds = true;
    i.params = bufferParams(false);
    i.params.push_back(planesParam());
    i.params.push_back(query(pDoubleList("colours", {}, "", "surface colours, 3 per threshold (default: colour, then a palette)")));
    i.params.push_back(query(pVec3("light", {0, 0, 0}, "",
                                   "moving light: direction towards a parallel light (world); the drawn intersections are "
                                   "re-shaded from their stored normals. (0, 0, 0) = the stored headlight intensities")));
    i.inputs = {{"volume", DataKind::Volume, false, "scalar volume"}};
    i.outputs = {{"image", DataKind::Image, false, "cut RGBA + depth"}};
    i.timings = {{"cast_buffer_ms", "building the buffer (once per build; repeated on every row that used it)"},
                 {"depth_buffers_ms", "scan-converting the planes into Dnear / Dfar (eq. 4.15)"},
                 {"extract_ms", "extracting the image from the buffer by comparisons (and re-shading with a moved light)"}};
    i.counters = bufferCounterSpecs();
    i.counters.push_back({"comparisons", "depth comparisons against Dnear / Dfar"});
    i.counters.push_back({"drawn_pixels", "pixels with a valid intersection"});
    i.counters.push_back({"plane_count", "cutting planes in the set"});
    return i;
  }
  std::shared_ptr<const void> build(StageContext& ctx) override {
    const Params& p = ctx.params();
    auto b = std::make_shared<BuiltBuffer>();
    const Volume<float> vol = toFloat(ctx.volume());
    b->view = viewOf(p, vol.worldMin(), vol.worldMax());
    b->zmax = dsr::maxDepth(b->view.cam, vol.worldMin(), vol.worldMax());
    Timer t;
    b->buf = dsr::castBuffer(vol, b->view.cam, bufferOptionsOf(p, "cut.planes"), &b->st);
    b->cast_ms = t.ms();
    return b;
  }
  void run(StageContext& ctx) override {
    const Params& p = ctx.params();
    const auto& b = *static_cast<const BuiltBuffer*>(ctx.built().get());
    const auto planes = planesOf(p.getDoubleList("planes"), b.view.lo, b.view.hi, "cut.planes");
    const auto colours = coloursOf(p.getDoubleList("colours"), b.buf.thresholds.size(), p.getVec3("colour"), "cut.planes");
    Timer t;
    const auto nf = dsr::depthBuffers(b.view.cam, planes, b.zmax);
    ctx.timing("depth_buffers_ms", t.ms());
    dsr::ExtractStats es;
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
    bufferCounters(ctx, b.buf, b.st);
    ctx.counter("comparisons", double(es.comparisons));
    ctx.counter("drawn_pixels", double(es.drawn_pixels));
    ctx.counter("plane_count", double(planes.size()));
    ctx.outputImage("image", std::move(img));
  }
};
VOXLAB_REGISTER_STAGE(CutPlanesStage);

// --- metric.surface_image ------------------------------------------------------------------

struct Truth {
  std::vector<uint8_t> hit;
  std::vector<double> t;
  std::vector<Vec3> n;
};

/// Ground truth per pixel, cached for the last few (source, view, threshold) keys.
KeyedCache<Truth>& truthCache() {
  static KeyedCache<Truth> c;
  return c;
}

class SurfaceImageStage : public Stage {
 public:
  static StageInfo info() {
    StageInfo i;
    i.name = "metric.surface_image";
    i.thesis = "§4.4.3";
    i.doc = "Per-pixel accuracy of a surface render (the `geometry` output of dsr.render, shade.*): depth error along "
            "the pixel's ray and normal angle error against ground truth - the analytic field behind the volume (exact "
            "ray-surface hit by marching the field along the ray in steps of `step` voxels and bisecting the first sign "
            "change of f - tau; normal -grad f), or, with truth: mesh, Embree hits on a mesh (angle against the "
            "geometric normal, unsigned; warns when that mesh is not closed). Only the volume's box of voxel centres counts. Holes: pixels the truth hits "
            "and the method misses; false hits: the reverse. Depth in voxels (the smallest spacing).";
    i.params = {pEnum("truth", "field", {"field", "trilinear", "mesh"},
                      "ground truth: the analytic field; the trilinear interpolant of the volume (isolates the "
                      "intersection rule from the reconstruction error); or Embree on `mesh`"),
                pDoubleOpt("threshold", -1e30, 1e30, "data units", "iso-value; unset = the render's"),
                pDouble("step", 0.05, 0.001, 1, "voxels", "marching step of the analytic root search")};
    i.inputs = {{"geometry", DataKind::Image, false, "the render's geometry output"},
                {"field", DataKind::Field, true,
                 "analytic field (procedural sources), for truth: field (without one the point warns and leaves the "
                 "accuracy empty)",
                 true},
                {"volume", DataKind::Volume, true, "the rendered volume, for truth: trilinear", true, "truth=trilinear"},
                {"mesh", DataKind::Mesh, true, "mesh for truth: mesh (no default: name it, e.g. mesh: dataset)", false,
                 "truth=mesh"}};
    i.timings = {{"truth_ms", "ground truth (cached across methods for the same view)"}};
    i.counters = {{"pixels", "pixels"},
                  {"truth_hits", "pixels whose ray meets the true surface"},
                  {"method_hits", "pixels the method drew"},
                  {"compared", "pixels hit by both"},
                  {"holes", "truth hits the method missed"},
                  {"false_hits", "method hits where the truth has none"},
                  {"normals_compared", "pixels with a normal compared"}};
    i.metrics = {{"depth_mean_voxels", "mean |depth - true depth|, voxels"},
                 {"depth_rms_voxels", "RMS depth error, voxels"},
                 {"depth_p95_voxels", "95th percentile depth error, voxels"},
                 {"depth_max_voxels", "largest depth error, voxels"},
                 {"normal_mean_deg", "mean angle between normal and true normal, degrees (a zero normal counts 90)"},
                 {"normal_p95_deg", "95th percentile normal angle error, degrees"},
                 {"normal_max_deg", "largest normal angle error, degrees"},
                 {"hole_fraction", "holes / truth hits"}};
    return i;
  }
  void run(StageContext& ctx) override {
    const Params& p = ctx.params();
    const Item& gi = ctx.input("geometry");
    auto attr = [&](const char* k) {
      auto it = gi.attrs.find(k);
      if (it == gi.attrs.end())
        throw InputError(std::string("metric.surface_image: the geometry input has no '") + k +
                         "' attribute (connect the geometry output of dsr.render or shade.*)");
      return it->second;
    };
    const Image& g = *gi.image;
    const Vec3 lo{attr("lo_x"), attr("lo_y"), attr("lo_z")}, hi{attr("hi_x"), attr("hi_y"), attr("hi_z")};
    const int w = int(attr("width")), h = int(attr("height"));
    const bool persp = attr("perspective") != 0;
    const Camera cam = Camera::fromAngles({attr("view_x"), attr("view_y"), attr("view_z")}, lo, hi, w, h,
                                          persp ? Projection::Perspective : Projection::Orthographic, attr("fov"),
                                          attr("zoom"));
    const double tau = p.has("threshold") ? p.getDouble("threshold") : attr("threshold");
    const double voxel = attr("voxel");
    const bool has_normals = attr("has_normals") != 0;
    const std::string truth_kind = p.getString("truth");
    const bool use_mesh = truth_kind == "mesh";
    char keybuf[512];
    std::snprintf(keybuf, sizeof keybuf, "%s|%d|%d|%.17g|%.17g|%.17g|%.17g|%.17g|%.17g|%.17g|%.17g|%.17g|%.17g|%.17g|%.17g|%.17g|%.17g",
                  truth_kind.c_str(), w, h, attr("view_x"), attr("view_y"), attr("view_z"), attr("fov"), attr("zoom"), lo.x,
                  lo.y, lo.z, hi.x, hi.y, hi.z, tau, p.getDouble("step"), attr("perspective"));
    std::string key = keybuf;
    std::shared_ptr<const Truth> truth;
    Timer t;
    if (use_mesh) {
      if (!ctx.hasInput("mesh")) throw InputError("metric.surface_image: truth: mesh needs a mesh input");
      const Item& mi = ctx.input("mesh");
      key += "|" + mi.id;
      // Holes in the truth mesh show as "holes" of the method: say so.
      static KeyedCache<TopologyReport> topologies(4);
      const auto topo = topologies.get(mi.id, [&] { return std::make_shared<const TopologyReport>(meshTopology(*mi.mesh)); });
      if (!topo->watertight)
        ctx.warn("the truth mesh is not closed (" + std::to_string(topo->boundary_edges) + " boundary, " +
                 std::to_string(topo->nonmanifold_edges) +
                 " non-manifold edges): pixels it misses through its holes count as false hits");
      truth = truthCache().get(key, [&] { return meshTruth(*mi.mesh, cam, lo, hi); });
    } else if (truth_kind == "trilinear") {
      if (!ctx.hasInput("volume")) throw InputError("metric.surface_image: truth: trilinear needs a volume input");
      const Item& vi = ctx.input("volume");
      key += "|" + vi.id + "|" + std::to_string(reinterpret_cast<uintptr_t>(vi.volume.get()));
      truth = truthCache().get(key, [&] {
        const Volume<float> vol = toFloat(*vi.volume);
        auto value = [&](const Vec3& q) { return vol.sampleWorld(q); };
        auto grad = [&](const Vec3& q) {
          const Vec3 ijk = vol.worldToIndex(q);
          const double e = 1e-5;
          Vec3 g;
          for (int a = 0; a < 3; ++a) {
            Vec3 lo2 = ijk, hi2 = ijk;
            lo2[a] -= e;
            hi2[a] += e;
            g[a] = (vol.sample(hi2) - vol.sample(lo2)) / (2 * e * vol.spacing()[a]);
          }
          return g;
        };
        return marchTruth(value, grad, tau, cam, lo, hi, p.getDouble("step") * voxel);
      });
    } else {
      FieldPtr f = ctx.field("field");
      if (!f) {
        ctx.warn("no analytic field for this dataset: surface accuracy left empty (use truth: mesh)");
        return;
      }
      key += "|" + std::to_string(reinterpret_cast<uintptr_t>(f.get()));
      truth = truthCache().get(key, [&] {
        return marchTruth([&](const Vec3& q) { return f->value(q); }, [&](const Vec3& q) { return f->gradient(q); }, tau,
                          cam, lo, hi, p.getDouble("step") * voxel);
      });
    }
    ctx.timing("truth_ms", t.ms());
    uint64_t th = 0, mh = 0, cmp = 0, holes = 0, fh = 0, nc = 0;
    std::vector<double> de, ne;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const size_t q = size_t(y) * size_t(w) + size_t(x);
        const float* px = g.pixel(x, y);
        const bool m = px[3] > 0, tr = truth->hit[q] != 0;
        th += tr; mh += m;
        if (tr && !m) ++holes;
        if (m && !tr) ++fh;
        if (!(m && tr)) continue;
        ++cmp;
        de.push_back(std::fabs(double(px[4]) - truth->t[q]) / voxel);
        if (has_normals) {
          const Vec3 N{px[0], px[1], px[2]};
          double ang = 90;
          if (length(N) > 0) {
            double c = dot(normalize(N), truth->n[q]);
            if (use_mesh) c = std::fabs(c);
            ang = std::acos(std::clamp(c, -1.0, 1.0)) * 180 / M_PI;
          }
          ne.push_back(ang);
          ++nc;
        }
      }
    ctx.counter("pixels", double(w) * h);
    ctx.counter("truth_hits", double(th));
    ctx.counter("method_hits", double(mh));
    ctx.counter("compared", double(cmp));
    ctx.counter("holes", double(holes));
    ctx.counter("false_hits", double(fh));
    ctx.counter("normals_compared", double(nc));
    ctx.metric("hole_fraction", th ? double(holes) / double(th) : 0);
    auto stats = [&](std::vector<double>& v, const char* mean, const char* p95, const char* mx, const char* rms) {
      if (v.empty()) return;
      double s = 0, s2 = 0;
      for (double e : v) { s += e; s2 += e * e; }
      std::sort(v.begin(), v.end());
      ctx.metric(mean, s / double(v.size()));
      ctx.metric(p95, v[std::min(v.size() - 1, size_t(0.95 * double(v.size())))]);
      ctx.metric(mx, v.back());
      if (rms) ctx.metric(rms, std::sqrt(s2 / double(v.size())));
    };
    stats(de, "depth_mean_voxels", "depth_p95_voxels", "depth_max_voxels", "depth_rms_voxels");
    stats(ne, "normal_mean_deg", "normal_p95_deg", "normal_max_deg", nullptr);
  }

 private:
  static bool clip(const Ray& r, Vec3 lo, Vec3 hi, double& t0, double& t1) {
    t0 = r.tmin;
    t1 = r.tmax;
    for (int a = 0; a < 3; ++a) {
      if (r.dir[a] == 0) {
        if (r.origin[a] < lo[a] || r.origin[a] > hi[a]) return false;
        continue;
      }
      double ta = (lo[a] - r.origin[a]) / r.dir[a], tb = (hi[a] - r.origin[a]) / r.dir[a];
      if (ta > tb) std::swap(ta, tb);
      t0 = std::max(t0, ta);
      t1 = std::min(t1, tb);
    }
    return t0 <= t1;
  }
  template <class Value, class Grad>
  static Truth marchTruth(Value&& value, Grad&& grad, double tau, const Camera& cam, Vec3 lo, Vec3 hi, double step) {
    const int w = cam.width(), h = cam.height();
    Truth tr;
    tr.hit.assign(size_t(w) * size_t(h), 0);
    tr.t.assign(tr.hit.size(), 0);
    tr.n.assign(tr.hit.size(), Vec3{});
    tbb::parallel_for(0, h, [&](int y) {
      for (int x = 0; x < w; ++x) {
        const size_t q = size_t(y) * size_t(w) + size_t(x);
        const Ray r = cam.ray(x, y);
        double t0, t1;
        if (!clip(r, lo, hi, t0, t1)) continue;
        double ta = t0;
        bool ina = value(r.origin + r.dir * ta) >= tau;
        for (;;) {
          const double tb = std::min(ta + step, t1);
          const bool inb = value(r.origin + r.dir * tb) >= tau;
          if (inb != ina) {
            double a = ta, b = tb;
            for (int it = 0; it < 60; ++it) {
              const double m = 0.5 * (a + b);
              if ((value(r.origin + r.dir * m) >= tau) == ina) a = m; else b = m;
            }
            const double tt = 0.5 * (a + b);
            tr.hit[q] = 1;
            tr.t[q] = tt;
            tr.n[q] = -normalize(grad(r.origin + r.dir * tt));
            break;
          }
          if (tb >= t1) break;
          ta = tb;
        }
      }
    });
    return tr;
  }
  static Truth meshTruth(const Mesh& m, const Camera& cam, Vec3 lo, Vec3 hi) {
    EmbreeScene scene(m);
    const int w = cam.width(), h = cam.height();
    Truth tr;
    tr.hit.assign(size_t(w) * size_t(h), 0);
    tr.t.assign(tr.hit.size(), 0);
    tr.n.assign(tr.hit.size(), Vec3{});
    tbb::parallel_for(0, h, [&](int y) {
      for (int x = 0; x < w; ++x) {
        const size_t q = size_t(y) * size_t(w) + size_t(x);
        Ray r = cam.ray(x, y);
        double t0, t1;
        if (!clip(r, lo, hi, t0, t1)) continue;
        r.tmin = t0;
        r.tmax = t1;
        const auto hit = scene.intersect(r);
        if (!hit.hit) continue;
        tr.hit[q] = 1;
        tr.t[q] = hit.t;
        tr.n[q] = hit.ng;
      }
    });
    return tr;
  }
};
VOXLAB_REGISTER_STAGE(SurfaceImageStage);

}  // namespace
}  // namespace voxlab
