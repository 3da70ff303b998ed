// Template-based volume viewing (thesis §3.5.2, after Yagel and Kaufman [40]) for parallel
// (orthographic) views.
//
// 1. The ray template is built once for the view direction: D = forward / spacing (index
//    space); the principal axis A is the largest |D_a| (the base plane is the volume face
//    perpendicular to A, the one the rays enter: index A = 0 when D_A > 0, n_A - 1 otherwise).
//    Step k = 0 .. n_A - 1 of the template moves one voxel along A and offsets the two other
//    axes by du_k = floor(k D_u / |D_A| + 1/2) (and dv_k likewise), a 3D Bresenham/DDA line:
//    consecutive template voxels differ by at most one in every axis (26-connected).
// 2. The template is moved over every pixel (i, j) of the base plane: the ray of pixel (i, j)
//    visits the voxels (i + du_k, j + dv_k, a_k) that lie inside the volume. The base plane is
//    extended beyond the face by the template's sideways reach, so every voxel is visited by
//    exactly one ray, once (the "sampled uniformly without gaps / repetition" property).
//    Samples are voxels — no trilinear interpolation: colour/opacity are the pre-classified
//    voxel RGBA (classifyVoxels, i.e. the TransferLut for integer data), the normal is the
//    voxel's central-difference normal (eq. 3.10/3.11, one-sided on the border).
// 3. Compositing: the ray caster's front-to-back models on these samples —
//      levoy_f2b (Phong headlight as raycast.h, L = V = -forward), unshaded (s = 1),
//      depth_cue (s = 1 - z/Z), with RenderOptions::epsilon adaptive termination, background,
//      depth_cue flag and opacity correction (interval d = the index-space length 1 / |D^_A| of
//      one template step along the continuous ray, D^ = D / |D|);
//      mip / depth_mip (max voxel value; grey normalised by the value window; depth = z).
//    Other models (levoy_b2f, X-ray, Sabella) are rejected.
// 4. Warp: the base-plane image is resampled into the output image by the 2D affine map taking
//    output pixel centres to base-plane coordinates (the intersection of the pixel's parallel
//    ray with the base plane), bilinearly between base-plane pixel centres; outside the base
//    plane the background is used. Depth (mip) is interpolated when the 4 depths are finite.
// The cost is independent of the output size (thesis: "the time is not scalable").
// Perspective cameras (beyond the thesis; its templates are for parallel rays): the rays
// diverge, so nothing is shared — each pixel's ray gets its own 26-connected voxel path by the
// same DDA (one voxel per step along that ray's principal axis from its entry into the box,
// the nearest voxel across it), sampled and composited as above (depth = distance from the eye,
// Z the largest eye–corner distance); no base plane, no warp; template_length and
// base_plane_pixels are 0.
// Parallel over base-plane rows (TBB); images and counters are identical for any thread count.
#pragma once

#include <cstdint>
#include <vector>

#include "core/camera.h"
#include "core/image.h"
#include "core/volume.h"
#include "volren/raycast.h"
#include "volren/transfer.h"

namespace voxlab::volren {

/// @brief A 26-connected ray template: step k visits offset (du[k], dv[k]) across the base
/// plane at depth a0 + sign * k along `axis`.
struct RayTemplate {
  int axis = 2;                     ///< principal axis A (base plane perpendicular to it)
  int axis_u = 0, axis_v = 1;       ///< the two base-plane axes (ascending)
  int sign = 1;                     ///< +1: rays go towards increasing A from face 0; -1 from face n_A - 1
  int64_t a0 = 0;                   ///< index of the base-plane face along A
  std::vector<int64_t> du, dv;      ///< per-step sideways offsets (du[0] = dv[0] = 0)
  double slope_u = 0, slope_v = 0;  ///< D_u / |D_A|, D_v / |D_A|
  double step_length = 1;           ///< index-space length of one step of the continuous ray (1..sqrt 3)
  int64_t length() const { return int64_t(du.size()); }
};

/// @brief Builds the template for an index-space direction `dir_index` through a grid of
/// `dims` voxels. @throws InputError for a zero/non-finite direction or empty dims
RayTemplate buildRayTemplate(const Vec3& dir_index, const Index3& dims);

struct TemplateStats {
  uint64_t rays = 0;               ///< base-plane rays cast (== base_plane_pixels)
  uint64_t rays_hit = 0;           ///< rays visiting at least one voxel
  uint64_t samples = 0;            ///< voxels visited
  uint64_t normals_computed = 0;   ///< voxel normals by central differences
  uint64_t terminated_rays = 0;    ///< stopped by adaptive termination
  uint64_t template_length = 0;    ///< steps of the template (n_A)
  uint64_t base_plane_pixels = 0;  ///< base_w * base_h (extended base plane)
  int base_w = 0, base_h = 0;      ///< extended base plane size (u by v)
  int axis = 2;                    ///< principal axis
  double seconds = 0;              ///< whole call
  double warp_seconds = 0;         ///< the 2D warp alone
};

/// @brief Template-based rendering (§3.5.2); orthographic (template + warp) or perspective
/// (per-ray discrete paths, see above); models levoy_f2b,
/// unshaded, depth_cue, mip, depth_mip. opt.sampling / opt.step are ignored (one sample per
/// template voxel). Optionally returns the base-plane image (base_w x base_h, row v, column u).
/// @throws InputError for an unsupported model, or bad volumes/options
Image renderTemplate(const AnyVolume& vol, const TransferFunction& tf, const Camera& cam, const RenderOptions& opt,
                     TemplateStats* stats = nullptr, Image* base_plane = nullptr);

}  // namespace voxlab::volren
