// vr.* stages: the chapter 3 ray caster (engine/volren), one stage per viewing model. Every stage
// reports its time and work counters and, unless `reference: false`, its image error against the
// reference render of the same model (trilinear, step <= 0.1 voxel, no termination).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <limits>
#include <memory>
#include <mutex>
#include <utility>

#include "core/camera.h"
#include "core/counters.h"
#include "core/error.h"
#include "core/keyed_cache.h"
#include "core/stage.h"
#include "core/view_params.h"
#include "metrics/image_error.h"
#include "volren/adaptive.h"
#include "volren/fast.h"
#include "volren/raycast.h"
#include "volren/template_view.h"
#include "volren/transfer.h"

namespace voxlab {

// What this file takes from the metrics (voxlab::metrics).
using metrics::compareImages;
using metrics::ImageError;
namespace {

using volren::Model;

/// Which model a stage renders; `variant` picks between the stage's two forms (order or rule).
struct ModelChoice {
  const char* name;
  const char* thesis;
  const char* doc;
  Model model;
  const char* variant_param = nullptr;  ///< e.g. "order"
  EnumNames<Model> variants = {};       ///< the variants' names and models; first = default
  enum Renderer { plain, adaptive, templ } renderer = plain;
};

/// Stages whose models classify (Levoy compositing) and so offer `classification: pre | post`.
bool classifies(const ModelChoice& mc) {
  const bool levoy = mc.model == Model::levoy_f2b || mc.model == Model::levoy_b2f || mc.model == Model::unshaded ||
                     mc.model == Model::depth_cue;
  return levoy && mc.renderer != ModelChoice::templ && std::string(mc.name) != "vr.fast";
}

/// The thesis's CT units are Hounsfield-like (air -1117, dense bone 2248): its classification
/// applies to HU data unmapped.
const volren::CtMapping kHounsfield{-1117, 2248, -1117, 2248};

constexpr double kInf = std::numeric_limits<double>::infinity();

/// A named transfer function and the units its breakpoints are in, so that data in other units
/// (CT in Hounsfield units through the CThead preset) warns instead of misclassifying silently.
struct Preset {
  const char* name;
  double units_lo, units_hi;  ///< the value range of the preset's units (scaled by tf_scale for hydrogen)
  const char* units;
  volren::TransferFunction (*make)(double tf_scale);
};

volren::TransferFunction huBone(double) {
  volren::TransferFunction tf;
  tf.addStep(300, kInf, {1, 1, 1, 0.8f});
  return tf;
}

/// Soft tissue with the bone as a faint landmark: fat (-190..-30 HU) and soft tissue (20..80 HU:
/// muscle, brain, blood), the ranges of clinical CT tables.
volren::TransferFunction huSoftTissue(double) {
  volren::TransferFunction tf;
  tf.addStep(-190, -30, {1.0f, 0.9f, 0.5f, 0.02f});
  tf.addStep(20, 80, {0.9f, 0.4f, 0.35f, 0.06f});
  tf.addStep(300, kInf, {1, 1, 1, 0.15f});
  return tf;
}

const std::vector<Preset>& presets() {
  static const std::vector<Preset> p = {
      {"hydrogen", 0, 255, "8-bit values x tf_scale", [](double s) { return volren::hydrogenTF(s); }},
      {"cthead", 0, 3272, "CThead data units", [](double) { return volren::ctheadTF(); }},
      {"ct_hu", -1024, 3071, "Hounsfield units", [](double) { return volren::ctheadTF(kHounsfield); }},
      {"ct_hu_bone", -1024, 3071, "Hounsfield units", huBone},
      {"ct_hu_soft_tissue", -1024, 3071, "Hounsfield units", huSoftTissue},
  };
  return p;
}

std::vector<std::string> presetNames() {
  std::vector<std::string> n;
  for (const Preset& p : presets()) n.push_back(p.name);
  n.push_back("ranges");
  return n;
}

const Preset* presetOf(const std::string& name) {
  for (const Preset& p : presets())
    if (name == p.name) return &p;
  return nullptr;
}

volren::TransferFunction transferOf(const Params& p) {
  if (const Preset* pr = presetOf(p.getString("transfer"))) return pr->make(p.getDouble("tf_scale"));
  const auto r = p.getDoubleList("ranges");
  if (r.empty() || r.size() % 6) throw InputError("transfer: ranges needs 6-tuples lo, hi, r, g, b, alpha");
  volren::TransferFunction tf;
  for (size_t k = 0; k < r.size(); k += 6)
    tf.addStep(r[k], r[k + 1], {float(r[k + 2]), float(r[k + 3]), float(r[k + 4]), float(r[k + 5])});
  return tf;
}

/// When Levoy models classify: the voxels before interpolation, or the interpolated value.
enum class Classification { pre, post };
const EnumNames<Classification>& classificationNames() {
  static const EnumNames<Classification> n = {{"pre", Classification::pre}, {"post", Classification::post}};
  return n;
}

/// The sampling parameter's names: the volume renderer's own (volren::samplingName), in §3.4's order.
const EnumNames<volren::Sampling>& samplingNames() {
  using volren::Sampling;
  static const EnumNames<Sampling> n = [] {
    EnumNames<Sampling> v;
    for (Sampling s : {Sampling::trilinear, Sampling::jumps, Sampling::bilinear})
      v.emplace_back(volren::samplingName(s), s);
    return v;
  }();
  return n;
}

std::vector<ParamSpec> vrParams(const ModelChoice& mc) {
  std::vector<ParamSpec> p = viewParams(ViewDefaults{{45, 45, 45}, 400});
  const std::vector<ParamSpec> model = {
      pEnum("sampling", volren::Sampling::trilinear, samplingNames(),
            "§3.4: trilinear at `step`; jumps of one cell along the ray's fastest axis; bilinear on the cell faces"),
      pDouble("step", 1, 0.01, 100, "voxels", "sample spacing for sampling: trilinear"),
      pBool("opacity_correction", false, "§3.4.4: alpha' = 1 - (1 - alpha)^(d / 1 voxel)"),
      pDouble("epsilon", 0, 0, 1, "",
              "§3.5.3 adaptive termination: stop when the remaining transparency < epsilon (0 = off)"),
      pEnum("transfer", "hydrogen", presetNames(),
            "transfer function, named for its modality and units: hydrogen (the thesis's §3.2.4, 8-bit values x "
            "tf_scale); cthead (the thesis's skin and bone, in CThead data units 0..3272); ct_hu (the same "
            "classification for CT in Hounsfield units: skin -300..50 HU, bone >= 300 HU); ct_hu_bone (bone only, "
            ">= 300 HU); ct_hu_soft_tissue (fat -190..-30 HU faint yellow, soft tissue 20..80 HU red, bone >= 300 HU "
            "faint white); or `ranges` (data units). Warns when the data range is not within the preset's units or "
            "nothing is opaque"),
      pDoubleList("ranges", {}, "",
                  "for transfer: ranges, flattened 6-tuples lo, hi, r, g, b, alpha (later ranges win)"),
      pDouble("tf_scale", 1, 1e-12, 1e12, "",
              "hydrogen transfer function: multiplies its 8-bit breakpoints (1/255 for 0..1 data)"),
      pBool("depth_cue", false, "multiply shading by 1 - z/Z (eq. 4.5)"),
      lengthOf(2,
               pDoubleList(
                   "window", {}, "data units",
                   "value range [lo, hi]: black..white of mip, depth_mip and sabella, and the X-ray attenuation range "
                   "(a value v attenuates clamp(v, lo, hi) - lo; e.g. [-1024, 3071] for CT in Hounsfield units); "
                   "empty: the data range (X-ray: the raw values, as the thesis; negative data warns)")),
      lengthOf(2, pDoubleList(
                      "level_width", {}, "data units",
                      "the same window as [level, width], as radiology states it: [lo, hi] = [level - width/2, "
                      "level + width/2] (e.g. [40, 400] soft tissue, [400, 1800] bone for CT in HU); not with window")),
      pBool("reference", true, "also render the reference (trilinear, no termination; untimed) and report image error"),
      pDouble("reference_step", 0.1, 0.01, 1, "voxels", "sample spacing of the reference render"),
  };
  p.insert(p.end(), model.begin(), model.end());
  if (mc.variant_param) p.push_back(pEnum(mc.variant_param, mc.variants.front().second, mc.variants, "model variant"));
  if (classifies(mc))
    p.push_back(pEnum("classification", Classification::pre, classificationNames(),
                      "pre: interpolate the classified voxels (§3.2.2, eq. 3.2); post: classify the interpolated value "
                      "(Levoy models)"));
  if (mc.renderer == ModelChoice::adaptive) {
    p.push_back(
        pInt("initial_size", 16, 1, 4096, "pixels", "§3.5.1: side of the initial squares whose corners are traced"));
    p.push_back(pDouble("tolerance", 0.0275, 0, 1, "",
                        "§3.5.1: subdivide a square when its corners differ by more than this "
                        "(largest RGBA channel range); 0 = trace every pixel"));
  }
  return p;
}

const CounterTable<volren::RenderStats>& renderCounters() {
  using S = volren::RenderStats;
  static const CounterTable<S> t = {
      {"rays", "rays cast (one per pixel)", &S::rays},
      {"rays_hit", "rays that met the volume", &S::rays_hit},
      {"samples", "samples taken", &S::samples},
      {"terminated_rays", "rays stopped by adaptive termination", &S::terminated_rays},
      {"normals_computed", "voxel normals computed (central differences)", &S::normals_computed},
      {"trilinear_interps", "trilinear interpolations", &S::trilinear_interps},
      {"bilinear_interps", "bilinear interpolations", &S::bilinear_interps},
      {"voxel_lookups", "voxel reads", &S::voxel_lookups}};
  return t;
}
/// Levoy models that offer classification: post.
const CounterTable<volren::RenderStats>& classifyCounters() {
  using S = volren::RenderStats;
  static const CounterTable<S> t = {
      {"classified_samples", "samples classified after interpolation (post)", &S::classified_samples}};
  return t;
}
const CounterTable<volren::AdaptiveStats>& adaptiveCounters() {
  using S = volren::AdaptiveStats;
  static const CounterTable<S> t = {
      {"pixels_interpolated", "pixels filled by bilinear interpolation instead of a ray", &S::pixels_interpolated},
      {"squares_subdivided", "squares split because their corners differed", &S::squares_subdivided}};
  return t;
}
const CounterTable<volren::TemplateStats>& templateCounters() {
  using S = volren::TemplateStats;
  static const CounterTable<S> t = {{"template_length", "steps of the 26-connected ray template", &S::template_length},
                                    {"base_plane_pixels", "rays cast from the base plane", &S::base_plane_pixels}};
  return t;
}

constexpr const char* kReferenceMsDoc =
    "diagnostic: the reference render (cached across methods of the same view) and its comparison (not in time_ms)";

StageInfo vrInfo(const ModelChoice& mc) {
  StageInfo i;
  i.name = mc.name;
  i.thesis = mc.thesis;
  i.doc = mc.doc;
  i.params = vrParams(mc);
  i.inputs = {{"volume", DataKind::Volume, false, "scalar volume"}};
  i.outputs = {{"image", DataKind::Image, false, "RGBA (+ depth for MIP)"}};
  i.timings = {{"render_ms", "ray casting (classification included)"}, {"reference_ms", kReferenceMsDoc}};
  i.counters = renderCounters().columns();
  if (classifies(mc)) classifyCounters().appendTo(i.counters);
  if (mc.renderer == ModelChoice::adaptive) adaptiveCounters().appendTo(i.counters);
  if (mc.renderer == ModelChoice::templ) templateCounters().appendTo(i.counters);
  i.metrics = {{"rmse", "RMS error against the reference render (RGB, 0..1)"},
               {"psnr_db", "PSNR against the reference render"},
               {"max_error", "largest channel difference against the reference"}};
  return i;
}

/// The input volume's value range, cached per item (a scan at every query point would show in time_ms).
std::pair<double, double> dataRange(const StageContext& ctx) {
  static KeyedCache<std::pair<double, double>> ranges(8);
  const Item& it = ctx.input("volume");
  const std::string key = it.id + "|" + std::to_string(reinterpret_cast<uintptr_t>(it.volume.get()));
  return *ranges.get(key, [&] { return std::make_shared<const std::pair<double, double>>(rangeOf(*it.volume)); });
}

/// A preset classifies values in its own units: on data in other units (CT in Hounsfield units
/// through the CThead preset) it misclassifies silently, so say so; and say when nothing in the
/// data range is opaque (an empty image).
void warnTransferUnits(StageContext& ctx, const Params& p, const volren::TransferFunction& tf,
                       std::pair<double, double> r) {
  const std::string t = p.getString("transfer");
  if (const Preset* pr = presetOf(t)) {
    const double scale = t == "hydrogen" ? p.getDouble("tf_scale") : 1.0;
    const double lo = pr->units_lo * scale, hi = pr->units_hi * scale;
    const bool hu = std::string(pr->units) == "Hounsfield units";
    if (r.first < lo || r.second > hi) {
      char buf[320];
      std::snprintf(buf, sizeof buf, "the data range [%g, %g] is not within transfer: %s's units (%s, %g..%g)%s",
                    r.first, r.second, t.c_str(), pr->units, lo, hi,
                    r.first < 0 && !hu ? ": for CT in Hounsfield units use transfer: ct_hu" : "");
      ctx.warn(buf);
    }
  }
  bool opaque = false;
  for (const auto& g : tf.ranges()) opaque |= (g.at_lo.a > 0 || g.at_hi.a > 0) && g.lo <= r.second && g.hi > r.first;
  if (!opaque) ctx.warn("transfer: " + t + " makes every value of the data range transparent: the image is empty");
}

bool usesTransfer(volren::Model m) {
  using volren::Model;
  return m == Model::levoy_f2b || m == Model::levoy_b2f || m == Model::unshaded || m == Model::depth_cue;
}

/// The window [lo, hi] in data units from `window` or `level_width`; empty when neither is given.
std::vector<double> windowOf(const Params& p) {
  if (!p.has("window")) return {};  // vr.fast: the Levoy model only, no window
  const auto w = p.getDoubleList("window"), lw = p.getDoubleList("level_width");
  if (!w.empty() && !lw.empty()) throw InputError("window and level_width: give one of them (the same window)");
  if (!lw.empty()) {
    if (!(lw[1] > 0)) throw InputError("level_width: the width must be > 0 (data units)");
    return {lw[0] - lw[1] / 2, lw[0] + lw[1] / 2};
  }
  if (!w.empty() && !(w[0] < w[1])) throw InputError("window: expected [lo, hi] with lo < hi (data units)");
  return w;
}

/// The `window` parameter into the render options, with a warning when it misses the data.
void applyWindow(StageContext& ctx, const Params& p, volren::RenderOptions& o, std::pair<double, double> r) {
  const auto w = windowOf(p);
  if (w.empty()) return;
  o.value_lo = w[0];
  o.value_hi = w[1];
  if (w[1] < r.first || w[0] > r.second) {
    char buf[200];
    std::snprintf(buf, sizeof buf, "window [%g, %g] misses the data range [%g, %g]: the image is uniform", w[0], w[1],
                  r.first, r.second);
    ctx.warn(buf);
  }
}

/// Reference renders depend on the volume, view, image, transfer function and model, not on the
/// sampling method, step or termination being measured: the last few are kept so a sweep over
/// those renders each reference once. Keyed by the volume's address (datasets stay loaded for
/// the whole run) and the parameters that matter; deterministic (a hit returns the same image).
KeyedCache<Image>& referenceCache() {
  static KeyedCache<Image> c;
  return c;
}

/// The reference error columns (rmse, psnr_db, max_error) of an image against the reference
/// render of the same model and view (trilinear, step <= reference_step, no termination), cached
/// across the sampling / termination variants and shared by vr.levoy f2b and vr.fast.
void reportReferenceError(StageContext& ctx, const Params& p, const Image& img, const volren::TransferFunction& tf,
                          const Camera& cam, const volren::RenderOptions& o) {
  std::string key = std::to_string(reinterpret_cast<uintptr_t>(&ctx.volume())) + "|" + std::to_string(int(o.model)) +
                    (o.post_classification ? "|post" : "") + "|" +
                    std::to_string(std::min(o.step, p.getDouble("reference_step"))) + "|" +
                    p.key({"view", "width", "height", "projection", "fov", "zoom", "transfer", "ranges", "tf_scale",
                           "depth_cue", "opacity_correction", "reference_step"});
  // The window changes mip, sabella and X-ray images; vr.fast has none (its key must stay vr.levoy's).
  if (const auto w = windowOf(p); !w.empty()) key += "|window=" + formatValue(w[0]) + "," + formatValue(w[1]);
  Timer t;
  const auto ref = referenceCache().get(
      key, [&] { return volren::referenceRender(ctx.volume(), tf, cam, o, nullptr, p.getDouble("reference_step")); });
  const ImageError e = compareImages(img, *ref);
  ctx.metric("rmse", e.rmse);
  ctx.metric("psnr_db", std::isfinite(e.psnr_db) ? e.psnr_db : 999.0);
  ctx.metric("max_error", e.max_abs);
  ctx.diagnostic("reference_ms", t.ms());
}

template <class Derived>
class VrStage : public Stage {
 public:
  static StageInfo info() { return vrInfo(Derived::choice()); }
  void run(StageContext& ctx) override {
    const ModelChoice mc = Derived::choice();
    const Params& p = ctx.params();
    volren::RenderOptions o;
    o.model = mc.model;
    if (mc.variant_param) o.model = p.getEnum(mc.variant_param, mc.variants);
    o.sampling = p.getEnum("sampling", samplingNames());
    o.step = p.getDouble("step");
    o.opacity_correction = p.getBool("opacity_correction");
    o.epsilon = p.getDouble("epsilon");
    o.depth_cue = p.getBool("depth_cue");
    if (classifies(mc))
      o.post_classification = p.getEnum("classification", classificationNames()) == Classification::post;
    const volren::TransferFunction tf = transferOf(p);
    const auto range = dataRange(ctx);
    applyWindow(ctx, p, o, range);
    if (usesTransfer(o.model)) warnTransferUnits(ctx, p, tf, range);
    const bool xray = o.model == volren::Model::xray_trapezium || o.model == volren::Model::xray_simpson;
    if (xray && range.first < 0 && windowOf(p).empty()) {
      char buf[240];
      std::snprintf(buf, sizeof buf,
                    "the data has negative values (minimum %g): their raw integrals darken the X-ray image (CT in "
                    "Hounsfield units renders black); give window: [lo, hi], e.g. [-1024, 3071] for HU",
                    range.first);
      ctx.warn(buf);
    }
    const auto [lo, hi] = worldBoundsOf(ctx.volume());
    const Camera cam = cameraFromParams(p, lo, hi);
    volren::RenderStats st;
    Timer t;
    Image img;
    if (mc.renderer == ModelChoice::adaptive) {
      volren::AdaptiveOptions ao;
      ao.initial_size = int(p.getInt("initial_size"));
      ao.epsilon = p.getDouble("tolerance");
      volren::AdaptiveStats as;
      img = volren::renderAdaptive(ctx.volume(), tf, cam, o, ao, &as);
      st = as.render;
      adaptiveCounters().report(ctx, as);
    } else if (mc.renderer == ModelChoice::templ) {
      volren::TemplateStats ts;
      img = volren::renderTemplate(ctx.volume(), tf, cam, o, &ts);
      st.rays = ts.rays;
      st.rays_hit = ts.rays_hit;
      st.samples = ts.samples;
      st.normals_computed = ts.normals_computed;
      st.terminated_rays = ts.terminated_rays;
      templateCounters().report(ctx, ts);
    } else {
      img = volren::render(ctx.volume(), tf, cam, o, &st);
    }
    ctx.timing("render_ms", t.ms());
    renderCounters().report(ctx, st);
    if (classifies(mc)) classifyCounters().report(ctx, st);
    if (p.getBool("reference")) reportReferenceError(ctx, p, img, tf, cam, o);
    ctx.outputImage("image", std::move(img));
  }
};

#define VOXLAB_VR_STAGE_R(Class, renderer_, ...) \
  class Class : public VrStage<Class> {          \
   public:                                       \
    static ModelChoice choice() {                \
      ModelChoice c{__VA_ARGS__};                \
      c.renderer = renderer_;                    \
      return c;                                  \
    }                                            \
  };                                             \
  VOXLAB_REGISTER_STAGE(Class)

#define VOXLAB_VR_STAGE(Class, ...)                                  \
  class Class : public VrStage<Class> {                              \
   public:                                                           \
    static ModelChoice choice() { return ModelChoice{__VA_ARGS__}; } \
  };                                                                 \
  VOXLAB_REGISTER_STAGE(Class)

VOXLAB_VR_STAGE(LevoyStage, "vr.levoy", "§3.2.3, §3.5.3",
                "Levoy's model: classified, Phong-shaded samples composited back to front (§3.2.3) or front to back "
                "with adaptive termination (§3.5.3).",
                Model::levoy_f2b, "order", {{"front_to_back", Model::levoy_f2b}, {"back_to_front", Model::levoy_b2f}});
VOXLAB_VR_STAGE(UnshadedStage, "vr.unshaded", "§3.3.3", "Levoy compositing without shading: no normals are computed.",
                Model::unshaded);
VOXLAB_VR_STAGE(DepthCueStage, "vr.depth_cue", "§3.3.3", "Compositing with shading replaced by depth cueing 1 - z/Z.",
                Model::depth_cue);
VOXLAB_VR_STAGE(MipStage, "vr.mip", "§3.3.1",
                "Maximum intensity projection; the depth channel holds the maximum's depth.", Model::mip);
VOXLAB_VR_STAGE(DepthMipStage, "vr.depth_mip", "§3.3.1", "MIP weighted by the depth of the maximum (1 - z/Z).",
                Model::depth_mip);
VOXLAB_VR_STAGE(XrayStage, "vr.xray", "§3.3.2",
                "X-ray: the line integral of the values, by the trapezium rule or Simpson's.", Model::xray_trapezium,
                "rule", {{"trapezium", Model::xray_trapezium}, {"simpson", Model::xray_simpson}});
VOXLAB_VR_STAGE(SabellaStage, "vr.sabella", "§3.3.4",
                "Sabella's model: peak value, its distance, attenuated intensity (and centroid) mapped to HSV.",
                Model::sabella);

VOXLAB_VR_STAGE_R(AdaptiveStage, ModelChoice::adaptive, "vr.adaptive", "§3.5.1",
                  "Image-space adaptive rendering: rays at the corners of initial squares, squares subdivided where "
                  "their corners differ by more than the tolerance, the rest bilinearly interpolated; counts the rays "
                  "actually traced.",
                  Model::levoy_f2b, "model",
                  {{"levoy_f2b", Model::levoy_f2b},
                   {"unshaded", Model::unshaded},
                   {"depth_cue", Model::depth_cue},
                   {"mip", Model::mip},
                   {"depth_mip", Model::depth_mip},
                   {"sabella", Model::sabella},
                   {"xray_trapezium", Model::xray_trapezium},
                   {"xray_simpson", Model::xray_simpson}});
VOXLAB_VR_STAGE_R(TemplateStage, ModelChoice::templ, "vr.template", "§3.5.2",
                  "Template-based viewing: orthographic - one 26-connected ray template cast from every pixel of the "
                  "base plane (the volume face most perpendicular to the view), voxel samples, then a 2D affine warp "
                  "to the image; perspective - a 26-connected voxel path per pixel ray (no shared template, no warp).",
                  Model::levoy_f2b, "model",
                  {{"levoy_f2b", Model::levoy_f2b},
                   {"unshaded", Model::unshaded},
                   {"depth_cue", Model::depth_cue},
                   {"mip", Model::mip},
                   {"depth_mip", Model::depth_mip}});

/// vr.fast: the levoy_f2b / trilinear image of vr.levoy from a prepared volume (engine/volren/fast.h).
class FastStage : public BuildingStage<volren::FastVolume> {
 public:
  static StageInfo info() {
    StageInfo i;
    i.name = "vr.fast";
    i.thesis = "§3.2.3, §3.5.3 (beyond)";
    i.doc =
        "Fast modern renderer of vr.levoy's front-to-back shaded image (trilinear at `step`): classification "
        "(a palette of the distinct colours), 16-bit voxel normals, an empty-space block map with Chebyshev "
        "distances and cell occupancy bits, built once per volume and transfer function (build_ms) and kept "
        "across frames; empty space skipped without changing the image; early termination; packets of 8 rays "
        "(4x2 pixels) in AVX2 lanes with lane interpolation and shading (chosen at run time; SSE2 one ray at a "
        "time without AVX2 or with packets = false, bit-identical); tiles in parallel. Same sample positions as "
        "vr.levoy; differs from it by rounding only (float "
        "interpolation, 16-bit normals; < 1e-3 tested).";
    ModelChoice mc{};
    mc.name = "vr.fast";
    mc.model = Model::levoy_f2b;
    for (ParamSpec p : vrParams(mc)) {
      if (p.name == "sampling" || p.name == "window" || p.name == "level_width") continue;  // levoy f2b only: no window
      const bool build = p.name == "transfer" || p.name == "ranges" || p.name == "tf_scale";
      i.params.push_back(build ? p : query(p));
    }
    i.params.push_back(pInt("block", 8, 1, 256, "cells", "edge of the empty-space skipping blocks"));
    i.params.push_back(query(pBool("skip_empty", true, "skip empty blocks (never changes the image)")));
    i.params.push_back(query(pBool("packets", true,
                                   "trace packets of neighbouring rays in SIMD lanes: 16 (4x4) in AVX-512 registers "
                                   "when the CPU has AVX-512, else 8 (4x2) in AVX2 (bit-identical image and counters "
                                   "to one ray at a time)")));
    i.params.push_back(query(pInt("packet_lanes", 0, 0, 16, "lanes",
                                  "rays per packet: 0 the widest the CPU runs, 8 (AVX2) or 16 (AVX-512; 8 on CPUs "
                                  "without it); the same image and counters")));
    i.params.push_back(query(pBool("simd_shading", true,
                                   "with packets: interpolate and shade the lanes together (bit-identical; "
                                   "integer specular exponent, no opacity correction)")));
    i.params.push_back(query(pBool("compare_levoy", false,
                                   "also render vr.levoy front to back with the same settings (untimed) and report the "
                                   "largest channel difference")));
    i.builds = true;
    i.inputs = {{"volume", DataKind::Volume, false, "scalar volume"}};
    i.outputs = {{"image", DataKind::Image, false, "RGBA"}};
    i.timings = {{"render_ms", "ray casting of one frame (build excluded)"},
                 {"reference_ms", kReferenceMsDoc},
                 {"compare_levoy_ms", "diagnostic: the compare_levoy render and comparison (not in time_ms)"}};
    i.counters = frameCounters().columns();
    builtCounters().appendTo(i.counters);
    i.metrics = {{"rmse", "RMS error against vr.levoy's reference render (RGB, 0..1)"},
                 {"psnr_db", "PSNR against the reference render"},
                 {"max_error", "largest channel difference against the reference"},
                 {"levoy_max_diff", "with compare_levoy: largest channel difference to vr.levoy front to back"}};
    return i;
  }
  static const CounterTable<volren::FastStats>& frameCounters() {
    using S = volren::FastStats;
    static const CounterTable<S> t = {
        {"rays", "rays cast (one per pixel)", &S::rays},
        {"rays_hit", "rays that met the volume", &S::rays_hit},
        {"samples", "samples evaluated", &S::samples},
        {"samples_skipped",
         "samples in empty blocks, skipped unevaluated (samples + samples_skipped = "
         "vr.levoy's samples, with and without termination)",
         &S::samples_skipped},
        {"block_skips", "jumps over empty blocks", &S::block_skips},
        {"shaded_samples", "samples with alpha > 0 (normal interpolated, shaded)", &S::shaded_samples},
        {"terminated_rays", "rays stopped by adaptive termination", &S::terminated_rays},
        {"normals_computed", "voxel normals computed in this frame: 0 (all precomputed in the build)",
         [](const S&) { return 0.0; }}};
    return t;
  }
  static const CounterTable<volren::FastVolume>& builtCounters() {
    using V = const volren::FastVolume&;
    static const CounterTable<volren::FastVolume> t = {
        {"normals_precomputed",
         "voxel normals computed once in the build (one per voxel record: every voxel, or those of the non-empty "
         "blocks' bricks, a face shared by two bricks counted in each)",
         [](V v) { return double(v.numNormals()); }},
        {"records_bricked", "1 if voxel records are kept only for non-empty blocks (bricks), 0 for every voxel",
         [](V v) { return v.layout() == volren::RecordLayout::bricked ? 1.0 : 0.0; }},
        {"blocks", "blocks of the empty-space map (build)", [](V v) { return double(v.numBlocks()); }},
        {"empty_blocks", "empty blocks (build)", [](V v) { return double(v.numEmptyBlocks()); }},
        {"structure_bytes", "prepared voxel records, their block table, palette, block map and cell bits (build)",
         [](V v) { return double(v.bytes()); }}};
    return t;
  }
  std::shared_ptr<const volren::FastVolume> buildOnce(StageContext& ctx) override {
    auto fv = std::make_shared<const volren::FastVolume>(
        volren::FastVolume::build(ctx.volume(), transferOf(ctx.params()), int(ctx.params().getInt("block"))));
    builtCounters().report(ctx, *fv);
    return fv;
  }
  void runWith(StageContext& ctx, const volren::FastVolume& fv) override {
    const Params& p = ctx.params();
    volren::FastOptions o;
    o.step = p.getDouble("step");
    o.opacity_correction = p.getBool("opacity_correction");
    o.epsilon = p.getDouble("epsilon");
    o.depth_cue = p.getBool("depth_cue");
    o.skip_empty = p.getBool("skip_empty");
    o.packets = p.getBool("packets");
    o.simd_shading = p.getBool("simd_shading");
    o.packet_lanes = int(p.getInt("packet_lanes"));
    const auto [lo, hi] = worldBoundsOf(ctx.volume());
    const Camera cam = cameraFromParams(p, lo, hi);
    volren::FastStats st;
    Timer t;
    Image img = volren::renderFast(fv, cam, o, &st);
    ctx.timing("render_ms", t.ms());
    frameCounters().report(ctx, st);
    const volren::RenderOptions ro = volren::fastAsRenderOptions(o);
    const volren::TransferFunction tf = transferOf(p);
    warnTransferUnits(ctx, p, tf, dataRange(ctx));
    if (p.getBool("reference")) reportReferenceError(ctx, p, img, tf, cam, ro);  // shares vr.levoy f2b's reference
    if (p.getBool("compare_levoy")) {
      Timer tc;
      const Image lv = volren::render(ctx.volume(), tf, cam, ro);
      ctx.metric("levoy_max_diff", compareImages(img, lv, true).max_abs);
      ctx.diagnostic("compare_levoy_ms", tc.ms());
    }
    ctx.outputImage("image", std::move(img));
  }
};
VOXLAB_REGISTER_STAGE(FastStage);

}  // namespace
}  // namespace voxlab
