// The chapter 3 ray caster: determinism, compositing order, adaptive termination, bilinear
// sampling's normal count, MIP, X-ray quadrature, convergence to the reference, the thesis TFs.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "core/camera.h"
#include "io/volume_io.h"
#include "metrics/image_error.h"
#include "sources/procedural.h"
#include "sources/quantise.h"
#include "volren/raycast.h"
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

const AnyVolume& hydrogen() {
  // The thesis' AVS Hydrogen is 8-bit: our float density 0..1 quantised to 0..255 (§2.5.2).
  static AnyVolume v = AnyVolume(sources::quantise(io::readVolume(kHydrogen)));
  return v;
}
#define NEED_HYDROGEN() \
  if (!std::filesystem::exists(kHydrogen)) GTEST_SKIP() << "missing " << kHydrogen

}  // namespace

TEST(VolRen, HydrogenTFClassifiesThesisRanges) {
  const TransferFunction tf = hydrogenTF();
  for (int v : {0, 10, 49}) EXPECT_EQ(tf.evaluate(v).a, 0.0f) << v;
  for (int v : {50, 75, 99}) {
    RGBA c = tf.evaluate(v);
    EXPECT_FLOAT_EQ(c.a, 0.15f);
    EXPECT_EQ(c.r, 1);
    EXPECT_EQ(c.g, 1);
    EXPECT_EQ(c.b, 1);
  }
  for (int v : {100, 150, 200}) {
    RGBA c = tf.evaluate(v);
    EXPECT_FLOAT_EQ(c.a, 0.15f);
    EXPECT_EQ(c.r, 1);
    EXPECT_EQ(c.g, 0);
    EXPECT_EQ(c.b, 0);
  }
  for (int v : {201, 230, 255}) {
    RGBA c = tf.evaluate(v);
    EXPECT_FLOAT_EQ(c.a, 0.8f);
    EXPECT_EQ(c.r, 0);
    EXPECT_EQ(c.g, 0);
    EXPECT_EQ(c.b, 1);
  }
  // The 8-bit LUT agrees with exact evaluation on every value.
  TransferLut lut(tf, 0, 255, 256);
  for (int v = 0; v < 256; ++v) {
    RGBA a = lut.lookup(v), b = tf.evaluate(v);
    EXPECT_TRUE(a.r == b.r && a.g == b.g && a.b == b.b && a.a == b.a) << v;
  }
  // Pre-classification of a uint8 volume goes through the LUT.
  Volume<uint8_t> u(4, 4, 4);
  for (size_t i = 0; i < u.size(); ++i) u.values()[i] = uint8_t(i * 4);
  auto cls = classifyVoxels(AnyVolume(u), tf);
  for (size_t i = 0; i < u.size(); ++i) EXPECT_EQ(cls[i].a, tf.evaluate(u.values()[i]).a);
  // CThead: thesis units mapped to our 0..3272.
  const CtMapping map;
  const TransferFunction ct = ctheadTF(map);
  EXPECT_EQ(ct.evaluate(map(-301)).a, 0.0f);
  EXPECT_FLOAT_EQ(ct.evaluate(map(-300)).a, 0.12f);
  EXPECT_FLOAT_EQ(ct.evaluate(map(0)).g, 0.79f);
  EXPECT_EQ(ct.evaluate(map(100)).a, 0.0f);
  EXPECT_FLOAT_EQ(ct.evaluate(map(300)).a, 0.8f);
  EXPECT_FLOAT_EQ(ct.evaluate(map(2248)).a, 0.8f);
  EXPECT_DOUBLE_EQ(map(-1117), 0.0);
  EXPECT_DOUBLE_EQ(map(2248), 3272.0);
  // Ramps and gradient scaling.
  TransferFunction r;
  r.addRamp(0, 10, {0, 0, 0, 0}, {1, 1, 1, 1});
  EXPECT_FLOAT_EQ(r.evaluate(2.5).a, 0.25f);
  r.setGradientScaling(0, 2);
  EXPECT_DOUBLE_EQ(r.gradientFactor(1), 0.5);
}

