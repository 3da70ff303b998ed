// soft::SoftField and its finite-radius sampling (thesis §5.2.1): the sampled volume equals a
// direct evaluation, soft objects are evaluated exactly at the voxels within their radius, the
// polynomial has the properties the thesis states, bad input is rejected.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <random>

#include "core/error.h"
#include "soft/soft_field.h"

using namespace voxlab;
using namespace voxlab::soft;

namespace {

Primitive softAt(Vec3 c, double R, double b = 1.0) { return {PrimitiveKind::Soft, c, b, 1.0, R}; }

std::vector<Primitive> mixed() {
  std::vector<Primitive> p;
  p.push_back(softAt({10.2, 12.5, 8.1}, 7.5));
  p.push_back(softAt({20.7, 14.0, 16.3}, 11.0, 0.8));
  p.push_back(softAt({-3, 5, 5}, 6));  // partly outside the grid
  p.push_back({PrimitiveKind::Blob, {15, 15, 15}, 0.7, 0.3, 1.0});
  Primitive sq{PrimitiveKind::Superquadric, {12, 18, 10}, 0.9, 0.05, 1.0, 0.4, 1.7};
  p.push_back(sq);
  return p;
}

}  // namespace

TEST(SoftPolynomial, WyvillCoefficientsAsTheThesisDescribes) {
  SoftCoefficients c;
  // The thesis's -0.444*, 1.888*, 2.444*: repeating decimals (c negative so that C(R) = 0).
  EXPECT_NEAR(c.a, -0.4444444444, 1e-9);
  EXPECT_NEAR(c.b, 1.8888888889, 1e-9);
  EXPECT_NEAR(c.c, -2.4444444444, 1e-9);
  SoftField f({softAt({0, 0, 0}, 30)});
  EXPECT_DOUBLE_EQ(f.value({0, 0, 0}), 1.0);     // C(0) = 1
  EXPECT_NEAR(f.wyvill(1.0), 0.0, 1e-15);        // drops to zero at R
  EXPECT_NEAR(f.value({15, 0, 0}), 0.5, 1e-15);  // C(R/2) = 1/2
  EXPECT_EQ(f.value({30, 0, 0}), 0.0);           // no influence at and beyond R
  EXPECT_EQ(f.value({0, 40, 0}), 0.0);
  // Monotone decreasing on [0, R] with zero slope at R (smooth cut-off).
  double prev = 2;
  for (int i = 0; i <= 300; ++i) {
    double v = f.value({i * 0.1, 0, 0});
    EXPECT_LE(v, prev);
    prev = v;
  }
  EXPECT_NEAR(f.gradient({30 - 1e-9, 0, 0}).x, 0.0, 1e-9);
  EXPECT_NEAR(softIsoRadius(c, 30, 1.0, 0.5), 15.0, 1e-10);
  // The printed +2.444 would not vanish at R: C(R) = -4/9 + 17/9 + 22/9 + 1 = 44/9.
  SoftField printed({softAt({0, 0, 0}, 30)}, SoftCoefficients{-4.0 / 9, 17.0 / 9, 22.0 / 9});
  EXPECT_NEAR(printed.wyvill(1.0), 44.0 / 9, 1e-12);
}

TEST(SoftField, BlobAndSuperquadricFormulas) {
  SoftField blob({{PrimitiveKind::Blob, {1, 2, 3}, 2.0, 0.5, 1.0}});
  EXPECT_NEAR(blob.value({4, 6, 3}), 2.0 * std::exp(-0.5 * 5.0), 1e-15);  // b e^{-a r}, r = 5
  SoftField gauss({{PrimitiveKind::Blob, {1, 2, 3}, 2.0, 0.5, 1.0}}, {}, BlobDistance::Squared);
  EXPECT_NEAR(gauss.value({4, 6, 3}), 2.0 * std::exp(-0.5 * 25.0), 1e-15);
  // Superquadric with e1 = e2 = 1 is Blinn's Gaussian bump.
  Primitive sq{PrimitiveKind::Superquadric, {1, 2, 3}, 2.0, 0.5, 1.0, 1.0, 1.0};
  SoftField sqf({sq});
  EXPECT_NEAR(sqf.value({4, 6, 3}), gauss.value({4, 6, 3}), 1e-15);
  sq.e1 = 0.5;
  sq.e2 = 2.0;
  SoftField sq2({sq});
  const double r = std::pow(std::pow(1.0, 1.0) + std::pow(2.0, 1.0), 4.0) + std::pow(0.5, 4.0);
  EXPECT_NEAR(sq2.value({2, 4, 3.5}), 2.0 * std::exp(-0.5 * r), 1e-12);
}

TEST(SoftField, ExactGradientsMatchCentralDifferences) {
  SoftField f(mixed());
  for (Vec3 p : {Vec3(11, 12, 9), Vec3(18, 14, 15), Vec3(14.5, 15.5, 13.2), Vec3(1, 5, 5)}) {
    Vec3 g = f.gradient(p);
    for (int a = 0; a < 3; ++a) {
      Vec3 e{0, 0, 0};
      e[a] = 1e-5;
      EXPECT_NEAR(g[a], (f.value(p + e) - f.value(p - e)) / 2e-5, 1e-6) << a;
    }
  }
}

