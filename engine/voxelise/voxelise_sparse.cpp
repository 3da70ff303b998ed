// voxeliseMeshSparse (voxelise.h): the blocks of voxelise_sparse_blocks.cpp as the leaves of an
// OpenVDB float tree, the signs of everything else by signed flood fill. The one OpenVDB
// translation unit of the sparse voxeliser.
#include <openvdb/tools/SignedFloodFill.h>

#include <algorithm>

#include "core/error.h"
#include "core/sparse_volume_vdb.h"
#include "core/stage.h"  // Timer
#include "io/vdb_grid.h"
#include "voxelise/voxelise.h"
#include "voxelise/voxelise_internal.h"

namespace voxlab::voxelise {
namespace {

using voxelise_internal::SparseBlock;

/// Leaf of the tree holding one block (values of every voxel, band and on voxels active).
openvdb::FloatTree::LeafNodeType* toLeaf(const SparseBlock& b, float outside) {
  const openvdb::Coord c(int(b.origin[0]), int(b.origin[1]), int(b.origin[2]));
  auto* leaf = new openvdb::FloatTree::LeafNodeType(c, outside, false);
  float* v = leaf->buffer().data();
  std::copy(b.value.begin(), b.value.end(), v);
  for (uint32_t off = 0; off < 512; ++off)
    if (b.isActive(off)) leaf->setActiveState(off, true);
  return leaf;
}

/// Inside voxels of the grid held by tiles (the blocks without band voxels): a tile is inside
/// when its value has the sign of the inside.
uint64_t insideTileVoxels(const openvdb::FloatTree& tree, const openvdb::CoordBBox& gridBox, bool inside_positive) {
  uint64_t n = 0;
  for (auto it = tree.cbeginValueAll(); it; ++it) {
    if (!it.isTileValue()) continue;
    const float v = *it;
    if (inside_positive ? !(v > 0) : !(v < 0)) continue;
    openvdb::CoordBBox b = it.getBoundingBox();
    b.intersect(gridBox);
    if (!b.empty()) n += uint64_t(b.volume());
  }
  return n;
}

}  // namespace

SparseVolume voxeliseMeshSparse(const Mesh& mesh, const VoxeliseOptions& o, VoxeliseStats& st) {
  using namespace voxelise_internal;
  checkInput(mesh, o);
  if (o.band != BandMode::Narrow)
    throw InputError(
        "voxelise: sparse storage holds the narrow band (band: narrow); band: all or dense is a dense volume");
  const int64_t nx = o.dims[0], ny = o.dims[1], nz = o.dims[2];
  // One root child (an internal node of 4096^3 voxels) holds the whole grid, so the flood fill
  // never has to guess the sign of a root-level gap between children.
  constexpr int64_t kMaxDim = 4096;
  if (nx > kMaxDim || ny > kMaxDim || nz > kMaxDim)
    throw InputError("voxelise: sparse grids are limited to 4096 voxels per axis");
  const Grid g{nx, ny, nz, o.origin, o.spacing, size_t(nx) * size_t(ny) * size_t(nz)};
  st = VoxeliseStats{};
  st.triangles = mesh.numTriangles();
  st.voxels = g.nvox;
  std::vector<std::unique_ptr<SparseBlock>> blocks = sparseBlocks(mesh, o, g, st);

  Timer timer;
  const float far = float(o.far_voxels * std::min({o.spacing.x, o.spacing.y, o.spacing.z}));
  const float outside = o.inside_positive ? -far : far;
  openvdb::FloatGrid::Ptr grid = openvdb::FloatGrid::create(outside);
  grid->setTransform(io::volumeTransform(o.spacing, o.origin));
  grid->setName("sdf");
  openvdb::FloatTree& tree = grid->tree();
  for (auto& b : blocks) {
    st.inside_voxels += b->inside;
    tree.addLeaf(toLeaf(*b, outside));
    b.reset();  // each block's memory goes back as its leaf takes over
  }
  // Tiles only (minLevel 1): the leaves already hold every voxel's value. Negative values mark
  // one side whichever sign the inside has: that side's tiles get -far, the other's +far; the
  // fill sets the background to +far, which is the inside when inside is positive.
  openvdb::tools::signedFloodFillWithValues(tree, far, -far, true, 1, 1);
  tree.root().setBackground(outside, false);
  const openvdb::CoordBBox gridBox(openvdb::Coord(0, 0, 0), openvdb::Coord(int(nx - 1), int(ny - 1), int(nz - 1)));
  st.inside_voxels += insideTileVoxels(tree, gridBox, o.inside_positive);
  if (!o.inside_positive) grid->setGridClass(openvdb::GRID_LEVEL_SET);
  st.grid_ms = timer.ms();
  return wrapGrid(openvdb::FloatGrid::ConstPtr(grid));
}

}  // namespace voxlab::voxelise
