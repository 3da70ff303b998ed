// `voxlab compare RUN_A RUN_B`: the regression check between two run directories. Points are
// matched by their sweep axes (dataset + swept keys), not by their index; counters and metrics
// must be equal, or within the relative tolerance their column declares; timings are reported as
// ratios B/A with their spread, never as drift.
#pragma once

#include <map>
#include <string>

#include "csv.h"

namespace voxlab::driver {

struct CompareOptions {
  /// column ("<label>.<name>") -> relative tolerance; overrides what the stage schema declares
  std::map<std::string, double> tolerances;
  size_t max_listed = 40;  ///< drift lines listed in the Markdown (all of them go to the CSV)
};

struct CompareResult {
  size_t matched = 0;  ///< points present in both runs
  size_t drifts = 0;   ///< values outside tolerance, missing points or columns, status changes
  std::string markdown;
  CsvTable csv;  ///< kind,point,column,a,b,tolerance,ratio,ratio_low,ratio_high,verdict
};

/// @brief Compares the summary.csv of two run directories (their config.yaml gives the axes
/// and the columns' tolerances). Throws InputError when a directory is not a run or the two
/// runs do not share their axes.
CompareResult compareRuns(const std::string& dir_a, const std::string& dir_b, const CompareOptions& opts = {});

/// Relative difference test used for declared tolerances: |a-b| <= tol * max(|a|, |b|).
bool withinTolerance(double a, double b, double tol);

}  // namespace voxlab::driver
