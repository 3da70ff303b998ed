// vr.fast (engine/volren/fast.h) against vr.levoy front to back, empty-space skipping,
// post-classification, X-ray in adaptive rendering without a fixed scale, perspective templates.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <cstring>
#include <filesystem>

#include "core/camera.h"
#include "core/error.h"
#include "io/volume_io.h"
#include "metrics/image_error.h"
#include "sources/quantise.h"
#include "volren/adaptive.h"
#include "volren/fast.h"
#include "volren/raycast.h"
#include "volren/template_view.h"
#include "volren/transfer.h"
#include "volren/volren_test_util.h"

using namespace voxlab;

// What this file takes from the metrics (voxlab::metrics).
using voxlab::metrics::compareImages;
using voxlab::testutil::maxDiff;
using voxlab::testutil::sameBytes;
using voxlab::testutil::viewOf;
using namespace voxlab::volren;

namespace {

const std::string kHydrogen = voxlab::testutil::hydrogenPath();

/// A 64^3 8-bit stand-in with empty space, thin shells and a bright core: values span the
/// hydrogen TF's ranges (transparent < 50, white, red, blue > 200).
Volume<uint8_t> blob() {
  const int n = 64;
  Volume<uint8_t> v(n, n, n, {1, 1, 1.5});
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const double x = (i - 30.2) / 9, y = (j - 33.1) / 11, z = (k - 31.7) / 8;
        const double r2 = x * x + y * y + z * z;
        const double lobe = std::exp(-((x - 1.2) * (x - 1.2) + y * y + z * z) * 2.0);
        v.at(i, j, k) = uint8_t(std::lround(std::min(1.0, 0.9 * std::exp(-r2 * 0.6) + 0.5 * lobe) * 255));
      }
  return v;
}

const AnyVolume& data() {
  static AnyVolume v = testutil::hydrogen8BitOr(blob);
  return v;
}
const AnyVolume& blobData() {
  static AnyVolume v = AnyVolume(blob());
  return v;
}

}  // namespace

// Stated tolerance: vr.fast differs from render() levoy_f2b by float interpolation and 16-bit
// normals only: largest channel difference < 1e-3 (about 1e-5..1e-4 in practice).
TEST(VrFast, EqualsLevoyFrontToBackWithinTolerance) {
  for (const AnyVolume* v : {&data(), &blobData()}) {
    const FastVolume fv = FastVolume::build(*v, hydrogenTF());
    for (Vec3 view : {Vec3{45, 45, 45}, Vec3{0, 90, 0}, Vec3{30, 20, 10}}) {
      for (double eps : {0.0, 0.1}) {
        const Camera cam = viewOf(*v, view, 96, 80);
        FastOptions fo;
        fo.epsilon = eps;
        fo.step = 0.7;
        FastStats fs;
        const Image f = renderFast(fv, cam, fo, &fs);
        RenderStats rs;
        const Image l = render(*v, hydrogenTF(), cam, fastAsRenderOptions(fo), &rs);
        EXPECT_LT(maxDiff(f, l), 1e-3) << view << " eps " << eps;
        EXPECT_EQ(fs.rays, rs.rays);
        EXPECT_EQ(fs.rays_hit, rs.rays_hit);
        // same sample positions, up to the same terminating sample when eps > 0
        EXPECT_EQ(fs.samples + fs.samples_skipped, rs.samples) << view << " eps " << eps;
        EXPECT_LE(fs.samples, rs.samples);
      }
    }
  }
}

