// BuildingStage: a stage's build result comes back to its run typed, built once per build point.
#include <gtest/gtest.h>

#include "core/stage.h"

namespace voxlab {
namespace {

struct Counted {
  int value = 0;
};

class Doubler : public BuildingStage<Counted> {
 public:
  int builds = 0, runs = 0, last = 0;
  std::shared_ptr<const Counted> buildOnce(StageContext&) override {
    ++builds;
    return std::make_shared<const Counted>(Counted{21});
  }
  void runWith(StageContext&, const Counted& c) override {
    ++runs;
    last = 2 * c.value;
  }
};

StageInfo info() {
  StageInfo i;
  i.name = "test.doubler";
  i.builds = true;
  return i;
}

TEST(BuildingStage, RunGetsTheBuildResultTyped) {
  const StageInfo si = info();
  Params p;
  StageContext ctx(si, p);
  Doubler d;
  Stage& s = d;
  ctx.setBuilt(s.build(ctx));
  s.run(ctx);
  s.run(ctx);
  EXPECT_EQ(d.builds, 1);
  EXPECT_EQ(d.runs, 2);
  EXPECT_EQ(d.last, 42);
}

TEST(BuildingStage, RunBeforeBuildIsAnErrorNotACrash) {
  const StageInfo si = info();
  Params p;
  StageContext ctx(si, p);
  Doubler d;
  EXPECT_THROW(static_cast<Stage&>(d).run(ctx), std::logic_error);
  EXPECT_EQ(d.runs, 0);
}

TEST(BuildingStage, ExactlyTheStagesThatBuildAreBuildingStages) {
  for (const StageInfo* s : Registry::all()) {
    const auto stage = Registry::create(s->name);
    EXPECT_EQ(s->builds, dynamic_cast<const BuildingStageBase*>(stage.get()) != nullptr) << s->name;
  }
}

}  // namespace
}  // namespace voxlab
