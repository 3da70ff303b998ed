// Direct surface rendering (thesis §4.4) and the voxel shading methods it is compared with
// (§4.2–4.3), sharing one shading model (§4.3.1, eqs. 4.5–4.6) and one output format.
//
// Direct surface rendering (render):
//  - one ray per pixel (Camera::ray), clipped to the box of voxel centres [0, n−1]³ (index space);
//  - Amanatides–Woo traversal over cells (a cell is bounded by eight voxels);
//  - a pre-computed bit volume of transverse cells (eq. 4.13 with the project's one inside rule,
//    that of marching cubes' eq. 2.5: a voxel is inside when its value is >= τ, so a cell is
//    transverse when min < τ <= max), so a non-transverse cell costs a bit test;
//  - linear rule (the thesis): the values α, β at the ray's entry and exit points are bilinear
//    interpolations on the cell faces (the exit value of cell k is kept as the entry value of
//    cell k+1); the span is transverse when one end is < τ and the other >= τ, and the surface
//    point is γ = α + (β − α)(τ − f(α))/(f(β) − f(α)) (eq. 4.14);
//  - exact rule (beyond the thesis): in every transverse cell the trilinear interpolant along
//    the ray is a cubic in t; its first root in the span (sign change of f − τ, found between
//    the cubic's critical points by bisection) is the surface point, so spans with two crossings
//    (thin features, grazing rays) are not missed;
//  - normal: trilinear interpolation, at γ, of the central-difference gradients (eq. 4.11, per
//    world unit) of the cell's eight voxels; outward = −∇f (inside is f >= τ);
//  - Phong headlight (eq. 4.6) and depth cueing (eq. 4.5), see Shading.
//
// Voxel shading methods (renderVoxels): ray casting to the first voxel >= τ (Höhne et al.:
// every voxel the ray passes, cuberille voxels [i ± ½]; or Tuy & Tuy: samples every `step`
// voxels, nearest voxel), then the pixel's normal from: nothing (depth only, §4.3.2), the
// Z-buffer gradient (§4.3.3: central, forward or backward differences of the hit points of
// neighbouring pixels), the hit voxel face (constant shading, §4.3.4), grey-level gradients from
// 6 or 26 neighbours (eqs. 4.11, 4.12), or the adaptive grey-level gradient (§4.3.6).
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
  double Idc = 0;         ///< depth cue intensity
  Vec3 colour{1, 1, 1};   ///< pixel = I × colour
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
DepthRange depthRange(const std::vector<Plane>& planes, const Ray& ray, double max_depth);

enum class Intersection { linear, exact };
/// plain: Amanatides–Woo over every cell (the thesis' choice); blocks: the octree option as a
/// two-level hierarchy (empty 8³ blocks jumped in one step, the cell traversal restarted in each
/// non-empty block) — the thesis found octree traversal slower; measured in bench_dsr.
enum class Traversal { plain, blocks };

/// @brief A partial mirror on one face of the volume's box (§4.4.3, the images of page 91): a
/// ray leaving the box through it is reflected back into the volume. The pixel becomes
/// colour × ((1 − reflectivity)·Ia·ka + reflectivity × what the reflected ray sees, depth-cued by
/// its distance from the mirror); mirrors only show where the primary ray misses the surface.
struct Mirror {
  int axis = 2;   ///< 0, 1, 2 = x, y, z
  int side = -1;  ///< −1: the face at the low end of the axis, +1: the high end
  Vec3 colour{1, 1, 1};
  double reflectivity = 0.7;
};

enum class ColourMap { grey, rainbow };
/// @brief Colour of t in [0, 1] (clamped): grey, or rainbow (HSV hue 240° → 0°, blue to red).
Vec3 colourMap(ColourMap m, double t);

struct DsrOptions {
  double threshold = 0;
  Intersection intersection = Intersection::linear;
  Traversal traversal = Traversal::plain;
  Shading shading;
  std::vector<Plane> planes;   ///< cut planes applied while tracing (a full re-render with a cut)
  std::vector<Mirror> mirrors; ///< partial mirrors on the box faces
  int mirror_bounces = 2;      ///< reflections followed per pixel
  /// Texture mapping (§4.4.3): a second volume sampled (trilinearly, world coordinates) at the
  /// surface point, mapped through colour_map over [texture_lo, texture_hi], replaces the colour.
  const Volume<float>* texture = nullptr;
  double texture_lo = 0, texture_hi = 1;
  ColourMap colour_map = ColourMap::rainbow;
  int tile = 16;
};

