// Internals of renderFast (fast.cpp) that its AVX2 packet path (fast_packet_avx2.cpp, compiled
// with -mavx2) shares: one ray's state, what the packet traversal needs of the prepared volume,
// and the packet entry point. Kept free of other headers' inline code, so that nothing compiled
// for AVX2 can stand in, at link time, for code the generic path runs.
#pragma once

#include <cstddef>
#include <cstdint>

// Packets of 8 rays in AVX2 lanes: x86-64 with GCC/Clang, chosen at run time (cpuHasAvx2); the
// rest of the build has no -march flags.
#if defined(__GNUC__) && defined(__x86_64__)
#define VOXLAB_FAST_PACKETS 1
#else
#define VOXLAB_FAST_PACKETS 0
#endif

namespace voxlab::volren::fast_internal {

/// One ray of renderFast: set-up, compositing state and counters.
struct FastRay {
  double p0[3], dd[3], invd[3];
  double t0, dt, inv_dt, expo;
  int64_t K, n_begin, n_end;
  float lx, ly, lz;
  double C0, C1, C2, o;
  uint64_t n_eval, n_skip, n_jumps, n_shaded;
  float* out;
};

constexpr int kPacket = 8;       // rays of an AVX2 packet (4x2 pixels)
constexpr int kWidePacket = 16;  // rays of an AVX-512 packet (4x4 pixels)

/// Shades sample n of ray r in the occupied cell whose base corner is record rec, with fractions
/// rr; true when the ray terminates. `ctx`: the caller's frame (renderFast's shadeSample behind it).
using LaneShade = bool (*)(void* ctx, FastRay& r, int64_t n, int64_t rec, const float* rr);

/// What the packet traversal needs of the prepared volume (32-bit indices: < 2^31 voxels).
struct PacketConst {
  double nmax[3];
  int32_t cmax[3];
  int32_t sy, sz, nbx, nbxy;
  int B, min_jump;
  bool skip;
  int lanes = kPacket;    // kPacket: marchPacketAvx2, kWidePacket: marchPacketAvx512
  const uint8_t* dist;    // block distances (one byte per block)
  const uint32_t* occ32;  // the occupancy words as 32-bit halves (little-endian)
  float invB = 1;         // 1 / B: block of cell i = int((i + 0.5f) * invB), exact for i + B < 2^22
  // Shading in the lanes (simd): shade()'s arithmetic for all lanes at once; else `shade` per lane.
  bool simd = false;
  const int* vox32 = nullptr;      // the voxel records as pairs of 32-bit words
  const int32_t* rbase = nullptr;  // per block: its first record (FastVolume::blockRecords32)
  int32_t rsy = 0, rsz = 0;        // record strides in y and z
  const float* pal = nullptr;
  size_t pal_size = 0;
  double amb = 0, flat = 0, Ip = 0, kd = 0, ks = 0, eps = 0, Z = 1;
  int n_int = 0;
  bool cue = false;
};

#if VOXLAB_FAST_PACKETS
/// The traversal of marchRay (fast.cpp) for up to 8 rays at once, one ray per AVX2 lane.
/// Every lane visits exactly the samples marchRay visits, computed with the same double
/// operations in the same order (no FMA: plain AVX2), takes the same jumps and counts the same;
/// the packet advances to the smallest next sample of its lanes, lanes whose next sample lies
/// further wait. Occupied samples are shaded in the lanes (pc.simd: shadeSample's arithmetic,
/// lane by lane the same operations) or one lane at a time by `shade`, so the image is
/// bit-identical to marchRay's. `terminated`: rays stopped by adaptive termination (lane shading).
void marchPacketAvx2(const PacketConst& pc, FastRay* R, int nl, uint64_t& terminated, LaneShade shade, void* shade_ctx);
/// The same for up to 16 rays in AVX-512 registers (CPUs with AVX-512 F/BW/DQ/VL): every lane
/// bit-identical to marchRay as above.
void marchPacketAvx512(const PacketConst& pc, FastRay* R, int nl, uint64_t& terminated, LaneShade shade,
                       void* shade_ctx);
#endif

}  // namespace voxlab::volren::fast_internal
