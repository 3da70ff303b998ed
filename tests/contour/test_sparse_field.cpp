// contour.field's sparse output (buildSparseField, built plane by plane without the dense volume)
// against the dense one: every voxel reads the value buildField returns, bit for bit, and the grid
// has the same active voxels, for the thesis's synthetic stacks and a sliced phantom, with every
// option that changes the planes (function, band, subdivisions, between, caps, uneven slices).
#include <gtest/gtest.h>

#include <cstring>

#include "contour/field.h"
#include "contour/phantoms.h"
#include "contour/slice_mesh.h"
#include "core/sparse_reader.h"

using namespace voxlab;
using namespace voxlab::contour;

namespace {

void expectSparseEqualsDense(const ContourStack& stack, const FieldOptions& o) {
  FieldStats ds, ss;
  const Volume<float> dense = buildField(stack, o, &ds);
  const SparseVolume sparse = buildSparseField(stack, o, &ss);
  SparseProbe probe(sparse);
  size_t wrong = 0;
  for (int64_t k = 0; k < dense.nz(); ++k)
    for (int64_t j = 0; j < dense.ny(); ++j)
      for (int64_t i = 0; i < dense.nx(); ++i) {
        const float want = dense.at(i, j, k), got = float(probe.value(i, j, k));
        if (std::memcmp(&want, &got, 4) != 0 && wrong++ < 5)
          ADD_FAILURE() << "voxel (" << i << ", " << j << ", " << k << "): dense " << want << ", sparse " << got;
      }
  EXPECT_EQ(wrong, 0u);
  EXPECT_EQ(ss.vdb_active_voxels, ds.vdb_active_voxels);
  EXPECT_EQ(uint64_t(sparse.activeVoxels()), ds.vdb_active_voxels);
  EXPECT_EQ(ss.distance_voxels, ds.distance_voxels);
  EXPECT_EQ(ss.planes, ds.planes);
  EXPECT_EQ(ss.dense_bytes, 0u);  // no dense volume was made
}

}  // namespace

TEST(SparseField, SyntheticStacksEqualDense) {
  for (const std::string& name : syntheticCaseNames()) {
    SCOPED_TRACE(name);
    const SyntheticCase c = syntheticCase(name);
    FieldOptions o;
    o.nx = o.ny = c.grid;
    o.has_extent = true;
    o.x0 = o.y0 = 0;
    o.x1 = o.y1 = c.resolution;
    expectSparseEqualsDense(c.stack, o);
  }
}

TEST(SparseField, EveryPlaneOptionEqualsDense) {
  const ContourStack stack = sliceMesh(phantomMesh(phantom("torus_x"), 0.5), 2.5, false, 0);
  for (auto fn : {FieldOptions::Function::distance, FieldOptions::Function::decision})
    for (bool band : {true, false})
      for (int sub : {1, 3})
        for (auto between : {FieldOptions::Between::linear, FieldOptions::Between::cubic})
          for (auto caps : {FieldOptions::Caps::none, FieldOptions::Caps::flat, FieldOptions::Caps::half}) {
            FieldOptions o;
            o.cell_size = 1.0;
            o.function = fn;
            o.narrow_band = band;
            o.z_subdivisions = sub;
            o.between = between;
            o.caps = caps;
            SCOPED_TRACE(testing::Message() << "band " << band << " sub " << sub << " caps " << int(caps));
            expectSparseEqualsDense(stack, o);
          }
}

TEST(SparseField, UnevenSlicesEqualDense) {
  ContourStack stack = sliceMesh(phantomMesh(phantom("ellipsoid"), 0.5), 2.0, false, 0);
  for (size_t s = 0; s < stack.slices.size(); ++s) stack.slices[s].z += (s % 3 == 0) ? 0.4 : 0.0;
  FieldOptions o;
  o.cell_size = 1.0;
  o.z_subdivisions = 2;
  expectSparseEqualsDense(stack, o);
}
