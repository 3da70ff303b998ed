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

namespace {

const std::vector<std::string> kTopKeys = {"experiment", "title",  "description", "datasets", "steps",
                                           "sweep",      "repeats", "warmups",    "outputs",  "tables",
                                           "quick"};
const std::vector<std::string> kStepKeys = {"stage", "label", "params", "inputs"};
const std::vector<std::string> kDatasetKeys = {"stage", "params", "inputs"};
const std::vector<std::string> kSweepKeys = {"grid", "zip"};
const std::vector<std::string> kOutputKeys = {"meshes", "images", "png_bits", "volumes", "chart", "charts"};
const std::vector<std::string> kChartKeys = {"name",  "x",     "y",    "series", "labels",   "title",     "logx",
                                             "logy",  "lines", "where", "facet", "pareto_by", "error_bars"};
const std::vector<std::string> kTableKeys = {"name", "title", "notes", "unit", "published_unit",
                                             "scale", "baseline", "rows", "columns"};
const std::vector<std::string> kRowKeys = {"label", "where", "column", "published", "baseline", "scale", "step", "unit"};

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

std::string dumpNode(const YAML::Node& n) {
  YAML::Emitter e;
  e.SetSeqFormat(YAML::Flow);
  e.SetMapFormat(YAML::Flow);
  e << n;
  return e.c_str();
}

bool asDouble(const YAML::Node& n, double& out) {
  if (!n.IsScalar()) return false;
  try {
    out = n.as<double>();
    return true;
  } catch (const YAML::Exception&) {
    return false;
  }
}
bool asInt(const YAML::Node& n, int64_t& out) {
  if (!n.IsScalar()) return false;
  try {
    out = n.as<int64_t>();
    return true;
  } catch (const YAML::Exception&) {
    double d;
    if (asDouble(n, d) && std::floor(d) == d && std::fabs(d) < 9e15) {
      out = int64_t(d);
      return true;
    }
    return false;
  }
}

std::string describeNode(const YAML::Node& n) {
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a map";
  return "nothing";
}

/// Range check of one number: NaN is never a value, and a bound of the schema's "no bound"
/// (±1e30) still excludes the infinities, so the message then says "a finite number".
bool inRange(Loader& L, const ParamSpec& s, double v, const YAML::Node& at, const std::string& ctx) {
  const std::string given = at.IsScalar() ? at.Scalar() : formatValue(ParamValue(v));
  if (std::isnan(v)) {
    L.error(at, ctx + " = " + given + " is not a number; expected " +
                    (formatDomain(s).empty() ? "a finite number" : "a number in " + formatDomain(s)));
    return false;
  }
  if (v < s.min || v > s.max) {
    // Schemas bound doubles that must stay finite by ±1e30, which formatDomain() shows as no bound.
    const std::string dom = formatDomain(s);
    L.error(at, ctx + " = " + given + " outside the allowed range " +
                    (dom.empty() ? "[" + formatValue(ParamValue(s.min)) + ", " + formatValue(ParamValue(s.max)) + "]" : dom) +
                    (s.unit.empty() ? "" : " " + s.unit) + (dom.empty() ? " (a finite number)" : ""));
    return false;
  }
  if (s.positive && !(v > 0)) {
    L.error(at, ctx + " = " + given + ": expected a positive number");
    return false;
  }
  return true;
}

/// Exact element count of Vec3 / list parameters that declare one (a volume's three dims).
bool rightLength(Loader& L, const ParamSpec& s, size_t n, const YAML::Node& at, const std::string& ctx) {
  if (s.length == 0 || n == s.length) return true;
  L.error(at, ctx + ": expected " + std::to_string(s.length) + " values, found " + std::to_string(n));
  return false;
}

/// Converts a YAML value to the spec's type with range/choice checks; reports and returns
/// nullopt on error. `ctx` names the parameter in messages, e.g. "stage 'iso.octree': 'threshold'".
std::optional<ParamValue> convertParam(Loader& L, const ParamSpec& s, const YAML::Node& n, const std::string& ctx) {
  auto range = [&](double v, const YAML::Node& at) { return inRange(L, s, v, at, ctx); };
  auto typeErr = [&](const YAML::Node& at, const std::string& expected) {
    L.error(at, ctx + ": expected " + expected + ", found " + describeNode(at));
    return std::nullopt;
  };
  switch (s.type) {
    case ParamType::Bool: {
      if (n.IsScalar()) {
        try {
          return ParamValue(n.as<bool>());
        } catch (const YAML::Exception&) {
        }
      }
      return typeErr(n, "a bool (true/false)");
    }
    case ParamType::Int: {
      int64_t v;
      if (!asInt(n, v)) return typeErr(n, "an integer");
      if (!range(double(v), n)) return std::nullopt;
      return ParamValue(v);
    }
    case ParamType::Double: {
      double v;
      if (!asDouble(n, v)) return typeErr(n, "a number");
      if (!range(v, n)) return std::nullopt;
      return ParamValue(v);
    }
    case ParamType::String:
      if (!n.IsScalar()) return typeErr(n, "a string");
      return ParamValue(n.Scalar());
    case ParamType::Enum: {
      if (!n.IsScalar()) return typeErr(n, "one of " + formatDomain(s));
      if (std::find(s.choices.begin(), s.choices.end(), n.Scalar()) == s.choices.end()) {
        L.error(n, ctx + " = '" + n.Scalar() + "' is not one of " + formatDomain(s) + didYouMean(n.Scalar(), s.choices));
        return std::nullopt;
      }
      return ParamValue(n.Scalar());
    }
    case ParamType::Vec3: {
      std::vector<double> c;
      if (n.IsSequence()) {
        for (const auto& e : n) {
          double d;
          if (!asDouble(e, d)) return typeErr(e, "a number");
          c.push_back(d);
        }
      } else if (n.IsScalar()) {  // "45,0,45"
        std::stringstream ss(n.Scalar());
        std::string part;
        while (std::getline(ss, part, ',')) {
          try {
            size_t used = 0;
            c.push_back(std::stod(part, &used));
          } catch (...) {
            return typeErr(n, "three numbers such as [45, 0, 45] or \"45,0,45\"");
          }
        }
      }
      if (c.size() != 3) return typeErr(n, "three numbers such as [45, 0, 45] or \"45,0,45\"");
      if (s.positive)
        for (double x : c)
          if (!(x > 0) || !std::isfinite(x)) {
            L.error(n, ctx + " = " + dumpNode(n) + ": expected three positive finite numbers");
            return std::nullopt;
          }
      return ParamValue(Vec3(c[0], c[1], c[2]));
    }
    case ParamType::IntList: {
      std::vector<int64_t> out;
      auto one = [&](const YAML::Node& e) {
        int64_t v;
        if (!asInt(e, v)) {
          typeErr(e, "an integer");
          return false;
        }
        if (!range(double(v), e)) return false;
        out.push_back(v);
        return true;
      };
      if (n.IsSequence()) {
        for (const auto& e : n)
          if (!one(e)) return std::nullopt;
      } else if (!one(n)) {
        return std::nullopt;
      }
      if (!rightLength(L, s, out.size(), n, ctx)) return std::nullopt;
      return ParamValue(out);
    }
    case ParamType::DoubleList: {
      std::vector<double> out;
      auto one = [&](const YAML::Node& e) {
        double v;
        if (!asDouble(e, v)) {
          typeErr(e, "a number");
          return false;
        }
        if (std::isnan(v) || (s.positive && !(v > 0))) {
          L.error(e, ctx + " = " + e.Scalar() + ": expected a " + (s.positive ? "positive " : "") + "number");
          return false;
        }
        out.push_back(v);
        return true;
      };
      if (n.IsSequence()) {
        for (const auto& e : n)
          if (!one(e)) return std::nullopt;
      } else if (!one(n)) {
        return std::nullopt;
      }
      return ParamValue(out);
    }
    case ParamType::StringList: {
      std::vector<std::string> out;
      if (n.IsSequence()) {
        for (const auto& e : n) {
          if (!e.IsScalar()) return typeErr(e, "a string");
          out.push_back(e.Scalar());
        }
      } else if (n.IsScalar()) {
        out.push_back(n.Scalar());
      } else {
        return typeErr(n, "a list of strings");
      }
      return ParamValue(out);
    }
  }
  return std::nullopt;
}

std::vector<std::string> paramNames(const StageInfo& info) {
  std::vector<std::string> v;
  for (const auto& p : info.params) v.push_back(p.name);
  return v;
}

std::vector<std::string> stageNames() {
  std::vector<std::string> v;
  for (const auto* i : Registry::all()) v.push_back(i->name);
  return v;
}

/// Reads stage + params of a step or dataset node into `out`.
bool readStep(Loader& L, const YAML::Node& n, StepConfig& out, bool is_dataset) {
  out.loc = L.loc(n);
  if (!n.IsMap()) {
    L.error(n, std::string(is_dataset ? "dataset '" + out.label + "'" : "step") + ": expected a map with 'stage' and 'params'");
    return false;
  }
  L.checkKeys(n, is_dataset ? kDatasetKeys : kStepKeys, is_dataset ? "dataset '" + out.label + "'" : "step");
  const YAML::Node st = n["stage"];
  if (!st) {
    L.error(n, std::string(is_dataset ? "dataset '" + out.label + "'" : "step") + ": missing required key 'stage'");
    return false;
  }
  auto name = L.scalar(st, "stage");
  if (!name) return false;
  out.stage = *name;
  out.info = Registry::find(out.stage);
  if (!out.info) {
    L.error(st, "unknown stage '" + out.stage + "'" + didYouMean(out.stage, stageNames()) +
                    " (voxlab stages lists them)");
    return false;
  }
  if (!is_dataset) {
    if (const YAML::Node lb = n["label"]) {
      auto l = L.scalar(lb, "label");
      if (l) out.label = *l;
    } else {
      out.label = out.stage.substr(out.stage.find('.') + 1);
    }
  }
  bool ok = true;
  const std::string ctx = "stage '" + out.stage + "'";
  const YAML::Node ps = n["params"];
  if (ps && !ps.IsMap() && !ps.IsNull()) {
    L.error(ps, ctx + ": 'params' must be a map of parameter: value");
    ok = false;
  }
  // Defaults first, then the config's values.
  for (const auto& spec : out.info->params) out.params.set(spec.name, spec.def);
  std::set<std::string> mentioned;  // given (even if invalid) or suggested: no "missing" error too
  if (ps && ps.IsMap()) {
    const auto names = paramNames(*out.info);
    for (auto it = ps.begin(); it != ps.end(); ++it) {
      const std::string k = it->first.Scalar();
      const ParamSpec* spec = out.info->param(k);
      mentioned.insert(k);
      if (!spec) {
        std::string hint = didYouMean(k, names);
        if (!hint.empty()) mentioned.insert(hint.substr(hint.find('\'') + 1, hint.rfind('\'') - hint.find('\'') - 1));
        L.error(it->first, ctx + " has no parameter '" + k + "'" + hint +
                               " (voxlab describe " + out.stage + " lists them)");
        ok = false;
        continue;
      }
      auto v = convertParam(L, *spec, it->second, ctx + ": '" + k + "'");
      if (!v) {
        ok = false;
        continue;
      }
      out.params.set(k, *v);
    }
  }
  for (const auto& spec : out.info->params) {
    if (spec.required && !out.params.has(spec.name) && !mentioned.count(spec.name)) {
      L.error(n, ctx + ": missing required parameter '" + spec.name + "' (" + spec.doc + ")");
      ok = false;
    }
  }
  if (const YAML::Node in = n["inputs"]) {
    if (!in.IsMap()) {
      L.error(in, ctx + ": 'inputs' must be a map of port: reference");
      ok = false;
    } else {
      for (auto it = in.begin(); it != in.end(); ++it) {
        InputRef r;
        r.port = it->first.Scalar();
        r.loc = L.loc(it->second);
        if (!out.info->input(r.port)) {
          std::vector<std::string> ports;
          for (const auto& p : out.info->inputs) ports.push_back(p.name);
          L.error(it->first, ctx + " has no input port '" + r.port + "'" + didYouMean(r.port, ports));
          ok = false;
          continue;
        }
        if (!it->second.IsScalar()) {
          L.error(it->second, ctx + ": input '" + r.port + "' must name a dataset or an earlier step");
          ok = false;
          continue;
        }
        r.ref = it->second.Scalar();
        out.inputs.push_back(r);
      }
    }
  }
  return ok;
}

std::vector<std::string> splitDots(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string p;
  while (std::getline(ss, p, '.')) out.push_back(p);
  return out;
}
std::string joinDots(const std::vector<std::string>& v, size_t from, size_t to) {
  std::string s;
  for (size_t i = from; i < to; ++i) s += (i > from ? "." : "") + v[i];
  return s;
}

std::string defaultLabel(const YAML::Node& step) {
  if (step["label"] && step["label"].IsScalar()) return step["label"].Scalar();
  if (step["stage"] && step["stage"].IsScalar()) {
    std::string s = step["stage"].Scalar();
    return s.substr(s.find('.') + 1);
  }
  return "";
}


/// An override of a swept key wins over the sweep: a grid axis becomes that one value; in a zip
/// group the tuples whose entry equals the value are kept (so `--set dataset=cthead` keeps
/// CThead's own threshold), or, if none does, the list becomes that value for every tuple.
/// `dataset` when not swept restricts the run to the given dataset(s). Returns true if the
/// key was a sweep axis.
bool pinSweep(YAML::Node root, const std::string& key, const YAML::Node& value) {
  YAML::Node sweep = root["sweep"];
  bool found = false;
  auto one = [&] {
    if (value.IsSequence() && key == "dataset") return YAML::Clone(value);
    YAML::Node l(YAML::NodeType::Sequence);
    l.push_back(value);
    return l;
  };
  if (sweep && sweep.IsMap()) {
    YAML::Node grid = sweep["grid"];
    if (grid && grid.IsMap() && grid[key]) {
      grid.remove(key);
      grid[key] = one();
      found = true;
    }
    std::vector<YAML::Node> groups;
    YAML::Node zip = sweep["zip"];
    if (zip && zip.IsSequence())
      for (size_t i = 0; i < zip.size(); ++i) groups.push_back(zip[i]);
    else if (zip && zip.IsMap())
      groups.push_back(zip);
    for (auto& g : groups) {
      if (!g.IsMap() || !g[key] || !g[key].IsSequence()) continue;
      found = true;
      YAML::Node list = g[key];
      // `dataset` may name several datasets: keep the tuples of any of them.
      std::set<std::string> want;
      if (value.IsSequence() && key == "dataset")
        for (const auto& v : value) want.insert(dumpNode(v));
      else
        want.insert(dumpNode(value));
      std::vector<size_t> keep;
      for (size_t i = 0; i < list.size(); ++i)
        if (want.count(dumpNode(list[i]))) keep.push_back(i);
      // Entries are replaced (remove, then insert), never assigned through: lists may be YAML
      // aliases of one anchored node, and assigning through one would change them all.
      if (keep.empty()) {
        g.remove(key);
        g[key] = one();
        continue;
      }
      std::vector<std::pair<std::string, YAML::Node>> lists;
      for (auto it = g.begin(); it != g.end(); ++it) lists.push_back({it->first.Scalar(), it->second});
      std::vector<std::pair<std::string, YAML::Node>> subs;
      for (auto& [k, l] : lists) {
        if (!l.IsSequence() || l.size() <= 1) continue;
        YAML::Node sub(YAML::NodeType::Sequence);
        for (size_t i : keep)
          if (i < l.size()) sub.push_back(YAML::Clone(l[i]));
        subs.push_back({k, sub});
      }
      for (auto& [k, sub] : subs) {
        g.remove(k);
        g[k] = sub;
      }
    }
  }
  if (!found && key == "dataset") {
    root["sweep"]["grid"]["dataset"] = one();
    found = true;
  }
  return found;
}

/// Applies one override `path = value` to the tree (see README "Overrides").
bool applyOverride(Loader& L, YAML::Node root, const std::string& path, const YAML::Node& value) {
  auto comps = splitDots(path);
  if (comps.empty() || comps[0].empty()) return false;
  if (path == "dataset") return pinSweep(root, path, value);
  // <dataset>.<param> and <step label>.<param> shorthands.
  if (comps.size() >= 2 && comps[0] != "datasets" && comps[0] != "steps") {
    YAML::Node ds = root["datasets"];
    if (ds && ds.IsMap() && ds[comps[0]]) {
      YAML::Node d = ds[comps[0]];
      if (!d["params"] || !d["params"].IsMap()) d["params"] = YAML::Node(YAML::NodeType::Map);
      d["params"][joinDots(comps, 1, comps.size())] = value;
      pinSweep(root, path, value);
      return true;
    }
    YAML::Node steps = root["steps"];
    if (steps && steps.IsSequence()) {
      for (size_t i = 0; i < steps.size(); ++i) {
        YAML::Node s = steps[i];
        if (s.IsMap() && defaultLabel(s) == comps[0]) {
          if (!s["params"] || !s["params"].IsMap()) s["params"] = YAML::Node(YAML::NodeType::Map);
          s["params"][joinDots(comps, 1, comps.size())] = value;
          pinSweep(root, path, value);
          return true;
        }
      }
    }
  }
  // Generic path: descend through existing keys, longest dotted prefix first.
  YAML::Node cur = root;
  size_t i = 0;
  while (i < comps.size()) {
    bool descended = false;
    if (cur.IsMap()) {
      for (size_t j = comps.size(); j > i; --j) {
        std::string k = joinDots(comps, i, j);
        if (cur[k] && j < comps.size() && (cur[k].IsMap() || cur[k].IsSequence())) {
          cur.reset(cur[k]);
          i = j;
          descended = true;
          break;
        }
      }
    } else if (cur.IsSequence()) {
      // steps.<label>: address a list element by its label
      for (size_t e = 0; e < cur.size(); ++e) {
        if (defaultLabel(cur[e]) == comps[i]) {
          YAML::Node el = cur[e];
          cur.reset(el);
          ++i;
          descended = true;
          break;
        }
      }
      if (!descended) return false;
    }
    if (!descended) break;
  }
  if (i >= comps.size() || (!cur.IsMap() && cur.IsDefined() && !cur.IsNull())) return false;
  cur[joinDots(comps, i, comps.size())] = value;
  return true;
}

/// The figure keys of a chart: facet, pareto_by, error_bars.
template <class CheckColumn>
void readChartFigure(Loader& L, const YAML::Node& ch, ChartConfig& cc, CheckColumn&& checkColumn) {
  if (const YAML::Node f = ch["facet"]) cc.facet = checkColumn(f, "outputs.chart.facet");
  if (const YAML::Node p = ch["pareto_by"]) {
    if (p.IsScalar()) cc.pareto_by.push_back(checkColumn(p, "outputs.chart.pareto_by"));
    else if (p.IsSequence())
      for (const auto& k : p) cc.pareto_by.push_back(checkColumn(k, "outputs.chart.pareto_by"));
    else L.error(p, "outputs.chart.pareto_by: expected a column name or a list of them");
  }
  if (const YAML::Node e = ch["error_bars"]) {
    const std::string v = e.IsScalar() ? e.Scalar() : "";
    if (v != "minmax" && v != "mad" && v != "none")
      L.error(e, "outputs.chart.error_bars: expected minmax, mad or none, found " + describeNode(e));
    else cc.error_bars = v;
  }
}

/// `outputs.images` (png, exr, both, none; true = png, false = none) and `outputs.png_bits`
/// (8 or 16, only where PNGs are written).
void readImageFiles(Loader& L, const YAML::Node& o, Config::ImageFiles& out) {
  if (const YAML::Node n = o["images"]) {
    const std::string v = n.IsScalar() ? n.Scalar() : "";
    bool b = false;
    if (v == "png" || v == "exr" || v == "both" || v == "none") {
      out.png = v == "png" || v == "both";
      out.exr = v == "exr" || v == "both";
    } else if (YAML::convert<bool>::decode(n, b)) {
      out.png = b;
      out.exr = false;
    } else {
      L.error(n, "outputs.images: expected png, exr, both or none (or true = png, false = none), found " + describeNode(n));
    }
  }
  if (const YAML::Node n = o["png_bits"]) {
    const std::string v = n.IsScalar() ? n.Scalar() : "";
    if (v != "8" && v != "16") L.error(n, "outputs.png_bits: expected 8 or 16, found " + describeNode(n));
    else if (!out.png) L.error(n, "outputs.png_bits: no PNG is written (outputs.images: " + out.name() + ")");
    else out.png_bits = std::stoi(v);
  }
}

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
      if (!spec.is_file || typed.count(s.label + "." + spec.name) || (is_dataset && typed.count("dataset." + spec.name)))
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
    else if (a.target_is_dataset)
      file = c.dataset(a.target) && isFileParam(c.dataset(a.target)->step, a.param);
    else
      file = c.step(a.target) && isFileParam(*c.step(a.target), a.param);
    if (!file) return;
    for (auto& v : a.values)
      if (const auto* str = std::get_if<std::string>(&v)) v = ParamValue(resolveFile(base, *str));
  };
  for (auto& a : c.grid) resolveAxis(a);
  for (auto& g : c.zips)
    for (auto& a : g) resolveAxis(a);
}

