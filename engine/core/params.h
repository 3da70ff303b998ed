// Typed parameter schemas (Mitsuba 3 / pbrt-v4 style): every stage declares its parameters once;
// the schema drives validation, `voxlab describe`, resolved configs and CSV columns.
#pragma once

#include <cstdint>
#include <limits>
#include <map>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "core/vec.h"

namespace voxlab {

enum class ParamType { Bool, Int, Double, String, Enum, Vec3, IntList, DoubleList, StringList };

const char* paramTypeName(ParamType t);

using ParamValue = std::variant<std::monostate, bool, int64_t, double, std::string, Vec3, std::vector<int64_t>,
                                std::vector<double>, std::vector<std::string>>;

/// @brief One declared parameter.
struct ParamSpec {
  std::string name;
  ParamType type = ParamType::Double;
  ParamValue def;  ///< monostate = no default (then `required` or optional-unset)
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  std::vector<std::string> choices;  ///< for Enum
  std::string unit;                  ///< e.g. "voxels", "mm", "deg"; empty if unitless
  std::string doc;                   ///< one line
  bool required = false;
  /// Vec3 and lists: the exact number of elements (0 = any), checked when a config is loaded.
  size_t length = 0;
  /// Vec3 and lists: every element must be > 0 (a spacing), checked when a config is loaded.
  bool positive = false;
  /// Query parameters can change without rebuilding a stage's acceleration structure
  /// (ann-benchmarks' query_args); all other parameters are build parameters.
  bool query = false;
  /// A file path (input or output): a relative value in a config resolves against the config
  /// file's folder when the config is loaded.
  bool is_file = false;
};

/// Builder helpers so schemas read as tables.
ParamSpec pBool(std::string name, bool def, std::string doc);
ParamSpec pInt(std::string name, int64_t def, double min, double max, std::string unit, std::string doc);
ParamSpec pDouble(std::string name, double def, double min, double max, std::string unit, std::string doc);
ParamSpec pDoubleOpt(std::string name, double min, double max, std::string unit, std::string doc);
ParamSpec pString(std::string name, std::string def, std::string doc);
ParamSpec pRequiredString(std::string name, std::string doc);
/// File paths (is_file): an optional one (empty default) and a required one.
ParamSpec pFile(std::string name, std::string doc);
ParamSpec pRequiredFile(std::string name, std::string doc);
ParamSpec pEnum(std::string name, std::string def, std::vector<std::string> choices, std::string doc);
/// The names of an enum-like parameter's values and the values they stand for, in the order
/// `describe` lists them: the one list its schema's choices (pEnum) and its reading
/// (Params::getEnum) both come from.
template <class E>
using EnumNames = std::vector<std::pair<std::string, E>>;
/// An Enum parameter whose choices are the names of `names` and whose default is `def`'s name.
template <class E, std::enable_if_t<std::is_enum_v<E>, int> = 0>
ParamSpec pEnum(std::string name, E def, const EnumNames<E>& names, std::string doc);
ParamSpec pVec3(std::string name, Vec3 def, std::string unit, std::string doc);
ParamSpec pIntList(std::string name, std::vector<int64_t> def, double min, double max, std::string unit,
                   std::string doc);
ParamSpec pDoubleList(std::string name, std::vector<double> def, std::string unit, std::string doc);
ParamSpec pStringList(std::string name, std::vector<std::string> def, std::string doc);
inline ParamSpec query(ParamSpec p) {
  p.query = true;
  return p;
}
inline ParamSpec lengthOf(size_t n, ParamSpec p) {
  p.length = n;
  return p;
}
inline ParamSpec positive(ParamSpec p) {
  p.positive = true;
  return p;
}

/// Canonical text of a value: used in CSV cells, cache keys and resolved configs.
std::string formatValue(const ParamValue& v);
/// Human-readable range/choices of a spec ("[0, 1]", "{none, facial, asymptotic}").
std::string formatDomain(const ParamSpec& s);

/// @brief Resolved parameter values of one stage invocation (defaults filled in).
class Params {
 public:
  void set(const std::string& name, ParamValue v) { values_[name] = std::move(v); }
  bool has(const std::string& name) const;
  const ParamValue& raw(const std::string& name) const;
  bool getBool(const std::string& name) const;
  int64_t getInt(const std::string& name) const;
  double getDouble(const std::string& name) const;              ///< ints convert
  const std::string& getString(const std::string& name) const;  ///< String and Enum
  /// The value of an Enum parameter as the E its name stands for in `names`.
  /// @throws InputError naming the parameter and the choices when the value is none of them.
  template <class E>
  E getEnum(const std::string& name, const EnumNames<E>& names) const;
  Vec3 getVec3(const std::string& name) const;
  std::vector<int64_t> getIntList(const std::string& name) const;
  std::vector<double> getDoubleList(const std::string& name) const;
  std::vector<std::string> getStringList(const std::string& name) const;
  const std::map<std::string, ParamValue>& values() const { return values_; }
  /// Canonical "k=v;k=v" of every parameter, for cache keys.
  std::string key() const;
  /// The same over the listed names only (none: empty key).
  std::string key(const std::vector<std::string>& names) const;

 private:
  std::map<std::string, ParamValue> values_;
};

namespace params_internal {
[[noreturn]] void unknownChoice(const std::string& param, const std::string& value,
                                const std::vector<std::string>& choices);
[[noreturn]] void noNameFor(const std::string& param);
template <class E>
std::vector<std::string> choicesOf(const EnumNames<E>& names) {
  std::vector<std::string> out;
  for (const auto& n : names) out.push_back(n.first);
  return out;
}
}  // namespace params_internal

template <class E, std::enable_if_t<std::is_enum_v<E>, int>>
ParamSpec pEnum(std::string name, E def, const EnumNames<E>& names, std::string doc) {
  for (const auto& [n, e] : names)
    if (e == def) return pEnum(std::move(name), n, params_internal::choicesOf(names), std::move(doc));
  params_internal::noNameFor(name);
}

template <class E>
E Params::getEnum(const std::string& name, const EnumNames<E>& names) const {
  const std::string& v = getString(name);
  for (const auto& [n, e] : names)
    if (n == v) return e;
  params_internal::unknownChoice(name, v, params_internal::choicesOf(names));
}

}  // namespace voxlab
