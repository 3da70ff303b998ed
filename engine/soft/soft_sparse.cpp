// sampleSoftFieldSparse (soft_field.h): a field of soft objects, whose support is bounded by
// their radii, sampled only in the 8^3 blocks their boxes meet, straight into an OpenVDB tree.
#include <tbb/combinable.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <vector>

#include "core/error.h"
#include "core/sparse_volume_vdb.h"
#include "io/vdb_grid.h"
#include "soft/soft_field.h"
#include "soft/soft_field_internal.h"

namespace voxlab::soft {
namespace {

constexpr int64_t kLeaf = 8;

uint64_t blockKey(int64_t i, int64_t j, int64_t k) { return (uint64_t(k) << 42) | (uint64_t(j) << 21) | uint64_t(i); }

/// (block, primitive) for every block each soft object's box meets, sorted: per block its
/// primitives in primitive order, the order every voxel's sum runs in.
std::vector<std::pair<uint64_t, uint32_t>> blockPrimitives(const std::vector<soft_internal::VoxelBox>& boxes) {
  std::vector<std::pair<uint64_t, uint32_t>> pairs;
  for (uint32_t q = 0; q < boxes.size(); ++q) {
    const auto& b = boxes[q];
    if (b.empty()) continue;
    for (int64_t k = b.lo[2] / kLeaf; k <= b.hi[2] / kLeaf; ++k)
      for (int64_t j = b.lo[1] / kLeaf; j <= b.hi[1] / kLeaf; ++j)
        for (int64_t i = b.lo[0] / kLeaf; i <= b.hi[0] / kLeaf; ++i) pairs.push_back({blockKey(i, j, k), q});
  }
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

}  // namespace

SparseVolume sampleSoftFieldSparse(const SoftField& f, int64_t nx, int64_t ny, int64_t nz, Vec3 spacing, Vec3 origin,
                                   SampleStats* stats) {
  if (nx < 1 || ny < 1 || nz < 1) throw InputError("soft field: dims must be positive");
  if (!(spacing.x > 0 && spacing.y > 0 && spacing.z > 0)) throw InputError("soft field: spacing must be positive");
  if (nx > 4096 || ny > 4096 || nz > 4096) throw InputError("soft field: sparse grids are limited to 4096 per axis");
  const auto& prims = f.primitives();
  for (const auto& q : prims)
    if (q.kind != PrimitiveKind::Soft)
      throw InputError(std::string("soft field: storage sparse needs soft objects only (bounded by their radius); a ") +
                       primitiveKindName(q.kind) + " reaches every voxel");
  std::vector<soft_internal::VoxelBox> boxes(prims.size());
  for (size_t q = 0; q < prims.size(); ++q) boxes[q] = soft_internal::voxelBox(prims[q], {nx, ny, nz}, spacing, origin);
  const auto pairs = blockPrimitives(boxes);
  std::vector<size_t> starts;  // first pair of each block
  for (size_t p = 0; p < pairs.size(); ++p)
    if (p == 0 || pairs[p].first != pairs[p - 1].first) starts.push_back(p);
  starts.push_back(pairs.size());
  const size_t nblocks = starts.size() - 1;
  std::vector<openvdb::FloatTree::LeafNodeType*> leaves(nblocks, nullptr);
  tbb::combinable<SampleStats> counts;
  tbb::parallel_for(size_t(0), nblocks, [&](size_t b) {
    SampleStats& n = counts.local();
    const uint64_t key = pairs[starts[b]].first;
    const int64_t bi = int64_t(key & 0x1fffff) * kLeaf, bj = int64_t((key >> 21) & 0x1fffff) * kLeaf,
                  bk = int64_t(key >> 42) * kLeaf;
    double acc[512] = {};
    bool on[512] = {};
    for (size_t p = starts[b]; p < starts[b + 1]; ++p) {
      const Primitive& q = prims[pairs[p].second];
      const auto& bx = boxes[pairs[p].second];
      const double R2 = q.radius * q.radius;
      for (int64_t i = std::max(bi, bx.lo[0]); i <= std::min(bi + kLeaf - 1, bx.hi[0]); ++i)
        for (int64_t j = std::max(bj, bx.lo[1]); j <= std::min(bj + kLeaf - 1, bx.hi[1]); ++j)
          for (int64_t k = std::max(bk, bx.lo[2]); k <= std::min(bk + kLeaf - 1, bx.hi[2]); ++k) {
            const Vec3 d = soft_internal::voxelCentre(origin, spacing, i, j, k) - q.centre;
            const double r2 = dot(d, d);
            ++n.box_voxels;
            if (!(r2 < R2)) continue;  // the same expression as SoftField::contribution
            const size_t off = size_t(((i - bi) << 6) | ((j - bj) << 3) | (k - bk));
            acc[off] += q.strength * f.wyvill(r2 / R2);
            on[off] = true;
            ++n.primitive_evaluations;
          }
    }
    if (std::find(on, on + 512, true) == on + 512) return;
    auto* leaf = new openvdb::FloatTree::LeafNodeType(openvdb::Coord(int(bi), int(bj), int(bk)), 0.f, false);
    for (size_t off = 0; off < 512; ++off)
      if (on[off]) leaf->setValueOn(openvdb::Index(off), float(acc[off]));
    leaves[b] = leaf;
  });
  io::initVdb();
  auto grid = openvdb::FloatGrid::create(0.f);
  grid->setName("soft_field");
  grid->setTransform(io::volumeTransform(spacing, origin));
  for (auto* leaf : leaves)
    if (leaf) grid->tree().addLeaf(leaf);
  if (stats) {
    *stats = {};
    stats->voxels = uint64_t(nx * ny * nz);
    stats->all_pairs = stats->voxels * prims.size();
    counts.combine_each([&](const SampleStats& n) {
      stats->primitive_evaluations += n.primitive_evaluations;
      stats->box_voxels += n.box_voxels;
    });
  }
  return wrapGrid(openvdb::FloatGrid::ConstPtr(grid));
}

}  // namespace voxlab::soft
