// A fast modern CPU renderer for Levoy's shaded front-to-back model (beyond the thesis): the
// image model of render() with Model::levoy_f2b and Sampling::trilinear (raycast.h), with the
// work that does not depend on the view moved into a build step that is kept across frames.
//
// FastVolume::build (once per volume and transfer function):
//  - pre-classification as classifyVoxels (the same straight, unassociated RGBA per voxel),
//  - the voxel normals of raycast.h (normalised central differences, eq. 3.10/3.11, one-sided
//    on the border; computed in double, stored as 16-bit fixed point, error <= 1.5e-5 per
//    component),
//  - 8 bytes per voxel record: the normal and an index into a palette of the distinct classified
//    colours (exact floats; the thesis's step transfer functions give a handful, 8-bit data at
//    most 256; more than 65,536 distinct colours is an InputError — use vr.levoy), so a cell's 8
//    corners are 4 pairs of adjacent records instead of 8 rgba and 48 value reads; records are
//    kept only where a sample can read them (RecordLayout::bricked, chosen whenever it is the
//    smaller: a brick of (block+1)^3 records per non-empty block, so every cell of the block has
//    its 8 corners in its own brick — a 512^3 scene with 3 % non-empty blocks keeps 47 MB instead
//    of 1 GB), or for every voxel in volume order (RecordLayout::dense, when most blocks are
//    non-empty); a block's first record is found through a table of one offset per block, and
//    the image does not depend on the layout (tested byte for byte),
//  - a min-max block map for empty-space skipping: the cells are grouped into blocks of
//    `block`^3 cells; a block is empty when every voxel touching its cells has alpha 0; each
//    block stores its Chebyshev distance (in blocks) to the nearest non-empty block, so a ray
//    leaves a whole cube of empty blocks in one jump (proximity clouds, Cohen & Sheffer 1994),
//  - an occupancy bit per cell (1 iff a corner has alpha > 0; 0.9 MB for CThead, cache-resident):
//    samples in transparent cells of non-empty blocks are rejected without reading voxels.
//
// renderFast (per frame): the rays, clipping and sample positions of render() (the same code),
// so every sample lies exactly where vr.levoy puts it. A sample whose cell has 8 transparent
// corners has interpolated alpha exactly 0 and contributes nothing in render(); such samples are
// not evaluated: (1) a ray's samples are restricted to the box of the non-empty blocks; (2) in an
// empty block whose Chebyshev distance d >= min_jump, the ray jumps out of the cube of empty
// blocks b - (d-1) .. b + (d-1) to the first sample at its exit face; (3) other samples are
// rejected by the cell's occupancy bit before any voxel is read. Box ends and jump targets keep
// a margin of 1e-6 of an interval (samples that close to a face are evaluated normally), so
// rounding can never skip a non-empty sample.
// Empty-space skipping therefore never changes the image (tested byte for byte against
// skip_empty = false). Remaining differences to render(): rgba and normals are interpolated in
// float (render() uses double) and the normals are stored in 16 bits, the specular power uses
// repeated squaring for integer exponents; compositing, termination and shading are as
// render(). The image differs from vr.levoy's front-to-back image by rounding only (largest
// channel difference < 1e-3 tested; about 1e-4 on CThead).
// Adaptive termination (§3.5.3) and opacity correction (§3.4.4) as render(). Parallel over
// tiles of pixels (TBB), each pixel independent: the image and counters are byte-identical for
// any thread count.
//
// Packets (FastOptions::packets, default on; x86-64 CPUs with AVX2, detected at run time — the
// build has no -march flag; only the packet files are compiled with -mavx2 / -mavx512*):
// the rays of 4x2 neighbouring pixels of a tile are traced together, one ray per AVX2 lane.
// Each lane visits exactly the samples of the one-ray loop, with the same double operations in
// the same order (no FMA), takes the same jumps and counts the same; the packet steps to the
// smallest next sample of its lanes (lanes whose next sample lies further wait), so the latency
// of the position -> block distance -> occupancy chain and its branches is paid once for 8
// rays. Block indices are computed by an exact float division (no table lookups); the block
// distances, occupancy words and block record offsets are read by one scalar load per lane
// (vpgatherdd was the slower way to make the same vector on the Zen 5 host measured). With
// simd_shading (default on; integer specular exponent 0..64, no opacity correction) the occupied
// samples of the lanes are interpolated (each lane's 4 corner pairs read as 16-byte loads and
// transposed into one vector per field; the palette through a register permute when it has <= 8
// colours, else per-lane 16-byte loads transposed), shaded and composited in the lanes, again
// with the one-ray operations in the same order. The image and every counter are therefore
// bit-identical to packets = false (tested for both projections, steps, termination, opacity
// correction, depth cue, tiles, min_jump, skipping, exponents and palettes of > 8 colours).
// On CPUs with AVX-512 F/BW/DQ/VL, packets are 4x4 pixels of 16 lanes in 512-bit registers
// (fast_packet_avx512.cpp, compiled alone with those flags): the same lane arithmetic, so the
// same image and counters (tested against 8 lanes and one ray), in fewer instructions, which
// is what bounds the packet path (results/bench/RESULTS_vr_fast.md). Without AVX2 the one-ray
// path runs.
#pragma once