TEST(SoftSample, EqualsDirectEvaluationBitForBit) {
  SoftField f(mixed());
  SampleStats st;
  Volume<float> v = sampleSoftField(f, 28, 26, 24, {1, 1.25, 1}, {0.5, -1, 0}, &st);
  Volume<float> d = sampleDirect(f, 28, 26, 24, {1, 1.25, 1}, {0.5, -1, 0});
  ASSERT_EQ(v.values().size(), d.values().size());
  for (size_t i = 0; i < v.values().size(); ++i) ASSERT_EQ(v.values()[i], d.values()[i]) << i;
  // And each voxel is the field at its world position.
  for (int64_t k = 0; k < 24; k += 5)
    for (int64_t j = 0; j < 26; j += 3)
      for (int64_t i = 0; i < 28; i += 2)
        EXPECT_EQ(v.at(i, j, k), float(f.value({0.5 + i * 1.0, -1 + j * 1.25, 0 + k * 1.0})));
}

TEST(SoftSample, FiniteRadiusEvaluatesExactlyTheVoxelsWithinEachRadius) {
  std::vector<Primitive> prims = {softAt({10.2, 12.5, 8.1}, 7.5),
                                  softAt({20.7, 14.0, 16.3}, 11.0),
                                  softAt({-3, 5, 5}, 6),
                                  softAt({100, 100, 100}, 5) /* no voxel */,
                                  softAt({15, 15, 15}, 4.0) /* radius hits voxel centres exactly */,
                                  softAt({1e200, 3, -1e200}, 5) /* far away: clamped box */};
  SoftField f(prims);
  const int64_t nx = 32, ny = 30, nz = 28;
  SampleStats st;
  sampleSoftField(f, nx, ny, nz, {1, 1, 1}, {0, 0, 0}, &st);
  uint64_t within = 0;
  for (const auto& q : prims)
    for (int64_t k = 0; k < nz; ++k)
      for (int64_t j = 0; j < ny; ++j)
        for (int64_t i = 0; i < nx; ++i) {
          Vec3 d = Vec3(double(i), double(j), double(k)) - q.centre;
          within += dot(d, d) < q.radius * q.radius ? 1 : 0;
        }
  EXPECT_EQ(st.voxels, uint64_t(nx * ny * nz));
  EXPECT_EQ(st.all_pairs, st.voxels * prims.size());
  EXPECT_EQ(st.primitive_evaluations, within);
  EXPECT_LT(st.primitive_evaluations, st.all_pairs);
  EXPECT_LE(st.primitive_evaluations, st.box_voxels);
  // Blobs and superquadrics have no finite radius: evaluated at every voxel.
  std::vector<Primitive> inf = prims;
  inf.push_back({PrimitiveKind::Blob, {5, 5, 5}, 1, 0.2, 1});
  SampleStats st2;
  sampleSoftField(SoftField(inf), nx, ny, nz, {1, 1, 1}, {0, 0, 0}, &st2);
  EXPECT_EQ(st2.primitive_evaluations, within + st.voxels);
}

TEST(SoftSample, IdenticalWithOneAndTwoThreads) {
  SoftField f(mixed());
  Volume<float> a, b;
  SampleStats sa, sb;
  {
    tbb::global_control gc(tbb::global_control::max_allowed_parallelism, 1);
    a = sampleSoftField(f, 30, 30, 30, {1, 1, 1}, {0, 0, 0}, &sa);
  }
  {
    tbb::global_control gc(tbb::global_control::max_allowed_parallelism, 2);
    b = sampleSoftField(f, 30, 30, 30, {1, 1, 1}, {0, 0, 0}, &sb);
  }
  EXPECT_EQ(a.values(), b.values());
  EXPECT_EQ(sa.primitive_evaluations, sb.primitive_evaluations);
  EXPECT_EQ(sa.box_voxels, sb.box_voxels);
}

TEST(SoftField, BadInputIsRejectedNamingTheParameter) {
  auto msg = [](std::vector<Primitive> p) {
    try {
      SoftField f(std::move(p));
    } catch (const InputError& e) { return std::string(e.what()); }
    return std::string();
  };
  EXPECT_NE(msg({softAt({0, 0, 0}, -1)}).find("radius"), std::string::npos);
  EXPECT_NE(msg({softAt({0, 0, 0}, 0)}).find("primitive 0: radius"), std::string::npos);
  EXPECT_NE(msg({{PrimitiveKind::Blob, {0, 0, 0}, 1, -0.5, 1}}).find("decay"), std::string::npos);
  EXPECT_NE(msg({{PrimitiveKind::Superquadric, {0, 0, 0}, 1, 0.5, 1, 0, 1}}).find("e1"), std::string::npos);
  EXPECT_NE(msg({softAt({NAN, 0, 0}, 1)}).find("centre"), std::string::npos);
  EXPECT_NE(msg({}).find("at least one"), std::string::npos);
  EXPECT_THROW(parsePrimitiveKind("metaball"), InputError);
  EXPECT_THROW(softIsoRadius({}, 30, 1.0, 1.5), InputError);
}
