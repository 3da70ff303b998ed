// Deterministic white noise and trilinearly upsampled noise: the saddle-heavy fields on which
// ambiguity handling and topological correctness are tested ("where methods fail").
#pragma once

#include <cstdint>

#include "core/volume.h"

namespace voxlab::sources {

/// @brief Uniform noise in [0, 1) from std::mt19937(seed), generated x fastest. With
/// upsample = u > 1 the noise is drawn on a coarse grid of ceil((n - 1) / u) + 1 points per
/// axis and trilinearly interpolated, so features are about u voxels wide.
Volume<float> noiseVolume(int64_t nx, int64_t ny, int64_t nz, uint32_t seed, int upsample = 1, Vec3 spacing = {1, 1, 1},
                          Vec3 origin = {0, 0, 0});

}  // namespace voxlab::sources
