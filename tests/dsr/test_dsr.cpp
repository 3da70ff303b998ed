// Direct surface rendering, voxel shading methods and real-time cutting (engine/dsr): geometry
// against exact answers, determinism across thread counts, the exact rule on thin features, and
// cut extraction equal to a full re-render.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <algorithm>
#include <array>
#include <cstring>
#include <vector>

#include "core/error.h"
#include "dsr/dsr.h"
#include "isosurface/marching_cubes.h"
#include "volren/volren_test_util.h"

using namespace voxlab;
using namespace voxlab::dsr;

namespace {

/// Signed distance sphere R - |p - c| sampled on an n^3 grid (inside positive).
Volume<float> sphereVolume(int n, double R, Vec3 spacing = {1, 1, 1}) {
  Volume<float> v(n, n, n, spacing);
  const Vec3 c = (v.worldMin() + v.worldMax()) * 0.5;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) v.at(i, j, k) = float(R - length(v.indexToWorld(Vec3(i, j, k)) - c));
  return v;
}

using testutil::sameBytes;

/// f(i, j, k) = i: a linear ramp along x.
Volume<float> rampX(int nx, int ny, int nz) {
  Volume<float> v(nx, ny, nz);
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) v.at(i, j, k) = float(i);
  return v;
}

}  // namespace

TEST(DsrRender, SphereCentreDepthAndNormalAreExact) {
  const Volume<float> v = sphereVolume(48, 15);
  const Camera cam = Camera::fromAngles({0, 0, 0}, v.worldMin(), v.worldMax(), 64, 64);
  DsrOptions o;
  o.threshold = 0;
  DsrStats st;
  const RenderResult r = render(v, cam, o, &st);
  // The centre pixel's ray passes (almost) through the centre: hit at distance |eye - c| - R.
  const Vec3 c = (v.worldMin() + v.worldMax()) * 0.5;
  const Ray ray = cam.ray(32, 32);
  const double tc = dot(c - ray.origin, ray.dir);
  const double closest = length(ray.origin + ray.dir * tc - c);
  const double expect = tc - std::sqrt(15.0 * 15.0 - closest * closest);
  EXPECT_NEAR(r.geometry.depth(32, 32), expect, 0.02);
  const float* g = r.geometry.pixel(32, 32);
  EXPECT_GT(g[2], 0.99);  // the outward normal faces the viewer (+z)
  EXPECT_EQ(st.rays, 64u * 64u);
  EXPECT_EQ(st.hit_pixels, st.normals);
  EXPECT_EQ(st.intersections, st.hit_pixels);  // first hit only, no cut
  EXPECT_LT(st.transverse_tested, st.cells_visited);
  // The projected disc: hit pixels about pi R^2 / pixel^2.
  const double area = M_PI * 15 * 15 / (cam.pixelSize() * cam.pixelSize());
  EXPECT_NEAR(double(st.hit_pixels), area, 0.03 * area);
}

TEST(DsrRender, DeterministicForAnyThreadCount) {
  const Volume<float> v = sphereVolume(40, 12, {1, 1, 1.5});
  const Camera cam = Camera::fromAngles({30, 40, 10}, v.worldMin(), v.worldMax(), 70, 50, Projection::Perspective);
  for (auto mode : {Intersection::linear, Intersection::exact}) {
    DsrOptions o;
    o.threshold = 0.25;
    o.intersection = mode;
    RenderResult a, b;
    DsrStats sa, sb;
    {
      tbb::global_control gc(tbb::global_control::max_allowed_parallelism, 1);
      a = render(v, cam, o, &sa);
    }
    {
      tbb::global_control gc(tbb::global_control::max_allowed_parallelism, 2);
      b = render(v, cam, o, &sb);
    }
    EXPECT_TRUE(sameBytes(a.image, b.image));
    EXPECT_TRUE(sameBytes(a.geometry, b.geometry));
    EXPECT_EQ(sa.cells_visited, sb.cells_visited);
    EXPECT_EQ(sa.transverse_tested, sb.transverse_tested);
    EXPECT_EQ(sa.intersections, sb.intersections);
  }
}

