// The DSR family (thesis chapter 4): direct surface rendering (§4.4) and the voxel shading
// methods it is compared with (§4.2–4.3), sharing one shading model (§4.3.1, eqs. 4.5–4.6) and
// one output format, plus cutting with the intersection buffer (§4.5.3). One method a file:
//   shading.h / .cpp        the shared shading model, depth cue, colour maps, output format
//   direct.h / .cpp         direct surface rendering (render, TransverseBits)   stage dsr.render
//   voxel_shading.h / .cpp  the seven voxel shading methods (renderVoxels)      stages shade.*
//   cutting.h / .cpp        cutting planes and the intersection buffer           stages cut.*
//   dsr_internal.h          traversal, crossings and the tile loop the methods share
//   sparse_cells.h / .cpp   a sparse volume's 8³ slot table, read by render / castBuffer
//   sparse_bits.cpp         the transverse-cell bit volume from the slot table
#pragma once

#include "dsr/cutting.h"
#include "dsr/direct.h"
#include "dsr/shading.h"
#include "dsr/voxel_shading.h"
