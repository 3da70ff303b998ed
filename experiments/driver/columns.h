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

/// The runs-level column of a summary column ("mc.extract_median_ms" -> "mc.extract_ms"),
/// and the statistic it holds in @p stat ("median"; empty for non-timing columns).
std::string runColumnOf(const std::string& summary_column, std::string* stat = nullptr);
/// Unit of a column from the naming convention: ms, bytes, %, s, world units, voxels; "" if none.
std::string columnUnit(const std::string& col);
/// A reader's label of a (runs- or summary-level) column: the first clause of the stage
/// schema's doc and the unit, e.g. "mc.extract_ms" -> "mc: extraction time (ms)". Falls back to
/// the column name when the schema has no doc for it.
std::string columnLabel(const Config& c, const std::string& col);
/// The schema's full doc of a column ("" when unknown), for tooltips.
std::string columnDoc(const Config& c, const std::string& col);

}  // namespace voxlab::driver
