// Tests for EmbreeScene (exact hits and closest distances) and the Phong reference renderer.
#include <gtest/gtest.h>
#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <atomic>
#include <cmath>
#include <cstring>
#include <map>
#include <random>
#include <utility>

#include "core/camera.h"
#include "metrics/embree_render.h"

using namespace voxlab;

// What this file takes from the metrics (voxlab::metrics).
using voxlab::metrics::EmbreeScene;
using voxlab::metrics::renderMesh;
using voxlab::metrics::RenderOptions;

namespace {

/// Axis-aligned box [lo, hi] as 12 triangles, counter-clockwise seen from outside.
Mesh boxMesh(Vec3 lo, Vec3 hi) {
  Mesh m;
  for (int k = 0; k < 8; ++k) m.addVertex({k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z});
  // Each face as a quad (a, b, c, d) in counter-clockwise order seen from outside.
  const uint32_t quads[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5},   // -x, +x
                                {0, 1, 5, 4}, {2, 6, 7, 3},   // -y, +y
                                {0, 2, 3, 1}, {4, 5, 7, 6}};  // -z, +z
  for (const auto& q : quads) {
    m.addTriangle(q[0], q[1], q[2]);
    m.addTriangle(q[0], q[2], q[3]);
  }
  return m;
}

/// Tetrahedron (0,0,0), (1,0,0), (0,1,0), (0,0,1), outward winding.
Mesh tetraMesh() {
  Mesh m;
  m.addVertex({0, 0, 0});
  m.addVertex({1, 0, 0});
  m.addVertex({0, 1, 0});
  m.addVertex({0, 0, 1});
  m.addTriangle(0, 2, 1);  // z = 0, normal -z
  m.addTriangle(0, 1, 3);  // y = 0, normal -y
  m.addTriangle(0, 3, 2);  // x = 0, normal -x
  m.addTriangle(1, 2, 3);  // x + y + z = 1
  return m;
}