TEST(VolRen, DeterministicAcrossThreadCounts) {
  NEED_HYDROGEN();
  const AnyVolume& v = hydrogen();
  auto rng = rangeOf(v);
  std::printf("hydrogen range %g .. %g\n", rng.first, rng.second);
  const Camera cam = viewOf(v, {45, 45, 45}, 96, 80);
  for (Model m : {Model::levoy_f2b, Model::mip, Model::xray_simpson, Model::sabella}) {
    for (Sampling s : {Sampling::trilinear, Sampling::bilinear}) {
      RenderOptions o;
      o.model = m;
      o.sampling = s;
      o.epsilon = 0.05;
      Image a, b, c;
      RenderStats sa, sb, sc;
      {
        tbb::global_control gc(tbb::global_control::max_allowed_parallelism, 1);
        a = render(v, hydrogenTF(), cam, o, &sa);
      }
      {
        tbb::global_control gc(tbb::global_control::max_allowed_parallelism, 2);
        b = render(v, hydrogenTF(), cam, o, &sb);
      }
      o.tile = 7;
      c = render(v, hydrogenTF(), cam, o, &sc);
      EXPECT_TRUE(sameBytes(a, b)) << modelName(m) << " " << samplingName(s);
      EXPECT_TRUE(sameBytes(a, c)) << modelName(m) << " tile 7";
      EXPECT_TRUE(sa.sameCounts(sb) && sa.sameCounts(sc)) << modelName(m);
      EXPECT_EQ(sa.rays, 96u * 80u);
      EXPECT_GT(sa.samples, 0u);
    }
  }
}

TEST(VolRen, FrontToBackEqualsBackToFront) {
  NEED_HYDROGEN();
  const AnyVolume& v = hydrogen();
  for (Vec3 ang : {Vec3(45, 45, 45), Vec3(0, 90, 0)}) {
    const Camera cam = viewOf(v, ang, 64, 64);
    for (Sampling s : {Sampling::trilinear, Sampling::bilinear}) {
      RenderOptions o;
      o.sampling = s;
      o.model = Model::levoy_f2b;
      RenderStats sf, sb;
      Image f = render(v, hydrogenTF(), cam, o, &sf);
      o.model = Model::levoy_b2f;
      Image b = render(v, hydrogenTF(), cam, o, &sb);
      // Same samples in reverse order: only float rounding differs (tolerance 1e-5).
      EXPECT_LT(maxDiff(f, b), 1e-5) << samplingName(s);
      EXPECT_EQ(sf.samples, sb.samples);
      EXPECT_EQ(sf.normals_computed, sb.normals_computed);
    }
  }
}

TEST(VolRen, EarlyTerminationNeverIncreasesSamples) {
  NEED_HYDROGEN();
  const AnyVolume& v = hydrogen();
  const Camera cam = viewOf(v, {45, 0, 45}, 64, 64);
  for (Sampling s : {Sampling::trilinear, Sampling::bilinear}) {
    RenderOptions o;
    o.sampling = s;
    RenderStats s0;
    Image full = render(v, hydrogenTF(), cam, o, &s0);
    uint64_t prev = s0.samples;
    std::printf("%s eps=0: samples %llu normals %llu\n", samplingName(s), (unsigned long long)s0.samples,
                (unsigned long long)s0.normals_computed);
    for (double eps : {1e-12, 0.01, 0.05, 0.1, 0.3}) {
      o.epsilon = eps;
      RenderStats se;
      Image im = render(v, hydrogenTF(), cam, o, &se);
      std::printf("%s eps=%g: samples %llu normals %llu terminated %llu rmse %.5f\n", samplingName(s), eps,
                  (unsigned long long)se.samples, (unsigned long long)se.normals_computed,
                  (unsigned long long)se.terminated_rays, compareImages(im, full).rmse);
      EXPECT_LE(se.samples, s0.samples);
      EXPECT_LE(se.samples, prev) << "larger epsilon must not take more samples";
      prev = se.samples;
      // The dropped contribution is below o < epsilon per channel (colours <= 1).
      EXPECT_LE(maxDiff(im, full), eps + 1e-6) << eps;
      if (eps == 1e-12) EXPECT_LT(maxDiff(im, full), 1e-6);
    }
  }
}

TEST(VolRen, BilinearComputesHalfTheNormals) {
  NEED_HYDROGEN();
  const AnyVolume& v = hydrogen();
  for (Vec3 ang : {Vec3(45, 45, 45), Vec3(0, 90, 0), Vec3(45, 0, 45)}) {
    const Camera cam = viewOf(v, ang, 64, 64);
    RenderOptions o;
    RenderStats st, sj, sb;
    o.sampling = Sampling::trilinear;
    render(v, hydrogenTF(), cam, o, &st);
    o.sampling = Sampling::jumps;
    render(v, hydrogenTF(), cam, o, &sj);
    o.sampling = Sampling::bilinear;
    render(v, hydrogenTF(), cam, o, &sb);
    const double rj = double(sb.normals_computed) / double(sj.normals_computed);
    const double rt = double(sb.normals_computed) / double(st.normals_computed);
    const OpCounts ot = thesisOperations(st), ob = thesisOperations(sb);
    std::printf(
        "angles %g,%g,%g: samples tri %llu jumps %llu bil %llu; normals tri %llu jumps %llu bil %llu; "
        "bil/jumps %.3f bil/tri %.3f; thesis-model mults tri %llu bil %llu\n",
        ang.x, ang.y, ang.z, (unsigned long long)st.samples, (unsigned long long)sj.samples,
        (unsigned long long)sb.samples, (unsigned long long)st.normals_computed,
        (unsigned long long)sj.normals_computed, (unsigned long long)sb.normals_computed, rj, rt,
        (unsigned long long)ot.mul, (unsigned long long)ob.mul);
    // 4 voxel normals per bilinear sample, 8 per trilinear one.
    EXPECT_EQ(sb.normals_computed, 4 * sb.normal_bilinear);
    EXPECT_EQ(sj.normals_computed, 8 * sj.normal_trilinear);
    EXPECT_EQ(sb.normal_trilinear, 0u);
    EXPECT_NEAR(rj, 0.5, 0.06);
    EXPECT_EQ(sb.bilinear_interps, 4 * sb.rgba_bilinear + 3 * sb.normal_bilinear);
  }
}

