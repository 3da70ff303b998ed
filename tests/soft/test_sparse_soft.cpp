// The sparse soft-field sampler against the dense one: the same value at every voxel, bit for
// bit, active exactly where some soft object contributes, the same work counters; refused for
// primitives whose support is not bounded.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "core/error.h"
#include "core/sparse_reader.h"
#include "soft/soft_field.h"

using namespace voxlab;
using namespace voxlab::soft;

TEST(SparseSoftField, EqualsDenseAtEveryVoxel) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> pos(-6, 46), rad(2, 9), str(0.3, 1.5);
  std::vector<Primitive> prims;
  for (int q = 0; q < 40; ++q)  // overlapping, some reaching past the grid
    prims.push_back({PrimitiveKind::Soft, {pos(rng), pos(rng), pos(rng)}, str(rng), 1.0, rad(rng)});
  const SoftField f(prims);
  const int64_t nx = 41, ny = 37, nz = 45;
  const Vec3 h{1, 1.25, 0.9}, org{0.5, -1, 0};
  SampleStats ds, ss;
  const Volume<float> dense = sampleSoftField(f, nx, ny, nz, h, org, &ds);
  const SparseVolume sparse = sampleSoftFieldSparse(f, nx, ny, nz, h, org, &ss);
  SparseProbe probe(sparse);
  size_t wrong = 0, active = 0, nonzero = 0;
  for (int64_t k = 0; k < nz; ++k)
    for (int64_t j = 0; j < ny; ++j)
      for (int64_t i = 0; i < nx; ++i) {
        const float want = dense.at(i, j, k), got = float(probe.value(i, j, k));
        if (std::memcmp(&want, &got, 4) != 0 && wrong++ < 5)
          ADD_FAILURE() << "voxel (" << i << ", " << j << ", " << k << "): dense " << want << ", sparse " << got;
        active += probe.isActive(i, j, k);
        nonzero += want != 0;
      }
  EXPECT_EQ(wrong, 0u);
  EXPECT_GE(active, nonzero);  // active: a contribution was summed (it may round to 0 at r ~ R)
  EXPECT_EQ(uint64_t(sparse.activeVoxels()), active);
  EXPECT_LT(active, uint64_t(nx * ny * nz));
  EXPECT_EQ(ss.primitive_evaluations, ds.primitive_evaluations);
  EXPECT_EQ(ss.box_voxels, ds.box_voxels);
  EXPECT_EQ(ss.all_pairs, ds.all_pairs);
}

TEST(SparseSoftField, RefusesUnboundedPrimitives) {
  const SoftField f({{PrimitiveKind::Soft, {5, 5, 5}, 1, 1, 3}, {PrimitiveKind::Blob, {9, 9, 9}, 1, 1, 3}});
  EXPECT_THROW(sampleSoftFieldSparse(f, 16, 16, 16, {1, 1, 1}, {0, 0, 0}), InputError);
}
