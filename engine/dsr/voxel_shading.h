// Voxel shading methods (thesis §4.2–4.3), the methods direct surface rendering is compared with.
// renderVoxels: ray casting to the first voxel >= τ (Höhne et al.:
// every voxel the ray passes, cuberille voxels [i ± ½]; or Tuy & Tuy: samples every `step`
// voxels, nearest voxel), then the pixel's normal from: nothing (depth only, §4.3.2), the
// Z-buffer gradient (§4.3.3: central, forward or backward differences of the hit points of
// neighbouring pixels), the hit voxel face (constant shading, §4.3.4), grey-level gradients from
#pragma once

#include <cstdint>

#include "dsr/shading.h"

namespace voxlab::dsr {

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
