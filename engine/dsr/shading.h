// What the DSR family's methods share (thesis chapter 4): the shading model (§4.3.1, eqs.
// 4.5–4.6) with its depth cue, the colour maps, the intersection rule, the cutting plane
// (§4.5.3) and the output format.
//
// Output (RenderResult): `image` RGBA + Z (Z = world distance along the ray from its origin, +inf
// and alpha 0 for a miss) and `geometry` (RGB = unit outward normal in world coordinates, zero
// when the method has none; A = 1 for a hit; Z = depth), which metric stages compare with ground
// truth. Parallel over 16 × 16 tiles (TBB); every pixel is independent and tile counters are
// summed in tile order, so images and counters are identical for any thread count.
#pragma once

#include <cstdint>
#include <vector>

#include "core/camera.h"
#include "core/image.h"
#include "core/volume.h"
#include "volren/raycast.h"

namespace voxlab::dsr {

/// @brief The shading model of §4.3.1 with a headlight (L = V = towards the eye).
///
/// I′ = Ia·ka + Ip·(kd·|cos θ| + ks·cosⁿα) (eq. 4.6; two-sided, cos α = R·V = 2cos²θ − 1 clamped
/// at 0; coefficients from volren::Lighting, the same model as the chapter 3 ray caster), then
/// I = s0·I′ + (1 − s0)·Idc with s0 = (Max − z0)/Max (eq. 4.5) when depth cueing is on: z0 is
/// the pixel's depth behind the volume box's nearest corner and Max the box's depth extent (see
/// depthCue). A zero normal gives cos θ = 1 and no highlight.
struct Shading {
  volren::Lighting light;
  bool depth_cue = true;
  double Idc = 0;        ///< depth cue intensity
  Vec3 colour{1, 1, 1};  ///< pixel = I × colour
};

/// @brief Eq. 4.6 then eq. 4.5 (see Shading). @param no_normal depth-only shading (cos θ = cosⁿα = 1)
float shadeIntensity(const Shading& s, const Vec3& N, const Vec3& V, double z0, double zmax, bool no_normal = false);
/// @brief The same with a parallel light from unit direction L (towards the light): the normal is
/// turned to face the viewer V (two-sided), cos θ = max(0, N·L), R = 2(N·L)N − L, cos α = max(0, R·V).
float shadeIntensityLight(const Shading& s, const Vec3& N, const Vec3& V, const Vec3& L, double z0, double zmax);

/// @brief A cutting plane (§4.5.3): C(p) = n·p + d in world coordinates; points with C(p) < 0
/// are cut away (the visible region is the intersection of the planes' non-negative half-spaces).
struct Plane {
  Vec3 n;
  double d = 0;
  double eval(const Vec3& p) const { return dot(n, p) + d; }
};

/// @brief Near and far depths of one ray from a set of planes by eq. 4.15 and its rules:
/// Dnear = 0, Dfar = MAX; a plane parallel to the ray with the ray in its negative half-space sets
/// Dnear = MAX, Dfar = 0; a plane facing the ray's direction (R·N > 0) raises Dnear to the
/// intersection depth, one facing against it lowers Dfar. A surface point at depth t is kept when
/// Dnear ≤ t ≤ Dfar.
struct DepthRange {
  float near = 0, far = 0;  ///< float, like the stored depths they are compared with
  bool keeps(float t) const { return t >= near && t <= far; }
};

/// The surface-point rule of direct surface rendering and the intersection buffer (direct.h):
/// linear (eq. 4.14, the thesis) or exact (the first root of the cubic along the ray).
enum class Intersection { linear, exact };

enum class ColourMap { grey, rainbow };
/// @brief Colour of t in [0, 1] (clamped): grey, or rainbow (HSV hue 240° → 0°, blue to red).
Vec3 colourMap(ColourMap m, double t);

struct RenderResult {
  Image image;     ///< RGBA + Z
  Image geometry;  ///< normal (RGB), hit (A), depth (Z)
};

/// @brief The MAX_DEPTH used by render/extract for a camera and volume box: the largest depth
/// of the box's corners (along forward() for orthographic, distance from the eye for perspective).
double maxDepth(const Camera& cam, const Vec3& lo, const Vec3& hi);
/// @brief Depth cueing range: z0 of eq. 4.5 is measured from the box's nearest corner depth
/// (`front`) and Max is the depth extent of the box (`span`), so s0 runs from 1 at the front of
/// the volume to 0 at its back.
struct DepthCue {
  double front = 0, span = 1;
};
DepthCue depthCue(const Camera& cam, const Vec3& lo, const Vec3& hi);

}  // namespace voxlab::dsr
