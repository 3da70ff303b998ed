// Slice-plane placement always ends: its count is known before the loop, a non-finite extent is
// an error, and an extent that would need more planes than the limit is refused at once.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>

#include "contour/slice_mesh.h"
#include "core/error.h"

using namespace voxlab;
using namespace voxlab::contour;

TEST(SlicePlanes, OrdinaryExtentsAreUnchanged) {
  const auto z = planePositions(0, 10, 2.5);
  ASSERT_EQ(z.size(), 4u);
  EXPECT_DOUBLE_EQ(z[0], 1.25);
  EXPECT_DOUBLE_EQ(z[3], 8.75);
  const auto f = planePositions(0, 10, 3, true, 1);
  ASSERT_EQ(f.size(), 3u);  // 1, 4, 7; 10 is not strictly inside
  EXPECT_DOUBLE_EQ(f[0], 1);
  EXPECT_DOUBLE_EQ(f[2], 7);
}

TEST(SlicePlanes, NonFiniteExtentIsAnError) {
  const double nan = std::nan(""), inf = std::numeric_limits<double>::infinity();
  EXPECT_THROW(planePositions(nan, 1, 0.5), InputError);
  EXPECT_THROW(planePositions(0, nan, 0.5), InputError);
  EXPECT_THROW(planePositions(-inf, inf, 0.5), InputError);
  EXPECT_THROW(planePositions(0, 1, 0.5, true, nan), InputError);
}

TEST(SlicePlanes, ExtentsBeyondTwoToThe53SpacingsEndAtOnce) {
  // A double counter stops advancing past 2^53; the bounded loop refuses such extents at once.
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_THROW(planePositions(-1e30, 1e30, 1e-9), InputError);
  EXPECT_THROW(planePositions(0, 1e17, 1), InputError);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5.0);
}
