// What the CPU runs, asked once: the kernels compiled for AVX2 or AVX-512 (volren packets, the
// voxeliser's closest-point packets, iso.fast's vertex lanes and cell passes) are only called where it does.
#pragma once

namespace voxlab {

/// True on x86-64 CPUs with AVX2 (false elsewhere).
inline bool cpuHasAvx2() {
#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
  static const bool has = __builtin_cpu_supports("avx2");
  return has;
#else
  return false;
#endif
}

/// True on x86-64 CPUs with AVX-512 F, BW, DQ and VL (false elsewhere).
inline bool cpuHasAvx512() {
#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
  static const bool has = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
                          __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512vl");
  return has;
#else
  return false;
#endif
}

/// True on x86-64 CPUs with cpuHasAvx512()'s subsets plus VBMI (byte permutes) and GFNI (bit-matrix
/// products): iso.fast's cell kernels (false elsewhere).
inline bool cpuHasAvx512Gfni() {
#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
  static const bool has = cpuHasAvx512() && __builtin_cpu_supports("avx512vbmi") && __builtin_cpu_supports("gfni");
  return has;
#else
  return false;
#endif
}

}  // namespace voxlab
