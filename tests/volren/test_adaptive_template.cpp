// Thesis §3.5.1 adaptive rendering and §3.5.2 template-based viewing.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <functional>

#include "core/camera.h"
#include "core/error.h"
#include "io/volume_io.h"
#include "metrics/image_error.h"
#include "sources/quantise.h"
#include "volren/adaptive.h"
#include "volren/raycast.h"
#include "volren/template_view.h"
#include "volren/transfer.h"
#include "volren/volren_test_util.h"

using namespace voxlab;

// What this file takes from the metrics (voxlab::metrics).
using voxlab::metrics::compareImages;
using voxlab::metrics::ImageError;
using voxlab::testutil::maxDiff;
using voxlab::testutil::sameBytes;
using voxlab::testutil::viewOf;
using namespace voxlab::volren;

namespace {

const std::string kHydrogen = voxlab::testutil::hydrogenPath();

/// A procedural stand-in when hydrogen.nrrd is missing: an 8-bit 64^3 "orbital" (two lobes and
/// a torus), values spanning the hydrogen TF's ranges.
Volume<uint8_t> proceduralOrbital() {
  const int n = 64;
  Volume<uint8_t> v(n, n, n);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const double x = (i - 31.5) / 10, y = (j - 31.5) / 10, z = (k - 31.5) / 10;
        const double lobes = std::exp(-(x * x + y * y + (std::fabs(z) - 1.5) * (std::fabs(z) - 1.5)) * 1.5);
        const double rho = std::sqrt(x * x + y * y) - 2.0;
        const double torus = 0.6 * std::exp(-(rho * rho + z * z) * 3.0);
        v.at(i, j, k) = uint8_t(std::lround(std::min(1.0, lobes + torus) * 255));
      }
  return v;
}

bool haveHydrogen() { return std::filesystem::exists(kHydrogen); }

/// Hydrogen quantised to 8 bits over [0, 1] (§2.5.2): the byte data the thesis renders in chapter 3, so
/// the counters are those of its data set; else the stand-in.
const AnyVolume& data() {
  static AnyVolume v = testutil::hydrogen8BitOr(proceduralOrbital);
  return v;
}
const char* dataName() { return haveHydrogen() ? "hydrogen (8-bit over [0,1])" : "procedural orbital stand-in"; }

bool sameAdaptiveCounts(const AdaptiveStats& a, const AdaptiveStats& b) {
  return a.rays_traced == b.rays_traced && a.pixels == b.pixels && a.squares == b.squares &&
         a.squares_subdivided == b.squares_subdivided && a.squares_interpolated == b.squares_interpolated &&
         a.levels == b.levels && a.render.sameCounts(b.render);
}

