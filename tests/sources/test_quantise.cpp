// Tests for the thesis §2.5.2 8-bit pre-processing g : [r, s] -> {0, ..., 255}
// (engine/sources/quantise.h): endpoints, rounding, clamping, defaults and threshold mapping.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <tbb/global_control.h>

#include "core/error.h"
#include "sources/procedural.h"
#include "sources/quantise.h"

using namespace voxlab;
using namespace voxlab::sources;

namespace {
const double kNaN = std::numeric_limits<double>::quiet_NaN();

Volume<float> line(const std::vector<float>& vals) {
  Volume<float> v(int64_t(vals.size()), 1, 1, {0.5, 2, 3}, {1, 2, 3});
  for (size_t i = 0; i < vals.size(); ++i) v.at(int64_t(i), 0, 0) = vals[i];
  return v;
}
}  // namespace

TEST(Quantise, EndpointsRoundingAndClamping) {
  // r = 2, s = 4: byte = 255 (v - 2) / 2.
  const double r = 2, s = 4;
  auto at = [&](double byte) { return float(r + byte * (s - r) / 255.0); };
  const Volume<float> v = line({2.0f, 4.0f, 3.0f,             // r -> 0, s -> 255, 127.5 -> 128
                                at(10.49), at(10.51),         // rounding to nearest
                                1.0f, -100.0f, 4.5f, 1e6f});  // clamping
  QuantiseMap used;
  const Volume<uint8_t> q = quantise(AnyVolume(v), r, s, &used);
  EXPECT_EQ(used.r, r);
  EXPECT_EQ(used.s, s);
  const std::vector<uint8_t> expect{0, 255, 128, 10, 11, 0, 0, 255, 255};
  ASSERT_EQ(q.size(), expect.size());
  for (size_t i = 0; i < expect.size(); ++i) EXPECT_EQ(int(q.values()[i]), int(expect[i])) << i;
  EXPECT_EQ(q.spacing(), v.spacing());
  EXPECT_EQ(q.origin(), v.origin());
}

TEST(Quantise, EveryByteIsReachedAndMonotone) {
  std::vector<float> vals;
  for (int i = 0; i <= 2550; ++i) vals.push_back(float(-1.0 + 2.0 * i / 2550.0));
  const Volume<uint8_t> q = quantise(AnyVolume(line(vals)), -1, 1);
  std::vector<int> hits(256, 0);
  for (size_t i = 0; i < q.size(); ++i) {
    ++hits[q.values()[i]];
    if (i > 0) { EXPECT_LE(q.values()[i - 1], q.values()[i]); }
  }
  for (int b = 0; b < 256; ++b) EXPECT_GT(hits[b], 0) << b;
}

TEST(Quantise, NaNSelectsDataRange) {
  const Volume<float> v = line({-3.0f, 1.0f, 5.0f, 0.0f});
  QuantiseMap used;
  Volume<uint8_t> q = quantise(AnyVolume(v), kNaN, kNaN, &used);
  EXPECT_EQ(used.r, -3.0);
  EXPECT_EQ(used.s, 5.0);
  EXPECT_EQ(q.at(0, 0, 0), 0);
  EXPECT_EQ(q.at(2, 0, 0), 255);
  EXPECT_EQ(q.at(1, 0, 0), uint8_t(std::lround(255.0 * 4 / 8)));
  // Only one end defaulted.
  q = quantise(AnyVolume(v), 0.0, kNaN, &used);
  EXPECT_EQ(used.r, 0.0);
  EXPECT_EQ(used.s, 5.0);
  EXPECT_EQ(q.at(0, 0, 0), 0);   // clamped
  EXPECT_EQ(q.at(1, 0, 0), 51);  // 255 / 5
  // Integer input types.
  Volume<uint16_t> u(3, 1, 1);
  u.at(0, 0, 0) = 100;
  u.at(1, 0, 0) = 4000;
  u.at(2, 0, 0) = 1100;
  q = quantise(AnyVolume(u), kNaN, kNaN, &used);
  EXPECT_EQ(used.r, 100.0);
  EXPECT_EQ(used.s, 4000.0);
  EXPECT_EQ(q.at(0, 0, 0), 0);
  EXPECT_EQ(q.at(1, 0, 0), 255);
  EXPECT_EQ(q.at(2, 0, 0), uint8_t(std::lround(255.0 * 1000 / 3900)));
}

