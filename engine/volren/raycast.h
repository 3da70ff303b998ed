// The chapter 3 ray caster (thesis "The Visualisation of Regular Three Dimensional Data").
//
// One ray per pixel from the Camera (Camera::ray), clipped against the voxel-centre box of the
// volume (world bounds worldMin()..worldMax()); samples R_p(1..K) are taken along the clipped
// segment and evaluated by a viewing model. Colour/opacity come from pre-classification
// (§3.2.2: each voxel through the transfer function, then g(r|g|b|alpha, x) is the trilinear —
// or, on cell faces, bilinear — interpolation of the classified voxels, eq. 3.2). Values for
// MIP/X-ray/Sabella are interpolated voxel values f(x) (eq. 3.1).
//
// Models (c_n, alpha_n: colour and opacity of sample n, n = 1 front .. K back; B background):
//  - levoy_b2f (§3.2.3): C = B; for n = K downto 1: C = (1 - alpha_n) C + alpha_n s_n c_n,
//    s_n the shading factor (Phong below, in [0, 1]).
//  - levoy_f2b (§3.5.3): C = 0, o = 1; for n = 1..K: C += o alpha_n s_n c_n; o *= 1 - alpha_n;
//    stop when o < epsilon (adaptive termination); pixel = C + o B. (The thesis' listing starts
//    with C = Background; the equivalent of the back-to-front loop adds o B at the end.)
//  - unshaded (§3.3.3): levoy_f2b with s_n = 1 — no normals are computed.
//  - depth_cue (§3.3.3 / §3.2.3): levoy_f2b with s_n = 1 - z_n / Z, z_n the distance from the
//    ray origin (pixel) to the sample, Z the largest such distance to the volume's box.
//  - Phong (§3.2.3 normals eq. 3.3, §4.3.1 eq. 4.6) for levoy_*: normals at the 8 (4) voxels
//    by central differences (eq. 3.10), normalised (eq. 3.11), interpolated, re-normalised;
//    headlight (L = V = towards the eye): s = clamp(Ia ka + Ip (kd |cos theta| + ks cos^n alpha)),
//    cos alpha = R.V = 2 (N.L)^2 - 1 (clamped at 0). A zero normal gives cos theta = 1, no
//    specular. RenderOptions::depth_cue additionally multiplies s by 1 - z/Z (eq. 4.5, Idc = 0).
//  - mip (§3.3.1): pixel grey = (max_n f_n - lo) / (hi - lo); depth channel = z of the maximum.
//  - depth_mip (§3.3.1): mip grey times (1 - z_max / Z).
//  - xray_trapezium (§3.3.2 eq. 3.5, 3.7): integral of f along the segment by the trapezium rule
//    over the samples, plus the partial end intervals to the entry/exit points (trapezium).
//  - xray_simpson (§3.3.2 eq. 3.6): composite Simpson (three ordinates per pair of intervals;
//    Simpson's 3/8 rule on the last three intervals when their count is odd; one interval:
//    trapezium) on the uniform samples, partial end intervals by the trapezium rule.
//    X-ray grey = xray_scale * integral (world length units), or with xray_scale <= 0 the
//    integral divided by the image's largest integral; xray_invert gives 1 - grey.
//  - sabella (§3.3.4, eq. 3.8/3.9): p = normalised value in [0,1], per sample of length d
//    (voxels) brightness b_i = p^gamma d and transmittance theta_i = exp(-tau p^gamma d);
//    B = sum b_i prod_{j<i} theta_j (the thesis' loop). HSV: hue = (1 - peak) * 240 degrees,
//    value = tau B (in [0, 1]), saturation = 1 - (distance of the peak, or the centroid of
//    p^gamma along the ray) / Z.
//
// Post-classification (RenderOptions::post_classification, Levoy models): the value f(x) is
// interpolated (eq. 3.1, counted as a value interpolation) and then classified by exact
// evaluation of the transfer function, instead of interpolating the classified voxels (eq. 3.2).
// Sharper material boundaries for step transfer functions; the reference render uses the same
// classification, so each order converges to its own reference.
//
// Sampling (§3.4): trilinear at `step` voxels (index-space length); jumps — step such that the
// ray advances one cell along its fastest axis (interval 1 .. sqrt 3, §3.4.2), trilinear;
// bilinear — the same interval, starting on the first cell face perpendicular to the fastest
// axis, so every sample lies in a face: values, rgba and normals interpolate bilinearly from 4
// voxels (Table 3.2) instead of 8 (Table 3.1). Opacity correction (§3.4.4): alpha' = 1 - (1 -
// alpha)^(d / d_ref), d the sample interval in voxels. Samples whose (corrected) opacity is 0
// contribute nothing and skip shading, so their normals are not computed (or counted).
//
// Parallel over 16 x 16 pixel tiles (TBB); each pixel and each tile's counters are computed
// independently and counters are summed in tile order, so images and RenderStats are
// byte-identical for any thread count.
#pragma once

#include <algorithm>
#include <cmath>

#include <cstdint>

#include "core/camera.h"
#include "core/image.h"
#include "core/volume.h"
#include "volren/transfer.h"