/// @brief Counters of one render (sums over rays; deterministic).
struct DsrStats {
  uint64_t rays = 0;               ///< primary rays (pixels)
  uint64_t rays_in_box = 0;        ///< rays meeting the volume's box
  uint64_t cells_visited = 0;      ///< cells the traversal entered
  uint64_t transverse_tested = 0;  ///< cells whose transverse bit was set (span tested)
  uint64_t face_values = 0;        ///< bilinear face interpolations (α, β)
  uint64_t intersections = 0;      ///< surface points found (kept or cut away)
  uint64_t normals = 0;            ///< surface normals computed (8 gradients each)
  uint64_t hit_pixels = 0;         ///< pixels showing a surface
  uint64_t blocks_visited = 0;     ///< blocks traversed (Traversal::blocks)
  uint64_t reflected_rays = 0;     ///< rays reflected by mirrors
  uint64_t texture_samples = 0;    ///< texture values sampled
  uint64_t transverse_cells = 0;   ///< set bits in the bit volume
  uint64_t bit_volume_bytes = 0;
  DsrStats& operator+=(const DsrStats& o);
};

struct RenderResult {
  Image image;     ///< RGBA + Z
  Image geometry;  ///< normal (RGB), hit (A), depth (Z)
};

/// @brief The transverse-cell bit volume of §4.4.2 for one or several thresholds (a cell is set
/// when it is transverse for any of them). Rows of cells are padded to 64-bit words.
class TransverseBits {
 public:
  TransverseBits() = default;
  TransverseBits(const Volume<float>& v, const std::vector<double>& thresholds);
  bool test(int64_t i, int64_t j, int64_t k) const {
    return (words_[size_t((k * cy_ + j) * wpr_ + (i >> 6))] >> (i & 63)) & 1u;
  }
  uint64_t count() const { return count_; }
  const uint64_t* words() const { return words_.data(); }
  static constexpr int64_t kBlock = 8;  ///< cells per block edge of the coarse level
  bool block(int64_t bi, int64_t bj, int64_t bk) const { return blocks_[size_t((bk * by_ + bj) * bx_ + bi)] != 0; }
  int64_t blocksX() const { return bx_; }
  int64_t blocksY() const { return by_; }
  int64_t blocksZ() const { return bz_; }
  int64_t rowsPerSlab() const { return cy_; }      ///< cell rows per z slab (ny − 1)
  int64_t wordsPerRow() const { return wpr_; }
  size_t bytes() const { return words_.size() * sizeof(uint64_t); }  ///< the fine bit volume
  size_t blockBytes() const { return blocks_.size(); }

 private:
  int64_t cx_ = 0, cy_ = 0, cz_ = 0, wpr_ = 0;
  std::vector<uint64_t> words_;
  uint64_t count_ = 0;
  int64_t bx_ = 0, by_ = 0, bz_ = 0;
  std::vector<uint8_t> blocks_;  ///< coarse level: a byte per block of kBlock³ cells, 1 = any transverse
};

/// @brief Direct surface rendering of `vol` (float copy of the data; dimensions >= 2) at
/// opt.threshold. @throws InputError for a volume with a dimension < 2
RenderResult render(const Volume<float>& vol, const Camera& cam, const DsrOptions& opt, DsrStats* stats = nullptr);
/// @brief As render with a prebuilt bit volume (for the same threshold).
RenderResult render(const Volume<float>& vol, const TransverseBits& bits, const Camera& cam, const DsrOptions& opt,
                    DsrStats* stats = nullptr);

// --- the intersection buffer of §4.5.3 (Figure 4.14) -------------------------------------------

/// @brief One surface intersection: depth, shaded intensity, normal (for moving lights) and
/// which threshold it belongs to. 16 bytes.
struct BufferEntry {
  float depth;
  float intensity;
  int16_t n[3];      ///< unit normal × 32767
  uint16_t surface;  ///< index into the thresholds
};
static_assert(sizeof(BufferEntry) == 16, "BufferEntry is 16 bytes");

/// @brief All surface intersections of every pixel's ray, front to back (CSR layout: the
/// thesis' k_i is offsets[i+1] − offsets[i]).
struct IntersectionBuffer {
  int width = 0, height = 0;
  std::vector<double> thresholds;
  Shading shading;      ///< the shading the intensities were computed with (for relighting)
  double cue_front = 0, cue_span = 1;  ///< its depth cue range (depthCue)
  std::vector<uint32_t> offsets;  ///< width·height + 1
  std::vector<BufferEntry> entries;
  size_t bytes() const { return offsets.size() * sizeof(uint32_t) + entries.size() * sizeof(BufferEntry); }
};