TEST(VrFast, EmptySpaceSkippingNeverChangesTheImageAndSavesSamples) {
  const AnyVolume& v = blobData();
  for (int block : {1, 4, 8, 16}) {
    const FastVolume fv = FastVolume::build(v, hydrogenTF(), block);
    EXPECT_GT(fv.numEmptyBlocks(), 0u) << block;
    for (Vec3 view : {Vec3{45, 45, 45}, Vec3{0, 0, 0}, Vec3{10, 70, 30}}) {
      for (bool ocorr : {false, true}) {
        const Camera cam = viewOf(v, view, 90, 70, Projection::Orthographic, 1.3);
        FastOptions off;
        off.opacity_correction = ocorr;
        off.step = 0.5;
        off.skip_empty = false;
        FastStats soff;
        const Image b = renderFast(fv, cam, off, &soff);
        EXPECT_EQ(soff.samples_skipped, 0u);
        for (int min_jump : {1, 2, 4}) {
          FastOptions on = off;
          on.skip_empty = true;
          on.min_jump = min_jump;
          FastStats son;
          const Image a = renderFast(fv, cam, on, &son);
          EXPECT_TRUE(sameBytes(a, b)) << "block " << block << " view " << view << " min_jump " << min_jump;
          EXPECT_LT(son.samples, soff.samples) << block;
          EXPECT_EQ(son.samples + son.samples_skipped, soff.samples);
          EXPECT_EQ(son.shaded_samples, soff.shaded_samples);
        }
      }
    }
  }
  // perspective too
  const FastVolume fv = FastVolume::build(v, hydrogenTF(), 8);
  const Camera cam = viewOf(v, {20, 30, 0}, 80, 80, Projection::Perspective);
  FastOptions on, off;
  off.skip_empty = false;
  FastStats son, soff;
  EXPECT_TRUE(sameBytes(renderFast(fv, cam, on, &son), renderFast(fv, cam, off, &soff)));
  EXPECT_LT(son.samples, soff.samples);
}

TEST(VrFast, ThreadIndependentAndRejectsBadInput) {
  const AnyVolume& v = data();
  const FastVolume fv = FastVolume::build(v, hydrogenTF());
  const Camera cam = viewOf(v, {30, 20, 10}, 100, 90);
  FastOptions fo;
  fo.epsilon = 0.05;
  Image a, b;
  FastStats sa, sb;
  {
    tbb::global_control gc(tbb::global_control::max_allowed_parallelism, 1);
    a = renderFast(fv, cam, fo, &sa);
  }
  {
    tbb::global_control gc(tbb::global_control::max_allowed_parallelism, 2);
    fo.tile = 7;  // any tile size gives the same image
    b = renderFast(fv, cam, fo, &sb);
  }
  EXPECT_TRUE(sameBytes(a, b));
  EXPECT_EQ(sa.samples, sb.samples);
  EXPECT_EQ(sa.samples_skipped, sb.samples_skipped);
  EXPECT_EQ(sa.terminated_rays, sb.terminated_rays);
  EXPECT_GT(sa.terminated_rays, 0u);
  fo.step = 0;
  EXPECT_THROW(renderFast(fv, cam, fo), InputError);
  fo.step = 1;
  fo.min_jump = 0;
  EXPECT_THROW(renderFast(fv, cam, fo), InputError);
  fo.min_jump = 2;
  for (int lanes : {4, 12, 32}) {  // a packet width the kernels do not have is refused, not rounded
    fo.packet_lanes = lanes;
    EXPECT_THROW(renderFast(fv, cam, fo), InputError) << lanes;
  }
  EXPECT_THROW(FastVolume::build(v, hydrogenTF(), 0), InputError);
  EXPECT_THROW(renderFast(FastVolume{}, cam, FastOptions{}), InputError);
}

