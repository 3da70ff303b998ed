// What the CPU runs, asked once: the kernels compiled for AVX2 or AVX-512 (volren packets, the
// voxeliser's closest-point packets, iso.fast's vertex lanes and cell passes) are only called where it does.
#pragma once

namespace voxlab {

namespace cpu_internal {

/// The instruction sets the kernels need, detected once (all false off x86 or GCC-compatible compilers).
struct CpuFeatures {
  bool avx2 = false;
  bool avx512 = false;       ///< F, BW, DQ and VL
  bool avx512_gfni = false;  ///< avx512 plus VBMI (byte permutes) and GFNI (bit-matrix products)
};

inline const CpuFeatures& cpuFeatures() {
  static const CpuFeatures f = [] {
    CpuFeatures c;
#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
    c.avx2 = __builtin_cpu_supports("avx2");
    c.avx512 = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
               __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512vl");
    c.avx512_gfni = c.avx512 && __builtin_cpu_supports("avx512vbmi") && __builtin_cpu_supports("gfni");
#endif
    return c;
  }();
  return f;
}

}  // namespace cpu_internal

/// True on x86-64 CPUs with AVX2.
inline bool cpuHasAvx2() { return cpu_internal::cpuFeatures().avx2; }

/// True on x86-64 CPUs with AVX-512 F, BW, DQ and VL.
inline bool cpuHasAvx512() { return cpu_internal::cpuFeatures().avx512; }

/// True on x86-64 CPUs with cpuHasAvx512()'s subsets plus VBMI and GFNI: iso.fast's cell kernels.
inline bool cpuHasAvx512Gfni() { return cpu_internal::cpuFeatures().avx512_gfni; }

}  // namespace voxlab