TEST(DsrRender, ExactRuleFindsAThinFeatureTheLinearRuleMisses) {
  // One cell whose corners are 1 except 0 at (0,0,0) and (1,1,1): along the diagonal
  // x = y = z = s the trilinear interpolant is 1 - (1 - s)^3 - s^3 = 3 s (1 - s), so a ray along it
  // enters and leaves at f = 0 < tau and the linear rule sees no transverse span.
  Volume<float> w(2, 2, 2);
  for (int q = 0; q < 8; ++q) w.at(q & 1, (q >> 1) & 1, (q >> 2) & 1) = (q == 0 || q == 7) ? 0.f : 1.f;
  Camera cam = Camera::lookAt({-1, -1, -1}, {1, 1, 1}, {0, 0, 1}, 1, 1, Projection::Perspective, 1);
  DsrOptions o;
  o.threshold = 0.5;
  DsrStats sl, sx;
  const RenderResult lin = render(w, cam, o, &sl);
  o.intersection = Intersection::exact;
  const RenderResult ex = render(w, cam, o, &sx);
  EXPECT_EQ(sl.hit_pixels, 0u);  // both ends 0 < tau: the span is not transverse
  EXPECT_EQ(sx.hit_pixels, 1u);
  // 3 s (1 - s) = 0.5 -> s = (1 - sqrt(1/3)) / 2; the ray starts sqrt(3) before the corner.
  const double s = (1 - std::sqrt(1.0 / 3)) / 2;
  EXPECT_NEAR(ex.geometry.depth(0, 0), std::sqrt(3.0) * (1 + s), 1e-5);
}

TEST(DsrRender, LinearAndExactAgreeOnPlanarData) {
  // f = x: the trilinear interpolant is linear along every ray, so both rules give the same point.
  const Volume<float> v = rampX(16, 16, 16);
  const Camera cam = Camera::fromAngles({20, 60, 0}, v.worldMin(), v.worldMax(), 32, 32);
  DsrOptions o;
  o.threshold = 7.3;
  const RenderResult a = render(v, cam, o);
  o.intersection = Intersection::exact;
  const RenderResult b = render(v, cam, o);
  int hits = 0;
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) {
      ASSERT_EQ(a.geometry.pixel(x, y)[3], b.geometry.pixel(x, y)[3]);
      if (a.geometry.pixel(x, y)[3] == 0) continue;
      ++hits;
      EXPECT_NEAR(a.geometry.depth(x, y), b.geometry.depth(x, y), 1e-4);
      const Ray r = cam.ray(x, y);
      EXPECT_NEAR((r.origin + r.dir * double(a.geometry.depth(x, y))).x, 7.3, 1e-4);
    }
  EXPECT_GT(hits, 100);
}

TEST(DsrRender, RejectsTooSmallVolumes) {
  Volume<float> v(1, 4, 4);
  const Camera cam = Camera::fromAngles({0, 0, 0}, v.worldMin(), v.worldMax() + Vec3{1, 0, 0}, 4, 4);
  EXPECT_THROW(render(v, cam, DsrOptions{}), InputError);
}

TEST(DsrTransverseBits, CountsTransverseCells) {
  const Volume<float> v = rampX(3, 2, 2);  // cells [0,1] and [1,2] along x
  EXPECT_EQ(TransverseBits(v, {0.5}).count(), 1u);
  EXPECT_EQ(TransverseBits(v, {1.0}).count(), 1u);  // a voxel equal to tau is inside (>= tau)
  EXPECT_EQ(TransverseBits(v, {0.5, 1.5}).count(), 2u);
  EXPECT_EQ(TransverseBits(v, {2.0}).count(), 1u);  // the voxel at 2 is inside, the one at 1 is not
  EXPECT_EQ(TransverseBits(v, {2.5}).count(), 0u);
}

