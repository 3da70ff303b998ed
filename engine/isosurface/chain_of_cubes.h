// Surface tracking by the chain of cubes (thesis §2.4.3, Zahlten & Jürgens): from seed cells
// known to be transverse, follow the surface into every face neighbour that shares a transverse
// face (a face with samples on both sides of tau), keeping a stack of cells still to follow.
// As the thesis does to allow a fair comparison, the tracking only builds a bit volume of the
// transverse cells it reaches; the shared tiler then tiles them in marching-cubes order.
// Only the surface components that contain a seed are found.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "core/mesh.h"
#include "core/volume.h"
#include "isosurface/cell_grid.h"
#include "isosurface/marching_cubes.h"

namespace voxlab::isosurface {

struct ChainOptions {
  /// How seeds are obtained:
  ///  given: the cells in `seeds` (grid cell coordinates; with the shell, cell (0,0,0) is the
  ///         shell cell at the volume's corner) - cells that are not transverse are skipped;
  ///  ray:   walk the cells from the volume centre along +x and take the first transverse cell
  ///         (a point known to be inside or outside an object, as for a function);
  ///  scan:  examine every cell in marching-cubes order and start a track at each transverse
  ///         cell not reached yet (finds every component; examines every cell).
  enum class Seeds { given, ray, scan } seed_mode = Seeds::ray;
  std::vector<std::array<int64_t, 3>> seeds;
};

struct ChainStats {
  uint64_t cells_examined = 0;  ///< cells whose case was computed while seeding and tracking
  uint64_t seed_cells = 0;      ///< transverse seeds that started a track
  uint64_t tracked_cells = 0;   ///< transverse cells reached
  uint64_t stack_peak = 0;      ///< largest stack of cells left to follow
  uint64_t mask_bytes = 0;
};

/// @brief Tracks the surface from the seeds, setting every reached transverse cell in `mask`.
CellMask trackSurface(const AnyVolume& vol, double tau, bool shell, const ChainOptions& opt,
                      ChainStats* stats = nullptr);

/// @brief Tracks and tiles. Equals marchingCubes() restricted to the reached components.
Mesh extractChain(const AnyVolume& vol, double tau, const McOptions& mc, const ChainOptions& opt,
                  McStats* stats = nullptr, ChainStats* cstats = nullptr);

/// What tracking missed: transverse cells and their face-connected components not in `reached`.
struct MissedReport {
  uint64_t transverse_cells = 0;  ///< all transverse cells (brute force)
  uint64_t missed_cells = 0;
  uint64_t missed_components = 0;
};
/// @brief Brute-force comparison of a tracked mask against every transverse cell (a diagnostic,
/// not part of the method's cost).
MissedReport missedByTracking(const AnyVolume& vol, double tau, bool shell, const CellMask& reached);

}  // namespace voxlab::isosurface