struct BufferOptions {
  std::vector<double> thresholds{0};
  Intersection intersection = Intersection::linear;
  Shading shading;
  int tile = 16;
};

/// @brief Casts every ray once and stores all its surface intersections (§4.5.3).
IntersectionBuffer castBuffer(const Volume<float>& vol, const Camera& cam, const BufferOptions& opt,
                              DsrStats* stats = nullptr);

struct ExtractStats {
  uint64_t comparisons = 0;   ///< depth comparisons against Dnear / Dfar
  uint64_t drawn_pixels = 0;  ///< pixels with a valid intersection
};

/// @brief The image for a set of cutting planes from the buffer by comparisons only: the first
/// intersection with Dnear ≤ depth ≤ Dfar is drawn with its stored intensity × colour of its
/// surface (colours: 3 per threshold; empty = shading.colour for all). Equal, pixel for pixel,
/// to render() with the same planes for a single threshold. Depth ranges use max_depth = the
/// camera's far distance. @param near_far optional precomputed ranges (width·height).
Image extractImage(const IntersectionBuffer& buf, const Camera& cam, const std::vector<Plane>& planes,
                   const std::vector<Vec3>& colours, ExtractStats* stats = nullptr,
                   const std::vector<DepthRange>* near_far = nullptr);
/// @brief Moving lights (§4.5.3: "surface normals ... could allow the user to move lights over the
/// object"): as extractInto, but the drawn intersection is re-shaded from its stored normal with a
/// parallel light from unit direction `light` (world, towards the light) by shadeIntensityLight,
/// with the buffer's shading and depth cue; no ray is re-cast. cam: the buffer's camera.
void extractRelit(const IntersectionBuffer& buf, const Camera& cam, const std::vector<DepthRange>* near_far,
                  const std::vector<Vec3>& colours, const Vec3& light, Image& out, ExtractStats* stats = nullptr);
/// @brief Dnear / Dfar of every pixel (the scan-converted planes). Orthographic cameras use the
/// plane equations incrementally across the image (the ray origins are an affine function of the
/// pixel); render() with planes uses the same buffers, so both see identical ranges.
std::vector<DepthRange> depthBuffers(const Camera& cam, const std::vector<Plane>& planes, double max_depth);
/// @brief extractImage into an existing image of the buffer's size with depth (reused frame).
/// near_far: null = no cut (the first intersection).
void extractInto(const IntersectionBuffer& buf, const std::vector<DepthRange>* near_far, const std::vector<Vec3>& colours,
                 Image& out, ExtractStats* stats = nullptr);
/// @brief The same comparisons writing only the stored intensity (0 for no surface) of every
/// pixel to out[width·height]: the display frame of the thesis' intersection buffer.
void extractIntensity(const IntersectionBuffer& buf, const std::vector<DepthRange>* near_far, float* out,
                      ExtractStats* stats = nullptr);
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

// --- voxel shading methods (§4.2–4.3) -----------------------------------------------------------

/// contextual (§4.3.5, normal-based contextual shading): the entered face's normal tilted by the
/// configuration across each of its four edges — per tangent axis u, state(+u) − state(−u) with
/// state +1 where the surface falls away (the neighbour in the layer is outside), 0 where the
/// neighbouring face is coplanar, −1 where it rises (the neighbour in front is inside): 5 × 5 =
/// 25 orientations, N ∝ n + ½ Σ g_u e_u (a 1:1 voxel staircase gives 45°).
enum class VoxelNormal { depth, zgradient, constant, grey6, grey26, adaptive, contextual };
enum class ZDiff { central, forward, backward };
enum class VoxelCast { voxel, sample };

struct VoxelOptions {
  double threshold = 0;
  VoxelNormal normal = VoxelNormal::grey6;
  ZDiff zdiff = ZDiff::central;
  VoxelCast cast = VoxelCast::voxel;  ///< Höhne (every voxel, exact faces) or Tuy & Tuy (samples)
  double step = 0.5;                  ///< sample interval, voxels (cast = sample)
  Shading shading;
  int tile = 16;
};

struct VoxelStats {
  uint64_t rays = 0, voxels_visited = 0, hit_pixels = 0, normals = 0;
  VoxelStats& operator+=(const VoxelStats& o);
};

/// @brief First-voxel ray casting then the chosen voxel shading method.
RenderResult renderVoxels(const Volume<float>& vol, const Camera& cam, const VoxelOptions& opt,
                          VoxelStats* stats = nullptr);

}  // namespace voxlab::dsr