TEST(DsrTransverseBits, BlockLinesHoldTheFlatBitsAndRenderTheSameImage) {
  // A sphere in a box whose sides are not multiples of 8 (partial blocks on every far face) and
  // integer data with ties at the threshold: the lines layout sets exactly the flat layout's
  // cells, blocks traversal over it takes the same steps to the same image, and a surface costs
  // a line per block it crosses instead of the whole box.
  Volume<float> tie(19, 13, 10);
  for (int64_t k = 0; k < tie.nz(); ++k)
    for (int64_t j = 0; j < tie.ny(); ++j)
      for (int64_t i = 0; i < tie.nx(); ++i) tie.at(i, j, k) = float((i * 3 + j * 5 + k * 7) % 11);
  for (const auto& [v, taus] : {std::pair{sphereVolume(45, 15, {1, 1.2, 0.9}), std::vector<double>{0.0}},
                                std::pair{tie, std::vector<double>{5.0, 10.0}}}) {
    const TransverseBits flat(v, taus), lines(v, taus, Traversal::blocks);
    EXPECT_EQ(lines.layout(), Traversal::blocks);
    EXPECT_EQ(lines.count(), flat.count());
    EXPECT_GT(lines.count(), 0u);
    for (int64_t k = 0; k + 1 < v.nz(); ++k)
      for (int64_t j = 0; j + 1 < v.ny(); ++j)
        for (int64_t i = 0; i + 1 < v.nx(); ++i) ASSERT_EQ(lines.test(i, j, k), flat.test(i, j, k));
    for (Vec3 view : {Vec3{0, 0, 0}, Vec3{30, 40, 10}}) {
      const Camera cam = Camera::fromAngles(view, v.worldMin(), v.worldMax(), 40, 36);
      DsrOptions o;
      o.threshold = taus[0];
      o.traversal = Traversal::blocks;
      DsrStats sf, sl;
      const RenderResult a = render(v, flat, cam, o, &sf), b = render(v, lines, cam, o, &sl);
      EXPECT_TRUE(sameBytes(a.image, b.image));
      EXPECT_TRUE(sameBytes(a.geometry, b.geometry));
      EXPECT_EQ(sf.cells_visited, sl.cells_visited);
      EXPECT_EQ(sf.blocks_visited, sl.blocks_visited);
      EXPECT_EQ(sf.hit_pixels, sl.hit_pixels);
      EXPECT_EQ(sl.bit_volume_bytes, lines.bytes());
      o.traversal = Traversal::plain;  // plain traversal reads the flat rows only
      EXPECT_THROW(render(v, lines, cam, o), std::logic_error);
    }
  }
  const Volume<float> shell = sphereVolume(96, 30);
  EXPECT_LT(TransverseBits(shell, {0.0}, Traversal::blocks).bytes(), TransverseBits(shell, {0.0}).bytes() / 2);
}

TEST(DsrTransverseBits, SameInsideRuleAsMarchingCubesOnIntegerData) {
  // CT-like integer data with many samples exactly at the threshold: direct surface rendering
  // and marching cubes must count the same transverse cells (one inside rule: value >= tau).
  Volume<float> v(9, 8, 7);
  for (int64_t k = 0; k < v.nz(); ++k)
    for (int64_t j = 0; j < v.ny(); ++j)
      for (int64_t i = 0; i < v.nx(); ++i) v.at(i, j, k) = float((i * 3 + j * 5 + k * 7) % 11);
  for (double tau : {0.0, 3.0, 5.0, 10.0, 4.5}) {
    isosurface::McStats st;
    isosurface::marchingCubes(v, tau, {}, &st);
    EXPECT_EQ(TransverseBits(v, {tau}).count(), st.transverse_cells) << tau;
  }
  // The first voxel a voxel cast stops at may equal the threshold.
  Volume<float> w(4, 4, 4);
  for (int64_t k = 0; k < 4; ++k)
    for (int64_t j = 0; j < 4; ++j)
      for (int64_t i = 0; i < 4; ++i)
        w.at(i, j, k) = (i == 1 || i == 2) && (j == 1 || j == 2) && (k == 1 || k == 2) ? 7.0f : 0.0f;
  const Camera cam = Camera::fromAngles({0, 0, 0}, w.worldMin(), w.worldMax(), 8, 8);
  VoxelOptions o;
  o.threshold = 7;
  o.normal = VoxelNormal::depth;
  VoxelStats st;
  renderVoxels(w, cam, o, &st);
  EXPECT_GT(st.hit_pixels, 0u);
}