TEST(Quantise, ThresholdAndFieldMapping) {
  const QuantiseMap m{-2.0, 3.0};
  EXPECT_DOUBLE_EQ(m.toByte(-2.0), 0.0);
  EXPECT_DOUBLE_EQ(m.toByte(3.0), 255.0);
  EXPECT_DOUBLE_EQ(m.toByte(0.5), 127.5);
  EXPECT_NEAR(m.fromByte(m.toByte(1.234)), 1.234, 1e-12);
  EXPECT_DOUBLE_EQ(m.scale(), 51.0);
  EXPECT_DOUBLE_EQ(m.offset(), 102.0);

  auto sphere = std::make_shared<Sphere>(Vec3(0, 0, 0), 2.5);
  FieldPtr f8 = quantiseField(sphere, m);
  for (Vec3 p : {Vec3(0, 0, 0), Vec3(1, 0.5, -0.3), Vec3(3, 3, 3)}) {
    EXPECT_NEAR(f8->value(p), 255.0 * (sphere->value(p) + 2.0) / 5.0, 1e-12);
    EXPECT_NEAR(f8->value(p), m.toByte(sphere->value(p)), 1e-12);
    // The byte-unit surface tau8 = toByte(tau) is the original surface f = tau.
    for (double tau : {-1.0, 0.0, 0.7})
      EXPECT_NEAR(f8->distanceToSurface(p, m.toByte(tau)), sphere->distanceToSurface(p, tau), 1e-12);
  }
  EXPECT_TRUE(f8->exactDistance());

  // The quantised grid is g applied to the sampled field.
  const Volume<float> v = sampleField(*sphere, 9, 9, 9, {0.75, 0.75, 0.75}, {-3, -3, -3});
  QuantiseMap used;
  const Volume<uint8_t> q = quantise(AnyVolume(v), kNaN, kNaN, &used);
  for (size_t i = 0; i < v.size(); ++i) EXPECT_EQ(q.values()[i], used.apply(v.values()[i]));
}

TEST(Quantise, DeterministicAcrossThreadCounts) {
  const MarschnerLobb ml({0, 0, 0}, {40, 40, 40});
  const AnyVolume v = sampleField(ml, 41, 41, 41, {1, 1, 1});
  Volume<uint8_t> a, b;
  {
    tbb::global_control gc(tbb::global_control::max_allowed_parallelism, 1);
    a = quantise(v);
  }
  {
    tbb::global_control gc(tbb::global_control::max_allowed_parallelism, 2);
    b = quantise(v);
  }
  EXPECT_TRUE(a.values() == b.values());
}

TEST(Quantise, RejectsBadIntervalsAndNaNData) {
  const Volume<float> v = line({0.0f, 1.0f});
  EXPECT_THROW(quantise(AnyVolume(v), 2.0, 1.0), InputError);
  EXPECT_THROW(quantise(AnyVolume(v), 0.0, std::numeric_limits<double>::infinity()), InputError);
  EXPECT_THROW(quantise(AnyVolume(line({0.0f, std::numeric_limits<float>::quiet_NaN()}))), InputError);
  EXPECT_THROW(quantiseField(std::make_shared<Sphere>(Vec3(0, 0, 0), 1.0), QuantiseMap{1.0, 1.0}), InputError);
  // Degenerate interval (constant data): values <= r -> 0, above -> 255.
  const Volume<uint8_t> q = quantise(AnyVolume(line({1.0f, 1.0f})));
  EXPECT_EQ(q.at(0, 0, 0), 0);
  EXPECT_EQ(q.at(1, 0, 0), 0);
}
