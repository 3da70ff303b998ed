// The config loader's internals, shared by its files: config.cpp (the loading phases),
// config_params.cpp (stage parameters), config_overrides.cpp (quick: and --set),
// config_outputs.cpp (outputs, charts, tables) and config_resolved.cpp (resolved.yaml).
#pragma once

#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "config.h"

namespace voxlab::driver::config_internal {

/// Everything the loader needs to locate a node in its source.
class Loader {
 public:
  Loader(std::string path, Diagnostics& d) : path_(std::move(path)), diags_(d) {}

  SourceLoc loc(const YAML::Node& n) const {
    for (const auto& [node, where] : overrides_)
      if (node.is(n)) return where;
    if (!n.IsDefined() || n.Mark().is_null()) return {path_, 0, 0};
    return {path_, n.Mark().line + 1, n.Mark().column + 1};
  }
  void error(const YAML::Node& n, const std::string& msg) { diags_.error(loc(n), msg); }
  void warning(const YAML::Node& n, const std::string& msg) { diags_.warning(loc(n), msg); }
  Diagnostics& diags() { return diags_; }
  const std::string& path() const { return path_; }

  void addOverride(const YAML::Node& n, SourceLoc where) {
    overrides_.push_back({n, where});
    if (n.IsSequence() || n.IsMap())
      for (auto it = n.begin(); it != n.end(); ++it) addOverride(n.IsMap() ? it->second : *it, where);
  }

  /// Reports keys of map `n` that are not in `known`, with a hint.
  void checkKeys(const YAML::Node& n, const std::vector<std::string>& known, const std::string& what) {
    if (!n.IsMap()) return;
    for (auto it = n.begin(); it != n.end(); ++it) {
      std::string k = it->first.Scalar();
      if (std::find(known.begin(), known.end(), k) == known.end())
        error(it->first, "unknown key '" + k + "' in " + what + didYouMean(k, known));
    }
  }

  std::optional<std::string> scalar(const YAML::Node& n, const std::string& what) {
    if (!n.IsScalar()) {
      error(n, what + ": expected a string");
      return std::nullopt;
    }
    return n.Scalar();
  }

 private:
  std::string path_;
  Diagnostics& diags_;
  std::vector<std::pair<YAML::Node, SourceLoc>> overrides_;
};

// --- config_params.cpp: values and stage parameters
std::string dumpNode(const YAML::Node& n);
bool asDouble(const YAML::Node& n, double& out);
bool asInt(const YAML::Node& n, int64_t& out);
/// A node's value as an error message shows it ("'abc'", "a list of 3", "a map").
std::string describeNode(const YAML::Node& n);
/// `n` as a value of parameter `s` (type, range and length checked); errors name `ctx`.
std::optional<ParamValue> convertParam(Loader& L, const ParamSpec& s, const YAML::Node& n, const std::string& ctx);
std::vector<std::string> paramNames(const StageInfo& info);
/// Reads stage + params of a step or dataset node into `out`.
bool readStep(Loader& L, const YAML::Node& n, StepConfig& out, bool is_dataset);

// --- config_overrides.cpp
/// Applies `quick:` (with --quick) and then every --set to the document, before it is read.
void applyOverrides(Loader& L, YAML::Node root, const LoadOptions& opts);

// --- config_outputs.cpp
/// Checks that a node names a column of the run.
class ColumnCheck {
 public:
  ColumnCheck(Loader& L, const YAML::Node& root, std::vector<std::string> columns)
      : L_(L), root_(root), columns_(std::move(columns)) {}
  /// The column `n` names ("" when it names none), with an error at `n` naming `what`.
  std::string operator()(const YAML::Node& n, const std::string& what) const;
  bool known(const std::string& column) const;
  const std::vector<std::string>& columns() const { return columns_; }

 private:
  Loader& L_;
  const YAML::Node& root_;
  std::vector<std::string> columns_;
};
/// `outputs:` (meshes, images, volumes, charts) into `c`.
void readOutputs(Loader& L, const YAML::Node& o, const ColumnCheck& checkColumn, Config& c);
/// `tables:` into `c.tables`.
void readTables(Loader& L, const YAML::Node& ts, const ColumnCheck& checkColumn, Config& c);

// --- config.cpp
/// Names that become file names in the run folder (datasets, step labels, tables, charts).
void checkFileName(Loader& L, const YAML::Node& at, const std::string& what, const std::string& name);

}  // namespace voxlab::driver::config_internal