TEST(VolRen, MipOfSphereDistanceField) {
  const int n = 33;
  const double R = 12;
  sources::Sphere sph({16, 16, 16}, R);
  AnyVolume v = sources::sampleField(sph, n, n, n, {1, 1, 1});
  const Camera cam = viewOf(v, {30, 40, 0}, 48, 48);
  RenderOptions o;
  o.model = Model::mip;
  o.step = 0.1;
  o.value_lo = -40;
  o.value_hi = R;
  RenderStats st;
  Image im = render(v, TransferFunction{}, cam, o, &st);
  double best = 0, maxerr = 0;
  int checked = 0;
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 48; ++x) {
      const Ray r = cam.ray(x, y);
      // Max of R - |p - c| along the line is R - dist(line, c) (when the closest point is inside the box).
      const Vec3 c(16, 16, 16);
      const Vec3 q = r.origin + r.dir * dot(c - r.origin, r.dir);
      const double dist = length(q - c);
      if (dist > 10) continue;
      const double expect = R - dist;
      const double got = im.pixel(x, y)[0] * (o.value_hi - o.value_lo) + o.value_lo;
      // Trilinear reconstruction of the distance cone rounds its apex: allow more near the centre.
      EXPECT_NEAR(got, expect, dist < 2 ? 0.4 : 0.1) << x << "," << y;
      maxerr = std::max(maxerr, std::fabs(got - expect));
      best = std::max(best, got);
      ++checked;
    }
  std::printf("MIP sphere: %d rays checked, max |error| %.3f, best %.3f (R = %g)\n", checked, maxerr, best, R);
  EXPECT_GT(checked, 200);
  EXPECT_LE(best, R + 1e-6);
  EXPECT_NEAR(best, R, 1.0);  // the rays closest to the centre pass within ~half a pixel (0.58) of it
  EXPECT_TRUE(im.hasDepth());
}

TEST(VolRen, XrayTrapeziumAndSimpsonExactOnLinearRamp) {
  const int64_t nx = 24, ny = 20, nz = 16;
  Volume<float> f(nx, ny, nz);
  auto lin = [](const Vec3& p) { return 2.0 + 0.5 * p.x - 0.25 * p.y + 0.75 * p.z; };
  for (int64_t k = 0; k < nz; ++k)
    for (int64_t j = 0; j < ny; ++j)
      for (int64_t i = 0; i < nx; ++i) f.at(i, j, k) = float(lin(Vec3(double(i), double(j), double(k))));
  AnyVolume v(f);
  for (Vec3 ang : {Vec3(0, 0, 0), Vec3(0, 90, 0), Vec3(30, 20, 10), Vec3(45, 45, 45)}) {
    const Camera cam = viewOf(v, ang, 24, 24);
    for (Model m : {Model::xray_trapezium, Model::xray_simpson})
      for (Sampling s : {Sampling::trilinear, Sampling::jumps, Sampling::bilinear}) {
        RenderOptions o;
        o.model = m;
        o.sampling = s;
        o.step = 0.7;
        o.xray_scale = 1;
        Image im = render(v, TransferFunction{}, cam, o);
        int hits = 0;
        for (int y = 0; y < 24; ++y)
          for (int x = 0; x < 24; ++x) {
            const Ray r = cam.ray(x, y);
            double tn = r.tmin, tf = r.tmax;
            const double hi[3] = {double(nx - 1), double(ny - 1), double(nz - 1)};
            bool miss = false;
            for (int a = 0; a < 3; ++a) {
              if (r.dir[a] == 0) {
                if (r.origin[a] < 0 || r.origin[a] > hi[a]) miss = true;
                continue;
              }
              double t1 = -r.origin[a] / r.dir[a], t2 = (hi[a] - r.origin[a]) / r.dir[a];
              if (t1 > t2) std::swap(t1, t2);
              tn = std::max(tn, t1);
              tf = std::min(tf, t2);
            }
            if (miss || tn > tf) continue;
            const double exact = 0.5 * (tf - tn) * (lin(r.origin + r.dir * tn) + lin(r.origin + r.dir * tf));
            EXPECT_NEAR(im.pixel(x, y)[0], exact, 1e-5 * std::max(1.0, exact))
                << modelName(m) << " " << samplingName(s);
            ++hits;
          }
        EXPECT_GT(hits, 50);
      }
  }
}