// Packets of 8 rays in AVX2 lanes or 16 in AVX-512 (FastOptions::packets) and their lane shading
// (simd_shading): the same samples, jumps and operations as one ray at a time, so the image is
// bit-identical and every counter equal, for any view, step, termination, opacity correction,
// depth cue, tile, min_jump, skipping, specular exponent and palette size (> 8 colours: the
// lanes gather from the palette instead of permuting a register). On a CPU without AVX2 both
// paths are the one-ray path and the test is trivially true.
TEST(VrFast, PacketsBitIdenticalToOneRayAtATime) {
  TransferFunction ramp_;  // 8-bit data through a ramp: more than 8 distinct colours
  ramp_.addRamp(60, 250, {1, 0.2f, 0.1f, 0.02f}, {0.3f, 0.6f, 1, 0.6f});
  const AnyVolume& v = blobData();
  int checked = 0;
  const TransferFunction hyd = hydrogenTF(), &ramp = ramp_;
  for (const TransferFunction* tf : {&hyd, &ramp}) {
    const FastVolume fv = FastVolume::build(v, *tf, 4, RecordLayout::dense);
    // the records of the non-empty blocks only: every path reads the same values through them
    const FastVolume fb = FastVolume::build(v, *tf, 4, RecordLayout::bricked);
    ASSERT_EQ(fb.layout(), RecordLayout::bricked);
    EXPECT_LT(fb.numRecords(), fv.numRecords());
    if (tf == &ramp) EXPECT_GT(fv.paletteSize(), 8u);
    for (Projection pr : {Projection::Orthographic, Projection::Perspective}) {
      for (Vec3 view : {Vec3{45, 45, 45}, Vec3{90, 0, 0}, Vec3{10, 70, 30}}) {
        const Camera cam = viewOf(v, view, 83, 61, pr, 1.2);
        for (int variant = 0; variant < 6; ++variant) {
          FastOptions one;
          one.packets = false;
          one.step = variant % 2 ? 0.6 : 1.0;
          one.epsilon = variant >= 2 ? 0.05 : 0.0;
          one.opacity_correction = variant == 3;
          one.depth_cue = variant == 4;
          if (variant == 5) one.light.n = 7.5;  // non-integer exponent: lanes shaded one by one
          one.min_jump = 1 + variant % 3;
          one.skip_empty = variant != 1;
          one.tile = variant == 2 ? 7 : 16;
          FastStats s1;
          const Image a = renderFast(fv, cam, one, &s1);
          // packets of 8 and of 16 lanes (16: AVX-512 CPUs, else 8 again), with and without lane
          // shading, per layout; then one ray at a time on bricks
          for (int path = 0; path < 9; ++path) {
            FastOptions pk = one;
            pk.packets = path < 8;
            pk.simd_shading = path % 2 == 0;
            pk.packet_lanes = path % 4 < 2 ? 8 : 16;
            FastStats s2;
            const Image b = renderFast(path < 4 ? fv : fb, cam, pk, &s2);
            EXPECT_TRUE(sameBytes(a, b)) << view << " variant " << variant << " path " << path;
            EXPECT_EQ(s1.samples, s2.samples);
            EXPECT_EQ(s1.samples_skipped, s2.samples_skipped);
            EXPECT_EQ(s1.block_skips, s2.block_skips);
            EXPECT_EQ(s1.shaded_samples, s2.shaded_samples);
            EXPECT_EQ(s1.terminated_rays, s2.terminated_rays);
            EXPECT_EQ(s1.rays_hit, s2.rays_hit);
            ++checked;
          }
        }
      }
    }
  }
  EXPECT_EQ(checked, 2 * 2 * 3 * 6 * 9);
}

// Post-classification: a different image from pre-classification (sharper boundaries), and each
// converges to its own reference as the step shrinks.
TEST(VrPostClassification, DiffersFromPreAndBothConverge) {
  const AnyVolume& v = blobData();
  const Camera cam = viewOf(v, {30, 40, 0}, 80, 80);
  for (Model m : {Model::levoy_f2b, Model::unshaded, Model::depth_cue}) {
    double err[2][2];
    Image at1[2];
    for (int post = 0; post < 2; ++post) {
      RenderOptions o;
      o.model = m;
      o.post_classification = post == 1;
      o.opacity_correction = true;
      const Image ref = referenceRender(v, hydrogenTF(), cam, o, nullptr, 0.1);
      int si = 0;
      for (double step : {1.0, 0.25}) {
        o.step = step;
        RenderStats st;
        const Image img = render(v, hydrogenTF(), cam, o, &st);
        if (step == 1.0) at1[post] = img;
        err[post][si++] = compareImages(img, ref).rmse;
        if (post) {
          EXPECT_EQ(st.classified_voxels, 0u);
          EXPECT_EQ(st.classified_samples, st.samples);
          EXPECT_EQ(st.rgba_trilinear, 0u);
        } else {
          EXPECT_EQ(st.classified_samples, 0u);
        }
      }
      EXPECT_LT(err[post][1], err[post][0]) << modelName(m) << " post " << post;
      EXPECT_LT(err[post][1], 0.02) << modelName(m) << " post " << post;
    }
    EXPECT_GT(maxDiff(at1[0], at1[1]), 0.01) << modelName(m);
  }
  RenderOptions o;
  o.post_classification = true;
  TransferFunction g = hydrogenTF();
  g.setGradientScaling(0, 10);
  EXPECT_THROW(render(v, g, cam, o), InputError);
}