TEST(ShadeVoxels, ConstantNormalsAreAxisAlignedAndDepthHasNone) {
  const Volume<float> v = sphereVolume(40, 12);
  const Camera cam = Camera::fromAngles({30, 30, 0}, v.worldMin(), v.worldMax(), 48, 48);
  VoxelOptions o;
  o.threshold = 0;
  o.normal = VoxelNormal::constant;
  VoxelStats st;
  const RenderResult r = renderVoxels(v, cam, o, &st);
  ASSERT_GT(st.hit_pixels, 100u);
  EXPECT_EQ(st.normals, st.hit_pixels);
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 48; ++x) {
      const float* g = r.geometry.pixel(x, y);
      if (g[3] == 0) continue;
      const int nonzero = (g[0] != 0) + (g[1] != 0) + (g[2] != 0);
      EXPECT_EQ(nonzero, 1);
      const Vec3 N{g[0], g[1], g[2]};
      EXPECT_GT(dot(N, -cam.ray(x, y).dir), 0);  // the entered face faces the viewer
    }
  o.normal = VoxelNormal::depth;
  const RenderResult d = renderVoxels(v, cam, o, &st);
  EXPECT_EQ(st.normals, 0u);
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 48; ++x) EXPECT_EQ(d.geometry.pixel(x, y)[0], 0.0f);
}

TEST(ShadeVoxels, GreyGradientsPointOutwardAndFirstVoxelIsAboveThreshold) {
  const Volume<float> v = sphereVolume(40, 12);
  const Camera cam = Camera::fromAngles({0, 0, 0}, v.worldMin(), v.worldMax(), 40, 40);
  const Vec3 c = (v.worldMin() + v.worldMax()) * 0.5;
  for (auto m : {VoxelNormal::grey6, VoxelNormal::grey26, VoxelNormal::adaptive, VoxelNormal::zgradient}) {
    VoxelOptions o;
    o.threshold = 0;
    o.normal = m;
    const RenderResult r = renderVoxels(v, cam, o);
    for (int y = 0; y < 40; ++y)
      for (int x = 0; x < 40; ++x) {
        const float* g = r.geometry.pixel(x, y);
        if (g[3] == 0) continue;
        const Ray ray = cam.ray(x, y);
        const Vec3 p = ray.origin + ray.dir * double(g[4]);
        const Vec3 N{g[0], g[1], g[2]};
        if (length(N) == 0) continue;
        EXPECT_GT(dot(N, normalize(p - c)), 0.5) << int(m);
        EXPECT_LT(std::fabs(length(p - c) - 12), 1.5) << int(m);  // within a voxel of the sphere
      }
  }
}

