// Overflow-safe volume sizes and the --max-bytes ceiling: a grid whose size does not fit, or
// exceeds the limit, is refused with its size before anything is allocated.
#include <gtest/gtest.h>

#include "core/error.h"
#include "core/volume.h"

using namespace voxlab;

namespace {
/// Restores the default limit when a test ends, whatever it set.
struct LimitGuard {
  ~LimitGuard() { setMaxVolumeBytes(0); }
};
std::string messageOf(int64_t nx, int64_t ny, int64_t nz) {
  try {
    Volume<float> v(nx, ny, nz);
  } catch (const InputError& e) { return e.what(); }
  return "";
}
}  // namespace

TEST(VolumeLimits, OverflowingDimensionsAreRefusedNotWrappedToZero) {
  // 2^32 × 2^32 × 16 wraps to 0 in 64-bit arithmetic.
  const std::string m = messageOf(int64_t(1) << 32, int64_t(1) << 32, 16);
  EXPECT_NE(m.find("4294967296×4294967296×16"), std::string::npos) << m;
  EXPECT_NE(m.find("over the limit"), std::string::npos) << m;
  EXPECT_THROW(checkedVolumeBytes(int64_t(1) << 62, 4, 1, 1, "x"), InputError);
  EXPECT_THROW(checkedVolumeBytes(1, 1, int64_t(1) << 62, 4, "x"), InputError);
}

TEST(VolumeLimits, NonPositiveDimensionsAreRefused) {
  EXPECT_THROW(Volume<uint8_t>(0, 4, 4), InputError);
  EXPECT_THROW(Volume<uint8_t>(4, -1, 4), InputError);
}

TEST(VolumeLimits, TheLimitNamesTheSizeAndIsAdjustable) {
  LimitGuard g;
  EXPECT_GT(maxVolumeBytes(), int64_t(1) << 26);  // half the physical memory: well above 64 MiB
  setMaxVolumeBytes(int64_t(1) << 20);
  EXPECT_EQ(maxVolumeBytes(), int64_t(1) << 20);
  const std::string m = messageOf(128, 128, 128);  // 8 MiB of floats
  EXPECT_NE(m.find("needs 8 MiB"), std::string::npos) << m;
  EXPECT_NE(m.find("limit of 1 MiB"), std::string::npos) << m;
  EXPECT_NE(m.find("--max-bytes"), std::string::npos) << m;
  EXPECT_NO_THROW(Volume<float>(64, 64, 64));  // exactly 1 MiB
  EXPECT_EQ(checkedVolumeBytes(64, 64, 64, 4, "x"), int64_t(1) << 20);
  setMaxVolumeBytes(0);
  EXPECT_NO_THROW(Volume<float>(128, 128, 128));
}

TEST(Messages, LongMessagesAreCappedWithTheMiddleElided) {
  const std::string shortMsg(100, 'a');
  EXPECT_EQ(capMessage(shortMsg), shortMsg);
  const std::string longMsg = "head:" + std::string(1 << 20, 'x') + ":tail";
  const std::string c = capMessage(longMsg);
  EXPECT_LE(c.size(), kMaxMessageBytes + 40);
  EXPECT_EQ(c.rfind("head:", 0), 0u);
  EXPECT_EQ(c.substr(c.size() - 5), ":tail");
  EXPECT_NE(c.find("bytes elided"), std::string::npos);
  // Never cut inside a UTF-8 sequence.
  std::string utf;
  for (int i = 0; i < 1000; ++i) utf += "×";
  const std::string cu = capMessage(utf);
  EXPECT_EQ(cu.substr(0, 2), "×");
  EXPECT_EQ(cu.substr(cu.size() - 2), "×");
}
