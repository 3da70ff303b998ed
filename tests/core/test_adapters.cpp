// The pieces stages share to describe and read themselves: enum parameters from one name table,
// the view parameters and their camera, the ray/box clip and a stage's dataset output.
#include <gtest/gtest.h>

#include "core/error.h"
#include "core/params.h"
#include "core/ray_box.h"
#include "core/stage.h"
#include "core/view_params.h"

namespace voxlab {
namespace {

enum class Colour { red, green, blue };
const EnumNames<Colour>& colourNames() {
  static const EnumNames<Colour> n = {{"red", Colour::red}, {"green", Colour::green}, {"blue", Colour::blue}};
  return n;
}

TEST(EnumParam, SchemaListsTheNamesInOrderWithTheDefaultsName) {
  const ParamSpec s = pEnum("colour", Colour::green, colourNames(), "doc");
  EXPECT_EQ(s.type, ParamType::Enum);
  EXPECT_EQ(s.choices, (std::vector<std::string>{"red", "green", "blue"}));
  EXPECT_EQ(std::get<std::string>(s.def), "green");
}

TEST(EnumParam, ReadsTheValueANameStandsFor) {
  Params p;
  p.set("colour", std::string("blue"));
  EXPECT_EQ(p.getEnum("colour", colourNames()), Colour::blue);
}

TEST(EnumParam, AnUnknownNameIsAnInputErrorListingTheChoices) {
  Params p;
  p.set("colour", std::string("mauve"));
  try {
    p.getEnum("colour", colourNames());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("{red, green, blue}"), std::string::npos) << e.what();
  }
}

TEST(ViewParams, KeepTheGivenDefaultsAndLimits) {
  const auto ps = viewParams(ViewDefaults{{45, 0, 45}, 300, 16384});
  ASSERT_EQ(ps.size(), 6u);
  const char* names[] = {"view", "width", "height", "projection", "fov", "zoom"};
  for (size_t k = 0; k < ps.size(); ++k) EXPECT_EQ(ps[k].name, names[k]);
  EXPECT_EQ(std::get<Vec3>(ps[0].def), (Vec3{45, 0, 45}));
  EXPECT_EQ(std::get<int64_t>(ps[1].def), 300);
  EXPECT_EQ(ps[2].max, 16384);
  EXPECT_EQ(ps[3].choices, (std::vector<std::string>{"orthographic", "perspective"}));
}

TEST(ViewParams, CameraIsFromAnglesOfTheValues) {
  Params p;
  p.set("view", Vec3{10, 20, 30});
  p.set("width", int64_t(7));
  p.set("height", int64_t(5));
  p.set("projection", std::string("perspective"));
  p.set("fov", 40.0);
  p.set("zoom", 1.5);
  const Vec3 lo{0, 0, 0}, hi{3, 4, 5};
  const Camera a = cameraFromParams(p, lo, hi);
  const Camera b = Camera::fromAngles({10, 20, 30}, lo, hi, 7, 5, Projection::Perspective, 40, 1.5);
  for (int y : {0, 4})
    for (int x : {0, 6}) {
      EXPECT_EQ(a.ray(x, y).origin, b.ray(x, y).origin);
      EXPECT_EQ(a.ray(x, y).dir, b.ray(x, y).dir);
    }
}

TEST(RayBox, ClipsToTheSlabsAndMissesParallelOutside) {
  double t0 = 0, t1 = 100;
  ASSERT_TRUE(clipToBox({-1, 0.5, 0.5}, {1, 0, 0}, {0, 0, 0}, {1, 1, 1}, t0, t1));
  EXPECT_EQ(t0, 1);
  EXPECT_EQ(t1, 2);
  t0 = 0, t1 = 100;
  EXPECT_FALSE(clipToBox({-1, 2, 0.5}, {1, 0, 0}, {0, 0, 0}, {1, 1, 1}, t0, t1));
  t0 = 0, t1 = 100;
  EXPECT_FALSE(clipToBox({-1, 0.5, 0.5}, {-1, 0, 0}, {0, 0, 0}, {1, 1, 1}, t0, t1));  // box behind
}

TEST(DatasetOutput, IsTheFirstVolumeMeshOrContoursOutput) {
  StageInfo i;
  i.outputs = {{"image", DataKind::Image, false, ""},
               {"mesh", DataKind::Mesh, false, ""},
               {"volume", DataKind::Volume, false, ""}};
  ASSERT_NE(i.datasetOutput(), nullptr);
  EXPECT_EQ(i.datasetOutput()->name, "mesh");
  i.outputs.erase(i.outputs.begin() + 1, i.outputs.end());
  EXPECT_EQ(i.datasetOutput(), nullptr);
}

}  // namespace
}  // namespace voxlab
