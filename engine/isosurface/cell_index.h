// The 2D (min, max) index of thesis §2.5, a new acceleration method of the thesis: every cell
// whose samples are not all equal is listed once, in the bucket (p, q) of its minimum and
// maximum; the candidates for a threshold tau are the buckets with p <= P(tau) <= q. For integer
// data whose range fits in n buckets the data is "fully indexed" (gamma = 1, §2.5.2): the
// candidate set is exactly the set of transverse cells. Otherwise (12-bit, float) n × n buckets
// over [alpha, beta] give a superset the tiler filters.
//
// Conventions: a sample is inside iff value >= tau, so a cell is transverse iff
// min < tau <= max. (The thesis states min <= tau < max for "value > tau inside"; the bucket
// formulas below are the thesis's with that shift.) Cells touching the virtual shell have
// min = -infinity and live in an extra bucket row p = 0.
//
//   full (integer, max - min + 1 <= n): p = 1 + (min - alpha), q = max - alpha; query
//        t = ceil(tau): rows p <= t - alpha (min <= t - 1), columns q >= t - alpha (max >= t).
//   buckets: gamma = n / (beta - alpha); p = 1 + min(floor((min - alpha) gamma), n - 1),
//        q = min(floor((max - alpha) gamma), n - 1); query P = floor((tau - alpha) gamma):
//        rows p <= 1 + P, columns q >= P (clamped).
//
// The lists are stored as one array of cell numbers sorted by bucket (rows p, then q) with
// bucket offsets (CSR), so a query reads, for each row, one contiguous run of columns; the
// candidates are set in a bit volume and tiled in marching-cubes order (§2.5.1).
#pragma once

#include <cstdint>
#include <vector>

#include "core/mesh.h"
#include "core/volume.h"
#include "isosurface/cell_grid.h"
#include "isosurface/marching_cubes.h"

namespace voxlab::isosurface {

struct IndexQueryStats {
  uint64_t buckets_visited = 0;  ///< non-empty buckets read
  uint64_t candidate_cells = 0;  ///< cells listed in them
  uint64_t mask_bytes = 0;
};

class CellIndex {
 public:
  CellIndex() = default;
  /// @brief Builds the index with at most n buckets per side (n >= 1). TBB-parallel, deterministic.
  static CellIndex build(const AnyVolume& vol, bool shell, int n = 256);

  void candidates(double tau, CellMask& mask, IndexQueryStats* stats = nullptr) const;

  const CellGrid& grid() const { return grid_; }
  VoxelType type() const { return type_; }
  /// True iff the data is fully indexed (candidates == transverse cells).
  bool full() const { return full_; }
  int buckets() const { return n_; }
  double alpha() const { return alpha_; }
  double gamma() const { return gamma_; }
  /// Cells listed (cells whose samples are not all equal).
  uint64_t numListed() const { return cells_.size(); }
  /// @brief "Space required": bucket offsets plus one 32-bit cell number per listed cell.
  uint64_t bytes() const { return offsets_.size() * sizeof(uint32_t) + cells_.size() * sizeof(uint32_t); }

 private:
  int row(double mn) const;
  int col(double mx) const;
  CellGrid grid_;
  VoxelType type_ = VoxelType::f32;
  bool full_ = false;
  int n_ = 0;
  double alpha_ = 0, gamma_ = 1;
  std::vector<uint32_t> offsets_;  ///< (n + 1) * n + 1 bucket starts, rows p = 0..n, columns q = 0..n-1
  std::vector<uint32_t> cells_;  ///< linear cell numbers (i + cx (j + cy k)), bucket-sorted, ascending within a bucket
  template <class T>
  friend struct IndexImpl;
};

/// @brief Extracts the isosurface through the index's candidate cells with the shared tiler;
/// equals marchingCubes(vol, tau, opt) exactly.
Mesh extractIndexed(const CellIndex& index, const AnyVolume& vol, double tau, const McOptions& opt,
                    McStats* stats = nullptr, IndexQueryStats* qstats = nullptr);

}  // namespace voxlab::isosurface
