// Analytic scalar fields: the exact functions behind the procedural sources, so metrics can
// measure an extracted surface or a rendered image against the truth.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "core/vec.h"

namespace voxlab {

/// @brief f : R^3 -> R in world coordinates; the inside is f > tau (thesis eq. 2.3).
class AnalyticField {
 public:
  virtual ~AnalyticField() = default;
  virtual std::string name() const = 0;
  virtual double value(const Vec3& p_world) const = 0;
  /// Exact gradient where known; the default is a central difference with step 1e-5.
  virtual Vec3 gradient(const Vec3& p_world) const;
  /// @brief Unsigned world distance from p to the surface f = tau.
  /// Exact for the simple shapes; the default projects p onto the surface by Newton steps
  /// along the gradient (accurate to second order near the surface, which is where
  /// extracted vertices lie) and returns |p - projection|.
  virtual double distanceToSurface(const Vec3& p_world, double tau) const;
  /// True when distanceToSurface is exact rather than the Newton projection.
  virtual bool exactDistance() const { return false; }
};

using FieldPtr = std::shared_ptr<const AnalyticField>;

/// f' = scale * f + offset (what source.quantise does to a field); distances map tau back.
FieldPtr affineField(FieldPtr inner, double scale, double offset);

}  // namespace voxlab
