// Internals of iso.fast's vertex pass (fast.cpp) that its AVX2 kernel (fast_vertices_avx2.cpp,
// compiled alone with -mavx2 -ffp-contract=off) shares. Kept free of other headers' inline code,
// so that nothing compiled for AVX2 can stand in, at link time, for code the generic path runs.
#pragma once

#include <cstdint>

#if defined(__GNUC__) && defined(__x86_64__)
#define VOXLAB_FAST_VERTEX_SIMD 1
#else
#define VOXLAB_FAST_VERTEX_SIMD 0
#endif

namespace voxlab::isosurface::fast_internal {

/// What EdgeSampler::point() reads besides the samples, the same for every edge row.
struct EdgeFrame {
  double tau;
  double inv2h[3];   ///< 1 / (2 h) per axis (central differences)
  double origin[3];  ///< TileFrame::origin
  double spacing[3];
  int64_t off[3];  ///< TileFrame::off
  int64_t sy, sz;  ///< sample strides in y and z
};

/// One edge row: sample row (vj, vk), its edges running from each sample to its neighbour along
/// `axis`.
struct EdgeRow {
  int64_t vj, vk;
  int axis;
};

#if VOXLAB_FAST_VERTEX_SIMD
/// The vertices of the four edges starting at samples row[is[0..3]] (each end and its six
/// neighbours inside the volume), as EdgeSampler::point() places them with gradient normals: the
/// same double operations in the same order, so the same floats. Writes 12 floats to pos and to
/// nrm. False (nothing written) when a lane's edge fraction is not a number (NaN samples), which
/// the scalar path resolves.
template <class T>
bool edgeVerticesAvx2(const T* row, const int32_t* is, const EdgeFrame& f, const EdgeRow& er, float* pos, float* nrm);
#endif

}  // namespace voxlab::isosurface::fast_internal