TEST(VolRen, MarschnerLobbConvergesToReference) {
  sources::ProceduralSpec spec;
  spec.kind = "marschner_lobb";
  spec.nx = spec.ny = spec.nz = 41;
  auto field = sources::makeField(spec);
  AnyVolume v = sources::sampleField(*field, spec);
  TransferFunction tf;
  tf.addRamp(0.3, 0.7, {1, 0.5, 0.2, 0.0f}, {0.2, 0.6, 1, 0.3f});
  tf.addStep(0.7, 2, {0.2f, 0.6f, 1, 0.3f});
  const Camera cam = viewOf(v, {30, 20, 0}, 64, 64);
  RenderOptions o;
  o.opacity_correction = true;
  const Image ref = referenceRender(v, tf, cam, o);
  double prev = 1e9;
  for (double step : {1.0, 0.5, 0.25}) {
    o.step = step;
    const double e = compareImages(render(v, tf, cam, o), ref).rmse;
    std::printf("Marschner-Lobb 41^3 levoy_f2b step %.2f: RMSE vs reference(0.1) = %.5f\n", step, e);
    EXPECT_LT(e, 0.03);
    EXPECT_LT(e, prev);
    prev = e;
  }
  // Bilinear (interval 1..sqrt 3) with opacity correction stays close to the reference too.
  o.sampling = Sampling::bilinear;
  const double eb = compareImages(render(v, tf, cam, o), ref).rmse;
  o.opacity_correction = false;
  const double eb_nc = compareImages(render(v, tf, cam, o), ref).rmse;
  std::printf("bilinear RMSE: with opacity correction %.5f, without %.5f\n", eb, eb_nc);
  EXPECT_LT(eb, 0.05);
  EXPECT_LT(eb, eb_nc);
}

TEST(VolRen, OtherModelsRender) {
  NEED_HYDROGEN();
  const AnyVolume& v = hydrogen();
  const Camera cam = viewOf(v, {45, 45, 45}, 32, 32);
  for (Model m : {Model::unshaded, Model::depth_cue, Model::depth_mip, Model::sabella}) {
    RenderOptions o;
    o.model = m;
    RenderStats st;
    Image im = render(v, hydrogenTF(), cam, o, &st);
    if (m != Model::sabella) EXPECT_EQ(st.normals_computed, 0u) << modelName(m);
    float mx = 0;
    for (int y = 0; y < 32; ++y)
      for (int x = 0; x < 32; ++x) mx = std::max(mx, im.pixel(x, y)[0] + im.pixel(x, y)[1] + im.pixel(x, y)[2]);
    EXPECT_GT(mx, 0.05f) << modelName(m);
  }
  EXPECT_EQ(parseModel("xray_simpson"), Model::xray_simpson);
  EXPECT_EQ(parseSampling("bilinear"), Sampling::bilinear);
}

// Timing (not part of the quick suite): run with --gtest_also_run_disabled_tests.
TEST(VolRenTiming, DISABLED_Hydrogen400) {
  NEED_HYDROGEN();
  const AnyVolume& v = hydrogen();
  for (Vec3 ang : {Vec3(45, 45, 45), Vec3(0, 90, 0), Vec3(45, 0, 45)}) {
    const Camera cam = viewOf(v, ang, 400, 400);
    for (double eps : {0.0, 0.1})
      for (Sampling s : {Sampling::trilinear, Sampling::jumps, Sampling::bilinear}) {
        RenderOptions o;
        o.sampling = s;
        o.epsilon = eps;
        RenderStats st;
        Image im = render(v, hydrogenTF(), cam, o, &st);
        if (ang == Vec3(45, 45, 45) && eps == 0.0)
          im.write(std::string("/tmp/volren_hydrogen_") + samplingName(s) + ".png");
        std::printf("%g,%g,%g eps %.1f %-9s: %.3f s, %.0f rays/s, samples %llu normals %llu terminated %llu\n", ang.x,
                    ang.y, ang.z, eps, samplingName(s), st.seconds, double(st.rays) / st.seconds,
                    (unsigned long long)st.samples, (unsigned long long)st.normals_computed,
                    (unsigned long long)st.terminated_rays);
      }
  }
}
