// Image comparisons shared by the volume rendering tests.
#pragma once

#include <cstring>
#include <string>

#include "core/image.h"
#include "metrics/image_error.h"

namespace voxlab::testutil {

/// The thesis's hydrogen field in ../shared/data (tests skip or fall back when it is absent).
inline std::string hydrogenPath() { return std::string(VOXLAB_SHARED_DATA) + "/volumes/hydrogen.nrrd"; }

/// Same size, channels and float bytes.
inline bool sameBytes(const Image& a, const Image& b) {
  if (a.width() != b.width() || a.height() != b.height() || a.channels() != b.channels()) return false;
  for (int y = 0; y < a.height(); ++y)
    if (std::memcmp(a.pixel(0, y), b.pixel(0, y), sizeof(float) * size_t(a.channels() * a.width())) != 0) return false;
  return true;
}

/// Largest channel difference (all channels).
inline double maxDiff(const Image& a, const Image& b) { return compareImages(a, b, true).max_abs; }

}  // namespace voxlab::testutil