/// Unit icosphere (subdivided icosahedron) around `c`, with radial vertex normals.
Mesh icosphere(int levels, Vec3 c, double radius) {
  const double t = (1 + std::sqrt(5.0)) / 2;
  std::vector<Vec3> v = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                         {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
  for (auto& p : v) p = normalize(p);
  std::vector<std::array<uint32_t, 3>> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                            {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                            {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                            {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<uint32_t, uint32_t>, uint32_t> mid;
    auto midpoint = [&](uint32_t a, uint32_t b) {
      auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      v.push_back(normalize(v[a] + v[b]));
      return mid[key] = uint32_t(v.size() - 1);
    };
    std::vector<std::array<uint32_t, 3>> g;
    for (auto& tri : f) {
      uint32_t a = midpoint(tri[0], tri[1]), b = midpoint(tri[1], tri[2]), cc = midpoint(tri[2], tri[0]);
      g.push_back({tri[0], a, cc});
      g.push_back({tri[1], b, a});
      g.push_back({tri[2], cc, b});
      g.push_back({a, b, cc});
    }
    f = std::move(g);
  }
  Mesh m;
  for (auto& p : v) {
    m.addVertex(c + p * radius);
    m.addNormal(p);
  }
  for (auto& tri : f) m.addTriangle(tri[0], tri[1], tri[2]);
  return m;
}

double boxDistance(Vec3 p, Vec3 lo, Vec3 hi) {
  Vec3 out{std::max({lo.x - p.x, 0.0, p.x - hi.x}), std::max({lo.y - p.y, 0.0, p.y - hi.y}),
           std::max({lo.z - p.z, 0.0, p.z - hi.z})};
  if (length(out) > 0) return length(out);
  return std::min({p.x - lo.x, hi.x - p.x, p.y - lo.y, hi.y - p.y, p.z - lo.z, hi.z - p.z});
}

}  // namespace

TEST(Embree, RayHitsCubeAtAnalyticDistance) {
  const Vec3 lo{0, 0, 0}, hi{1, 1, 1};
  EmbreeScene scene(boxMesh(lo, hi));

  EmbreeScene::Hit h = scene.intersect({{0.3, 0.4, -2}, {0, 0, 1}, 0, 100});
  ASSERT_TRUE(h.hit);
  EXPECT_EQ(h.t, 2.0);
  EXPECT_EQ(h.ng, Vec3(0, 0, -1));
  EXPECT_NEAR(h.p.x, 0.3, 1e-15);
  EXPECT_EQ(h.p.z, 0.0);

  // Random rays from outside towards random interior points: slab-method entry distance.
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> U(0, 1);
  for (int i = 0; i < 500; ++i) {
    Vec3 target{0.05 + 0.9 * U(rng), 0.05 + 0.9 * U(rng), 0.05 + 0.9 * U(rng)};
    Vec3 d = normalize(Vec3{U(rng) - 0.5, U(rng) - 0.5, U(rng) - 0.5});
    Vec3 o = target - d * 5.0;
    double tin = -1e300;
    int axis = -1;
    for (int a = 0; a < 3; ++a) {
      double t0 = (lo[a] - o[a]) / d[a], t1 = (hi[a] - o[a]) / d[a];
      if (std::min(t0, t1) > tin) {
        tin = std::min(t0, t1);
        axis = a;
      }
    }
    h = scene.intersect({o, d, 0, 1e30});
    ASSERT_TRUE(h.hit);
    EXPECT_NEAR(h.t, tin, 1e-12);
    Vec3 n;
    n[axis] = d[axis] > 0 ? -1 : 1;
    EXPECT_EQ(h.ng, n);
    EXPECT_NEAR(length(h.p - (o + d * tin)), 0, 1e-12);
  }

  EmbreeScene::Hit miss = scene.intersect({{2, 2, -2}, {0, 0, 1}, 0, 100});
  EXPECT_FALSE(miss.hit);
  EXPECT_TRUE(std::isinf(miss.t));
  EXPECT_FALSE(scene.intersect({{0.5, 0.5, -2}, {0, 0, 1}, 0, 1.5}).hit);  // tmax before the cube
  // From inside, the exit face is hit and its normal still points outward.
  h = scene.intersect({{0.5, 0.5, 0.5}, {1, 0, 0}, 0, 100});
  ASSERT_TRUE(h.hit);
  EXPECT_EQ(h.t, 0.5);
  EXPECT_EQ(h.ng, Vec3(1, 0, 0));
  EXPECT_EQ(scene.raysCast(), 504u);
}

TEST(Embree, ClosestDistanceIsExactForCube) {
  const Vec3 lo{-0.5, 0, 1}, hi{1.5, 1, 2.5};
  EmbreeScene scene(boxMesh(lo, hi));
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(-2, 4);
  for (int i = 0; i < 2000; ++i) {
    Vec3 p{U(rng), U(rng), U(rng)};
    ASSERT_NEAR(scene.closestDistance(p), boxDistance(p, lo, hi), 1e-5) << p;
  }
  EXPECT_NEAR(scene.closestDistance({0.5, 0.5, 1.75}), 0.5, 1e-15);  // centre: nearest faces ±y
  EXPECT_TRUE(std::isinf(EmbreeScene(Mesh()).closestDistance({0, 0, 0})));
}

TEST(Embree, ClosestDistanceIsExactForTetrahedron) {
  EmbreeScene scene(tetraMesh());
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> U(0, 1);
  const double s3 = std::sqrt(3.0);
  const Vec3 n111{1 / s3, 1 / s3, 1 / s3};
  for (int i = 0; i < 600; ++i) {
    double a = U(rng), b = U(rng), c = U(rng), s = 0.01 + 2 * U(rng);
    Vec3 p;
    double expect = 0;
    switch (i % 5) {
      case 0: {  // inside: nearest face plane
        double w = U(rng) * (1 - a);
        double z = U(rng) * (1 - a - w);
        p = {a, w, z};
        expect = std::min({p.x, p.y, p.z, (1 - p.x - p.y - p.z) / s3});
        break;
      }
      case 1: {  // above the slanted face: straight out along its normal
        if (a + b > 1) {
          a = 1 - a;
          b = 1 - b;
        }
        Vec3 q = Vec3{1, 0, 0} * (1 - a - b) + Vec3{0, 1, 0} * a + Vec3{0, 0, 1} * b;
        p = q + n111 * s;
        expect = s;
        break;
      }
      case 2: {  // below the face z = 0
        if (a + b > 1) {
          a = 1 - a;
          b = 1 - b;
        }
        p = {a, b, -s};
        expect = s;
        break;
      }
      case 3:  // in the normal cone of the vertex at the origin
        p = {-a, -b, -c};
        expect = length(p);
        break;
      default:  // near the edge along x, between faces y = 0 and z = 0
        p = {a, -b, -c};
        expect = std::hypot(b, c);
        break;
    }
    ASSERT_NEAR(scene.closestDistance(p), expect, 1e-5) << "case " << i % 5 << " p " << p;
  }
}

TEST(Embree, ConcurrentIntersectCountsRays) {
  EmbreeScene scene(boxMesh({0, 0, 0}, {1, 1, 1}));
  std::atomic<int> wrong{0};
  tbb::parallel_for(tbb::blocked_range<int>(0, 4000), [&](const tbb::blocked_range<int>& r) {
    for (int i = r.begin(); i != r.end(); ++i) {
      double x = (i % 100 + 0.5) / 100.0;
      EmbreeScene::Hit h = scene.intersect({{x, 0.5, 3}, {0, 0, -1}, 0, 10});
      if (!h.hit || h.t != 2.0) ++wrong;
    }
  });
  EXPECT_EQ(wrong.load(), 0);
  EXPECT_EQ(scene.raysCast(), 4000u);
}

TEST(Embree, RenderIcosphereDiscAreaAndDeterminism) {
  const Vec3 c{0.2, -0.1, 0.3};
  const Mesh sphere = icosphere(4, c, 1.0);
  auto [lo, hi] = sphere.bounds();
  const int w = 160, h = 120;
  const Camera cam = Camera::fromAngles({45, 0, 45}, lo, hi, w, h);
  RenderOptions opt;
  uint64_t rays = 0;
  Image img;
  {
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    img = renderMesh(sphere, cam, opt, &rays);
  }
  EXPECT_EQ(rays, uint64_t(w) * uint64_t(h));
  ASSERT_TRUE(img.hasDepth());

  int hits = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float* p = img.pixel(x, y);
      if (p[3] == 1.0f) {
        ++hits;
        EXPECT_TRUE(std::isfinite(p[4]));
      } else {
        EXPECT_EQ(p[3], 0.0f);
        EXPECT_TRUE(std::isinf(p[4]));
        EXPECT_EQ(p[0], float(opt.background.x));
      }
    }
  const double rpix = 1.0 / cam.pixelSize();
  EXPECT_NEAR(hits, M_PI * rpix * rpix, 0.02 * M_PI * rpix * rpix);

  // The pixel under the sphere's centre faces the headlight: ambient + diffuse + specular.
  const Vec3 q = cam.project(c);
  const float* mid = img.pixel(int(q.x), int(q.y));
  EXPECT_NEAR(mid[0], opt.colour.x * (opt.ambient + opt.diffuse) + opt.specular, 0.02);
  EXPECT_NEAR(mid[4], q.z - 1.0, 0.01);  // depth from the ray origin plane to the front
  // Near the silhouette the surface turns away: darker than the centre.
  const float* edge = img.pixel(int(q.x + 0.95 * rpix), int(q.y));
  ASSERT_EQ(edge[3], 1.0f);
  EXPECT_LT(edge[0], 0.5f * mid[0]);

  Image img2;
  {
    tbb::global_control two(tbb::global_control::max_allowed_parallelism, 2);
    img2 = renderMesh(sphere, cam, opt, &rays);
  }
  ASSERT_EQ(img2.width(), w);
  EXPECT_EQ(std::memcmp(img.pixel(0, 0), img2.pixel(0, 0), size_t(w) * h * 5 * sizeof(float)), 0);

  // Perspective view of the same sphere is a disc too, and fully inside the image.
  const Camera pc = Camera::fromAngles({0, 90, 0}, lo, hi, w, h, Projection::Perspective, 30);
  Image pimg = renderMesh(sphere, pc);
  for (int x = 0; x < w; ++x) {
    EXPECT_EQ(pimg.pixel(x, 0)[3], 0.0f);
    EXPECT_EQ(pimg.pixel(x, h - 1)[3], 0.0f);
  }
  EXPECT_EQ(pimg.pixel(w / 2, h / 2)[3], 1.0f);
}