#include <cstdint>
#include <vector>

#include "core/camera.h"
#include "core/image.h"
#include "core/volume.h"
#include "volren/raycast.h"
#include "volren/transfer.h"

namespace voxlab::volren {

/// @brief View-independent data of the fast renderer (classification, normals, block map).
/// Where the voxel records live (FastVolume): automatic picks the smaller of the two.
enum class RecordLayout { automatic, dense, bricked };

class FastVolume {
 public:
  /// @param block edge of the empty-space blocks in cells (>= 1)
  /// @throws InputError for a dimension < 2 or block < 1
  static FastVolume build(const AnyVolume& vol, const TransferFunction& tf, int block = 8,
                          RecordLayout layout = RecordLayout::automatic);

  /// 8 bytes per voxel: index into palette() and the unit normal in 1/32767 units.
  struct Voxel {
    uint16_t colour;
    int16_t n[3];
  };
  static constexpr float kNormalScale = 1.0f / 32767.0f;
  /// The distinct classified colours (straight RGBA, exact values of classifyVoxels), as 4 floats.
  const float* palette() const { return palette_.data(); }
  size_t paletteSize() const { return palette_.size() / 4; }
  const Index3& dims() const { return dims_; }
  const Vec3& spacing() const { return spacing_; }
  Vec3 worldMin() const { return origin_; }
  Vec3 worldMax() const;
  Vec3 worldToIndex(const Vec3& p) const { return cdiv(p - origin_, spacing_); }
  /// The records; block b's cells read them from blockRecord(b) with strides recordStride().
  const Voxel* records() const { return vox_.data(); }
  uint64_t numRecords() const { return uint64_t(vox_.size()); }
  /// Records made in the build, a normal each (bricked: voxels on a face shared by two bricks
  /// count in each; slots past the volume's edge are not made).
  uint64_t numNormals() const { return normals_; }
  RecordLayout layout() const { return layout_; }
  /// Record offset of block b's first voxel (b * B, by * B, bz * B); 0 for an empty bricked block.
  const int64_t* blockRecords() const { return rec_base_.data(); }
  /// Record strides of one voxel step in y and z (x is 1).
  int64_t recordStrideY() const { return rsy_; }
  int64_t recordStrideZ() const { return rsz_; }
  /// blockRecords() as 32-bit offsets (the packet path's gathers); empty for >= 2^31 records.
  const std::vector<int32_t>& blockRecords32() const { return rec_base32_; }
  /// The record of voxel (i, j, k) as the cells of its block read it (the block of cell
  /// min(i, nx - 2), ...), or nullptr when that block is empty and holds no records.
  const Voxel* record(int64_t i, int64_t j, int64_t k) const;
  int block() const { return block_; }
  const Index3& blocks() const { return nb_; }
  /// 1 iff block (bx, by, bz) is empty (every voxel of its cells transparent).
  bool blockEmpty(int64_t bx, int64_t by, int64_t bz) const {
    return empty_[size_t((bz * nb_[1] + by) * nb_[0] + bx)] != 0;
  }
  /// Chebyshev distance in blocks to the nearest non-empty block (0: non-empty; d: every block
  /// within d - 1 of this one is empty; capped at 255).
  int blockDistance(int64_t bx, int64_t by, int64_t bz) const {
    return dist_[size_t((bz * nb_[1] + by) * nb_[0] + bx)];
  }
  const uint8_t* distances() const { return dist_.data(); }
  /// Box of the non-empty blocks in index space (voxel coordinates, closed): every cell outside
  /// it has transparent corners. lo > hi when the volume is entirely transparent.
  const Vec3& occupiedLo() const { return occ_lo_; }
  const Vec3& occupiedHi() const { return occ_hi_; }
  /// Bit per cell (at its base voxel's linear index): 1 iff one of its 8 corners has alpha > 0.
  const uint64_t* occupancy() const { return occ_.data(); }
  uint64_t numBlocks() const { return uint64_t(empty_.size()); }
  uint64_t numEmptyBlocks() const { return empty_count_; }
  uint64_t numVoxels() const { return uint64_t(dims_[0] * dims_[1] * dims_[2]); }
  /// Memory of the prepared data (voxel records, their block table, palette, block map, bits).
  uint64_t bytes() const {
    return uint64_t(vox_.size() * sizeof(Voxel) + rec_base_.size() * 8 + palette_.size() * 4 + empty_.size() +
                    dist_.size() + occ_.size() * 8);
  }

