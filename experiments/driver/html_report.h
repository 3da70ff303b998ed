// `voxlab report RUN_DIR…` (also written at the end of every run): one self-contained
// index.html per run directory — config, machine, date, revision, the tables (sortable, units in
// the headers), the charts and image grids captioned with the sweep axes. Everything is inline
// (CSS, script, images as data URIs), so the file opens from the file system with no server.
#pragma once

#include <string>

#include "config.h"

namespace voxlab::driver {

struct HtmlReportOptions {
  /// Images beyond this many bytes of embedded data are linked relatively instead of inlined
  /// (image sequences of hundreds of frames would make the page unusably large).
  size_t embed_budget_bytes = size_t(24) << 20;
};

/// @brief Writes `<dir>/index.html` from the run's config.yaml, resolved.yaml, summary.csv,
/// tables, charts and images. Throws InputError when `dir` is not a run directory.
/// @return the path written
std::string writeHtmlReport(const std::string& dir, const HtmlReportOptions& opts = {});
/// @brief The effective config a run directory recorded (its config.yaml), with the path of the
/// config file it came from. Throws InputError when `dir` is not a run directory.
Config loadRunConfig(const std::string& dir);

/// Same, for a run whose config is already loaded (the end of `voxlab run` and `merge`).
std::string writeHtmlReport(const Config& c, const std::string& dir, const HtmlReportOptions& opts = {});

}  // namespace voxlab::driver
