// The phases of voxeliseMesh (voxelise.cpp), each in a file of its own:
//   1. the state field by scan conversion along x rows (eq. 5.2)     voxelise_state.cpp
//   2. the voxels that need a distance (eq. 5.4)                      voxelise_band.cpp
//   3. the distances of those voxels (§5.5)                           voxelise_distance.cpp
//   4. the signed volume, band and state outputs                      voxelise_assemble.cpp
//   5. dense mode: the exact distance of every other voxel            voxelise_assemble.cpp
// and of voxeliseMeshSparse (voxelise_sparse.cpp):
//   1-3. the 8^3 blocks holding band voxels, their states, band and distances  voxelise_sparse_blocks.cpp
//   4.   the OpenVDB tree of those blocks, signs of the rest by flood fill    voxelise_sparse.cpp
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "core/mesh.h"
#include "voxelise/voxelise.h"

namespace voxlab::voxelise::voxelise_internal {

/// The voxel grid of one voxelisation: its sizes, linear voxel index and voxel positions.
struct Grid {
  int64_t nx = 0, ny = 0, nz = 0;
  Vec3 origin, spacing;
  size_t nvox = 0;

  size_t lin(int64_t i, int64_t j, int64_t k) const { return size_t((k * ny + j) * nx + i); }
  Vec3 pos(int64_t i, int64_t j, int64_t k) const {
    return Vec3(origin.x + double(i) * spacing.x, origin.y + double(j) * spacing.y, origin.z + double(k) * spacing.z);
  }
  /// The position of voxel `v` (a linear index).
  Vec3 posOf(size_t v) const {
    return pos(int64_t(v % size_t(nx)), int64_t((v / size_t(nx)) % size_t(ny)), int64_t(v / size_t(nx * ny)));
  }
};

/// @throws InputError for an empty mesh, non-finite vertices, or a bad grid (both voxelisers).
void checkInput(const Mesh& mesh, const VoxeliseOptions& o);

/// Phase 1: the state field, one byte per voxel: +1 inside, −1 outside, 0 on the surface, by the
/// sign rule of `o`. Fills the scan's and the winding sign's counters of `st`.
std::unique_ptr<int8_t[]> stateField(const Mesh& mesh, const VoxeliseOptions& o, const Grid& g, VoxeliseStats& st);

/// Phase 2: the voxels that need a distance, in index order: eq. 5.4's narrow band, or every
/// voxel for BandMode::All.
std::vector<uint32_t> bandVoxels(const int8_t* S, const Grid& g, BandMode mode);

/// Phase 3: the unsigned distance of each band voxel to the mesh by o.method, with o's culling
/// and candidate lists. Fills the distance counters of `st`.
std::vector<float> bandDistances(const Mesh& mesh, const VoxeliseOptions& o, const Grid& g,
                                 const std::vector<uint32_t>& band, VoxeliseStats& st);

/// Phase 4: res.sdf, res.band and res.state from the state field and the band's distances.
/// Fills inside_voxels and on_voxels.
void assembleVolumes(const int8_t* S, const std::vector<uint32_t>& band, const std::vector<float>& dist,
                     const VoxeliseOptions& o, const Grid& g, VoxeliseResult& res);

/// Phase 5 (BandMode::Dense): the exact distance of every voxel outside the band, into res.sdf.
/// Fills the far-field counters.
void denseFarField(const Mesh& mesh, const int8_t* S, const VoxeliseOptions& o, const Grid& g, VoxeliseResult& res);

constexpr int64_t kLeaf = 8;  // block edge: OpenVDB's leaf nodes

/// One 8^3 block of the sparse result, values and active flags in OpenVDB's leaf order
/// (offset = x << 6 | y << 3 | z): every voxel holds what the dense volume holds there (band
/// voxels their signed distance, on voxels 0, the others ±far by state; outside the grid −far
/// of the outside), band and on voxels active.
struct SparseBlock {
  std::array<int64_t, 3> origin{};  ///< voxel index of the block's (0, 0, 0)
  std::array<float, 512> value{};
  std::array<uint64_t, 8> active{};
  uint64_t inside = 0;  ///< inside voxels of the block in the grid
  void setActive(uint32_t off) { active[off >> 6] |= uint64_t(1) << (off & 63); }
  bool isActive(uint32_t off) const { return (active[off >> 6] >> (off & 63)) & 1; }
};

/// Sparse phases 1-3: the blocks holding band or on voxels (in (z, y, x) order), computed block
/// by block with a halo of two voxels, never a dense volume. Fills the counters of `st` the
/// blocks know (inside_voxels: those of the returned blocks only) and state_ms (choosing the
/// blocks), band_ms (their states, band and distances), distance_ms (exact fallback queries).
std::vector<std::unique_ptr<SparseBlock>> sparseBlocks(const Mesh& mesh, const VoxeliseOptions& o, const Grid& g,
                                                       VoxeliseStats& st);

}  // namespace voxlab::voxelise::voxelise_internal
