#include <gtest/gtest.h>

#include "core/volume.h"

using namespace voxlab;

TEST(Volume, IndexWorldRoundTrip) {
  Volume<float> v(4, 5, 6, {1, 2, 3}, {10, 20, 30});
  Vec3 w = v.indexToWorld({1, 2, 3});
  EXPECT_EQ(w, Vec3(11, 24, 39));
  EXPECT_EQ(v.worldToIndex(w), Vec3(1, 2, 3));
}

TEST(Volume, TrilinearSampleIsExactForLinearField) {
  Volume<float> v(5, 5, 5);
  for (int k = 0; k < 5; ++k)
    for (int j = 0; j < 5; ++j)
      for (int i = 0; i < 5; ++i) v.at(i, j, k) = float(2 * i + 3 * j - k);
  EXPECT_NEAR(v.sample({1.25, 2.5, 3.75}), 2 * 1.25 + 3 * 2.5 - 3.75, 1e-9);
  EXPECT_NEAR(v.sample({4, 4, 4}), 2 * 4 + 3 * 4 - 4, 1e-9);
}

TEST(Volume, CentralDifferenceGradientUsesSpacing) {
  Volume<float> v(5, 5, 5, {0.5, 1, 2});
  for (int k = 0; k < 5; ++k)
    for (int j = 0; j < 5; ++j)
      for (int i = 0; i < 5; ++i) v.at(i, j, k) = float(i + j + k);
  Vec3 g = v.gradient(2, 2, 2);
  EXPECT_DOUBLE_EQ(g.x, 2.0);  // 1 per voxel / 0.5 world units
  EXPECT_DOUBLE_EQ(g.y, 1.0);
  EXPECT_DOUBLE_EQ(g.z, 0.5);
  Vec3 gb = v.gradient(0, 4, 0);  // one-sided on the border
  EXPECT_DOUBLE_EQ(gb.x, 2.0);
  EXPECT_DOUBLE_EQ(gb.y, 1.0);
}
