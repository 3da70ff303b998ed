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
bool outputsSparse(const StageInfo& info) {
  for (const auto& o : info.outputs)
    if (o.kind == DataKind::Volume && o.storage != Storage::dense) return true;
  return false;
}

/// A config with a sparse producer may hand a sparse volume to any dense-only volume input; the
/// driver's conversion is then reported in the consumer's densify columns (on every such step,
/// so the columns do not depend on which dataset a point uses).
bool mayDensify(const Config& c, const StageInfo& info) {
  bool any = false;
  for (const auto& d : c.datasets) any |= d.step.info && outputsSparse(*d.step.info);
  for (const auto& s : c.steps) any |= s.info && outputsSparse(*s.info);
  if (!any) return false;
  for (const auto& in : info.inputs)
    if (in.kind == DataKind::Volume && in.storage == Storage::dense) return true;
  return false;
}

void addStep(std::vector<std::string>& out, const std::string& label, const StageInfo& info, bool densify) {
  auto add = [&](const std::string& n) {
    std::string col = label + "." + n;
    if (std::find(out.begin(), out.end(), col) == out.end()) out.push_back(col);
  };
  add("time_ms");
  if (info.builds) add("build_ms");
  if (densify) {
    add("densify_ms");
    add("densify_bytes");
  }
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
    if (d.step.info) addStep(out, "source", *d.step.info, mayDensify(c, *d.step.info));
  for (const auto& s : c.steps)
    if (s.info) addStep(out, s.label, *s.info, mayDensify(c, *s.info));
  out.push_back("total_ms");
  for (const auto& p : runProvenanceColumns()) out.push_back(p);
  return out;
}

bool isTimingColumn(const std::string& col) { return col.size() > 3 && col.compare(col.size() - 3, 3, "_ms") == 0; }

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

std::string runColumnOf(const std::string& col, std::string* stat) {
  if (stat) stat->clear();
  if (!isTimingColumn(col)) return col;
  const std::string stem = col.substr(0, col.size() - 3);
  for (const char* s : {"median", "min", "max", "mad"}) {
    const std::string suffix = std::string("_") + s;
    if (stem.size() > suffix.size() && stem.compare(stem.size() - suffix.size(), suffix.size(), suffix) == 0) {
      if (stat) *stat = s;
      return stem.substr(0, stem.size() - suffix.size()) + "_ms";
    }
  }
  return col;
}

namespace {
bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

/// The schema entry of a runs-level column, or null (implicit columns like time_ms).
const ColumnSpec* columnSpec(const Config& c, const std::string& col) {
  const size_t dot = col.find('.');
  if (dot == std::string::npos) return nullptr;
  const std::string label = col.substr(0, dot), name = col.substr(dot + 1);
  std::vector<const StageInfo*> infos;
  if (label == "source") {
    for (const auto& d : c.datasets) infos.push_back(d.step.info);
  } else if (const StepConfig* s = c.step(label)) {
    infos.push_back(s->info);
  }
  for (const StageInfo* info : infos) {
    if (!info) continue;
    for (const auto* cols : {&info->timings, &info->counters, &info->metrics})
      for (const auto& spec : *cols)
        if (spec.name == name) return &spec;
  }
  return nullptr;
}
}  // namespace

std::string columnUnit(const std::string& col) {
  const std::string c = runColumnOf(col);
  if (endsWith(c, "_ms")) return "ms";
  if (endsWith(c, "_bytes")) return "bytes";
  if (endsWith(c, "_percent")) return "%";
  if (endsWith(c, "_s")) return "s";
  if (endsWith(c, "_world")) return "world units";
  if (endsWith(c, "_voxels")) return "voxels";
  return "";
}

std::string columnDoc(const Config& c, const std::string& col) {
  const ColumnSpec* s = columnSpec(c, runColumnOf(col));
  return s ? s->doc : "";
}

std::string columnLabel(const Config& c, const std::string& col) {
  const std::string run = runColumnOf(col);
  const size_t dot = run.find('.');
  const std::string name = dot == std::string::npos ? run : run.substr(dot + 1);
  std::string text;
  if (name == "time_ms") text = dot == std::string::npos ? "total time" : "stage time";
  else if (name == "build_ms") text = "build time";
  else if (name == "densify_ms") text = "densify time";
  else if (name == "densify_bytes") text = "densified volume";
  else if (const ColumnSpec* s = columnSpec(c, run)) text = s->doc;
  if (text.empty()) text = name;
  // The first clause: docs go on with parentheses, semicolons and explanations.
  for (const char* stop : {" (", "; ", ", ", ": ", " — "}) {
    const size_t p = text.find(stop);
    if (p != std::string::npos && p > 0) text = text.substr(0, p);
  }
  if (text.size() > 60) {
    size_t cut = text.rfind(' ', 59);
    text = text.substr(0, cut == std::string::npos ? 59 : cut) + "…";
  }
  const std::string unit = columnUnit(run);
  if (!unit.empty() && text.find(unit) == std::string::npos) text += " (" + unit + ")";
  return (dot == std::string::npos || run.substr(0, dot) == "source" ? "" : run.substr(0, dot) + ": ") + text;
}

}  // namespace voxlab::driver
