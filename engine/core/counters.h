// A stage's work counters declared once: a table over the Stats struct of the algorithm (or a
// small view of the structures the stage holds) gives both the columns a stage declares in
// its StageInfo (name, doc, order) and the values it reports, so a counter cannot be declared
// without being reported or reported under a name the schema does not know.
#pragma once

#include <functional>
#include <initializer_list>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/stage.h"

namespace voxlab {

/// @brief One counter: its column name and doc, and how its value is read from an S.
template <class S>
struct Counter {
  /// A member of S or of a base of S (any arithmetic type or bool), reported as a double.
  template <class M, class B, std::enable_if_t<std::is_arithmetic_v<M> && std::is_base_of_v<B, S>, int> = 0>
  Counter(const char* name_, const char* doc_, M B::*member)
      : name(name_), doc(doc_), value([member](const S& s) { return double(s.*member); }) {}
  /// A value derived from S (a sum, a ratio, a size of a held structure).
  template <class F,
            std::enable_if_t<!std::is_member_pointer_v<F> && std::is_invocable_r_v<double, F, const S&>, int> = 0>
  Counter(const char* name_, const char* doc_, F f) : name(name_), doc(doc_), value(std::move(f)) {}

  const char* name;
  const char* doc;
  std::function<double(const S&)> value;
};

/// @brief The counters one report of a stage gives, in column order.
template <class S>
class CounterTable {
 public:
  CounterTable(std::initializer_list<Counter<S>> counters) : counters_(counters) {}

  /// The column specs, in table order.
  std::vector<ColumnSpec> columns() const {
    std::vector<ColumnSpec> out;
    appendTo(out);
    return out;
  }
  /// Appends the column specs to a stage's counter list (after the counters it already has).
  void appendTo(std::vector<ColumnSpec>& cols) const {
    for (const auto& c : counters_) cols.push_back({c.name, c.doc});
  }
  /// Reports every counter of the table from s.
  void report(StageContext& ctx, const S& s) const {
    for (const auto& c : counters_) ctx.counter(c.name, c.value(s));
  }

 private:
  std::vector<Counter<S>> counters_;
};

}  // namespace voxlab
