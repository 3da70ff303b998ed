#include "config.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "columns.h"
#include "config_internal.h"
#include "ports.h"

namespace voxlab::driver {

const DatasetConfig* Config::dataset(const std::string& name) const {
  for (const auto& d : datasets)
    if (d.name == name) return &d;
  return nullptr;
}
std::vector<const Axis*> Config::axes() const {
  std::vector<const Axis*> out;
  for (const auto& a : grid) out.push_back(&a);
  for (const auto& g : zips)
    for (const auto& a : g) out.push_back(&a);
  return out;
}

const StepConfig* Config::step(const std::string& label) const {
  for (const auto& s : steps)
    if (s.label == label) return &s;
  return nullptr;
}

namespace config_internal {

/// Reports the second and later occurrences of a key in any map of the document: yaml-cpp keeps
/// both and every lookup returns the first, so a repeated dataset or parameter would silently
/// never be used. `budget` bounds the walk (aliases can make a small document a huge tree).
void checkDuplicateKeys(Loader& L, const YAML::Node& n, int depth, int64_t& budget) {
  if (depth > 256 || --budget < 0) return;
  if (n.IsMap()) {
    std::map<std::string, SourceLoc> seen;
    for (auto it = n.begin(); it != n.end(); ++it) {
      const std::string k = it->first.IsScalar() ? it->first.Scalar() : dumpNode(it->first);
      const SourceLoc where = L.loc(it->first);
      auto [first, fresh] = seen.emplace(k, where);
      if (!fresh)
        L.error(it->first, "duplicate key '" + k + "' (first given at line " + std::to_string(first->second.line) +
                               ", column " + std::to_string(first->second.column) + "); each key may appear once");
      checkDuplicateKeys(L, it->second, depth + 1, budget);
    }
  } else if (n.IsSequence()) {
    for (const auto& e : n) checkDuplicateKeys(L, e, depth + 1, budget);
  }
}

/// Names that become file names in the run folder (datasets, step labels, tables, charts):
/// letters, digits, '_', '-', '.', not starting with '.', so none can leave the folder or hide.
void checkFileName(Loader& L, const YAML::Node& at, const std::string& what, const std::string& name) {
  static const std::regex ok("[A-Za-z0-9_-][A-Za-z0-9_.-]*");
  if (!std::regex_match(name, ok))
    L.error(at, what + " '" + name.substr(0, 80) + (name.size() > 80 ? "..." : "") +
                    "' may use only letters, digits, '_', '-' and '.' (not first): it names files in the run folder");
}

/// Datasets may derive from other datasets; a chain that comes back to where it started would
/// recurse without end when the run resolves it, so it is an error at the input that closes it.
void checkDatasetCycles(const Config& c, Diagnostics& diags) {
  std::map<std::string, int> state;  // 0 unvisited, 1 on the current path, 2 done
  std::vector<std::string> path;
  std::function<void(const DatasetConfig&)> visit = [&](const DatasetConfig& d) {
    state[d.name] = 1;
    path.push_back(d.name);
    for (const auto& r : d.step.inputs) {
      const std::string ref = r.ref.substr(0, r.ref.find('.'));
      const DatasetConfig* next = ref == "dataset" ? &d : c.dataset(ref);
      if (!next) continue;
      if (state[next->name] == 1) {
        std::string chain;
        for (auto it = std::find(path.begin(), path.end(), next->name); it != path.end(); ++it) chain += *it + " -> ";
        diags.error(r.loc, "dataset '" + d.name + "': input '" + r.port + "' makes a cycle of datasets (" + chain +
                               next->name + "); a dataset may derive only from other datasets");
      } else if (state[next->name] == 0) {
        visit(*next);
      }
    }
    path.pop_back();
    state[d.name] = 2;
  };
  for (const auto& d : c.datasets)
    if (state[d.name] == 0) visit(d);
}

}  // namespace config_internal

namespace {

using namespace config_internal;

const std::vector<std::string> kTopKeys = {"experiment", "title",   "description", "datasets", "steps", "sweep",
                                           "repeats",    "warmups", "outputs",     "tables",   "quick"};
const std::vector<std::string> kSweepKeys = {"grid", "zip"};

/// A relative file parameter joined to `base` (lexically: `..` and `.` folded, nothing read
/// from the file system); absolute and empty values unchanged.
std::string resolveFile(const std::filesystem::path& base, const std::string& value) {
  if (value.empty() || base.empty()) return value;
  const std::filesystem::path p(value);
  if (p.is_absolute()) return value;
  return (base / p).lexically_normal().string();
}

/// Whether `param` of the stage behind `s` is a file parameter.
bool isFileParam(const StepConfig& s, const std::string& param) {
  const ParamSpec* spec = s.info ? s.info->param(param) : nullptr;
  return spec && spec->is_file;
}

/// Every relative file parameter of the datasets, steps and sweep axes, resolved against
/// `base` once here, so whatever reads a path later (the stages, check-time checks of the
/// inputs, resolved.yaml, the CSV axis columns) sees the same resolved value. Values given with
/// --set were typed in a shell and stay relative to the working directory.
void resolveFileParams(Config& c, const std::filesystem::path& base, const std::vector<std::string>& sets) {
  std::set<std::string> typed;  // keys given with --set
  for (const auto& s : sets) typed.insert(s.substr(0, s.find('=')));
  auto resolveStep = [&](StepConfig& s, bool is_dataset) {
    for (const auto& spec : s.info->params) {
      if (!spec.is_file || typed.count(s.label + "." + spec.name) ||
          (is_dataset && typed.count("dataset." + spec.name)))
        continue;
      if (const auto* v = std::get_if<std::string>(&s.params.raw(spec.name)))
        s.params.set(spec.name, ParamValue(resolveFile(base, *v)));
    }
  };
  for (auto& d : c.datasets) resolveStep(d.step, true);
  for (auto& s : c.steps) resolveStep(s, false);
  auto resolveAxis = [&](Axis& a) {
    if (typed.count(a.key)) return;
    bool file = false;
    if (a.current_dataset)
      for (const auto& d : c.datasets) file = file || isFileParam(d.step, a.param);
    else if (a.target_is_dataset) file = c.dataset(a.target) && isFileParam(c.dataset(a.target)->step, a.param);
    else file = c.step(a.target) && isFileParam(*c.step(a.target), a.param);
    if (!file) return;
    for (auto& v : a.values)
      if (const auto* str = std::get_if<std::string>(&v)) v = ParamValue(resolveFile(base, *str));
  };
  for (auto& a : c.grid) resolveAxis(a);
  for (auto& g : c.zips)
    for (auto& a : g) resolveAxis(a);
}

/// The document, or nullopt with an error when it is not YAML or not a map at the top.
std::optional<YAML::Node> parseDocument(const std::string& text, const std::string& path, Diagnostics& diags) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    diags.error({path, e.mark.line + 1, e.mark.column + 1}, "malformed YAML: " + e.msg);
    return std::nullopt;
  }
  if (!root.IsMap()) {
    diags.error({path, 1, 1}, "expected a map of experiment settings at the top level");
    return std::nullopt;
  }
  return root;
}

