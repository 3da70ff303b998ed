#include "columns.h"

#include <algorithm>

#include "config.h"

namespace voxlab::driver {

std::vector<std::string> axisColumns(const Config& c) {
  std::vector<std::string> out;
  for (const Axis* a : c.axes())
    if (a->key != "dataset") out.push_back(a->key);
  return out;
}

namespace {
void addStep(std::vector<std::string>& out, const std::string& label, const StageInfo& info) {
  auto add = [&](const std::string& n) {
    std::string col = label + "." + n;
    if (std::find(out.begin(), out.end(), col) == out.end()) out.push_back(col);
  };
  add("time_ms");
  if (info.builds) add("build_ms");
  for (const auto& t : info.timings) add(t.name);
  for (const auto& t : info.counters) add(t.name);
  for (const auto& t : info.metrics) add(t.name);
}
}  // namespace

std::vector<std::string> runColumns(const Config& c) {
  std::vector<std::string> out = runKeyColumns();
  for (const auto& a : axisColumns(c)) out.push_back(a);
  // All datasets share the "source." columns: one row has one dataset.
  for (const auto& d : c.datasets)
    if (d.step.info) addStep(out, "source", *d.step.info);
  for (const auto& s : c.steps)
    if (s.info) addStep(out, s.label, *s.info);
  out.push_back("total_ms");
  for (const auto& p : runProvenanceColumns()) out.push_back(p);
  return out;
}

bool isTimingColumn(const std::string& col) {
  return col.size() > 3 && col.compare(col.size() - 3, 3, "_ms") == 0;
}

bool isVolatileColumn(const std::string& col) {
  const auto& p = runProvenanceColumns();
  return isTimingColumn(col) || std::find(p.begin(), p.end(), col) != p.end();
}

std::string timingStatColumn(const std::string& col, const std::string& stat) {
  return col.substr(0, col.size() - 3) + "_" + stat + "_ms";
}

std::vector<std::string> summaryColumns(const Config& c) {
  std::vector<std::string> out = {"point", "status", "repeats_ok", "message", "dataset"};
  for (const auto& a : axisColumns(c)) out.push_back(a);
  const auto runs = runColumns(c);
  for (size_t i = runKeyColumns().size() + axisColumns(c).size(); i < runs.size(); ++i) {
    if (isVolatileColumn(runs[i]) && !isTimingColumn(runs[i])) continue;
    if (isTimingColumn(runs[i])) {
      for (const char* s : {"median", "min", "max", "mad"}) out.push_back(timingStatColumn(runs[i], s));
    } else {
      out.push_back(runs[i]);
    }
  }
  return out;
}

}  // namespace voxlab::driver
