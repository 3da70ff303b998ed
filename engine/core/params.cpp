#include "core/params.h"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "core/error.h"

namespace voxlab {

const char* paramTypeName(ParamType t) {
  switch (t) {
    case ParamType::Bool: return "bool";
    case ParamType::Int: return "int";
    case ParamType::Double: return "double";
    case ParamType::String: return "string";
    case ParamType::Enum: return "enum";
    case ParamType::Vec3: return "vec3";
    case ParamType::IntList: return "int list";
    case ParamType::DoubleList: return "double list";
    case ParamType::StringList: return "string list";
  }
  return "?";
}

namespace {
ParamSpec make(std::string name, ParamType t, ParamValue def, std::string unit, std::string doc) {
  ParamSpec s;
  s.name = std::move(name);
  s.type = t;
  s.def = std::move(def);
  s.unit = std::move(unit);
  s.doc = std::move(doc);
  return s;
}

std::string fmtDouble(double d) {
  if (std::isnan(d)) return "nan";
  if (std::isinf(d)) return d > 0 ? "inf" : "-inf";
  // Integers print as integers; otherwise the shortest text that round-trips, so CSV cells and
  // cache keys are exact and stable.
  char buf[64];
  if (std::floor(d) == d && std::fabs(d) < 1e15) {
    std::snprintf(buf, sizeof buf, "%.0f", d);
    return buf;
  }
  for (int prec = 1; prec <= 17; ++prec) {
    std::snprintf(buf, sizeof buf, "%.*g", prec, d);
    if (std::strtod(buf, nullptr) == d) break;
  }
  return buf;
}
}  // namespace

ParamSpec pBool(std::string name, bool def, std::string doc) {
  return make(std::move(name), ParamType::Bool, def, "", std::move(doc));
}
ParamSpec pInt(std::string name, int64_t def, double min, double max, std::string unit, std::string doc) {
  auto s = make(std::move(name), ParamType::Int, def, std::move(unit), std::move(doc));
  s.min = min;
  s.max = max;
  return s;
}
ParamSpec pDouble(std::string name, double def, double min, double max, std::string unit, std::string doc) {
  auto s = make(std::move(name), ParamType::Double, def, std::move(unit), std::move(doc));
  s.min = min;
  s.max = max;
  return s;
}
ParamSpec pDoubleOpt(std::string name, double min, double max, std::string unit, std::string doc) {
  auto s = make(std::move(name), ParamType::Double, std::monostate{}, std::move(unit), std::move(doc));
  s.min = min;
  s.max = max;
  return s;
}
ParamSpec pString(std::string name, std::string def, std::string doc) {
  return make(std::move(name), ParamType::String, std::move(def), "", std::move(doc));
}
ParamSpec pRequiredString(std::string name, std::string doc) {
  auto s = make(std::move(name), ParamType::String, std::monostate{}, "", std::move(doc));
  s.required = true;
  return s;
}
ParamSpec pFile(std::string name, std::string doc) {
  auto s = pString(std::move(name), "", std::move(doc));
  s.is_file = true;
  return s;
}
ParamSpec pRequiredFile(std::string name, std::string doc) {
  auto s = pRequiredString(std::move(name), std::move(doc));
  s.is_file = true;
  return s;
}
ParamSpec pEnum(std::string name, std::string def, std::vector<std::string> choices, std::string doc) {
  auto s = make(std::move(name), ParamType::Enum, std::move(def), "", std::move(doc));
  s.choices = std::move(choices);
  return s;
}
namespace params_internal {
void unknownChoice(const std::string& param, const std::string& value, const std::vector<std::string>& choices) {
  std::string list;
  for (size_t i = 0; i < choices.size(); ++i) list += (i ? ", " : "") + choices[i];
  throw InputError(param + " = '" + value + "' is not one of {" + list + "}");
}
void noNameFor(const std::string& param) {
  throw std::logic_error("parameter '" + param + "': its default is not among its names");
}
}  // namespace params_internal

ParamSpec pVec3(std::string name, Vec3 def, std::string unit, std::string doc) {
  return make(std::move(name), ParamType::Vec3, def, std::move(unit), std::move(doc));
}
ParamSpec pIntList(std::string name, std::vector<int64_t> def, double min, double max, std::string unit,
                   std::string doc) {
  auto s = make(std::move(name), ParamType::IntList, std::move(def), std::move(unit), std::move(doc));
  s.min = min;
  s.max = max;
  return s;
}
ParamSpec pDoubleList(std::string name, std::vector<double> def, std::string unit, std::string doc) {
  return make(std::move(name), ParamType::DoubleList, std::move(def), std::move(unit), std::move(doc));
}
ParamSpec pStringList(std::string name, std::vector<std::string> def, std::string doc) {
  return make(std::move(name), ParamType::StringList, std::move(def), "", std::move(doc));
}

std::string formatValue(const ParamValue& v) {
  struct V {
    std::string operator()(std::monostate) const { return ""; }
    std::string operator()(bool b) const { return b ? "true" : "false"; }
    std::string operator()(int64_t i) const { return std::to_string(i); }
    std::string operator()(double d) const { return fmtDouble(d); }
    std::string operator()(const std::string& s) const { return s; }
    std::string operator()(const Vec3& p) const {
      return "[" + fmtDouble(p.x) + ", " + fmtDouble(p.y) + ", " + fmtDouble(p.z) + "]";
    }
    std::string operator()(const std::vector<int64_t>& l) const {
      std::string s = "[";
      for (size_t i = 0; i < l.size(); ++i) s += (i ? ", " : "") + std::to_string(l[i]);
      return s + "]";
    }
    std::string operator()(const std::vector<double>& l) const {
      std::string s = "[";
      for (size_t i = 0; i < l.size(); ++i) s += (i ? ", " : "") + fmtDouble(l[i]);
      return s + "]";
    }
    std::string operator()(const std::vector<std::string>& l) const {
      std::string s = "[";
      for (size_t i = 0; i < l.size(); ++i) s += (i ? ", " : "") + l[i];
      return s + "]";
    }
  };
  return std::visit(V{}, v);
}

std::string formatDomain(const ParamSpec& s) {
  if (s.type == ParamType::Enum) {
    std::string out = "{";
    for (size_t i = 0; i < s.choices.size(); ++i) out += (i ? ", " : "") + s.choices[i];
    return out + "}";
  }
  // Bounds beyond +-1e29 are "no bound" (schemas use 1e30 for doubles that must stay finite).
  const bool noMin = std::isinf(s.min) || s.min <= -1e29, noMax = std::isinf(s.max) || s.max >= 1e29;
  if (noMin && noMax) return "";
  return "[" + (noMin ? std::string("-inf") : fmtDouble(s.min)) + ", " +
         (noMax ? std::string("inf") : fmtDouble(s.max)) + "]";
}

bool Params::has(const std::string& name) const {
  auto it = values_.find(name);
  return it != values_.end() && !std::holds_alternative<std::monostate>(it->second);
}

const ParamValue& Params::raw(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) throw std::logic_error("parameter '" + name + "' was not declared by the stage");
  return it->second;
}