/// A ratio to a baseline row is only meaningful in one unit.
void checkRowUnits(Loader& L, const YAML::Node& t, const TableConfig& tc) {
  const YAML::Node rows = t["rows"];
  const bool aligned = rows.size() == tc.rows.size();  // else a bad row was left out: point at the table
  for (size_t i = 0; i < tc.rows.size(); ++i) {
    const TableRow& row = tc.rows[i];
    for (const auto& b : tc.rows)
      if (!row.baseline.empty() && b.label == row.baseline && b.unit != row.unit)
        L.error(aligned ? rows[i] : t, "table '" + tc.name + "': row '" + row.label + "' (" + (row.unit.empty() ? "no unit" : row.unit) +
                             ") has its ratio taken to '" + b.label + "' (" + (b.unit.empty() ? "no unit" : b.unit) +
                             "): a baseline must be in the row's unit");
  }
}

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

}  // namespace

std::optional<Config> loadConfigText(const std::string& text, const std::string& path, const LoadOptions& opts,
                                     Diagnostics& diags) {
  Loader L(path, diags);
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
  int64_t budget = 1000000;
  checkDuplicateKeys(L, root, 0, budget);

  // quick: overrides first, so --set can still change a quick value.
  if (opts.quick) {
    const YAML::Node q = root["quick"];
    if (!q) {
      diags.warning({path, 1, 1}, "--quick given but the config has no 'quick:' section; running it in full");
    } else if (!q.IsMap()) {
      L.error(q, "'quick' must be a map of key.path: value overrides");
    } else {
      std::vector<std::pair<std::string, YAML::Node>> qs;
      for (auto it = q.begin(); it != q.end(); ++it) qs.push_back({it->first.Scalar(), it->second});
      for (const auto& [k, v] : qs)
        if (!applyOverride(L, root, k, v)) L.error(v, "quick: cannot apply override '" + k + "'");
    }
  }
  for (const auto& s : opts.sets) {
    auto eq = s.find('=');
    SourceLoc where{"--set " + s, 0, 0};
    if (eq == std::string::npos || eq == 0) {
      diags.error(where, "expected key.path=value");
      continue;
    }
    YAML::Node v;
    try {
      v = YAML::Load(s.substr(eq + 1));
    } catch (const YAML::ParserException& e) {
      diags.error(where, "malformed YAML value: " + e.msg);
      continue;
    }
    if (v.IsNull()) v = YAML::Node(std::string());
    L.addOverride(v, where);
    if (!applyOverride(L, root, s.substr(0, eq), v)) diags.error(where, "cannot apply override '" + s.substr(0, eq) + "'");
  }

  Config c;
  c.path = path;
  c.effective = root;
  L.checkKeys(root, kTopKeys, "the experiment config");

  if (const YAML::Node e = root["experiment"]) {
    if (auto s = L.scalar(e, "experiment")) {
      c.experiment = *s;
      static const std::regex ok("[A-Za-z0-9_][A-Za-z0-9_./-]*");
      if (!std::regex_match(c.experiment, ok) || c.experiment.find("..") != std::string::npos)
        L.error(e, "experiment id '" + c.experiment + "' may use only letters, digits, '_', '-', '.' and '/'");
    }
  } else {
    diags.error({path, 1, 1}, "missing required key 'experiment' (the id that names the run folder runs/<experiment>/)");
  }
  if (const YAML::Node t = root["title"]) c.title = t.IsScalar() ? t.Scalar() : "";
  if (const YAML::Node t = root["description"]) c.description = t.IsScalar() ? t.Scalar() : "";

  // datasets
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
          bool data_out = false;
          for (const auto& p : d.step.info->outputs)
            data_out |= p.kind == DataKind::Volume || p.kind == DataKind::Mesh || p.kind == DataKind::Contours;
          if (!data_out)
            L.error(it->second["stage"], "dataset '" + d.name + "': stage '" + d.step.stage +
                                             "' does not produce a volume, a mesh or contours");
        }
        c.datasets.push_back(std::move(d));
      }
    }
  }
  if (c.datasets.empty() && !diags.hasErrors())
    diags.error({path, 1, 1}, "missing required key 'datasets' (at least one source, e.g. source.sphere)");

  // steps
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
          L.error(n["label"] ? n["label"] : n, "step label '" + s.label + "' is already used; give this step a unique 'label'");
        labels.insert(s.label);
        c.steps.push_back(std::move(s));
      }
    }
  }

  // inputs: references must resolve to something earlier of the right kind
  auto checkInputs = [&](StepConfig& s, size_t index, bool is_dataset) {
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
  };
  for (auto& d : c.datasets) checkInputs(d.step, 0, true);
  checkDatasetCycles(c, diags);
  for (size_t i = 0; i < c.steps.size(); ++i) checkInputs(c.steps[i], i, false);

  // sweep
  auto readAxes = [&](const YAML::Node& n, std::vector<Axis>& out, const char* kind) {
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
  };
  if (const YAML::Node sw = root["sweep"]) {
    if (!sw.IsMap()) {
      L.error(sw, "'sweep' must be a map with 'grid' and/or 'zip'");
    } else {
      L.checkKeys(sw, kSweepKeys, "sweep");
      readAxes(sw["grid"], c.grid, "grid");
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
        readAxes(g, group, "zip");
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

  auto readCount = [&](const char* key, int& out, int min) {
    if (const YAML::Node n = root[key]) {
      int64_t v;
      if (!asInt(n, v)) {
        L.error(n, std::string("'") + key + "': expected an integer, found " + describeNode(n));
      } else if (v < min || v > 1000000) {
        L.error(n, std::string("'") + key + "' = " + n.Scalar() + " outside the allowed range [" + std::to_string(min) + ", 1000000]");
      } else {
        out = int(v);
      }
    }
  };
  readCount("repeats", c.repeats, 1);
  readCount("warmups", c.warmups, 0);

  std::vector<std::string> columns = runColumns(c);
  auto checkColumn = [&](const YAML::Node& n, const std::string& what) -> std::string {
    if (!n || !n.IsScalar()) {
      L.error(n ? n : root, what + ": expected a column name");
      return "";
    }
    std::string col = n.Scalar();
    if (std::find(columns.begin(), columns.end(), col) == columns.end())
      L.error(n, what + ": unknown column '" + col + "'" + didYouMean(col, columns));
    return col;
  };

  if (const YAML::Node o = root["outputs"]) {
    if (!o.IsMap()) {
      L.error(o, "'outputs' must be a map");
    } else {
      L.checkKeys(o, kOutputKeys, "outputs");
      auto readBool = [&](const char* key, bool& out) {
        if (const YAML::Node n = o[key]) {
          try {
            out = n.as<bool>();
          } catch (const YAML::Exception&) {
            L.error(n, std::string("outputs.") + key + ": expected a bool (true/false), found " + describeNode(n));
          }
        }
      };
      readBool("meshes", c.write_meshes);
      readImageFiles(L, o, c.images);
      if (const YAML::Node n = o["volumes"]) {
        const std::string v = n.IsScalar() ? n.Scalar() : "";
        if (v == "none" || v == "vdb" || v == "nrrd") c.write_volumes = v;
        else L.error(n, "outputs.volumes: expected one of none, vdb, nrrd, found " + describeNode(n));
      }
      if (o["chart"] && o["charts"]) L.error(o["charts"], "outputs: give either 'chart' or 'charts', not both");
      if (const YAML::Node chs = o["charts"] ? o["charts"] : o["chart"]) {
        std::vector<YAML::Node> list;
        if (chs.IsSequence())
          for (const auto& ch : chs) list.push_back(ch);
        else
          list.push_back(chs);
        for (size_t ci = 0; ci < list.size(); ++ci) {
          const YAML::Node ch = list[ci];
          if (!ch.IsMap()) {
            L.error(ch, "outputs.chart must be a map with x, y and series (or a list of such maps)");
            continue;
          }
          L.checkKeys(ch, kChartKeys, "outputs.chart");
          ChartConfig cc;
          if (ci > 0) cc.name = "chart_" + std::to_string(ci + 1);
          if (ch["name"] && ch["name"].IsScalar()) cc.name = ch["name"].Scalar();
          if (ch["name"]) checkFileName(L, ch["name"], "chart name", cc.name);
          for (const auto& other : c.charts)
            if (other.name == cc.name) L.error(ch["name"] ? ch["name"] : ch, "outputs.chart: two charts named '" + cc.name + "'");
          if (ch["x"] && ch["x"].IsSequence()) {
            for (const auto& x : ch["x"]) cc.xs.push_back(checkColumn(x, "outputs.chart.x"));
            if (cc.xs.empty()) L.error(ch["x"], "outputs.chart.x: empty list");
            else cc.x = cc.xs[0];
          } else {
            cc.x = checkColumn(ch["x"], "outputs.chart.x");
          }
          if (ch["y"] && ch["y"].IsSequence()) {
            for (const auto& y : ch["y"]) cc.ys.push_back(checkColumn(y, "outputs.chart.y"));
            if (cc.ys.empty()) L.error(ch["y"], "outputs.chart.y: empty list");
            else cc.y = cc.ys[0];
          } else {
            cc.y = checkColumn(ch["y"], "outputs.chart.y");
          }
          if (!cc.xs.empty() && cc.xs.size() != cc.ys.size())
            L.error(ch["x"], "outputs.chart: a list of x columns needs a list of y columns of the same length");
          if (const YAML::Node lb = ch["labels"]) {
            if (!lb.IsSequence() || lb.size() != std::max(cc.xs.size(), cc.ys.size()))
              L.error(lb, "outputs.chart.labels: expected one label per y column");
            else
              for (const auto& l : lb) cc.labels.push_back(l.IsScalar() ? l.Scalar() : "");
          }
          cc.series = ch["series"] ? checkColumn(ch["series"], "outputs.chart.series") : "dataset";
          cc.title = ch["title"] && ch["title"].IsScalar() ? ch["title"].Scalar() : c.title;
          if (ch["logx"]) cc.logx = ch["logx"].as<bool>(true);
          if (ch["logy"]) cc.logy = ch["logy"].as<bool>(false);
          if (ch["lines"]) cc.lines = ch["lines"].as<bool>(false);
          if (const YAML::Node w = ch["where"]) {
            if (!w.IsMap()) L.error(w, "outputs.chart.where: expected a map of column: value");
            else
              for (auto it = w.begin(); it != w.end(); ++it) {
                checkColumn(it->first, "outputs.chart.where");
                cc.where[it->first.Scalar()] = it->second.IsScalar() ? it->second.Scalar() : "";
              }
          }
          readChartFigure(L, ch, cc, checkColumn);
          c.charts.push_back(cc);
        }
      }
    }
  }

  if (const YAML::Node ts = root["tables"]) {
    if (!ts.IsSequence()) {
      L.error(ts, "'tables' must be a list");
    } else {
      for (const auto& t : ts) {
        if (!t.IsMap()) {
          L.error(t, "table: expected a map");
          continue;
        }
        L.checkKeys(t, kTableKeys, "table");
        TableConfig tc;
        if (t["name"] && t["name"].IsScalar()) {
          tc.name = t["name"].Scalar();
          checkFileName(L, t["name"], "table name", tc.name);
        }
        else L.error(t, "table: missing required key 'name' (the output file is <name>.md)");
        auto str = [&](const char* k) { return t[k] && t[k].IsScalar() ? t[k].Scalar() : std::string(); };
        tc.title = str("title");
        tc.notes = str("notes");
        tc.unit = str("unit");
        tc.published_unit = str("published_unit");
        tc.baseline = str("baseline");
        if (t["scale"] && !asDouble(t["scale"], tc.scale)) L.error(t["scale"], "table.scale: expected a number");
        if (!t["rows"] || !t["rows"].IsSequence()) {
          L.error(t, "table '" + tc.name + "': missing 'rows' list");
          continue;
        }
        if (const YAML::Node cols = t["columns"]) {
          if (!cols.IsSequence()) {
            L.error(cols, "table '" + tc.name + "': 'columns' must be a list of {header, column}");
          } else {
            for (const auto& col : cols) {
              if (!col.IsMap() || !col["column"] || !col["column"].IsScalar()) {
                L.error(col, "table column: expected {header: ..., column: ...}");
                continue;
              }
              TableColumn tcol;
              tcol.column = col["column"].Scalar();
              tcol.header = col["header"] && col["header"].IsScalar() ? col["header"].Scalar() : tcol.column;
              tc.columns.push_back(tcol);
            }
          }
        }
        for (const auto& r : t["rows"]) {
          if (!r.IsMap()) {
            L.error(r, "table row: expected a map");
            continue;
          }
          L.checkKeys(r, kRowKeys, "table row");
          TableRow row;
          row.label = r["label"] && r["label"].IsScalar() ? r["label"].Scalar() : "";
          if (row.label.empty()) L.error(r, "table row: missing 'label'");
          if (r["step"] && r["step"].IsScalar()) row.step = r["step"].Scalar();
          if (!tc.columns.empty()) {
            // Matrix table: check every column of this row instead of one 'column'.
            for (const auto& tcol : tc.columns) {
              std::string name = tcol.column;
              for (size_t pos; (pos = name.find('$')) != std::string::npos;) name.replace(pos, 1, row.step);
              if (std::find(columns.begin(), columns.end(), name) == columns.end())
                L.error(r, "table row '" + row.label + "': unknown column '" + name + "'" + didYouMean(name, columns));
            }
          } else {
            row.column = checkColumn(r["column"], "table row '" + row.label + "'");
          }
          if (r["published"] && !r["published"].IsNull() && r["published"].Scalar() != "-" &&
              !asDouble(r["published"], row.published))
            L.error(r["published"], "table row '" + row.label + "': 'published' must be a number or '-'");
          if (r["scale"] && !asDouble(r["scale"], row.scale)) L.error(r["scale"], "table row: 'scale' must be a number");
          row.baseline = r["baseline"] && r["baseline"].IsScalar() ? r["baseline"].Scalar() : tc.baseline;
          row.unit = r["unit"] && r["unit"].IsScalar() ? r["unit"].Scalar() : tc.unit;
          if (const YAML::Node w = r["where"]) {
            if (!w.IsMap()) {
              L.error(w, "table row '" + row.label + "': 'where' must be a map of column: value");
            } else {
              for (auto it = w.begin(); it != w.end(); ++it) {
                checkColumn(it->first, "table row '" + row.label + "' where");
                row.where[it->first.Scalar()] = it->second.IsScalar() ? it->second.Scalar() : "";
              }
            }
          }
          tc.rows.push_back(std::move(row));
        }
        for (const auto& row : tc.rows)
          if (!row.baseline.empty() &&
              std::none_of(tc.rows.begin(), tc.rows.end(), [&](const TableRow& x) { return x.label == row.baseline; }))
            L.error(t, "table '" + tc.name + "': baseline '" + row.baseline + "' is not a row label");
        checkRowUnits(L, t, tc);
        c.tables.push_back(std::move(tc));
      }
    }
  }

  if (!diags.hasErrors()) checkPortBindings(c, diags);
  if (diags.hasErrors()) return std::nullopt;
  resolveFileParams(c, opts.base_dir ? std::filesystem::path(*opts.base_dir) : std::filesystem::path(path).parent_path(),
                    opts.sets);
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

YAML::Node paramValueNode(const ParamValue& v) {
  YAML::Node n;
  struct V {
    YAML::Node& n;
    void operator()(std::monostate) const { n = YAML::Node(YAML::NodeType::Null); }
    void operator()(bool b) const { n = b; }
    void operator()(int64_t i) const { n = i; }
    void operator()(double d) const { n = formatValue(ParamValue(d)); }
    void operator()(const std::string& s) const { n = s; }
    void operator()(const Vec3& p) const {
      n = YAML::Node(YAML::NodeType::Sequence);
      for (int i = 0; i < 3; ++i) n.push_back(formatValue(ParamValue(p[i])));
      n.SetStyle(YAML::EmitterStyle::Flow);
    }
    void operator()(const std::vector<int64_t>& l) const {
      n = YAML::Node(YAML::NodeType::Sequence);
      for (auto x : l) n.push_back(x);
      n.SetStyle(YAML::EmitterStyle::Flow);
    }
    void operator()(const std::vector<double>& l) const {
      n = YAML::Node(YAML::NodeType::Sequence);
      for (auto x : l) n.push_back(formatValue(ParamValue(x)));
      n.SetStyle(YAML::EmitterStyle::Flow);
    }
    void operator()(const std::vector<std::string>& l) const {
      n = YAML::Node(YAML::NodeType::Sequence);
      for (const auto& x : l) n.push_back(x);
      n.SetStyle(YAML::EmitterStyle::Flow);
    }
  };
  std::visit(V{n}, v);
  return n;
}

YAML::Node resolvedNode(const Config& c) {
  YAML::Node r;
  r["experiment"] = c.experiment;
  if (!c.title.empty()) r["title"] = c.title;
  auto stepNode = [](const StepConfig& s, bool with_label) {
    YAML::Node n;
    n["stage"] = s.stage;
    if (with_label) n["label"] = s.label;
    YAML::Node p(YAML::NodeType::Map);
    for (const auto& spec : s.info->params) p[spec.name] = paramValueNode(s.params.raw(spec.name));
    n["params"] = p;
    if (!s.inputs.empty())
      for (const auto& in : s.inputs) n["inputs"][in.port] = in.ref;
    return n;
  };
  for (const auto& d : c.datasets) r["datasets"][d.name] = stepNode(d.step, false);
  for (size_t i = 0; i < c.steps.size(); ++i) {
    YAML::Node n = stepNode(c.steps[i], true);
    if (YAML::Node d = defaultBindingsNode(c, i); d.size()) n["default_inputs"] = d;
    r["steps"].push_back(n);
  }
  auto axisNode = [](const Axis& a) {
    YAML::Node vals(YAML::NodeType::Sequence);
    for (const auto& v : a.values) vals.push_back(paramValueNode(v));
    vals.SetStyle(YAML::EmitterStyle::Flow);
    return vals;
  };
  for (const auto& a : c.grid) r["sweep"]["grid"][a.key] = axisNode(a);
  for (const auto& g : c.zips) {
    YAML::Node gn(YAML::NodeType::Map);
    for (const auto& a : g) gn[a.key] = axisNode(a);
    r["sweep"]["zip"].push_back(gn);
  }
  r["repeats"] = c.repeats;
  r["warmups"] = c.warmups;
  r["outputs"]["meshes"] = c.write_meshes;
  r["outputs"]["images"] = c.images.name();
  if (c.images.png) r["outputs"]["png_bits"] = c.images.png_bits;
  r["outputs"]["volumes"] = c.write_volumes;
  for (const auto& ch : c.charts) {
    YAML::Node n;
    n["name"] = ch.name;
    if (!ch.xs.empty()) {
      for (const auto& x : ch.xs) n["x"].push_back(x);
    } else {
      n["x"] = ch.x;
    }
    for (const auto& l : ch.labels) n["labels"].push_back(l);
    if (ch.ys.size() > 1) {
      for (const auto& y : ch.ys) n["y"].push_back(y);
    } else {
      n["y"] = ch.y;
      n["series"] = ch.series;
    }
    n["logx"] = ch.logx;
    n["logy"] = ch.logy;
    n["lines"] = ch.lines;
    for (const auto& [k, v] : ch.where) n["where"][k] = v;
    if (!ch.facet.empty()) n["facet"] = ch.facet;
    for (const auto& k : ch.pareto_by) n["pareto_by"].push_back(k);
    n["error_bars"] = ch.error_bars;
    r["outputs"]["chart"].push_back(n);
  }
  return r;
}

}  // namespace voxlab::driver