TEST(ShadeVoxels, SampleCastMatchesVoxelCastWithinAStep) {
  const Volume<float> v = sphereVolume(40, 12);
  const Camera cam = Camera::fromAngles({10, 20, 0}, v.worldMin(), v.worldMax(), 32, 32);
  VoxelOptions o;
  o.threshold = 0;
  o.normal = VoxelNormal::depth;
  const RenderResult a = renderVoxels(v, cam, o);
  o.cast = VoxelCast::sample;
  o.step = 0.25;
  const RenderResult b = renderVoxels(v, cam, o);
  int both = 0, far = 0;
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x)
      if (a.geometry.pixel(x, y)[3] > 0 && b.geometry.pixel(x, y)[3] > 0) {
        ++both;
        // Nearest-voxel samples find the same voxel boundary within about a voxel, except at
        // grazing incidence on the silhouette.
        if (std::fabs(a.geometry.depth(x, y) - b.geometry.depth(x, y)) > 1.0) ++far;
      }
  EXPECT_GT(both, 100);
  EXPECT_LT(far, both / 20);
}

TEST(CutPlanes, DepthRangeFollowsEquation415Rules) {
  Ray r{{0, 0, 0}, {0, 0, 1}, 0, 100};
  // plane z = 5 keeping z >= 5 (n = +z, d = -5): faces the ray's direction -> near = 5
  DepthRange a = depthRange({{{0, 0, 1}, -5}}, r, 100);
  EXPECT_DOUBLE_EQ(a.near, 5);
  EXPECT_DOUBLE_EQ(a.far, 100);
  // plane z = 8 keeping z <= 8: faces against the ray -> far = 8
  DepthRange b = depthRange({{{0, 0, 1}, -5}, {{0, 0, -1}, 8}}, r, 100);
  EXPECT_DOUBLE_EQ(b.near, 5);
  EXPECT_DOUBLE_EQ(b.far, 8);
  // a plane parallel to the ray with the ray in its negative half-space: nothing visible
  DepthRange c = depthRange({{{1, 0, 0}, -1}}, r, 100);
  EXPECT_DOUBLE_EQ(c.near, 100);
  EXPECT_DOUBLE_EQ(c.far, 0);
  // ... and in its positive half-space: no effect
  DepthRange d = depthRange({{{1, 0, 0}, 1}}, r, 100);
  EXPECT_DOUBLE_EQ(d.near, 0);
  EXPECT_DOUBLE_EQ(d.far, 100);
}

TEST(CutPlanes, ExtractionEqualsAFullReRenderPixelForPixel) {
  // Two nested spheres (a shell): the cut reveals the inner one (Figure 4.13).
  Volume<float> v(48, 48, 48);
  const Vec3 c = (v.worldMin() + v.worldMax()) * 0.5;
  for (int k = 0; k < 48; ++k)
    for (int j = 0; j < 48; ++j)
      for (int i = 0; i < 48; ++i) {
        const double r = length(v.indexToWorld(Vec3(i, j, k)) - c);
        v.at(i, j, k) = float(std::max(8 - r, std::min(20 - r, r - 16)));
      }
  for (auto proj : {Projection::Orthographic, Projection::Perspective})
    for (auto mode : {Intersection::linear, Intersection::exact}) {
      const Camera cam = Camera::fromAngles({25, 35, 5}, v.worldMin(), v.worldMax(), 80, 64, proj);
      BufferOptions bo;
      bo.thresholds = {0};
      bo.intersection = mode;
      DsrStats bs;
      const IntersectionBuffer buf = castBuffer(v, cam, bo, &bs);
      EXPECT_EQ(buf.bytes(), buf.offsets.size() * 4 + buf.entries.size() * 16);
      EXPECT_EQ(buf.entries.size(), bs.intersections);
      const double maxd = maxDepth(cam, v.worldMin(), v.worldMax());
      const std::vector<std::vector<Plane>> sets = {
          {},
          {{normalize(Vec3{0.3, -0.2, 1}), -dot(normalize(Vec3{0.3, -0.2, 1}), c)}},
          {{{0, 0, 1}, -c.z + 3}, {{0, 0, -1}, c.z + 6}},  // a band
          {{{1, 0, 0}, -c.x}, {{0, 1, 0}, -c.y + 2}, {{-1, -1, 1}, 30}}};
      int revealed = 0;
      for (const auto& planes : sets) {
        DsrOptions o;
        o.threshold = 0;
        o.intersection = mode;
        o.planes = planes;
        const RenderResult full = render(v, cam, o);
        const auto nf = depthBuffers(cam, planes, maxd);
        ExtractStats es;
        const Image cut = extractImage(buf, cam, planes, {Vec3{1, 1, 1}}, &es, &nf);
        EXPECT_TRUE(sameBytes(cut, full.image)) << planes.size() << " planes";
        if (!planes.empty()) EXPECT_GT(es.comparisons, 0u);
        // the inner sphere shows through somewhere when cut
        for (int y = 0; y < 64; ++y)
          for (int x = 0; x < 80; ++x)
            if (cut.pixel(x, y)[3] > 0 &&
                length(cam.ray(x, y).origin + cam.ray(x, y).dir * double(cut.depth(x, y)) - c) < 10)
              ++revealed;
      }
      EXPECT_GT(revealed, 0);
    }
}

