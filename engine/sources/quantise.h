// Quantisation to 8 bits: the pre-processing step of thesis §2.5.2 that makes data "fully
// indexed" (n = 256, gamma = 1): "For each V_ijk in [r, s], each V'_ijk in the new 8 bit data is
// given by V'_ijk = g(V_ijk) where g : [r, s] -> {0, ..., 255} and r, s are real."
// The thesis leaves g unspecified beyond its domain and range; voxlab uses the linear map with
// rounding, g(v) = round(255 (v - r) / (s - r)), clamping values outside [r, s].
#pragma once

#include <cstdint>
#include <limits>

#include "core/field.h"
#include "core/volume.h"

namespace voxlab::sources {

/// @brief The interval [r, s] mapped linearly onto [0, 255]: byte = 255 (v - r) / (s - r)
/// (before rounding and clamping).
struct QuantiseMap {
  double r = 0, s = 255;

  /// @brief Slope of the map, 255 / (s - r).
  double scale() const { return 255.0 / (s - r); }
  /// @brief Intercept of the map, -255 r / (s - r).
  double offset() const { return -255.0 * r / (s - r); }
  /// @brief A threshold in data units mapped to byte units: tau8 = 255 (tau - r) / (s - r).
  /// Not rounded or clamped, so a surface f = tau of the original data corresponds to the
  /// surface f8 = tau8 of the (unquantised) affine image.
  double toByte(double tau) const { return 255.0 * (tau - r) / (s - r); }
  /// @brief Inverse of toByte: a byte-unit threshold back in data units.
  double fromByte(double tau8) const { return r + tau8 * (s - r) / 255.0; }
  /// @brief g itself: round(255 (v - r) / (s - r)) with v clamped to [r, s].
  uint8_t apply(double v) const;
};

/// @brief Quantises a volume to uint8 with g(v) = round(255 (clamp(v, r, s) - r) / (s - r))
/// (thesis §2.5.2), so r -> 0 and s -> 255. Parallel over z slices (deterministic).
/// @param v input volume of any voxel type; spacing and origin are kept.
/// @param r lower end of the interval; NaN (default) selects the data minimum.
/// @param s upper end; NaN (default) selects the data maximum.
/// @param used if not null, receives the interval actually used (for mapping thresholds with
///        QuantiseMap::toByte and fields with quantiseField).
/// Throws InputError when r > s, when either is infinite, or when the data contain NaN. When
/// r == s (e.g. constant data) values <= r map to 0 and values > r to 255.
Volume<uint8_t> quantise(const AnyVolume& v, double r = std::numeric_limits<double>::quiet_NaN(),
                         double s = std::numeric_limits<double>::quiet_NaN(), QuantiseMap* used = nullptr);

/// @brief The analytic field in byte units, affineField(f, 255/(s - r), -255 r/(s - r)): its
/// value is the unrounded, unclamped quantised value, and distanceToSurface(p, tau8) measures
/// against the original surface f = map.fromByte(tau8). Requires r < s.
FieldPtr quantiseField(FieldPtr f, const QuantiseMap& map);

}  // namespace voxlab::sources
