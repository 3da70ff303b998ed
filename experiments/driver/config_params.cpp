// Values and stage parameters of a config: a YAML node converted to a parameter of its stage's
// schema (type, range, length), and the stage, params and inputs of one step or dataset.
#include <algorithm>
#include <sstream>

#include "config_internal.h"

namespace voxlab::driver::config_internal {

namespace {
const std::vector<std::string> kStepKeys = {"stage", "label", "params", "inputs"};
const std::vector<std::string> kDatasetKeys = {"stage", "params", "inputs"};
}  // namespace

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
  } catch (const YAML::Exception&) { return false; }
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
                    (dom.empty() ? "[" + formatValue(ParamValue(s.min)) + ", " + formatValue(ParamValue(s.max)) + "]"
                                 : dom) +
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
/// A list parameter's value: each item of a sequence, or a single scalar as a list of one, given
/// to `one` in order; false as soon as one refuses its item.
template <class F>
bool eachItem(const YAML::Node& n, F&& one) {
  if (!n.IsSequence()) return one(n);
  for (const auto& e : n)
    if (!one(e)) return false;
  return true;
}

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
        } catch (const YAML::Exception&) {}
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
        L.error(n,
                ctx + " = '" + n.Scalar() + "' is not one of " + formatDomain(s) + didYouMean(n.Scalar(), s.choices));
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
          } catch (...) { return typeErr(n, "three numbers such as [45, 0, 45] or \"45,0,45\""); }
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
      if (!eachItem(n, one)) return std::nullopt;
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
      if (!eachItem(n, one)) return std::nullopt;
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
    L.error(n, std::string(is_dataset ? "dataset '" + out.label + "'" : "step") +
                   ": expected a map with 'stage' and 'params'");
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
    L.error(st,
            "unknown stage '" + out.stage + "'" + didYouMean(out.stage, stageNames()) + " (voxlab stages lists them)");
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
        L.error(it->first,
                ctx + " has no parameter '" + k + "'" + hint + " (voxlab describe " + out.stage + " lists them)");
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

}  // namespace voxlab::driver::config_internal