TEST(CutBuffer, SeveralThresholdsAreStoredInDepthOrder) {
  const Volume<float> v = sphereVolume(32, 10);
  const Camera cam = Camera::fromAngles({0, 0, 0}, v.worldMin(), v.worldMax(), 24, 24);
  BufferOptions bo;
  bo.thresholds = {0, 4};
  const IntersectionBuffer b = castBuffer(v, cam, bo);
  size_t both = 0;
  for (size_t p = 0; p + 1 < b.offsets.size(); ++p) {
    for (uint32_t k = b.offsets[p] + 1; k < b.offsets[p + 1]; ++k)
      EXPECT_LE(b.entries[k - 1].depth, b.entries[k].depth);
    if (b.offsets[p + 1] - b.offsets[p] == 4) {
      ++both;  // sphere R = 10 (in, out) and R = 6 (in, out): surfaces 0, 1, 1, 0
      EXPECT_EQ(b.entries[b.offsets[p]].surface, 0);
      EXPECT_EQ(b.entries[b.offsets[p] + 1].surface, 1);
    }
  }
  EXPECT_GT(both, 20u);
}

TEST(DsrRender, BlockTraversalFindsTheSameSurfaceWithFewerCells) {
  const Volume<float> v = sphereVolume(64, 14, {1, 1, 1.5});
  for (Vec3 view : {Vec3{0, 0, 0}, Vec3{30, 40, 10}}) {
    const Camera cam = Camera::fromAngles(view, v.worldMin(), v.worldMax(), 64, 64);
    DsrOptions o;
    o.threshold = 0;
    DsrStats sp, sb;
    const RenderResult a = render(v, cam, o, &sp);
    o.traversal = Traversal::blocks;
    const RenderResult b = render(v, cam, o, &sb);
    EXPECT_EQ(sp.hit_pixels, sb.hit_pixels);
    EXPECT_LT(sb.cells_visited, sp.cells_visited / 2);
    EXPECT_GT(sb.blocks_visited, 0u);
    for (int y = 0; y < 64; ++y)
      for (int x = 0; x < 64; ++x) {
        ASSERT_EQ(a.image.pixel(x, y)[3], b.image.pixel(x, y)[3]);
        if (a.image.pixel(x, y)[3] > 0) EXPECT_NEAR(a.image.depth(x, y), b.image.depth(x, y), 1e-4);
      }
  }
}

