// The stable CSV columns of an experiment, derived from its config and the stage schemas
// (documented in README "Result columns").
#pragma once

#include <string>
#include <vector>

namespace voxlab::driver {

struct Config;

/// Leading identification columns of runs.csv.
inline const std::vector<std::string>& runKeyColumns() {
  static const std::vector<std::string> k = {"point", "repeat", "status", "message", "dataset"};
  return k;
}
/// Every runs.csv column in order: keys, swept parameters, then per step "<label>.<column>".
std::vector<std::string> runColumns(const Config& c);
/// The swept-parameter columns (without "dataset").
std::vector<std::string> axisColumns(const Config& c);
/// Timing columns end in "_ms"; they are excluded from determinism comparisons.
bool isTimingColumn(const std::string& col);
/// "mc.extract_ms" -> "mc.extract_<stat>_ms".
std::string timingStatColumn(const std::string& col, const std::string& stat);
/// summary.csv columns.
std::vector<std::string> summaryColumns(const Config& c);

}  // namespace voxlab::driver
