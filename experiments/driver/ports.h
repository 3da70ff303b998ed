// Static port binding: what every input of every step connects to, decided from the config
// alone, so `check` rejects (at file:line:col) a binding that would fail every point, and
// resolved.yaml records the inputs bound by a documented default.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

#include "config.h"

namespace voxlab::driver {

/// Errors for bindings that fail when the points run: a mode-required input left unnamed
/// without a default, a required input with nothing of its kind before it, a `dataset`
/// reference whose dataset is of the wrong kind. Checked per distinct dataset and parameter
/// set of the sweep.
void checkPortBindings(const Config& c, Diagnostics& diags);

/// The unnamed inputs of step `index` that bind by default, port -> the reference they bind
/// for the config's first dataset ("dataset", "<label>.<port>"), e.g. {field: dataset}.
YAML::Node defaultBindingsNode(const Config& c, size_t index);

}  // namespace voxlab::driver