TEST(DsrRender, MirrorsReflectTheSurfaceBackIntoView) {
  // A small sphere near the -z face... the viewer looks along -z; a mirror on the far face (-z)
  // and one on +x. Pixels that miss the sphere but see its reflection light up; no mirror: black.
  const Volume<float> v = sphereVolume(40, 8);
  const Camera cam = Camera::fromAngles({20, 30, 0}, v.worldMin(), v.worldMax(), 48, 48);
  DsrOptions o;
  o.threshold = 0;
  DsrStats s0, s1;
  const RenderResult plain = render(v, cam, o, &s0);
  o.mirrors = {Mirror{2, -1, {0.5, 0.7, 1}, 0.8}, Mirror{0, 1, {1, 1, 1}, 0.8}};
  const RenderResult mir = render(v, cam, o, &s1);
  EXPECT_GT(s1.reflected_rays, 0u);
  EXPECT_EQ(s0.hit_pixels, s1.hit_pixels);  // the surface itself is unchanged
  int brighter = 0;
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 48; ++x) {
      if (plain.image.pixel(x, y)[3] > 0) {
        EXPECT_EQ(plain.image.pixel(x, y)[0], mir.image.pixel(x, y)[0]);
        continue;
      }
      if (mir.image.pixel(x, y)[2] > 0.1f) ++brighter;  // reflected surface (blue-tinted mirror)
      EXPECT_EQ(mir.geometry.pixel(x, y)[3], 0.0f);     // mirrors are no surface hits
    }
  EXPECT_GT(brighter, 20);
}

TEST(DsrRender, TextureColoursTheSurfaceByASecondVolume) {
  const Volume<float> v = sphereVolume(32, 10);
  const Volume<float> tex = rampX(32, 32, 32);
  const Camera cam = Camera::fromAngles({0, 0, 0}, v.worldMin(), v.worldMax(), 32, 32);
  DsrOptions o;
  o.threshold = 0;
  o.texture = &tex;
  o.texture_lo = 0;
  o.texture_hi = 31;
  DsrStats st;
  const RenderResult r = render(v, cam, o, &st);
  EXPECT_EQ(st.texture_samples, st.hit_pixels);
  // left (low x) blue, right (high x) red
  const float* l = r.image.pixel(12, 16);
  const float* rr = r.image.pixel(20, 16);
  ASSERT_GT(l[3], 0);
  ASSERT_GT(rr[3], 0);
  EXPECT_GT(l[2], l[0]);
  EXPECT_GT(rr[0], rr[2]);
  const Vec3 mid = colourMap(ColourMap::rainbow, 0.5);
  EXPECT_NEAR(mid.y, 1.0, 1e-12);
  EXPECT_EQ(colourMap(ColourMap::rainbow, 0), (Vec3{0, 0, 1}));
  EXPECT_EQ(colourMap(ColourMap::rainbow, 1), (Vec3{1, 0, 0}));
}

TEST(CutBuffer, MovingTheLightReshadesFromStoredNormals) {
  const Volume<float> v = sphereVolume(40, 12);
  const Camera cam = Camera::fromAngles({10, 20, 0}, v.worldMin(), v.worldMax(), 48, 48);
  BufferOptions bo;
  bo.thresholds = {0};
  const IntersectionBuffer b = castBuffer(v, cam, bo);
  const Image stored = extractImage(b, cam, {}, {Vec3{1, 1, 1}});
  Image head(48, 48, true), side(48, 48, true);
  extractRelit(b, cam, nullptr, {Vec3{1, 1, 1}}, -cam.forward(), head);  // the headlight again
  extractRelit(b, cam, nullptr, {Vec3{1, 1, 1}}, cam.right(), side);     // a light from the right
  double right = 0, left = 0;
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 48; ++x) {
      ASSERT_EQ(stored.pixel(x, y)[3], head.pixel(x, y)[3]);
      if (stored.pixel(x, y)[3] == 0) continue;
      EXPECT_NEAR(stored.pixel(x, y)[0], head.pixel(x, y)[0], 2e-3);  // normals stored as 16-bit
      EXPECT_EQ(stored.depth(x, y), side.depth(x, y));
      (x >= 24 ? right : left) += side.pixel(x, y)[0];
    }
  EXPECT_GT(right, 2 * left);  // the right half of the sphere faces the light
}

