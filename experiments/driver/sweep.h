// Sweep expansion: grid axes form a cartesian product (first axis outermost); each zip group's
// lists advance together as one axis, after the grid axes; the dataset axis defaults to every
// dataset, outermost. A list of length 1 in a zip group is broadcast.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "core/params.h"

namespace voxlab::driver {

struct Config;

struct SweepPoint {
  size_t index = 0;
  /// Digits of the point id: the sweep's size, at least 4, so that ids sort as numbers.
  int id_width = 4;
  std::string dataset;
  std::vector<std::pair<std::string, ParamValue>> values;  ///< axis key -> value (not "dataset")
  std::string id() const;                                  ///< "p0007" (p00007 past 9,999 points)
  const ParamValue* value(const std::string& key) const;
};

std::vector<SweepPoint> expandSweep(const Config& c);

struct StepConfig;
/// The step's params with this point's sweep values applied ("<label>.<param>" axes; step
/// labels and dataset names are distinct, so a key names exactly one of them).
/// `current`: s is the point's own dataset, which "dataset.<param>" axes address.
Params paramsAt(const StepConfig& s, const SweepPoint& p, bool current = false);

}  // namespace voxlab::driver
