// Check-time validation of the files a config reads (voxlab check): every source's files exist
// and their headers parse (dims, type, spacing, orientation), raw slice patterns are sane, RT
// Structure Set ROIs exist; and the header facts resolved.yaml records.
#pragma once

#include <yaml-cpp/yaml.h>

#include "config.h"
#include "diagnostics.h"

namespace voxlab::driver {

/// @brief Runs the input probe (StageInfo::probe) of every dataset and step, once for each
/// distinct parameter set the sweep gives it. A failure is an error at the config key that
/// names the file: the sweep axis that set `path`, else the `path` parameter, else the step.
void checkInputs(const Config& c, Diagnostics& diags);

/// @brief The header facts of every file source (dims, type, spacing, the file's and the
/// canonical index-to-world), per dataset or step label and, when a sweep changes them, per
/// path. Sources whose probe fails are left out: the run reports them per point.
YAML::Node inputFactsNode(const Config& c);

}  // namespace voxlab::driver