/// `experiment` (the run's id), `title` and `description`.
void readExperiment(Loader& L, const YAML::Node& root, Config& c) {
  Diagnostics& diags = L.diags();
  const std::string& path = L.path();
  if (const YAML::Node e = root["experiment"]) {
    if (auto s = L.scalar(e, "experiment")) {
      c.experiment = *s;
      static const std::regex ok("[A-Za-z0-9_][A-Za-z0-9_./-]*");
      if (!std::regex_match(c.experiment, ok) || c.experiment.find("..") != std::string::npos)
        L.error(e, "experiment id '" + c.experiment + "' may use only letters, digits, '_', '-', '.' and '/'");
    }
  } else {
    diags.error({path, 1, 1},
                "missing required key 'experiment' (the id that names the run folder runs/<experiment>/)");
  }
  if (const YAML::Node t = root["title"]) c.title = t.IsScalar() ? t.Scalar() : "";
  if (const YAML::Node t = root["description"]) c.description = t.IsScalar() ? t.Scalar() : "";
}

/// `datasets`: each a source stage producing a volume, a mesh or contours.
void readDatasets(Loader& L, const YAML::Node& root, Config& c) {
  Diagnostics& diags = L.diags();
  const std::string& path = L.path();
  if (const YAML::Node ds = root["datasets"]) {
    if (!ds.IsMap()) {
      L.error(ds, "'datasets' must be a map of name: {stage, params}");
    } else {
      for (auto it = ds.begin(); it != ds.end(); ++it) {
        DatasetConfig d;
        d.name = it->first.Scalar();
        d.step.label = d.name;
        checkFileName(L, it->first, "dataset name", d.name);
        if (readStep(L, it->second, d.step, true)) {
          if (!d.step.info->datasetOutput())
            L.error(it->second["stage"], "dataset '" + d.name + "': stage '" + d.step.stage +
                                             "' does not produce a volume, a mesh or contours");
        }
        c.datasets.push_back(std::move(d));
      }
    }
  }
  if (c.datasets.empty() && !diags.hasErrors())
    diags.error({path, 1, 1}, "missing required key 'datasets' (at least one source, e.g. source.sphere)");
}