 private:
  Index3 dims_{0, 0, 0};
  Vec3 spacing_{1, 1, 1}, origin_{0, 0, 0};
  std::vector<Voxel> vox_;
  RecordLayout layout_ = RecordLayout::dense;
  std::vector<int64_t> rec_base_;
  std::vector<int32_t> rec_base32_;
  int64_t rsy_ = 0, rsz_ = 0;
  uint64_t normals_ = 0;
  std::vector<float> palette_;
  int block_ = 8;
  Index3 nb_{0, 0, 0};
  std::vector<uint8_t> empty_, dist_;
  std::vector<uint64_t> occ_;
  Vec3 occ_lo_{1, 1, 1}, occ_hi_{0, 0, 0};
  uint64_t empty_count_ = 0;
};

struct FastOptions {
  double step = 1.0;                ///< sample interval in voxels (index-space length), > 0
  double epsilon = 0.0;             ///< adaptive termination when the remaining transparency < epsilon
  bool opacity_correction = false;  ///< §3.4.4, as RenderOptions
  double opacity_reference = 1.0;
  bool depth_cue = false;  ///< multiply shading by 1 - z/Z (as RenderOptions::depth_cue)
  Lighting light;
  RGBA background{0, 0, 0, 1};
  bool skip_empty = true;  ///< empty-space skipping through the block map
  /// Jump only out of empty cubes of at least this Chebyshev distance (blocks); samples in
  /// blocks nearer to a non-empty one are rejected one by one through the occupancy bits,
  /// which is cheaper than a jump of one block. >= 1; never changes the image.
  int min_jump = 2;
  int tile = 16;  ///< tile edge in pixels (any value gives the same image)
  /// Trace packets of up to 8 neighbouring rays (4x2 pixels) in AVX2 lanes when the CPU has
  /// AVX2 (x86-64): the same samples, jumps, counters and bit-identical image as one ray at a
  /// time (false), only faster.
  bool packets = true;
  /// Lanes per packet: 0 the widest the CPU runs (16 in AVX-512 registers, 4x4 pixels, when it
  /// has AVX-512 F/BW/DQ/VL; else 8, 4x2), 8 or 16 to choose (16 without AVX-512 runs 8). The
  /// same image and counters whatever the choice.
  int packet_lanes = 0;
  /// With packets: interpolate and shade the lanes' samples together in AVX2 (same operations
  /// as one at a time: bit-identical); used with an integer specular exponent 0..64 and without
  /// opacity correction (otherwise each lane's sample is shaded on its own).
  bool simd_shading = true;
};

struct FastStats {
  uint64_t rays = 0, rays_hit = 0;
  uint64_t samples = 0;          ///< samples evaluated (8 voxel records read)
  uint64_t samples_skipped = 0;  ///< samples in empty blocks, not evaluated
  uint64_t block_skips = 0;      ///< jumps over (part of) an empty block
  uint64_t shaded_samples = 0;   ///< samples with alpha > 0 (normal interpolated and shaded)
  uint64_t terminated_rays = 0;  ///< stopped by adaptive termination
  double seconds = 0;            ///< wall time (not deterministic)
  FastStats& operator+=(const FastStats& o);
};

/// @brief The levoy_f2b / trilinear image of render() from the prepared volume.
/// @throws InputError for bad options (step <= 0, tile < 1, opacity_reference <= 0)
Image renderFast(const FastVolume& fv, const Camera& cam, const FastOptions& opt, FastStats* stats = nullptr);

/// @brief The RenderOptions of render() that renderFast reproduces (levoy_f2b, trilinear).
RenderOptions fastAsRenderOptions(const FastOptions& opt);

}  // namespace voxlab::volren
