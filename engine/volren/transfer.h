// Transfer functions for volume rendering (thesis §3.2.2 classification, §3.2.4 results): value
// ranges mapped to colour and opacity <r, g, b, alpha>, evaluated exactly or through a lookup
// table (the LUT of §3.2.2), optionally scaled by the gradient magnitude (§3.2.2, "opacity
// classification": high gradients at interfaces get high opacity).
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "core/volume.h"

namespace voxlab::volren {

/// @brief Straight (unassociated) colour and opacity, each in [0, 1].
struct RGBA {
  float r = 0, g = 0, b = 0, a = 0;
};

/// @brief A piecewise transfer function: a list of value ranges, each a constant colour (step)
/// or a linear ramp between two colours.
///
/// A range covers lo <= v < hi (half-open; use +/-infinity for open ends). Ranges added later
/// take precedence where they overlap; values covered by no range are transparent black.
class TransferFunction {
 public:
  struct Range {
    double lo = 0, hi = 0;
    RGBA at_lo, at_hi;  ///< equal for a step; linear ramp from at_lo (v = lo) to at_hi (v -> hi)
  };

  /// @brief Constant colour/opacity on [lo, hi). @throws InputError unless lo < hi (NaN-free)
  TransferFunction& addStep(double lo, double hi, RGBA c);
  /// @brief Linear ramp on [lo, hi) from c_lo at lo to c_hi at hi (finite lo < hi).
  TransferFunction& addRamp(double lo, double hi, RGBA c_lo, RGBA c_hi);

  /// @brief Opacity scaling by gradient magnitude (§3.2.2): alpha *= clamp((|g| - g_lo) /
  /// (g_hi - g_lo), 0, 1), |g| the central-difference gradient (eq. 3.3, value units per world
  /// unit) at the voxel. Applied only by classifyVoxels. @throws InputError unless g_lo < g_hi
  TransferFunction& setGradientScaling(double g_lo, double g_hi);
  void clearGradientScaling() { grad_enabled_ = false; }
  bool gradientScaling() const { return grad_enabled_; }
  /// @brief The gradient factor in [0, 1] for a gradient magnitude (1 when scaling is off).
  double gradientFactor(double grad_mag) const;

  /// @brief Exact evaluation at a value.
  RGBA evaluate(double v) const;
  const std::vector<Range>& ranges() const { return ranges_; }

 private:
  std::vector<Range> ranges_;
  bool grad_enabled_ = false;
  double g_lo_ = 0, g_hi_ = 1;
};

/// @brief A lookup table of a transfer function: n entries for the values lo + i * (hi - lo) /
/// (n - 1); lookup takes the nearest entry (values outside [lo, hi] clamp). For integer data
/// with lo, hi the integer range and n = hi - lo + 1 every entry is an exact evaluation.
class TransferLut {
 public:
  TransferLut() = default;
  /// @throws InputError unless n >= 2 and lo < hi
  TransferLut(const TransferFunction& tf, double lo, double hi, int n);
  RGBA lookup(double v) const;
  int size() const { return int(table_.size()); }

 private:
  std::vector<RGBA> table_;
  double lo_ = 0, inv_step_ = 1;
};

/// @brief The thesis' Hydrogen classification (§3.2.4, Figure 3.1), on 8-bit values:
/// v < 50 transparent; 50 <= v < 100 white, alpha 0.15; 100 <= v <= 200 red, alpha 0.15;
/// v > 200 blue, alpha 0.8. (The thesis says "between 100 and 200" and "above 200"; 200
/// itself is red here.) `scale` multiplies the thresholds for data in other units, e.g. 1/255
/// for a density in [0, 1] such as our hydrogen.nrrd (or quantise it to uint8 first).
TransferFunction hydrogenTF(double scale = 1.0);

/// @brief Linear map from the thesis' CT units to the data's values: the thesis range
/// [thesis_min, thesis_max] (its CThead runs -1117..2248, §3.2.4) goes to [data_min,
/// data_max]. The default assumes our CThead's 0..3272 covers the same span.
struct CtMapping {
  double thesis_min = -1117, thesis_max = 2248;
  double data_min = 0, data_max = 3272;
  double operator()(double thesis_value) const {
    return data_min + (thesis_value - thesis_min) * (data_max - data_min) / (thesis_max - thesis_min);
  }
};

/// @brief The thesis' CThead classification (§3.2.4, Figure 3.2) in thesis CT units, mapped
/// to data values with `map`: below -300 transparent; skin -300..50 colour (1, 0.79, 0.6)
/// alpha 0.12; bone 300..2248 white alpha 0.8 (upper end open); 50..300 transparent.
TransferFunction ctheadTF(const CtMapping& map = {});

/// @brief Pre-classification (§3.2.2 LUT loop, §3.2.3 "<r,g,b,alpha> at each data point is
/// calculated from the lookup table"): one RGBA per voxel, in the volume's linear order.
/// Integer volumes go through an exact TransferLut over their value range; float volumes use
/// evaluate(). With gradient scaling the alpha of each voxel is multiplied by its factor.
/// Parallel (TBB) and deterministic.
std::vector<RGBA> classifyVoxels(const AnyVolume& vol, const TransferFunction& tf);

/// @brief classifyVoxels one row at a time, without the volume of RGBA: row(j, k, rgba) for
/// every row of voxels (nx values, exactly classifyVoxels's), in parallel over z slabs; the rows
/// of one slab arrive in order of j from one thread.
void classifyRows(const AnyVolume& vol, const TransferFunction& tf,
                  const std::function<void(int64_t j, int64_t k, const RGBA* row)>& row);

}  // namespace voxlab::volren
