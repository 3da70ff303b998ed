// iso.fast's vertex pass, four interior edges at a time in AVX2 registers: EdgeSampler::point()'s
// arithmetic (tiler_impl.h) for four lanes, the same double operations in the same order (no FMA:
// -ffp-contract=off), so the positions and normals are bit-identical to the scalar path and to
// marchingCubes() (tested). Compiled alone with -mavx2 (CMakeLists.txt) and only called when the
// CPU reports AVX2 (fast.cpp).
#include "isosurface/fast_vertices.h"

#if VOXLAB_FAST_VERTEX_SIMD
#include <immintrin.h>

namespace voxlab::isosurface::fast_internal {
namespace {

/// double(p[l][off]) for the four lanes: exact for every voxel type.
template <class T>
inline __m256d load4(const T* const* p, int64_t off) {
  if constexpr (sizeof(T) <= 2)
    return _mm256_cvtepi32_pd(
        _mm_setr_epi32(int32_t(p[0][off]), int32_t(p[1][off]), int32_t(p[2][off]), int32_t(p[3][off])));
  else return _mm256_cvtps_pd(_mm_setr_ps(float(p[0][off]), float(p[1][off]), float(p[2][off]), float(p[3][off])));
}

/// Central differences times 1 / (2 h) at the four points p (EdgeSampler::gradient inside).
template <class T>
inline void gradient4(const T* const* p, const EdgeFrame& f, __m256d g[3]) {
  const int64_t st[3] = {1, f.sy, f.sz};
  for (int a = 0; a < 3; ++a)
    g[a] = _mm256_mul_pd(_mm256_sub_pd(load4(p, st[a]), load4(p, -st[a])), _mm256_set1_pd(f.inv2h[a]));
}

/// Four lanes of x, y, z into 12 floats x0 y0 z0 x1 ...
inline void storeXyz(float* out, __m128 x, __m128 y, __m128 z) {
  alignas(16) float c[3][4];
  _mm_store_ps(c[0], x);
  _mm_store_ps(c[1], y);
  _mm_store_ps(c[2], z);
  for (int l = 0; l < 4; ++l)
    for (int a = 0; a < 3; ++a) out[3 * l + a] = c[a][l];
}

}  // namespace

template <class T>
bool edgeVerticesAvx2(const T* row, const int32_t* is, const EdgeFrame& f, const EdgeRow& er, float* pos, float* nrm) {
  const int axis = er.axis;
  const int64_t step = axis == 0 ? 1 : axis == 1 ? f.sy : f.sz;
  const T* a[4] = {row + is[0], row + is[1], row + is[2], row + is[3]};
  const T* b[4] = {a[0] + step, a[1] + step, a[2] + step, a[3] + step};
  const __m256d va = load4(a, 0), vb = load4(b, 0), tau = _mm256_set1_pd(f.tau);
  const __m256d zero = _mm256_setzero_pd(), one = _mm256_set1_pd(1.0);
  // std::clamp((tau - va) / (vb - va), 0.0, 1.0): x < 0 ? 0 : 1 < x ? 1 : x
  const __m256d x = _mm256_div_pd(_mm256_sub_pd(tau, va), _mm256_sub_pd(vb, va));
  __m256d t = _mm256_blendv_pd(x, zero, _mm256_cmp_pd(x, zero, _CMP_LT_OQ));
  t = _mm256_blendv_pd(t, one, _mm256_cmp_pd(one, t, _CMP_LT_OQ));
  if (_mm256_movemask_pd(_mm256_cmp_pd(t, zero, _CMP_GE_OQ)) != 0xF) return false;  // !(t >= 0)
  __m256d ga[3], gb[3], g[3];
  gradient4(a, f, ga);
  gradient4(b, f, gb);
  const __m256d u = _mm256_sub_pd(one, t);
  for (int c = 0; c < 3; ++c) g[c] = _mm256_add_pd(_mm256_mul_pd(ga[c], u), _mm256_mul_pd(gb[c], t));
  const __m256d l = _mm256_sqrt_pd(
      _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(g[0], g[0]), _mm256_mul_pd(g[1], g[1])), _mm256_mul_pd(g[2], g[2])));
  const __m256d lpos = _mm256_cmp_pd(l, zero, _CMP_GT_OQ);
  const __m256d inv = _mm256_div_pd(_mm256_set1_pd(-1.0), l);
  // where the gradient vanishes: the edge direction, pointing out of the inside end
  const double d = f.spacing[axis] < 0 ? -1.0 : 1.0;  // outward world direction along the edge
  const __m256d dir = _mm256_set1_pd(d), ndir = _mm256_set1_pd(-d);
  const __m256d edge_n = _mm256_blendv_pd(ndir, dir, _mm256_cmp_pd(va, tau, _CMP_GE_OQ));
  __m128 n[3];
  for (int c = 0; c < 3; ++c) {
    const __m256d flat = c == axis ? edge_n : zero;
    n[c] = _mm256_cvtpd_ps(_mm256_blendv_pd(flat, _mm256_mul_pd(g[c], inv), lpos));
  }
  storeXyz(nrm, n[0], n[1], n[2]);
  const __m256d pi = _mm256_cvtepi32_pd(
      _mm_add_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(is)), _mm_set1_epi32(int32_t(f.off[0]))));
  __m256d p[3] = {pi, _mm256_set1_pd(double(er.vj + f.off[1])), _mm256_set1_pd(double(er.vk + f.off[2]))};
  p[axis] = _mm256_add_pd(p[axis], t);
  __m128 q[3];
  for (int c = 0; c < 3; ++c)
    q[c] =
        _mm256_cvtpd_ps(_mm256_add_pd(_mm256_set1_pd(f.origin[c]), _mm256_mul_pd(p[c], _mm256_set1_pd(f.spacing[c]))));
  storeXyz(pos, q[0], q[1], q[2]);
  return true;
}

template bool edgeVerticesAvx2<uint8_t>(const uint8_t*, const int32_t*, const EdgeFrame&, const EdgeRow&, float*,
                                        float*);
template bool edgeVerticesAvx2<int16_t>(const int16_t*, const int32_t*, const EdgeFrame&, const EdgeRow&, float*,
                                        float*);
template bool edgeVerticesAvx2<uint16_t>(const uint16_t*, const int32_t*, const EdgeFrame&, const EdgeRow&, float*,
                                         float*);
template bool edgeVerticesAvx2<float>(const float*, const int32_t*, const EdgeFrame&, const EdgeRow&, float*, float*);

}  // namespace voxlab::isosurface::fast_internal
#endif
