// Image comparisons shared by the volume rendering tests.
#pragma once

#include <cstring>
#include <filesystem>
#include <string>
#include <variant>

#include "core/camera.h"
#include "core/image.h"
#include "core/volume.h"
#include "io/volume_io.h"
#include "metrics/image_error.h"
#include "sources/quantise.h"

namespace voxlab::testutil {

// What this file takes from the metrics (voxlab::metrics).
using metrics::compareImages;

/// The thesis's hydrogen field in ../shared/data (tests skip or fall back when it is absent).
inline std::string hydrogenPath() { return std::string(VOXLAB_SHARED_DATA) + "/volumes/hydrogen.nrrd"; }

/// Same size, channels and float bytes.
inline bool sameBytes(const Image& a, const Image& b) {
  if (a.width() != b.width() || a.height() != b.height() || a.channels() != b.channels()) return false;
  for (int y = 0; y < a.height(); ++y)
    if (std::memcmp(a.pixel(0, y), b.pixel(0, y), sizeof(float) * size_t(a.channels() * a.width())) != 0) return false;
  return true;
}

/// A camera at the thesis's angles framing the volume's world box.
inline Camera viewOf(const AnyVolume& v, Vec3 angles, int w, int h, Projection p = Projection::Orthographic,
                     double zoom = 1) {
  return std::visit(
      [&](const auto& vol) { return Camera::fromAngles(angles, vol.worldMin(), vol.worldMax(), w, h, p, 30, zoom); },
      v);
}

/// Hydrogen quantised to 8 bits over [0, 1] (§2.5.2) when the shared data is there, else `standIn()`.
template <class F>
AnyVolume hydrogen8BitOr(F standIn) {
  const std::string path = hydrogenPath();
  return std::filesystem::exists(path) ? AnyVolume(sources::quantise(io::readVolume(path), 0.0, 1.0))
                                       : AnyVolume(standIn());
}

/// Largest channel difference (all channels).
inline double maxDiff(const Image& a, const Image& b) { return compareImages(a, b, true).max_abs; }

}  // namespace voxlab::testutil