/// `steps`, each with a label unique among the datasets and steps; returns all those labels.
std::set<std::string> readSteps(Loader& L, const YAML::Node& root, Config& c) {
  std::set<std::string> labels;
  for (const auto& d : c.datasets) labels.insert(d.name);
  if (const YAML::Node st = root["steps"]) {
    if (!st.IsSequence()) {
      L.error(st, "'steps' must be a list of {stage, label, params, inputs}");
    } else {
      for (size_t i = 0; i < st.size(); ++i) {
        StepConfig s;
        const YAML::Node n = st[i];
        if (!readStep(L, n, s, false)) {
          if (!s.label.empty()) labels.insert(s.label);
          c.steps.push_back(std::move(s));
          continue;
        }
        checkFileName(L, n["label"] ? n["label"] : n, "step label", s.label);
        if (labels.count(s.label) || s.label == "dataset" || s.label == "source")
          L.error(n["label"] ? n["label"] : n,
                  "step label '" + s.label + "' is already used; give this step a unique 'label'");
        labels.insert(s.label);
        c.steps.push_back(std::move(s));
      }
    }
  }

  return labels;
}

/// The inputs of step `index` (or of a dataset): each reference names a dataset or an earlier
/// step, and an output of the kind the port takes.
void checkInputs(const Config& c, const StepConfig& s, size_t index, bool is_dataset, Diagnostics& diags) {
  if (!s.info) return;
  for (const auto& r : s.inputs) {
    const PortSpec* port = s.info->input(r.port);
    auto dot = r.ref.find('.');
    std::string ref = r.ref.substr(0, dot);
    std::vector<std::string> known = {"dataset"};
    for (const auto& d : c.datasets) known.push_back(d.name);
    if (!is_dataset)
      for (size_t j = 0; j < index; ++j) known.push_back(c.steps[j].label);
    if (std::find(known.begin(), known.end(), ref) == known.end() || (is_dataset && ref == s.label)) {
      diags.error(r.loc, "stage '" + s.stage + "': input '" + r.port + "' refers to '" + r.ref +
                             "', which is not a dataset or an earlier step" + didYouMean(ref, known));
      continue;
    }
    if (ref == "dataset" || c.dataset(ref)) {
      // A dataset's kind is that of its stage's first volume/mesh/contours output ("dataset"
      // itself may be any of the datasets, so it is checked when the point runs).
      const DatasetConfig* dc = ref == "dataset" ? nullptr : c.dataset(ref);
      if (dc && dc->step.info) {
        const PortSpec* out = dc->step.info->datasetOutput();
        const DataKind k = out ? out->kind : DataKind::Volume;
        bool ok = k == port->kind || (k == DataKind::Volume && port->kind == DataKind::Field);
        if (!ok)
          diags.error(r.loc, "stage '" + s.stage + "': input '" + r.port + "' expects a " + dataKindName(port->kind) +
                                 ", but '" + r.ref + "' is a " + dataKindName(k));
      }
      continue;
    }
    const StepConfig* src = c.step(ref);
    if (!src || !src->info) continue;
    bool match = false;
    for (const auto& o : src->info->outputs)
      if ((dot == std::string::npos || o.name == r.ref.substr(dot + 1)) &&
          (o.kind == port->kind || (port->kind == DataKind::Field && o.kind == DataKind::Volume)))
        match = true;
    if (!match)
      diags.error(r.loc, "stage '" + s.stage + "': input '" + r.port + "' expects a " + dataKindName(port->kind) +
                             ", but step '" + r.ref + "' (" + src->stage + ") produces none");
  }
}