TEST(VrPostClassification, AdaptiveTracesPostClassifiedRays) {
  const AnyVolume& v = blobData();
  const Camera cam = viewOf(v, {30, 40, 0}, 64, 64);
  RenderOptions o;
  o.post_classification = true;
  AdaptiveOptions ao;
  ao.epsilon = 0;  // every pixel traced: equals render()
  EXPECT_TRUE(sameBytes(renderAdaptive(v, hydrogenTF(), cam, o, ao), render(v, hydrogenTF(), cam, o)));
}

TEST(VolRenAdaptive, XrayWithoutFixedScale) {
  const AnyVolume& v = data();
  const Camera cam = viewOf(v, {30, 20, 10}, 96, 96);
  for (Model m : {Model::xray_trapezium, Model::xray_simpson}) {
    RenderOptions o;
    o.model = m;
    AdaptiveOptions all;
    all.epsilon = 0;
    const Image full = render(v, hydrogenTF(), cam, o);
    EXPECT_TRUE(sameBytes(renderAdaptive(v, hydrogenTF(), cam, o, all), full)) << modelName(m);
    AdaptiveOptions ao;
    ao.initial_size = 8;
    ao.epsilon = 0.02;
    AdaptiveStats as;
    const Image img = renderAdaptive(v, hydrogenTF(), cam, o, ao, &as);
    EXPECT_LT(as.rays_traced, as.pixels);
    EXPECT_LT(compareImages(img, full).rmse, 0.02) << modelName(m);
    o.xray_invert = true;
    EXPECT_TRUE(sameBytes(renderAdaptive(v, hydrogenTF(), cam, o, all), render(v, hydrogenTF(), cam, o)));
  }
}

TEST(VolRenTemplate, PerspectiveCloseToRayCaster) {
  const AnyVolume& v = data();
  const Camera cam = viewOf(v, {30, 20, 0}, 96, 96, Projection::Perspective);
  for (Model m : {Model::levoy_f2b, Model::unshaded, Model::mip}) {
    RenderOptions o;
    o.model = m;
    TemplateStats ts, ts2;
    Image a, b;
    {
      tbb::global_control gc(tbb::global_control::max_allowed_parallelism, 1);
      a = renderTemplate(v, hydrogenTF(), cam, o, &ts);
    }
    {
      tbb::global_control gc(tbb::global_control::max_allowed_parallelism, 2);
      b = renderTemplate(v, hydrogenTF(), cam, o, &ts2);
    }
    EXPECT_TRUE(sameBytes(a, b));
    EXPECT_EQ(ts.samples, ts2.samples);
    EXPECT_EQ(ts.rays, 96u * 96u);
    EXPECT_EQ(ts.template_length, 0u);
    EXPECT_GT(ts.rays_hit, 0u);
    RenderOptions ro = o;
    ro.sampling = Sampling::jumps;  // one sample per cell crossing, as the voxel path
    const Image r = render(v, hydrogenTF(), cam, ro);
    EXPECT_LT(compareImages(a, r).rmse, 0.08) << modelName(m);  // nearest-voxel vs trilinear samples
  }
}

