// Cutting (thesis §4.5.3): the depth range a set of cutting planes leaves on a ray (eq. 4.15),
// scan-converted per pixel, and the intersection buffer (Figure 4.14): every ray cast once, all
// its surface intersections kept, so that a new set of planes (or a moving light) costs depth
// comparisons only. Direct surface rendering (direct.h) cuts with the same depth ranges.
#pragma once

#include <cstdint>
#include <vector>

#include "dsr/direct.h"
#include "dsr/shading.h"

namespace voxlab::dsr {

/// @brief The DepthRange (shading.h) a set of planes leaves on one ray, by eq. 4.15 and its rules.
DepthRange depthRange(const std::vector<Plane>& planes, const Ray& ray, double max_depth);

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
  Shading shading;                     ///< the shading the intensities were computed with (for relighting)
  double cue_front = 0, cue_span = 1;  ///< its depth cue range (depthCue)
  std::vector<uint32_t> offsets;       ///< width·height + 1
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
/// @brief As castBuffer on the densified box of a sparse volume, read through its slot table:
/// the same buffer and counters, no dense copy.
IntersectionBuffer castBuffer(const SparseCells& cells, const Camera& cam, const BufferOptions& opt,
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
void extractInto(const IntersectionBuffer& buf, const std::vector<DepthRange>* near_far,
                 const std::vector<Vec3>& colours, Image& out, ExtractStats* stats = nullptr);
/// @brief The same comparisons writing only the stored intensity (0 for no surface) of every
/// pixel to out[width·height]: the display frame of the thesis' intersection buffer.
void extractIntensity(const IntersectionBuffer& buf, const std::vector<DepthRange>* near_far, float* out,
                      ExtractStats* stats = nullptr);
}  // namespace voxlab::dsr