/// The axes of `sweep.grid` or of one `sweep.zip` group (`kind`), each value converted to its
/// parameter's type; an axis with a bad value is kept, so its column exists.
void readAxes(Loader& L, const Config& c, const std::set<std::string>& labels, const YAML::Node& n,
              std::vector<Axis>& out, const char* kind) {
  if (!n) return;
  if (!n.IsMap()) {
    L.error(n, std::string("sweep.") + kind + " must be a map of key: [values]");
    return;
  }
  for (auto it = n.begin(); it != n.end(); ++it) {
    Axis a;
    a.key = it->first.Scalar();
    a.loc = L.loc(it->first);
    const YAML::Node vals = it->second;
    if (!vals.IsSequence() || vals.size() == 0) {
      L.error(vals, "sweep." + std::string(kind) + "." + a.key + ": expected a non-empty list of values");
      continue;
    }
    if (a.key == "dataset") {
      for (const auto& v : vals) {
        if (!v.IsScalar() || !c.dataset(v.Scalar())) {
          std::vector<std::string> names;
          for (const auto& d : c.datasets) names.push_back(d.name);
          L.error(v, "sweep: '" + (v.IsScalar() ? v.Scalar() : std::string("?")) + "' is not a dataset" +
                         didYouMean(v.IsScalar() ? v.Scalar() : "", names));
          continue;
        }
        a.values.push_back(v.Scalar());
      }
      out.push_back(std::move(a));
      continue;
    }
    auto dot = a.key.find('.');
    if (dot == std::string::npos) {
      L.error(it->first, "sweep key '" + a.key + "' must be 'dataset', '<step label>.<param>' or '<dataset>.<param>'");
      continue;
    }
    a.target = a.key.substr(0, dot);
    a.param = a.key.substr(dot + 1);
    // Stages whose schema must declare the parameter (all datasets for "dataset.<param>").
    std::vector<const StageInfo*> infos;
    if (a.target == "dataset") {
      a.current_dataset = true;
      a.target_is_dataset = true;
      for (const auto& d : c.datasets)
        if (d.step.info) infos.push_back(d.step.info);
    } else if (const auto* st = c.step(a.target)) {
      if (st->info) infos.push_back(st->info);
    } else if (const auto* d = c.dataset(a.target)) {
      if (d->step.info) infos.push_back(d->step.info);
      a.target_is_dataset = true;
    } else {
      std::vector<std::string> names(labels.begin(), labels.end());
      L.error(it->first, "sweep key '" + a.key + "': no step or dataset labelled '" + a.target + "'" +
                             didYouMean(a.target, names));
      continue;
    }
    if (infos.empty()) continue;
    const ParamSpec* spec = nullptr;
    for (const StageInfo* info : infos) {
      spec = info->param(a.param);
      if (!spec) {
        L.error(it->first, "sweep key '" + a.key + "': stage '" + info->name + "' has no parameter '" + a.param + "'" +
                               didYouMean(a.param, paramNames(*info)));
        break;
      }
    }
    if (!spec) continue;
    const StageInfo* info = infos.front();
    bool ok = true;
    for (const auto& v : vals) {
      auto pv = convertParam(L, *spec, v, "stage '" + info->name + "': '" + a.param + "'");
      if (!pv) {
        ok = false;
        continue;
      }
      a.values.push_back(*pv);
    }
    (void)ok;  // keep the axis even when a value is bad, so its column exists and errors don't cascade
    out.push_back(std::move(a));
  }
}

