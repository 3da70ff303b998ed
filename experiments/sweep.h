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
  std::string dataset;
  std::vector<std::pair<std::string, ParamValue>> values;  ///< axis key -> value (not "dataset")
  std::string id() const;                                   ///< "p0007"
  const ParamValue* value(const std::string& key) const;
};

std::vector<SweepPoint> expandSweep(const Config& c);

}  // namespace voxlab::driver
