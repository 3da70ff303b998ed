// CounterTable: one declaration of a stage's counters gives its column specs and its reported
// values, in the same order, so the two cannot drift apart.
#include <gtest/gtest.h>

#include <set>

#include "core/counters.h"

namespace voxlab {
namespace {

struct Base {
  uint64_t a = 0;
};
struct Stats : Base {
  int b = 0;
  bool flag = false;
};

const CounterTable<Stats>& table() {
  static const CounterTable<Stats> t = {{"a", "from the base", &Base::a},
                                        {"b", "a member", &Stats::b},
                                        {"flag", "a bool as 0 or 1", &Stats::flag},
                                        {"sum", "derived", [](const Stats& s) { return double(s.a) + s.b; }}};
  return t;
}

StageInfo infoWith(std::vector<ColumnSpec> counters) {
  StageInfo i;
  i.name = "test.counters";
  i.counters = std::move(counters);
  return i;
}

TEST(CounterTable, ColumnsKeepTheTableOrderAndDocs) {
  const auto cols = table().columns();
  ASSERT_EQ(cols.size(), 4u);
  EXPECT_EQ(cols[0].name, "a");
  EXPECT_EQ(cols[1].name, "b");
  EXPECT_EQ(cols[2].name, "flag");
  EXPECT_EQ(cols[3].name, "sum");
  EXPECT_EQ(cols[3].doc, "derived");
  std::vector<ColumnSpec> more = {{"first", "already there"}};
  table().appendTo(more);
  ASSERT_EQ(more.size(), 5u);
  EXPECT_EQ(more[0].name, "first");
  EXPECT_EQ(more[1].name, "a");
}

TEST(CounterTable, ReportsEveryValueUnderItsDeclaredName) {
  const StageInfo info = infoWith(table().columns());
  Params p;
  StageContext ctx(info, p);
  Stats s;
  s.a = 7;
  s.b = -2;
  s.flag = true;
  table().report(ctx, s);
  ASSERT_EQ(ctx.counters().size(), 4u);
  EXPECT_EQ(ctx.counters().at("a"), 7);
  EXPECT_EQ(ctx.counters().at("b"), -2);
  EXPECT_EQ(ctx.counters().at("flag"), 1);
  EXPECT_EQ(ctx.counters().at("sum"), 5);
}

TEST(CounterTable, AStageWithoutTheTableDeclaredRejectsItsReport) {
  const StageInfo info = infoWith({{"a", ""}});
  Params p;
  StageContext ctx(info, p);
  EXPECT_THROW(table().report(ctx, Stats{}), std::logic_error);
}

TEST(CounterTable, NoStageDeclaresACounterTwice) {
  for (const StageInfo* s : Registry::all()) {
    std::set<std::string> seen;
    for (const auto& c : s->counters) EXPECT_TRUE(seen.insert(c.name).second) << s->name << ": " << c.name;
  }
}

}  // namespace
}  // namespace voxlab
