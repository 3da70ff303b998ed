// Direct surface rendering (thesis §4.4, render):
//  - one ray per pixel (Camera::ray), clipped to the box of voxel centres [0, n−1]³ (index space);
//  - Amanatides–Woo traversal over cells (a cell is bounded by eight voxels);
//  - a pre-computed bit volume of transverse cells (eq. 4.13 with the project's one inside rule,
//    that of marching cubes' eq. 2.5: a voxel is inside when its value is >= τ, so a cell is
//    transverse when min < τ <= max), so a non-transverse cell costs a bit test;
//  - linear rule (the thesis): the values α, β at the ray's entry and exit points are bilinear
//    interpolations on the cell faces (the exit value of cell k is kept as the entry value of
//    cell k+1); the span is transverse when one end is < τ and the other >= τ, and the surface
//    point is γ = α + (β − α)(τ − f(α))/(f(β) − f(α)) (eq. 4.14);
//  - exact rule (beyond the thesis): in every transverse cell the trilinear interpolant along
//    the ray is a cubic in t; its first root in the span (sign change of f − τ, found between
//    the cubic's critical points by bisection) is the surface point, so spans with two crossings
//    (thin features, grazing rays) are not missed;
//  - normal: trilinear interpolation, at γ, of the central-difference gradients (eq. 4.11, per
//    world unit) of the cell's eight voxels; outward = −∇f (inside is f >= τ);
//  - Phong headlight (eq. 4.6) and depth cueing (eq. 4.5), see Shading.
#pragma once

#include <cstdint>
#include <vector>

#include "dsr/shading.h"
#include "dsr/sparse_cells.h"

namespace voxlab::dsr {

/// plain: Amanatides–Woo over every cell (the thesis' choice); blocks: the octree option as a
/// two-level hierarchy (empty 8³ blocks jumped in one step, the cell traversal restarted in each
/// non-empty block) — the thesis found octree traversal slower; measured in bench_dsr.
enum class Traversal { plain, blocks };

/// @brief A partial mirror on one face of the volume's box (§4.4.3, the images of page 91): a
/// ray leaving the box through it is reflected back into the volume. The pixel becomes
/// colour × ((1 − reflectivity)·Ia·ka + reflectivity × what the reflected ray sees, depth-cued by
/// its distance from the mirror); mirrors only show where the primary ray misses the surface.
struct Mirror {
  int axis = 2;   ///< 0, 1, 2 = x, y, z
  int side = -1;  ///< −1: the face at the low end of the axis, +1: the high end
  Vec3 colour{1, 1, 1};
  double reflectivity = 0.7;
};

struct DsrOptions {
  double threshold = 0;
  Intersection intersection = Intersection::linear;
  Traversal traversal = Traversal::plain;
  Shading shading;
  std::vector<Plane> planes;    ///< cut planes applied while tracing (a full re-render with a cut)
  std::vector<Mirror> mirrors;  ///< partial mirrors on the box faces
  int mirror_bounces = 2;       ///< reflections followed per pixel
  /// Texture mapping (§4.4.3): a second volume sampled (trilinearly, world coordinates) at the
  /// surface point, mapped through colour_map over [texture_lo, texture_hi], replaces the colour.
  const Volume<float>* texture = nullptr;
  double texture_lo = 0, texture_hi = 1;
  ColourMap colour_map = ColourMap::rainbow;
  int tile = 16;
};

/// @brief Counters of one render (sums over rays; deterministic).
struct DsrStats {
  uint64_t rays = 0;               ///< primary rays (pixels)
  uint64_t rays_in_box = 0;        ///< rays meeting the volume's box
  uint64_t cells_visited = 0;      ///< cells the traversal entered
  uint64_t transverse_tested = 0;  ///< cells whose transverse bit was set (span tested)
  uint64_t face_values = 0;        ///< bilinear face interpolations (α, β)
  uint64_t intersections = 0;      ///< surface points found (kept or cut away)
  uint64_t normals = 0;            ///< surface normals computed (8 gradients each)
  uint64_t hit_pixels = 0;         ///< pixels showing a surface
  uint64_t blocks_visited = 0;     ///< blocks traversed (Traversal::blocks)
  uint64_t reflected_rays = 0;     ///< rays reflected by mirrors
  uint64_t texture_samples = 0;    ///< texture values sampled
  uint64_t transverse_cells = 0;   ///< set bits in the bit volume
  uint64_t bit_volume_bytes = 0;
  // sparse input only (0 for a dense volume): what reading the tree through its slot table cost
  uint64_t slot_table_bytes = 0;     ///< the slot table (one slot per 8³ leaf position of the box)
  uint64_t leaf_slots = 0;           ///< slots holding a leaf (the rest are tiles or background)
  uint64_t bit_blocks_examined = 0;  ///< 8³ blocks of cells whose cells the bit volume build tested
  DsrStats& operator+=(const DsrStats& o);
};

/// @brief The transverse-cell bit volume of §4.4.2 for one or several thresholds (a cell is set
/// when it is transverse for any of them), in the layout of the traversal that reads it:
///  - Traversal::plain (the thesis's): rows of cells along x padded to 64-bit words, and a coarse
///    byte per block of kBlock³ cells;
///  - Traversal::blocks: one 512-bit line (64 bytes, a cache line) per non-empty block of 8³
///    cells, bit z · 64 + y · 8 + x, and an index per block (0 = empty). A ray's steps inside a
///    block read one line, and empty blocks cost no bits: at 1024³ the flat rows are 110 MB whose
///    z neighbours lie 128 KB apart, the lines of a narrow band's surface a few MB.
/// The set of transverse cells is the same in both layouts.
class TransverseBits {
 public:
  TransverseBits() = default;
  TransverseBits(const Volume<float>& v, const std::vector<double>& thresholds, Traversal layout = Traversal::plain);
  /// The same bits from a sparse volume's slot table (sparse_bits.cpp): only the 8³ blocks of
  /// cells whose slots' ranges hold a threshold are looked at.
  TransverseBits(const SparseCells& s, const std::vector<double>& thresholds, Traversal layout = Traversal::plain);
  Traversal layout() const { return layout_; }
  bool test(int64_t i, int64_t j, int64_t k) const;
  uint64_t count() const { return count_; }
  const uint64_t* words() const { return words_.data(); }  ///< the flat layout's rows
  static constexpr int64_t kBlock = 8;                     ///< cells per block edge of the coarse level
  bool block(int64_t bi, int64_t bj, int64_t bk) const { return blocks_[size_t((bk * by_ + bj) * bx_ + bi)] != 0; }
  int64_t blocksX() const { return bx_; }
  int64_t blocksY() const { return by_; }
  int64_t blocksZ() const { return bz_; }
  int64_t rowsPerSlab() const { return cy_; }  ///< cell rows per z slab (ny − 1)
  int64_t wordsPerRow() const { return wpr_; }
  /// The fine level: the flat rows, or the block lines and their index.
  size_t bytes() const {
    return words_.size() * sizeof(uint64_t) + lines_.size() * sizeof(uint64_t) + index_.size() * sizeof(uint32_t);
  }
  size_t blockBytes() const { return blocks_.size(); }
  const uint8_t* blockBytesData() const { return blocks_.data(); }  ///< the coarse level, x fastest
  /// The 8 words of block `b`'s line (blocks layout; b = (bk · by + bj) · bx + bi, non-empty).
  const uint64_t* line(size_t b) const { return &lines_[size_t(index_[b] - 1) * 8]; }
  /// Blocks of 8³ cells whose cells the sparse build looked at (0 for a dense build).
  uint64_t blocksExamined() const { return blocks_examined_; }
  /// Same layout, box and transverse cells.
  bool operator==(const TransverseBits& o) const;