double secondsOf(const std::function<void()>& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// §3.5.1 adaptive rendering

TEST(VolRenAdaptive, EpsilonZeroEqualsRender) {
  const AnyVolume& v = data();
  const Camera cam = viewOf(v, {45, 45, 45}, 53, 41);  // sizes not multiples of the square
  struct Case {
    Model m;
    Sampling s;
    double term;
  };
  for (const Case& cs :
       {Case{Model::levoy_f2b, Sampling::trilinear, 0.0}, Case{Model::levoy_f2b, Sampling::bilinear, 0.1},
        Case{Model::levoy_b2f, Sampling::jumps, 0.0}, Case{Model::unshaded, Sampling::trilinear, 0.1},
        Case{Model::depth_cue, Sampling::trilinear, 0.0}, Case{Model::mip, Sampling::trilinear, 0.0},
        Case{Model::depth_mip, Sampling::bilinear, 0.0}, Case{Model::sabella, Sampling::trilinear, 0.0},
        Case{Model::xray_simpson, Sampling::trilinear, 0.0}, Case{Model::xray_trapezium, Sampling::jumps, 0.0}}) {
    RenderOptions o;
    o.model = cs.m;
    o.sampling = cs.s;
    o.epsilon = cs.term;
    o.xray_scale = 0.01;
    RenderStats rs;
    const Image full = render(v, hydrogenTF(), cam, o, &rs);
    AdaptiveStats as;
    std::vector<uint8_t> mask;
    const Image ad = renderAdaptive(v, hydrogenTF(), cam, o, {16, 0.0}, &as, &mask);
    EXPECT_TRUE(sameBytes(ad, full)) << modelName(cs.m) << " " << samplingName(cs.s);
    EXPECT_TRUE(as.render.sameCounts(rs))
        << modelName(cs.m) << " samples " << as.render.samples << " vs " << rs.samples;
    EXPECT_EQ(as.rays_traced, uint64_t(53 * 41));
    EXPECT_EQ(as.pixels_interpolated, 0u);
    for (uint8_t t : mask) ASSERT_EQ(t, 1);
  }
  // X-ray with render()'s image-wide normalisation (no fixed scale) is supported now: see
  // VolRenAdaptive.XrayWithoutFixedScale in test_fast_post.cpp.
  EXPECT_THROW(renderAdaptive(v, hydrogenTF(), cam, RenderOptions{}, {0, 0.1}), InputError);
}

TEST(VolRenAdaptive, HydrogenThesisSettings400) {
  // §3.5.1: initial squares of 16, epsilon = 0.0275, 400 x 400: 34,335 of 160,000 rays traced,
  // 53.0 s instead of 129.4 s. (The thesis does not give the view of Figure 3.9; 45,45,45 is
  // asserted, the others are reported.)
  const AnyVolume& v = data();
  RenderOptions o;  // levoy_f2b, trilinear, step 1, Phong: the thesis "standard method"
  const AdaptiveOptions ao{16, 0.0275};
  for (Vec3 ang : {Vec3(45, 45, 45), Vec3(0, 90, 0), Vec3(45, 0, 45)}) {
    const Camera cam = viewOf(v, ang, 400, 400);
    RenderStats rs;
    Image full;
    const double t_full = secondsOf([&] { full = render(v, hydrogenTF(), cam, o, &rs); });
    AdaptiveStats as;
    Image ad;
    const double t_ad = secondsOf([&] { ad = renderAdaptive(v, hydrogenTF(), cam, o, ao, &as); });
    const ImageError e = compareImages(ad, full, true);
    uint64_t covered = 0;  // pixels of the full render that are not the background
    for (int y = 0; y < 400; ++y)
      for (int x = 0; x < 400; ++x) {
        const float* p = full.pixel(x, y);
        if (p[0] != o.background.r || p[1] != o.background.g || p[2] != o.background.b) ++covered;
      }
    std::printf("[adaptive] non-background pixels in the full render: %llu (%.1f %%)\n", (unsigned long long)covered,
                100.0 * double(covered) / 160000.0);
    std::printf(
        "[adaptive] %s view %g,%g,%g 400x400 size 16 eps 0.0275: rays traced %llu of %llu (%.1f %%; thesis "
        "34335 = 21.5 %%), squares %llu subdivided %llu levels %d, samples %llu vs full %llu, time %.3f s vs "
        "full %.3f s (x%.2f; thesis 53.0 vs 129.4 s = x0.41), rmse %.5f max %.4f vs full render\n",
        dataName(), ang.x, ang.y, ang.z, (unsigned long long)as.rays_traced, (unsigned long long)as.pixels,
        100.0 * double(as.rays_traced) / double(as.pixels), (unsigned long long)as.squares,
        (unsigned long long)as.squares_subdivided, as.levels, (unsigned long long)as.render.samples,
        (unsigned long long)rs.samples, t_ad, t_full, t_ad / t_full, e.rmse, e.max_abs);
    EXPECT_EQ(as.pixels, 160000u);
    EXPECT_EQ(as.render.rays, as.rays_traced);
    EXPECT_LT(as.rays_traced, as.pixels);
    EXPECT_LT(as.render.samples, rs.samples);
    if (ang == Vec3(45, 45, 45)) {
      EXPECT_LT(as.rays_traced, as.pixels / 2);
      EXPECT_GE(as.rays_traced, 26u * 26u);  // at least the initial corners
      EXPECT_LT(e.rmse, 0.005);
    }
  }
}

TEST(VolRenAdaptive, HydrogenZoomSensitivity) {
  // Report only: the share of traced rays depends on how much of the frame the object fills
  // (fromAngles frames the bounding sphere; hydrogen's visible density is small in it).
  const AnyVolume& v = data();
  for (double zoom : {1.0, 2.0, 3.0}) {
    const Camera cam = std::visit(
        [&](const auto& vol) {
          return Camera::fromAngles({45, 45, 45}, vol.worldMin(), vol.worldMax(), 400, 400, Projection::Orthographic,
                                    30, zoom);
        },
        v);
    AdaptiveStats as;
    renderAdaptive(v, hydrogenTF(), cam, RenderOptions{}, {16, 0.0275}, &as);
    std::printf("[adaptive] 45,45,45 zoom %g: rays traced %llu of 160000 (%.1f %%)\n", zoom,
                (unsigned long long)as.rays_traced, 100.0 * double(as.rays_traced) / 160000.0);
    EXPECT_LT(as.rays_traced, as.pixels);
  }
}

TEST(VolRenAdaptive, CornersCastOnceAndCounts) {
  const AnyVolume& v = data();
  for (auto [w, h] : {std::pair{400, 400}, std::pair{37, 23}, std::pair{1, 9}, std::pair{16, 1}}) {
    const Camera cam = viewOf(v, {30, 60, 0}, w, h);
    // A huge tolerance never subdivides: only the initial lattice is cast, each point once.
    AdaptiveStats as;
    std::vector<uint8_t> mask;
    renderAdaptive(v, hydrogenTF(), cam, RenderOptions{}, {16, 10.0}, &as, &mask);
    auto lattice = [](int n) { return n == 1 ? uint64_t(1) : uint64_t((n - 1 + 15) / 16 + 1); };
    EXPECT_EQ(as.rays_traced, lattice(w) * lattice(h)) << w << "x" << h;
    EXPECT_EQ(as.squares_subdivided, 0u);
    // Any tolerance: the mask's count is the number of rays cast (no ray cast twice).
    for (double eps : {0.0275, 0.1}) {
      renderAdaptive(v, hydrogenTF(), cam, RenderOptions{}, {8, eps}, &as, &mask);
      uint64_t n = 0;
      for (uint8_t t : mask) n += t;
      EXPECT_EQ(n, as.rays_traced);
      EXPECT_EQ(as.render.rays, as.rays_traced);
      EXPECT_EQ(as.pixels_interpolated + as.rays_traced, uint64_t(w) * uint64_t(h));
    }
  }
  // Traced pixels equal render()'s pixels exactly.
  const Camera cam = viewOf(v, {45, 45, 45}, 120, 100);
  const Image full = render(v, hydrogenTF(), cam, RenderOptions{});
  std::vector<uint8_t> mask;
  const Image ad = renderAdaptive(v, hydrogenTF(), cam, RenderOptions{}, {16, 0.0275}, nullptr, &mask);
  for (int y = 0; y < 100; ++y)
    for (int x = 0; x < 120; ++x)
      if (mask[size_t(y) * 120 + size_t(x)]) ASSERT_EQ(std::memcmp(ad.pixel(x, y), full.pixel(x, y), 16), 0);
}

TEST(VolRenAdaptive, DeterministicAcrossThreadCounts) {
  const AnyVolume& v = data();
  const Camera cam = viewOf(v, {45, 0, 45}, 160, 144);
  for (Model m : {Model::levoy_f2b, Model::mip}) {
    RenderOptions o;
    o.model = m;
    o.epsilon = 0.05;
    Image a, b;
    AdaptiveStats sa, sb;
    {
      tbb::global_control gc(tbb::global_control::max_allowed_parallelism, 1);
      a = renderAdaptive(v, hydrogenTF(), cam, o, {16, 0.0275}, &sa);
    }
    {
      tbb::global_control gc(tbb::global_control::max_allowed_parallelism, 2);
      b = renderAdaptive(v, hydrogenTF(), cam, o, {16, 0.0275}, &sb);
    }
    EXPECT_TRUE(sameBytes(a, b)) << modelName(m);
    EXPECT_TRUE(sameAdaptiveCounts(sa, sb)) << modelName(m);
    EXPECT_GT(sa.squares_subdivided, 0u);
  }
}

TEST(VolRenAdaptive, LargerToleranceTracesFewerRays) {
  const AnyVolume& v = data();
  const Camera cam = viewOf(v, {45, 45, 45}, 200, 200);
  const Image full = render(v, hydrogenTF(), cam, RenderOptions{});
  uint64_t prev = ~0ull;
  for (double eps : {0.005, 0.0275, 0.1, 0.3}) {
    AdaptiveStats as;
    const Image ad = renderAdaptive(v, hydrogenTF(), cam, RenderOptions{}, {16, eps}, &as);
    const ImageError e = compareImages(ad, full, true);
    std::printf("[adaptive] 200x200 eps %g: rays %llu (%.1f %%) rmse %.5f max %.4f\n", eps,
                (unsigned long long)as.rays_traced, 100.0 * double(as.rays_traced) / 40000.0, e.rmse, e.max_abs);
    EXPECT_LE(as.rays_traced, prev);
    prev = as.rays_traced;
  }
}

// ---------------------------------------------------------------------------------------------
// §3.5.2 template-based viewing

TEST(VolRenTemplate, TemplateIs26ConnectedAndVisitsEveryVoxelOnce) {
  const Index3 dims{40, 33, 27};
  for (Vec3 d : {Vec3(0, 0, -1), Vec3(1, 0, 0), Vec3(0.3, -0.7, 0.2), Vec3(-1, 1, 1), Vec3(0.5, 0.2, -0.9)}) {
    const RayTemplate t = buildRayTemplate(d, dims);
    EXPECT_EQ(t.length(), dims[size_t(t.axis)]);
    EXPECT_EQ(t.du[0], 0);
    EXPECT_EQ(t.dv[0], 0);
    for (int64_t k = 1; k < t.length(); ++k) {
      EXPECT_LE(std::llabs(t.du[size_t(k)] - t.du[size_t(k - 1)]), 1);
      EXPECT_LE(std::llabs(t.dv[size_t(k)] - t.dv[size_t(k - 1)]), 1);
      // the nearest voxel to the continuous line
      EXPECT_LE(std::fabs(double(t.du[size_t(k)]) - double(k) * t.slope_u), 0.5 + 1e-12);
    }
    EXPECT_GE(t.step_length, 1.0);
    EXPECT_LE(t.step_length, std::sqrt(3.0) + 1e-12);
  }
  EXPECT_THROW(buildRayTemplate(Vec3(0, 0, 0), dims), InputError);
  // Every voxel visited exactly once over the extended base plane (no termination).
  const AnyVolume& v = data();
  const Index3 vd = dimsOf(v);
  for (Vec3 ang : {Vec3(45, 45, 45), Vec3(0, 90, 0), Vec3(20, -35, 10)}) {
    TemplateStats ts;
    renderTemplate(v, hydrogenTF(), viewOf(v, ang, 64, 64), RenderOptions{}, &ts);
    EXPECT_EQ(ts.samples, uint64_t(vd[0] * vd[1] * vd[2])) << ang.x << "," << ang.y << "," << ang.z;
    EXPECT_EQ(ts.rays, ts.base_plane_pixels);
    EXPECT_EQ(ts.template_length, uint64_t(vd[size_t(ts.axis)]));
  }
}

TEST(VolRenTemplate, CloseToRenderAndFaster) {
  // Table 3.6 "Template" row: 1.95 s vs 130.94 s (standard, eps 0.1) on hydrogen 400 x 400.
  const AnyVolume& v = data();
  for (Model m : {Model::levoy_f2b, Model::unshaded, Model::mip}) {
    for (Vec3 ang : {Vec3(45, 45, 45), Vec3(0, 90, 0), Vec3(45, 0, 45)}) {
      const Camera cam = viewOf(v, ang, 400, 400);
      RenderOptions o;
      o.model = m;
      o.epsilon = m == Model::mip ? 0.0 : 0.1;  // the thesis' table setting
      Image full, tmpl;
      RenderStats rs;
      TemplateStats ts;
      const double t_full = secondsOf([&] { full = render(v, hydrogenTF(), cam, o, &rs); });
      const double t_tmpl = secondsOf([&] { tmpl = renderTemplate(v, hydrogenTF(), cam, o, &ts); });
      RenderOptions oj = o;
      oj.sampling = Sampling::jumps;  // the same interval as the template's steps
      const Image jumps = render(v, hydrogenTF(), cam, oj);
      const Image ref = referenceRender(v, hydrogenTF(), cam, o, nullptr, 0.25);
      const ImageError e_full = compareImages(tmpl, full), e_ref = compareImages(tmpl, ref),
                       e_jumps = compareImages(tmpl, jumps), e_full_ref = compareImages(full, ref);
      std::printf(
          "[template] %s %s %g,%g,%g 400x400: template %.3f s (base %dx%d, length %llu, samples %llu) vs "
          "render %.3f s (samples %llu) x%.1f faster; rmse vs render %.4f, vs jumps %.4f, vs reference %.4f "
          "(render vs reference %.4f); max vs render %.3f\n",
          dataName(), modelName(m), ang.x, ang.y, ang.z, t_tmpl, ts.base_w, ts.base_h,
          (unsigned long long)ts.template_length, (unsigned long long)ts.samples, t_full,
          (unsigned long long)rs.samples, t_full / t_tmpl, e_full.rmse, e_jumps.rmse, e_ref.rmse, e_full_ref.rmse,
          e_full.max_abs);
      // Stated bound: RMSE <= 0.03 against both render() and referenceRender (measured <= 0.018).
      EXPECT_LT(e_full.rmse, 0.03) << modelName(m);
      EXPECT_LT(e_ref.rmse, 0.03) << modelName(m);
      EXPECT_LT(ts.samples, rs.samples);
    }
  }
}

TEST(VolRenTemplate, DeterministicAndRejectsUnsupported) {
  const AnyVolume& v = data();
  const Camera cam = viewOf(v, {30, 20, 10}, 100, 90);
  RenderOptions o;
  o.epsilon = 0.1;
  Image a, b;
  TemplateStats sa, sb;
  {
    tbb::global_control gc(tbb::global_control::max_allowed_parallelism, 1);
    a = renderTemplate(v, hydrogenTF(), cam, o, &sa);
  }
  {
    tbb::global_control gc(tbb::global_control::max_allowed_parallelism, 2);
    b = renderTemplate(v, hydrogenTF(), cam, o, &sb);
  }
  EXPECT_TRUE(sameBytes(a, b));
  EXPECT_EQ(sa.samples, sb.samples);
  EXPECT_EQ(sa.normals_computed, sb.normals_computed);
  EXPECT_EQ(sa.terminated_rays, sb.terminated_rays);
  EXPECT_GT(sa.terminated_rays, 0u);
  o.model = Model::sabella;
  EXPECT_THROW(renderTemplate(v, hydrogenTF(), cam, o), InputError);
  o.model = Model::levoy_f2b;
  const Camera persp = std::visit(
      [&](const auto& vol) {
        return Camera::fromAngles({0, 0, 0}, vol.worldMin(), vol.worldMax(), 32, 32, Projection::Perspective);
      },
      v);
  // perspective is supported now (per-ray discrete paths): see test_fast_post.cpp
  EXPECT_NO_THROW(renderTemplate(v, hydrogenTF(), persp, o));
}