namespace {
template <class T>
const T& need(const ParamValue& v, const std::string& name) {
  if (auto p = std::get_if<T>(&v)) return *p;
  throw InputError("parameter '" + name + "' has no value (it has no default: set it in the config)");
}
}  // namespace

bool Params::getBool(const std::string& n) const { return need<bool>(raw(n), n); }
int64_t Params::getInt(const std::string& n) const { return need<int64_t>(raw(n), n); }
double Params::getDouble(const std::string& n) const {
  const auto& v = raw(n);
  if (auto i = std::get_if<int64_t>(&v)) return double(*i);
  return need<double>(v, n);
}
const std::string& Params::getString(const std::string& n) const { return need<std::string>(raw(n), n); }
Vec3 Params::getVec3(const std::string& n) const { return need<Vec3>(raw(n), n); }
std::vector<int64_t> Params::getIntList(const std::string& n) const { return need<std::vector<int64_t>>(raw(n), n); }
std::vector<double> Params::getDoubleList(const std::string& n) const { return need<std::vector<double>>(raw(n), n); }
std::vector<std::string> Params::getStringList(const std::string& n) const {
  return need<std::vector<std::string>>(raw(n), n);
}

std::string Params::key() const {
  std::string k;
  for (const auto& [n, v] : values_) k += n + "=" + formatValue(v) + ";";
  return k;
}

std::string Params::key(const std::vector<std::string>& names) const {
  std::string k;
  for (const auto& n : names) k += n + "=" + formatValue(raw(n)) + ";";
  return k;
}

}  // namespace voxlab