 private:
  /// The box of cx × cy × cz cells and its block grid; for the flat layout the zeroed rows.
  void allocate(int64_t cx, int64_t cy, int64_t cz);
  /// The count and the coarse level, from the fine bits.
  void finish();
  /// The blocks layout: line(bi, bj, bk, words) fills a block's 8 words (all zero: empty), in
  /// parallel over z rows of blocks; the lines are stored in block order.
  template <class LineOf>
  void fillLines(LineOf&& line);
  /// The fine bits of the candidate blocks of a slot table (sparse_bits.cpp).
  template <class T>
  void fillFrom(const SparseCellsOf<T>& c, const std::vector<double>& thresholds);
  template <class T>
  void fillLinesFrom(const SparseCellsOf<T>& c, const std::vector<double>& thresholds);
  Traversal layout_ = Traversal::plain;
  int64_t cx_ = 0, cy_ = 0, cz_ = 0, wpr_ = 0;
  std::vector<uint64_t> words_;  ///< flat layout
  std::vector<uint64_t> lines_;  ///< blocks layout: 8 words per non-empty block
  std::vector<uint32_t> index_;  ///< blocks layout: 1 + the line of each block, 0 = empty
  uint64_t count_ = 0;
  int64_t bx_ = 0, by_ = 0, bz_ = 0;
  std::vector<uint8_t> blocks_;  ///< coarse level: a byte per block of kBlock³ cells, 1 = any transverse
  uint64_t blocks_examined_ = 0;
};

/// @brief Direct surface rendering of `vol` (float copy of the data; dimensions >= 2) at
/// opt.threshold. @throws InputError for a volume with a dimension < 2
RenderResult render(const Volume<float>& vol, const Camera& cam, const DsrOptions& opt, DsrStats* stats = nullptr);
/// @brief As render with a prebuilt bit volume (for the same threshold).
RenderResult render(const Volume<float>& vol, const TransverseBits& bits, const Camera& cam, const DsrOptions& opt,
                    DsrStats* stats = nullptr);
/// @brief As render on the densified box of a sparse volume, read through its slot table (no
/// dense copy): the same image and counters as render(densify(...)) with the same options.
RenderResult render(const SparseCells& cells, const TransverseBits& bits, const Camera& cam, const DsrOptions& opt,
                    DsrStats* stats = nullptr);
}  // namespace voxlab::dsr