TEST(VrFast, BuildHoldsClassifyVoxelsColoursInFirstAppearanceOrder) {
  // The build classifies row by row into per-slab palettes (no volume of RGBA): every voxel's
  // palette colour must be classifyVoxels's RGBA bit for bit, the palette in order of each
  // colour's first voxel, and the occupancy bits those of the voxels' alphas; on 8-bit data
  // through the LUT, and on float data (several slabs, a ramp: many colours) through evaluate().
  TransferFunction ramp;
  ramp.addRamp(0.2, 0.9, {1, 0.2f, 0.1f, 0.02f}, {0.3f, 0.6f, 1, 0.6f});
  Volume<float> fl(23, 17, 11);
  for (int64_t k = 0; k < fl.nz(); ++k)
    for (int64_t j = 0; j < fl.ny(); ++j)
      for (int64_t i = 0; i < fl.nx(); ++i) fl.at(i, j, k) = float(std::fmod(0.037 * double(i * j + 3 * k), 1.0));
  const TransferFunction hyd = hydrogenTF();
  for (const auto& [vol, tf] : {std::pair<AnyVolume, const TransferFunction*>{blobData(), &hyd},
                                std::pair<AnyVolume, const TransferFunction*>{AnyVolume(fl), &ramp}}) {
    const FastVolume fv = FastVolume::build(vol, *tf, 4, RecordLayout::dense);
    const std::vector<RGBA> cls = classifyVoxels(vol, *tf);
    ASSERT_EQ(fv.numVoxels(), cls.size());
    ASSERT_EQ(fv.numRecords(), cls.size());
    const Index3 n = fv.dims();
    size_t next = 0;  // the next new colour must be the next palette entry
    for (size_t q = 0; q < cls.size(); ++q) {
      const int64_t i = int64_t(q) % n[0], j = int64_t(q) / n[0] % n[1], k = int64_t(q) / (n[0] * n[1]);
      ASSERT_EQ(fv.record(i, j, k), fv.records() + q);
      const size_t id = fv.records()[q].colour;
      ASSERT_LE(id, next) << q;
      if (id == next) ++next;
      ASSERT_EQ(std::memcmp(fv.palette() + 4 * id, &cls[q], sizeof(RGBA)), 0) << q;
    }
    EXPECT_EQ(next, fv.paletteSize());
    EXPECT_GT(fv.paletteSize(), 2u);
    // bricked: the same record (colour and normal) for every voxel of a non-empty block's cells,
    // none for the others
    const FastVolume fb = FastVolume::build(vol, *tf, 4, RecordLayout::bricked);
    size_t held = 0;
    for (int64_t k = 0; k < n[2]; ++k)
      for (int64_t j = 0; j < n[1]; ++j)
        for (int64_t i = 0; i < n[0]; ++i) {
          const FastVolume::Voxel* r = fb.record(i, j, k);
          const int64_t b[3] = {std::min(i, n[0] - 2) / 4, std::min(j, n[1] - 2) / 4, std::min(k, n[2] - 2) / 4};
          ASSERT_EQ(r == nullptr, fb.blockEmpty(b[0], b[1], b[2])) << i << "," << j << "," << k;
          if (!r) continue;
          ++held;
          ASSERT_EQ(std::memcmp(r, fv.record(i, j, k), sizeof(*r)), 0) << i << "," << j << "," << k;
        }
    EXPECT_GT(held, 0u);
    EXPECT_EQ(fb.numRecords(), (fb.numBlocks() - fb.numEmptyBlocks()) * 125u);
    EXPECT_GE(fb.numNormals(), held);  // voxels on faces shared by two bricks are made in each
    EXPECT_LE(fb.numNormals(), fb.numRecords());
    EXPECT_EQ(fv.numNormals(), fv.numVoxels());
    const size_t sy = size_t(n[0]), sz = size_t(n[0] * n[1]);
    for (int64_t k = 0; k < n[2]; ++k)
      for (int64_t j = 0; j < n[1]; ++j)
        for (int64_t i = 0; i < n[0]; ++i) {
          const size_t b = size_t(k) * sz + size_t(j) * sy + size_t(i);
          bool occ = false;
          if (i + 1 < n[0] && j + 1 < n[1] && k + 1 < n[2])
            for (size_t o : {size_t(0), size_t(1), sy, sy + 1, sz, sz + 1, sz + sy, sz + sy + 1})
              occ = occ || cls[b + o].a > 0;
          ASSERT_EQ(((fv.occupancy()[b >> 6] >> (b & 63)) & 1) != 0, occ) << i << "," << j << "," << k;
        }
  }
}
