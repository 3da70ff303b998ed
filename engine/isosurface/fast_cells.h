// Internals of iso.fast's triangle and counting passes (fast.cpp) that their AVX-512 kernel
// (fast_cells_avx512.cpp, compiled alone with AVX-512, VBMI and GFNI) shares. Kept free of other
// headers' inline code, so that nothing compiled for AVX-512 can stand in, at link time, for code
// the generic path runs.
#pragma once

#include <cstdint>

#if defined(__GNUC__) && defined(__x86_64__)
#define VOXLAB_FAST_CELL_SIMD 1
#else
#define VOXLAB_FAST_CELL_SIMD 0
#endif

namespace voxlab::isosurface::fast_internal {

/// The inside bits of the four sample rows around a cell row, (j, k), (j + 1, k), (j, k + 1) and
/// (j + 1, k + 1), `words` 64-bit words each (InsideBits' layout: bit b of word w is sample 64 w + b).
struct CellRowBits {
  const uint64_t* row[4];
  int64_t words;
};

/// What a cell of a table case becomes, per case: its triangles' corner refs (counter | 8 when
/// the vertex is the next one of that counter's row; 15 used at most, padded to 16), its triangle
/// count, the increments of the eight running vertex counters past it, and whether it needs the
/// scalar planner instead (null: no case does).
struct CellTables {
  const uint8_t (*corner)[16];
  const uint8_t* ntri;
  const uint32_t (*inc)[8];
  const uint8_t* planned;
};

#if VOXLAB_FAST_CELL_SIMD
/// @brief The marching-cubes cases of the 64 cells of word w of a cell row (byte s = cell
/// 64 w + s; bit n = corner n as CellWords::caseAt numbers them), by a byte permute and an 8 x 8
/// bit-matrix transpose per 8 cells.
void cellCasesAvx512(const CellRowBits& r, int64_t w, uint8_t* cases64);

/// @brief Tiles the transverse cells i of the row with from <= i < i1 in x order from the tables:
/// triangles at *tri (advanced), the counters advanced past each cell. Stops at the first cell
/// whose case is planned and returns its position (i1 when there is none), which the caller tiles
/// and resumes after.
int64_t tileRowAvx512(const CellRowBits& r, int64_t from, int64_t i1, const CellTables& t, uint32_t* cnt,
                      uint32_t** tri);

/// @brief Counts the transverse cells i with from <= i < i1 (added to *cells) and their table
/// triangles (added to *ntri) up to the first cell whose case is planned; returns its position (i1
/// when there is none), which the caller counts and resumes after.
int64_t countRowAvx512(const CellRowBits& r, int64_t from, int64_t i1, const CellTables& t, uint64_t* cells,
                       uint64_t* ntri);
#endif

}  // namespace voxlab::isosurface::fast_internal