/// `sweep`: the grid axes and the zip groups (each zipped list of one length).
void readSweep(Loader& L, const YAML::Node& root, const std::set<std::string>& labels, Config& c) {
  Diagnostics& diags = L.diags();
  if (const YAML::Node sw = root["sweep"]) {
    if (!sw.IsMap()) {
      L.error(sw, "'sweep' must be a map with 'grid' and/or 'zip'");
    } else {
      L.checkKeys(sw, kSweepKeys, "sweep");
      readAxes(L, c, labels, sw["grid"], c.grid, "grid");
      // zip: one group (a map) or several (a list of maps), each advancing as one axis
      const YAML::Node zn = sw["zip"];
      std::vector<YAML::Node> groups;
      if (zn && zn.IsSequence()) {
        for (size_t gi = 0; gi < zn.size(); ++gi) groups.push_back(zn[gi]);
      } else if (zn) {
        groups.push_back(zn);
      }
      for (const auto& g : groups) {
        std::vector<Axis> group;
        readAxes(L, c, labels, g, group, "zip");
        size_t n = 0;
        for (const auto& a : group)
          if (a.values.size() > 1) {
            if (n && a.values.size() != n)
              diags.error(a.loc, "sweep.zip." + a.key + " has " + std::to_string(a.values.size()) +
                                     " values but the other zipped lists have " + std::to_string(n));
            n = std::max(n, a.values.size());
          }
        c.zips.push_back(std::move(group));
      }
      std::set<std::string> seen;
      for (const Axis* a : c.axes())
        if (!seen.insert(a->key).second) diags.error(a->loc, "sweep key '" + a->key + "' appears twice");
    }
  }
}

/// `repeats` or `warmups`: an integer in [min, 1000000].
void readCount(Loader& L, const YAML::Node& root, const char* key, int& out, int min) {
  if (const YAML::Node n = root[key]) {
    int64_t v;
    if (!asInt(n, v)) {
      L.error(n, std::string("'") + key + "': expected an integer, found " + describeNode(n));
    } else if (v < min || v > 1000000) {
      L.error(n, std::string("'") + key + "' = " + n.Scalar() + " outside the allowed range [" + std::to_string(min) +
                     ", 1000000]");
    } else {
      out = int(v);
    }
  }
}

}  // namespace

std::optional<Config> loadConfigText(const std::string& text, const std::string& path, const LoadOptions& opts,
                                     Diagnostics& diags) {
  Loader L(path, diags);
  std::optional<YAML::Node> doc = parseDocument(text, path, diags);
  if (!doc) return std::nullopt;
  YAML::Node root = *doc;
  int64_t budget = 1000000;
  checkDuplicateKeys(L, root, 0, budget);
  applyOverrides(L, root, opts);

  Config c;
  c.path = path;
  c.effective = root;
  L.checkKeys(root, kTopKeys, "the experiment config");
  readExperiment(L, root, c);
  readDatasets(L, root, c);
  const std::set<std::string> labels = readSteps(L, root, c);
  for (auto& d : c.datasets) checkInputs(c, d.step, 0, true, diags);
  checkDatasetCycles(c, diags);
  for (size_t i = 0; i < c.steps.size(); ++i) checkInputs(c, c.steps[i], i, false, diags);
  readSweep(L, root, labels, c);
  readCount(L, root, "repeats", c.repeats, 1);
  readCount(L, root, "warmups", c.warmups, 0);

  // Outputs and tables name columns, which follow from everything read so far.
  const ColumnCheck checkColumn(L, root, runColumns(c));
  if (const YAML::Node o = root["outputs"]) readOutputs(L, o, checkColumn, c);
  if (const YAML::Node ts = root["tables"]) readTables(L, ts, checkColumn, c);

  if (!diags.hasErrors()) checkPortBindings(c, diags);
  if (diags.hasErrors()) return std::nullopt;
  resolveFileParams(
      c, opts.base_dir ? std::filesystem::path(*opts.base_dir) : std::filesystem::path(path).parent_path(), opts.sets);
  return c;
}

std::optional<Config> loadConfig(const std::string& path, const LoadOptions& opts, Diagnostics& diags) {
  std::ifstream in(path);
  if (!in) {
    diags.error({path, 0, 0}, "cannot open config file");
    return std::nullopt;
  }
  std::stringstream ss;
  ss << in.rdbuf();
  return loadConfigText(ss.str(), path, opts, diags);
}

}  // namespace voxlab::driver
