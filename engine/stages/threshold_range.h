// The warning every thresholded stage gives when its threshold lies outside the data: the
// result (an empty surface, a blank image) is then what the data says, but rarely what was meant.
#pragma once

#include <cstdio>
#include <string>

#include "core/stage.h"

namespace voxlab {

/// Warns when tau is outside [lo, hi]; `consequence` says what the stage produces then.
inline void warnThresholdRange(StageContext& ctx, double tau, double lo, double hi, const char* consequence) {
  if (tau >= lo && tau <= hi) return;
  char buf[200];
  std::snprintf(buf, sizeof buf, "threshold %g is outside the data range [%g, %g]: %s", tau, lo, hi, consequence);
  ctx.warn(buf);
}

}  // namespace voxlab
