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
/// Trailing columns of runs.csv: where and when each row was made (host name, "local" / "rank
/// R/N" / "shard K/N", UTC start time). Like timings they differ between runs; summary.csv
/// leaves them out.
inline const std::vector<std::string>& runProvenanceColumns() {
  static const std::vector<std::string> k = {"host", "worker", "started"};
  return k;
}
/// Every runs.csv column in order: keys, swept parameters, per step "<label>.<column>",
/// total_ms, then the provenance columns.
std::vector<std::string> runColumns(const Config& c);
/// The swept-parameter columns (without "dataset").
std::vector<std::string> axisColumns(const Config& c);
/// Timing columns end in "_ms"; they are excluded from determinism comparisons.
bool isTimingColumn(const std::string& col);
/// Timing or provenance: the columns that may differ between two runs of one config.
bool isVolatileColumn(const std::string& col);
/// "mc.extract_ms" -> "mc.extract_<stat>_ms".
std::string timingStatColumn(const std::string& col, const std::string& stat);
/// summary.csv columns.
std::vector<std::string> summaryColumns(const Config& c);

}  // namespace voxlab::driver