namespace voxlab::volren {

enum class Model { levoy_f2b, levoy_b2f, unshaded, depth_cue, mip, depth_mip, xray_trapezium, xray_simpson, sabella };
enum class Sampling { trilinear, jumps, bilinear };

const char* modelName(Model m);
const char* samplingName(Sampling s);
/// @throws InputError for unknown names
Model parseModel(const std::string& s);
Sampling parseSampling(const std::string& s);

/// @brief Phong lighting of §4.3.1 (eq. 4.6) with a headlight.
struct Lighting {
  double Ia = 1.0, ka = 0.2;  ///< ambient intensity and coefficient
  double Ip = 1.0, kd = 0.7;  ///< light intensity and diffuse coefficient
  double ks = 0.3, n = 20.0;  ///< specular coefficient and exponent
};

/// @brief Eq. 4.6 with the light at the eye (the thesis's headlight), two-sided: cos θ = |N·L|,
/// cos α = 2 cos²θ − 1; a zero normal (no gradient) gets ambient + diffuse. Clamped to [0, 1].
/// The one Phong formula of the volume renderers and of direct surface rendering.
inline double phongHeadlight(const Lighting& l, const Vec3& N, const Vec3& L) {
  if (N == Vec3{0, 0, 0}) return std::clamp(l.Ia * l.ka + l.Ip * l.kd, 0.0, 1.0);
  const double ct = std::fabs(dot(N, L));
  const double ca = std::max(0.0, 2 * ct * ct - 1);
  return std::clamp(l.Ia * l.ka + l.Ip * (l.kd * ct + l.ks * std::pow(ca, l.n)), 0.0, 1.0);
}

struct RenderOptions {
  Model model = Model::levoy_f2b;
  Sampling sampling = Sampling::trilinear;
  double step = 1.0;  ///< trilinear interval in voxels (index-space length), > 0
  /// Post-classification (beyond §3.2.2, Levoy models only): classify the interpolated value,
  /// g(rgba, x) = TF(f(x)) by exact evaluation, instead of interpolating pre-classified voxels.
  /// Not with gradient opacity scaling (InputError).
  bool post_classification = false;
  bool opacity_correction = false;  ///< §3.4.4
  double opacity_reference = 1.0;   ///< d_ref in voxels for the correction
  double epsilon = 0.0;             ///< adaptive termination (§3.5.3) when o < epsilon; 0 = off
  Lighting light;
  bool depth_cue = false;       ///< also depth-cue the shaded Levoy models (eq. 4.5, Idc = 0)
  RGBA background{0, 0, 0, 1};  ///< composited behind the volume (Levoy models)
  /// Value window for mip/depth_mip/sabella normalisation and the X-ray attenuation range (a
  /// value v attenuates clamp(v, lo, hi) - lo); lo >= hi means the data range (X-ray: the raw
  /// values, as the thesis integrates them).
  double value_lo = 0, value_hi = 0;
  double xray_scale = 0;  ///< <= 0: normalise by the image's largest integral
  bool xray_invert = false;
  double sabella_tau = 0.05;  ///< attenuation per voxel of length
  double sabella_gamma = 1.0;
  bool sabella_centroid = false;  ///< saturation from centroid instead of peak distance
  int tile = 16;                  ///< tile edge in pixels (any value gives the same image)
};

/// @brief Counters of one render (sums over all rays; deterministic).
struct RenderStats {
  uint64_t rays = 0;                                   ///< primary rays (pixels)
  uint64_t rays_hit = 0;                               ///< rays meeting the volume's box
  uint64_t samples = 0;                                ///< samples taken (incl. X-ray end points)
  uint64_t terminated_rays = 0;                        ///< stopped by adaptive termination
  uint64_t normals_computed = 0;                       ///< voxel normals by central differences (eq. 3.10/3.11)
  uint64_t normal_trilinear = 0, normal_bilinear = 0;  ///< sample normals interpolated
  uint64_t rgba_trilinear = 0, rgba_bilinear = 0;      ///< sample rgba interpolated
  uint64_t value_trilinear = 0, value_bilinear = 0;    ///< sample values interpolated
  uint64_t trilinear_interps = 0;                      ///< scalar trilinear interpolations (7 lerps each)
  uint64_t bilinear_interps = 0;                       ///< scalar bilinear interpolations (3 lerps each)
  uint64_t voxel_lookups = 0;                          ///< voxel reads by interpolation and central differences
  uint64_t classified_voxels = 0;                      ///< voxels passed through the transfer function / LUT
  uint64_t classified_samples = 0;                     ///< samples classified after interpolation (post-classification)
  double seconds = 0;                                  ///< wall time (not deterministic; excluded from equality)
  RenderStats& operator+=(const RenderStats& o);
  bool sameCounts(const RenderStats& o) const;
};

/// @brief Operation counts of Tables 3.1 / 3.2 (per interpolated normal, rgba, value).
struct OpCounts {
  uint64_t add = 0, sub = 0, div = 0, mul = 0, sqrt = 0, voxel_lookups = 0, table_lookups = 0;
};
/// @brief The thesis' operation model applied to a render's interpolation counts: each
/// trilinear normal/rgba/value costs the Table 3.1 column, each bilinear one Table 3.2's.
OpCounts thesisOperations(const RenderStats& s);

/// @brief Renders `vol` through `tf` (used by the Levoy models only) from `cam`.
/// Output: cam.width() x cam.height() RGBA (plus depth for mip/depth_mip).
/// @throws InputError for bad options (step <= 0, volume dimension < 2, ...)
Image render(const AnyVolume& vol, const TransferFunction& tf, const Camera& cam, const RenderOptions& opt,
             RenderStats* stats = nullptr);

/// @brief The same model without shortcuts: trilinear sampling at min(ref_step, opt.step)
/// voxels, no adaptive termination, opacity correction on (relative to opt.opacity_reference,
/// so the result approximates the continuous model whose opacities are defined per reference
/// interval). For comparison with metrics::compareImages.
Image referenceRender(const AnyVolume& vol, const TransferFunction& tf, const Camera& cam, const RenderOptions& opt,
                      RenderStats* stats = nullptr, double ref_step = 0.1);

}  // namespace voxlab::volren