TEST(CutBuffer, DeterministicForAnyThreadCount) {
  const Volume<float> v = sphereVolume(36, 11, {1, 1.25, 1});
  const Camera cam = Camera::fromAngles({35, 15, 5}, v.worldMin(), v.worldMax(), 50, 37);
  BufferOptions bo;
  bo.thresholds = {0, 3};
  bo.intersection = Intersection::exact;
  IntersectionBuffer a, b;
  {
    tbb::global_control gc(tbb::global_control::max_allowed_parallelism, 1);
    a = castBuffer(v, cam, bo);
  }
  {
    tbb::global_control gc(tbb::global_control::max_allowed_parallelism, 2);
    b = castBuffer(v, cam, bo);
  }
  ASSERT_EQ(a.offsets, b.offsets);
  ASSERT_EQ(a.entries.size(), b.entries.size());
  EXPECT_EQ(std::memcmp(a.entries.data(), b.entries.data(), a.entries.size() * sizeof(BufferEntry)), 0);
}

TEST(ShadeVoxels, ContextualNormalsTakeAtMost25OrientationsPerFaceAndBeatFaceNormals) {
  const Volume<float> v = sphereVolume(40, 13);
  const Camera cam = Camera::fromAngles({20, 30, 0}, v.worldMin(), v.worldMax(), 64, 64);
  const Vec3 c = (v.worldMin() + v.worldMax()) * 0.5;
  VoxelOptions o;
  o.threshold = 0;
  double err_face = 0, err_ctx = 0;
  int n = 0;
  o.normal = VoxelNormal::constant;
  const RenderResult face = renderVoxels(v, cam, o);
  o.normal = VoxelNormal::contextual;
  const RenderResult ctx = renderVoxels(v, cam, o);
  std::vector<std::array<float, 3>> seen;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      const float* g = ctx.geometry.pixel(x, y);
      if (g[3] == 0) continue;
      const Ray r = cam.ray(x, y);
      const Vec3 truth = normalize(r.origin + r.dir * double(g[4]) - c);
      const Vec3 nc{g[0], g[1], g[2]};
      const float* f = face.geometry.pixel(x, y);
      err_ctx += std::acos(std::clamp(dot(nc, truth), -1.0, 1.0));
      err_face += std::acos(std::clamp(dot(Vec3{f[0], f[1], f[2]}, truth), -1.0, 1.0));
      ++n;
      std::array<float, 3> key{g[0], g[1], g[2]};
      if (std::find(seen.begin(), seen.end(), key) == seen.end()) seen.push_back(key);
    }
  ASSERT_GT(n, 100);
  EXPECT_LT(err_ctx, 0.6 * err_face);  // the context halves the face normals' error or better
  EXPECT_LE(seen.size(), 6u * 25u);    // 25 orientations per face direction
}

TEST(DsrRender, PerspectiveDepthIsTheDistanceAlongTheRay) {
  const Volume<float> v = sphereVolume(48, 15);
  const Camera cam = Camera::fromAngles({10, 20, 0}, v.worldMin(), v.worldMax(), 41, 41, Projection::Perspective, 40);
  DsrOptions o;
  o.threshold = 0;
  o.intersection = Intersection::exact;
  const RenderResult r = render(v, cam, o);
  const Vec3 c = (v.worldMin() + v.worldMax()) * 0.5;
  int checked = 0;
  for (int y = 0; y < 41; y += 2)
    for (int x = 0; x < 41; x += 2) {
      const Ray ray = cam.ray(x, y);
      const double tc = dot(c - ray.origin, ray.dir);
      const double d2 = dot(ray.origin + ray.dir * tc - c, ray.origin + ray.dir * tc - c);
      if (d2 > 14.0 * 14.0) continue;  // well inside the silhouette
      ASSERT_GT(r.geometry.pixel(x, y)[3], 0) << x << "," << y;
      EXPECT_NEAR(r.geometry.depth(x, y), tc - std::sqrt(15.0 * 15.0 - d2), 0.05) << x << "," << y;
      ++checked;
    }
  EXPECT_GT(checked, 20);
}
