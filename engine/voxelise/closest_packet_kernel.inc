// The packet traversal and point–triangle kernel of closest_packet.h, included by
// closest_packet.cpp (generic x86-64 / any CPU) and closest_packet_avx2.cpp (-mavx2), each with
// VOXLAB_PK_NS naming its namespace and VOXLAB_PK_ENTRY its entry point. Plain SoA loops over the
// lanes of a packet that the compiler vectorises; both builds are compiled with
// -ffp-contract=off so every lane of either build evaluates the same IEEE operations: the
// distance of a (point, triangle) pair does not depend on the lane, packet or build.
// Uses only builtins (no std:: inline functions: see closest_packet_kernel.h).
#ifndef VOXLAB_PK_NS
#error "define VOXLAB_PK_NS and VOXLAB_PK_ENTRY before including closest_packet_kernel.inc"
#endif

#include <immintrin.h>

namespace voxlab::voxelise::packet_kernel {
namespace VOXLAB_PK_NS {
namespace {

#define VOXLAB_PK_INLINE inline __attribute__((always_inline))

constexpr int L = 64;  // lanes per packet
#ifndef VOXLAB_PK_G
#define VOXLAB_PK_G 8
#endif
constexpr int G = VOXLAB_PK_G;  // lanes per group: one float vector (8: AVX2, 16: AVX-512)
constexpr unsigned kGMask = (1u << G) - 1u;
constexpr double kInfD = __builtin_huge_val();
constexpr float kInfF = __builtin_huge_valf();
constexpr uint32_t kNoTri = 0xffffffffu;
constexpr int kStack = 256;

typedef double v4d __attribute__((vector_size(32)));
typedef long long v4l __attribute__((vector_size(32)));
typedef float VF __attribute__((vector_size(4 * G)));
typedef int VI __attribute__((vector_size(4 * G)));

struct alignas(64) Packet {
  double x[L], y[L], z[L];
  double best2[L];
  float fx[L], fy[L], fz[L];
  float ub2[L];  // conservative float bound (sqrt(best2) + margin)^2 for the box test
  float ub[L];   // sqrt of it
  uint32_t tri[L];
  double margin;
  int ngroups;
  uint64_t nodes, tests, pairs, exact;
};

VOXLAB_PK_INLINE v4d ld4(const double* p) {
  v4d v;
  __builtin_memcpy(&v, p, sizeof v);
  return v;
}
VOXLAB_PK_INLINE VF ldF(const float* p) {
  VF v;
  __builtin_memcpy(&v, p, sizeof v);
  return v;
}
VOXLAB_PK_INLINE v4d bc4(double s) { return v4d{s, s, s, s}; }
VOXLAB_PK_INLINE VF bcF(float s) {
  VF v;
  for (int l = 0; l < G; ++l) v[l] = s;
  return v;
}
VOXLAB_PK_INLINE VF sqrtF(VF v) {
#if VOXLAB_PK_G == 16 && defined(__AVX512F__)
  return VF(_mm512_sqrt_ps(__m512(v)));
#elif VOXLAB_PK_G == 8 && defined(__AVX__)
  return VF(_mm256_sqrt_ps(__m256(v)));
#elif VOXLAB_PK_G == 8 && defined(__SSE2__)
  __m128 lo, hi;
  __builtin_memcpy(&lo, &v, 16);
  __builtin_memcpy(&hi, reinterpret_cast<const char*>(&v) + 16, 16);
  lo = _mm_sqrt_ps(lo);
  hi = _mm_sqrt_ps(hi);
  __builtin_memcpy(&v, &lo, 16);
  __builtin_memcpy(reinterpret_cast<char*>(&v) + 16, &hi, 16);
  return v;
#else
  for (int l = 0; l < G; ++l) v[l] = __builtin_sqrtf(v[l]);
  return v;
#endif
}

/// Bit l set where lane l of the mask is true (all ones).
VOXLAB_PK_INLINE unsigned bits4(v4l m) {
#if defined(__AVX__)
  return unsigned(_mm256_movemask_pd(__m256d(m)));
#else
  unsigned b = 0;
  for (int l = 0; l < 4; ++l) b |= unsigned(m[l] & 1) << l;
  return b;
#endif
}
VOXLAB_PK_INLINE unsigned bitsF(VI m) {
#if VOXLAB_PK_G == 16 && defined(__AVX512DQ__)
  return unsigned(_mm512_movepi32_mask(__m512i(m)));
#elif VOXLAB_PK_G == 8 && defined(__AVX__)
  return unsigned(_mm256_movemask_ps(__m256(m)));
#elif VOXLAB_PK_G == 8 && defined(__SSE2__)
  __m128i lo, hi;
  __builtin_memcpy(&lo, &m, 16);
  __builtin_memcpy(&hi, reinterpret_cast<const char*>(&m) + 16, 16);
  return unsigned(_mm_movemask_ps(_mm_castsi128_ps(lo))) | (unsigned(_mm_movemask_ps(_mm_castsi128_ps(hi))) << 4);
#else
  unsigned b = 0;
  for (int l = 0; l < G; ++l) b |= unsigned(m[l] & 1) << l;
  return b;
#endif
}

VOXLAB_PK_INLINE void setBound(Packet& P, int l, double margin) {
  if (!(P.best2[l] < kInfD)) {
    P.ub[l] = P.ub2[l] = kInfF;
    return;
  }
  const double u = (__builtin_sqrt(P.best2[l]) + margin) * (1 + 1e-6);
  P.ub[l] = float(u);
  P.ub2[l] = float(u * u);
}

VOXLAB_PK_INLINE v4d clamp01(v4d s) {
  const v4d z = bc4(0.0), o = bc4(1.0);
  s = s < z ? z : s;
  return s > o ? o : s;
}

VOXLAB_PK_INLINE VF clamp01f(VF s) {
  const VF z = bcF(0.f), o = bcF(1.f);
  s = s < z ? z : s;
  return s > o ? o : s;
}

/// pairs4 in float for 8 lanes: the screening estimate.
VOXLAB_PK_INLINE VF pairsF(const TriF& t, VF px, VF py, VF pz) {
  const VF apx = px - t.a[0], apy = py - t.a[1], apz = pz - t.a[2];
  const VF bpx = px - t.b[0], bpy = py - t.b[1], bpz = pz - t.b[2];
  const VF cpx = px - t.c[0], cpy = py - t.c[1], cpz = pz - t.c[2];
  VF s = clamp01f((apx * t.ab[0] + apy * t.ab[1] + apz * t.ab[2]) * t.inv_ab);
  VF qx = apx - s * t.ab[0], qy = apy - s * t.ab[1], qz = apz - s * t.ab[2];
  const VF e1 = qx * qx + qy * qy + qz * qz;
  s = clamp01f((bpx * t.bc[0] + bpy * t.bc[1] + bpz * t.bc[2]) * t.inv_bc);
  qx = bpx - s * t.bc[0];
  qy = bpy - s * t.bc[1];
  qz = bpz - s * t.bc[2];
  const VF e2 = qx * qx + qy * qy + qz * qz;
  s = clamp01f((cpx * t.ca[0] + cpy * t.ca[1] + cpz * t.ca[2]) * t.inv_ca);
  qx = cpx - s * t.ca[0];
  qy = cpy - s * t.ca[1];
  qz = cpz - s * t.ca[2];
  const VF e3 = qx * qx + qy * qy + qz * qz;
  VF m = e1 < e2 ? e1 : e2;
  m = m < e3 ? m : e3;
  if (t.face == 0.f) return m;
  const VF s1 = apx * t.nab[0] + apy * t.nab[1] + apz * t.nab[2];
  const VF s2 = bpx * t.nbc[0] + bpy * t.nbc[1] + bpz * t.nbc[2];
  const VF s3 = cpx * t.nca[0] + cpy * t.nca[1] + cpz * t.nca[2];
  const VF h = apx * t.nu[0] + apy * t.nu[1] + apz * t.nu[2];
  const VF f = h * h;
  const VF zero = bcF(0.f);
  const VI inside = (s1 >= zero) & (s2 >= zero) & (s3 >= zero);
  const VF mf = f < m ? f : m;
  return inside ? mf : m;
}

/// Squared distance of 4 lane points to one triangle: min of the plane distance (projection
/// inside) and the three edge distances. Branchless, one operation sequence for every lane.
VOXLAB_PK_INLINE v4d pairs4(const Tri& t, v4d px, v4d py, v4d pz) {
  const v4d apx = px - t.a[0], apy = py - t.a[1], apz = pz - t.a[2];
  const v4d bpx = px - t.b[0], bpy = py - t.b[1], bpz = pz - t.b[2];
  const v4d cpx = px - t.c[0], cpy = py - t.c[1], cpz = pz - t.c[2];
  v4d s = clamp01((apx * t.ab[0] + apy * t.ab[1] + apz * t.ab[2]) * t.inv_ab);
  v4d qx = apx - s * t.ab[0], qy = apy - s * t.ab[1], qz = apz - s * t.ab[2];
  const v4d e1 = qx * qx + qy * qy + qz * qz;
  s = clamp01((bpx * t.bc[0] + bpy * t.bc[1] + bpz * t.bc[2]) * t.inv_bc);
  qx = bpx - s * t.bc[0];
  qy = bpy - s * t.bc[1];
  qz = bpz - s * t.bc[2];
  const v4d e2 = qx * qx + qy * qy + qz * qz;
  s = clamp01((cpx * t.ca[0] + cpy * t.ca[1] + cpz * t.ca[2]) * t.inv_ca);
  qx = cpx - s * t.ca[0];
  qy = cpy - s * t.ca[1];
  qz = cpz - s * t.ca[2];
  const v4d e3 = qx * qx + qy * qy + qz * qz;
  v4d m = e1 < e2 ? e1 : e2;
  m = m < e3 ? m : e3;
  if (t.face == 0.0) return m;
  const v4d s1 = apx * t.nab[0] + apy * t.nab[1] + apz * t.nab[2];
  const v4d s2 = bpx * t.nbc[0] + bpy * t.nbc[1] + bpz * t.nbc[2];
  const v4d s3 = cpx * t.nca[0] + cpy * t.nca[1] + cpz * t.nca[2];
  const v4d h = apx * t.nu[0] + apy * t.nu[1] + apz * t.nu[2];
  const v4d f = h * h;
  const v4d zero = bc4(0.0);
  const v4l inside = (s1 >= zero) & (s2 >= zero) & (s3 >= zero);
  const v4d mf = f < m ? f : m;
  return inside ? mf : m;
}

/// Exact double distances of one triangle for the lanes in `act`; keeps the minimum.
VOXLAB_PK_INLINE void testTriangleExact(const Tri& t, Packet& P, uint64_t act) {
  for (int q = 0; q < 2 * P.ngroups; ++q) {
    const unsigned wh = unsigned(act >> (4 * q)) & 0xfu;
    if (!wh) continue;
    const int o = 4 * q;
    P.exact += uint64_t(__builtin_popcount(wh));
    const v4d d = pairs4(t, ld4(P.x + o), ld4(P.y + o), ld4(P.z + o));
    unsigned u = bits4(d < ld4(P.best2 + o)) & wh;
    while (u) {
      const int l = o + __builtin_ctz(u);
      u &= u - 1;
      P.best2[l] = d[l - o];
      P.tri[l] = t.id;
      setBound(P, l, P.margin);
    }
  }
}

/// Tests one triangle against the active lanes (bit per lane) and keeps the minimum: a float
/// screening distance for 8 lanes at a time, the exact double distance for the lanes it cannot
/// rule out (float estimate below the bound, which carries the margin).
VOXLAB_PK_INLINE void testTriangle(const Tri& t, const TriF& tf, const Disc& dc, Packet& P, uint64_t act) {
  for (int g = 0; g < P.ngroups; ++g) {
    unsigned w = unsigned(act >> (g * G)) & kGMask;
    if (!w) continue;
    const int og = g * G;
    const VF px = ldF(P.fx + og), py = ldF(P.fy + og), pz = ldF(P.fz + og);
    P.tests += uint64_t(__builtin_popcount(w));
    {  // distance to the triangle's disc (in its plane, around its centroid): a lower bound that
       // stays tight far from the triangle, unlike a sphere's
      const VF dx = px - dc.sc[0], dy = py - dc.sc[1], dz = pz - dc.sc[2];
      const VF h = dx * dc.nu[0] + dy * dc.nu[1] + dz * dc.nu[2];
      const VF qx = dx - h * dc.nu[0], qy = dy - h * dc.nu[1], qz = dz - h * dc.nu[2];
      VF t = qx * qx + qy * qy + qz * qz;
      t = sqrtF(t);
      t = t - dc.sr;
      t = t > bcF(0.f) ? t : bcF(0.f);
      w &= bitsF(~(h * h + t * t >= ldF(P.ub2 + og)));
      if (!w) continue;
    }
    P.pairs += uint64_t(__builtin_popcount(w));
    // not ruled out: estimate < bound, or NaN (never happens for finite data; conservative)
    w &= bitsF(~(pairsF(tf, px, py, pz) >= ldF(P.ub2 + og)));
    if (!w) continue;
    for (int h = 0; h < G / 4; ++h) {
      const unsigned wh = (w >> (4 * h)) & 0xfu;
      if (!wh) continue;
      const int o = og + 4 * h;
      P.exact += uint64_t(__builtin_popcount(wh));
      const v4d d = pairs4(t, ld4(P.x + o), ld4(P.y + o), ld4(P.z + o));
      unsigned u = bits4(d < ld4(P.best2 + o)) & wh;
      while (u) {
        const int l = o + __builtin_ctz(u);
        u &= u - 1;
        P.best2[l] = d[l - o];
        P.tri[l] = t.id;
        setBound(P, l, P.margin);
      }
    }
  }
}

/// Box test of one node for the lanes active in `in`: the lanes whose box distance is below
/// their bound.
VOXLAB_PK_INLINE uint64_t testBox(const Node& nd, const Packet& P, uint64_t in) {
  const VF lx = bcF(nd.lo[0]), ly = bcF(nd.lo[1]), lz = bcF(nd.lo[2]);
  const VF hx = bcF(nd.hi[0]), hy = bcF(nd.hi[1]), hz = bcF(nd.hi[2]);
  const VF zero = bcF(0.f);
  uint64_t out = 0;
  for (int g = 0; g < P.ngroups; ++g) {
    const unsigned w = unsigned(in >> (g * G)) & kGMask;
    if (!w) continue;
    const int o = g * G;
    const VF px = ldF(P.fx + o), py = ldF(P.fy + o), pz = ldF(P.fz + o);
    VF dx = lx - px, ex = px - hx;
    VF dy = ly - py, ey = py - hy;
    VF dz = lz - pz, ez = pz - hz;
    dx = dx > ex ? dx : ex;
    dy = dy > ey ? dy : ey;
    dz = dz > ez ? dz : ez;
    dx = dx > zero ? dx : zero;
    dy = dy > zero ? dy : zero;
    dz = dz > zero ? dz : zero;
    const VF d = dx * dx + dy * dy + dz * dz;
    out |= uint64_t(bitsF(d < ldF(P.ub2 + o)) & w) << o;
  }
  return out;
}

/// Cylinder test of a flat-ish node for the lanes active in `in`.
VOXLAB_PK_INLINE uint64_t testCylinder(const Cylinder& cy, const Packet& P, uint64_t in) {
  uint64_t out = 0;
  const VF zero = bcF(0.f);
  for (int g = 0; g < P.ngroups; ++g) {
    const unsigned w = unsigned(in >> (g * G)) & kGMask;
    if (!w) continue;
    const int o = g * G;
    const VF dx = ldF(P.fx + o) - cy.c[0], dy = ldF(P.fy + o) - cy.c[1], dz = ldF(P.fz + o) - cy.c[2];
    const VF h = dx * cy.n[0] + dy * cy.n[1] + dz * cy.n[2];
    const VF qx = dx - h * cy.n[0], qy = dy - h * cy.n[1], qz = dz - h * cy.n[2];
    VF rho = qx * qx + qy * qy + qz * qz;
    rho = sqrtF(rho);
    VF a = (h < zero ? -h : h) - cy.t;
    a = a > zero ? a : zero;
    VF b = rho - cy.r;
    b = b > zero ? b : zero;
    out |= uint64_t(bitsF(~(a * a + b * b >= ldF(P.ub2 + o))) & w) << o;
  }
  return out;
}

VOXLAB_PK_INLINE float boxDist2(const Node& nd, float x, float y, float z) {
  float dx = nd.lo[0] - x, ex = x - nd.hi[0];
  float dy = nd.lo[1] - y, ey = y - nd.hi[1];
  float dz = nd.lo[2] - z, ez = z - nd.hi[2];
  dx = dx > ex ? dx : ex;
  dy = dy > ey ? dy : ey;
  dz = dz > ez ? dz : ez;
  dx = dx > 0.f ? dx : 0.f;
  dy = dy > 0.f ? dy : 0.f;
  dz = dz > 0.f ? dz : 0.f;
  return dx * dx + dy * dy + dz * dz;
}

struct Entry {
  uint64_t act;
  uint32_t node;
};

void traverse(const QueryArgs& A, Packet& P, uint64_t act0) {
  if (!act0) return;
  // Packet centre (of the active lanes) for the near-first order of the children.
  double sx = 0, sy = 0, sz = 0;
  int na = 0;
  for (int l = 0; l < A.n; ++l)
    if ((act0 >> l) & 1) {
      sx += P.x[l];
      sy += P.y[l];
      sz += P.z[l];
      ++na;
    }
  const float cx = float(sx / na), cy = float(sy / na), cz = float(sz / na);
  Entry stack[kStack];
  stack[0] = {act0, 0};
  int sp = 1;
  while (sp > 0) {
    --sp;
    const uint32_t ni = stack[sp].node;
    const Node& nd = A.nodes[ni];
    ++P.nodes;
    uint64_t cur = testBox(nd, P, stack[sp].act);
    if (cur && (nd.count & kHasCylinder)) cur = testCylinder(A.cyls[ni], P, cur);
    if (!cur) continue;
    const uint32_t cnt = nd.count & kCountMask;
    if (cnt) {
      for (uint32_t k = nd.first_or_second; k < nd.first_or_second + cnt; ++k)
        testTriangle(A.tris[k], A.trisf[k], A.discs[k], P, cur);
      continue;
    }
    uint32_t c0 = ni + 1, c1 = nd.first_or_second;
    const float d0 = boxDist2(A.nodes[c0], cx, cy, cz), d1 = boxDist2(A.nodes[c1], cx, cy, cz);
    if (d1 < d0) {
      const uint32_t t = c0;
      c0 = c1;
      c1 = t;
    }
    // far child below the near one: the near one is popped first
    stack[sp] = {cur, c1};
    stack[sp + 1] = {cur, c0};
    sp += 2;
    if (sp > kStack - 2) __builtin_trap();  // the build caps the depth well below this
  }
}

void run(QueryArgs& A) {
  Packet P;
  const int n = A.n < L ? A.n : L;
  P.ngroups = (n + G - 1) / G;
  P.margin = A.margin;
  P.nodes = 0;
  P.tests = 0;
  P.pairs = 0;
  P.exact = 0;
  uint64_t act = n == L ? ~0ull : ((1ull << n) - 1);
  for (int l = 0; l < L; ++l) {
    const bool on = l < n;
    P.x[l] = on ? A.x[l] : 0.0;
    P.y[l] = on ? A.y[l] : 0.0;
    P.z[l] = on ? A.z[l] : 0.0;
    P.fx[l] = float(P.x[l]);
    P.fy[l] = float(P.y[l]);
    P.fz[l] = float(P.z[l]);
    P.best2[l] = on && A.bound2 ? A.bound2[l] : kInfD;
    setBound(P, l, P.margin);
    P.tri[l] = kNoTri;
  }
  // Seeds: float estimates of every seed for every lane, then the exact distance of each lane's
  // nearest seed only (the bound the traversal starts from; the others are met again in leaves).
  if (A.nseeds > 0) {
    alignas(32) float est[L];
    alignas(32) uint8_t arg[L];
    for (int l = 0; l < L; ++l) {
      est[l] = kInfF;
      arg[l] = 0;
    }
    const int ns = A.nseeds < 255 ? A.nseeds : 255;
    for (int si = 0; si < ns; ++si) {
      const TriF& tf = A.trisf[A.slot[A.seeds[si]]];
      for (int g = 0; g < P.ngroups; ++g) {
        const int o = g * G;
        const VF e = pairsF(tf, ldF(P.fx + o), ldF(P.fy + o), ldF(P.fz + o));
        for (int l = 0; l < G; ++l)
          if (e[l] < est[o + l]) {
            est[o + l] = e[l];
            arg[o + l] = uint8_t(si);
          }
      }
    }
    P.tests += uint64_t(ns) * uint64_t(n);
    P.pairs += uint64_t(ns) * uint64_t(n);
    for (int si = 0; si < ns; ++si) {
      uint64_t m = 0;
      for (int l = 0; l < n; ++l) m |= uint64_t(arg[l] == si) << l;
      if (m) testTriangleExact(A.tris[A.slot[A.seeds[si]]], P, m);
    }
  }
  traverse(A, P, act);
  // A bound below the true distance finds nothing: search those lanes again without it.
  uint64_t again = 0;
  for (int l = 0; l < n; ++l)
    if (P.tri[l] == kNoTri) {
      again |= 1ull << l;
      P.best2[l] = kInfD;
      setBound(P, l, P.margin);
    }
  traverse(A, P, again);
  for (int l = 0; l < n; ++l) {
    A.d2[l] = P.best2[l];
    A.tri[l] = P.tri[l];
  }
  A.nodes_visited += P.nodes;
  A.tests += P.tests;
  A.pairs += P.pairs;
  A.exact += P.exact;
}

#undef VOXLAB_PK_INLINE
}  // namespace
}  // namespace VOXLAB_PK_NS

void VOXLAB_PK_ENTRY(QueryArgs& A) { VOXLAB_PK_NS::run(A); }
}  // namespace voxlab::voxelise::packet_kernel
