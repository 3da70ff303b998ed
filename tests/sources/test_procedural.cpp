// Tests for the procedural sources (engine/sources/procedural.h): gradients against central
// differences, exact distances against brute-force dense sampling of the surface, the Newton
// default against the exact sphere distance, hydrogen normalisation, Marschner–Lobb values,
// and deterministic TBB sampling.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <tbb/global_control.h>

#include "core/error.h"
#include "sources/procedural.h"

using namespace voxlab;
using namespace voxlab::sources;

namespace {

constexpr double kPi = 3.14159265358979323846;

Vec3 numericGradient(const AnalyticField& f, const Vec3& p, double h) {
  return {(f.value(p + Vec3(h, 0, 0)) - f.value(p - Vec3(h, 0, 0))) / (2 * h),
          (f.value(p + Vec3(0, h, 0)) - f.value(p - Vec3(0, h, 0))) / (2 * h),
          (f.value(p + Vec3(0, 0, h)) - f.value(p - Vec3(0, 0, h))) / (2 * h)};
}

std::vector<Vec3> randomPoints(Vec3 lo, Vec3 hi, int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec3> pts;
  for (int i = 0; i < n; ++i)
    pts.push_back({lo.x + (hi.x - lo.x) * u(rng), lo.y + (hi.y - lo.y) * u(rng), lo.z + (hi.z - lo.z) * u(rng)});
  return pts;
}

void expectGradientMatches(const AnalyticField& f, const std::vector<Vec3>& pts, double h, double tol) {
  for (const Vec3& p : pts) {
    const Vec3 g = f.gradient(p), n = numericGradient(f, p, h);
    const double scale = std::max(1.0, length(g));
    EXPECT_LE(length(g - n), tol * scale) << f.name() << " at " << p << ": analytic " << g << " numeric " << n;
  }
}

double bruteDistance(const std::vector<Vec3>& surface, const Vec3& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const Vec3& s : surface) best = std::min(best, length(s - p));
  return best;
}

/// The exact distance must never exceed the distance to an actual surface sample, and must be
/// within the sampling resolution of it: `tol` everywhere, `tol_far` (second-order sampling
/// error) where the point is more than 0.1 from the surface. The samples must lie on f = tau.
void expectDistanceMatchesBrute(const AnalyticField& f, double tau, const std::vector<Vec3>& surface,
                                const std::vector<Vec3>& queries, double tol = 1e-2, double tol_far = 1e-3) {
  ASSERT_FALSE(surface.empty());
  for (const Vec3& s : surface) ASSERT_NEAR(f.value(s), tau, 1e-9) << "sampled surface point " << s;
  for (const Vec3& p : queries) {
    const double exact = f.distanceToSurface(p, tau);
    const double brute = bruteDistance(surface, p);
    EXPECT_LE(exact, brute + 1e-9) << f.name() << " tau=" << tau << " at " << p;
    EXPECT_LE(brute - exact, exact > 0.1 ? tol_far : tol)
        << f.name() << " tau=" << tau << " at " << p << " exact " << exact;
  }
}

std::vector<Vec3> sphereSurface(Vec3 c, double rs, int m) {
  std::vector<Vec3> pts;
  for (int i = 0; i <= m; ++i) {
    const double th = kPi * i / m;
    const int nphi = std::max(1, int(std::ceil(2 * m * std::sin(th))));
    for (int j = 0; j < nphi; ++j) {
      const double ph = 2 * kPi * j / nphi;
      pts.push_back(c + Vec3(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)) * rs);
    }
  }
  return pts;
}

std::vector<double> grid(double lo, double hi, double step) {
  const int n = std::max(1, int(std::ceil((hi - lo) / step)));
  std::vector<double> v;
  for (int i = 0; i <= n; ++i) v.push_back(lo + (hi - lo) * i / n);
  return v;
}

/// Surface of the box of half-size h offset outwards by L >= 0: six faces, twelve quarter
/// cylinders, eight sphere octants, sampled at about ds.
std::vector<Vec3> boxSurface(Vec3 c, Vec3 h, double L, double ds) {
  std::vector<Vec3> pts;
  for (int a = 0; a < 3; ++a) {
    const int b = (a + 1) % 3, e = (a + 2) % 3;
    for (double sg : {-1.0, 1.0})
      for (double u : grid(-h[b], h[b], ds))
        for (double v : grid(-h[e], h[e], ds)) {
          Vec3 q;
          q[a] = sg * (h[a] + L);
          q[b] = u;
          q[e] = v;
          pts.push_back(c + q);
        }
  }
  if (L <= 0) return pts;
  const std::vector<double> angles = grid(0, kPi / 2, ds / L);
  for (int a = 0; a < 3; ++a) {  // edges parallel to axis a
    const int b = (a + 1) % 3, e = (a + 2) % 3;
    for (double sb : {-1.0, 1.0})
      for (double se : {-1.0, 1.0})
        for (double t : grid(-h[a], h[a], ds))
          for (double th : angles) {
            Vec3 q;
            q[a] = t;
            q[b] = sb * (h[b] + L * std::cos(th));
            q[e] = se * (h[e] + L * std::sin(th));
            pts.push_back(c + q);
          }
  }
  for (double sx : {-1.0, 1.0})
    for (double sy : {-1.0, 1.0})
      for (double sz : {-1.0, 1.0})
        for (double th : angles)
          for (double ph : grid(0, kPi / 2, ds / (L * std::max(std::sin(th), 1e-3)))) {
            const Vec3 n{std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)};
            pts.push_back(c + Vec3(sx * (h.x + L * n.x), sy * (h.y + L * n.y), sz * (h.z + L * n.z)));
          }
  return pts;
}

/// Torus tube of radius rs about the circle of radius R in the xy plane, keeping only the part
/// with rho >= 0 (the whole tube unless rs > R); the arc ends on the axis are added exactly.
std::vector<Vec3> torusSurface(Vec3 c, double R, double rs, double ds) {
  std::vector<Vec3> pts;
  for (double th : grid(0, 2 * kPi, ds / rs)) {
    const double rho = R + rs * std::cos(th), z = rs * std::sin(th);
    if (rho < 0) continue;
    for (double ph : grid(0, 2 * kPi, ds / std::max(rho, 1e-3)))
      pts.push_back(c + Vec3(rho * std::cos(ph), rho * std::sin(ph), z));
  }
  if (rs > R) {
    const double e = std::sqrt(rs * rs - R * R);
    pts.push_back(c + Vec3(0, 0, e));
    pts.push_back(c + Vec3(0, 0, -e));
  }
  return pts;
}

/// A sphere without the exact distance override: exercises AnalyticField::distanceToSurface.
class NewtonSphere final : public AnalyticField {
 public:
  explicit NewtonSphere(const Sphere& s) : s_(s) {}
  std::string name() const override { return "newton_sphere"; }
  double value(const Vec3& p) const override { return s_.value(p); }
  Vec3 gradient(const Vec3& p) const override { return s_.gradient(p); }

 private:
  Sphere s_;
};

}  // namespace

// ---------------------------------------------------------------------------------- gradients

TEST(ProceduralGradient, SphereCubeTorusMatchCentralDifferences) {
  const auto pts = randomPoints({-2, -2, -2}, {2, 2, 2}, 300, 1);
  expectGradientMatches(Sphere({0.1, -0.2, 0.3}, 1.2), pts, 1e-6, 1e-6);
  expectGradientMatches(Cube({0.1, -0.2, 0.3}, {1.0, 0.7, 0.5}), pts, 1e-6, 1e-6);
  expectGradientMatches(Torus({0.1, -0.2, 0.3}, 1.0, 0.4), pts, 1e-6, 1e-6);
}

TEST(ProceduralGradient, HydrogenMatchesCentralDifferences) {
  const auto pts = randomPoints({-12, -12, -12}, {12, 12, 12}, 300, 2);
  for (const char* orb : {"1s", "2pz", "3dz2"})
    expectGradientMatches(HydrogenOrbital({0.5, -0.5, 0.25}, 1.3, orb), pts, 1e-6, 1e-7);
}

TEST(ProceduralGradient, MarschnerLobbMatchesCentralDifferences) {
  // World box [0, 40]^3 mapped onto [-1, 1]^3, plus the identity mapping.
  const MarschnerLobb ml({0, 0, 0}, {40, 40, 40});
  expectGradientMatches(ml, randomPoints({0, 0, 0}, {40, 40, 40}, 300, 3), 1e-5, 1e-6);
  const MarschnerLobb unit({-1, -1, -1}, {1, 1, 1});
  expectGradientMatches(unit, randomPoints({-1, -1, -1}, {1, 1, 1}, 300, 4), 1e-7, 1e-5);
  // On the z axis (r = 0) the radial limit is used.
  expectGradientMatches(unit, {Vec3(0, 0, 0.3), Vec3(0, 0, -0.7)}, 1e-7, 1e-5);
}

TEST(ProceduralGradient, BlobsMatchCentralDifferences) {
  const Blobs b({Blob{{0, 0, 0}, 1.0, 2.0}, Blob{{0.8, 0.1, 0}, 0.7, 3.5}, Blob{{0, 0.5, 0.6}, -0.3, 1.0}});
  expectGradientMatches(b, randomPoints({-1.5, -1.5, -1.5}, {1.5, 1.5, 1.5}, 300, 5), 1e-6, 1e-7);
}

// ---------------------------------------------------------------------------- exact distances

TEST(ProceduralDistance, SphereMatchesBruteForce) {
  const Vec3 c{0.1, -0.2, 0.3};
  const Sphere s(c, 1.0);
  EXPECT_TRUE(s.exactDistance());
  auto queries = randomPoints({-2, -2, -2}, {2, 2, 2}, 40, 6);
  queries.push_back(c);
  for (double tau : {-0.5, 0.0, 0.4}) { expectDistanceMatchesBrute(s, tau, sphereSurface(c, 1.0 - tau, 400), queries); }
  EXPECT_NEAR(s.distanceToSurface(c + Vec3(3, 0, 0), 0.25), 3 - 0.75, 1e-12);
  EXPECT_NEAR(s.distanceToSurface(c + Vec3(0, 0.5, 0), 1.0), 0.5, 1e-12);  // surface is the centre
  EXPECT_TRUE(std::isinf(s.distanceToSurface(c, 1.5)));                    // no surface
}

TEST(ProceduralDistance, CubeMatchesBruteForceForShrunkAndRoundedBoxes) {
  const Vec3 c{0.1, -0.2, 0.3}, h{1.0, 0.7, 0.5};
  const Cube cube(c, h);
  EXPECT_TRUE(cube.exactDistance());
  auto queries = randomPoints(c - Vec3(2, 2, 2), c + Vec3(2, 2, 2), 40, 7);
  // Places where a naive |sdf - tau| would be wrong: beyond corners and edges, deep inside.
  queries.push_back(c + Vec3(1.5, 1.2, 1.0));
  queries.push_back(c + Vec3(-1.3, 0.0, -0.9));
  queries.push_back(c + Vec3(0.0, 0.85, 0.75));
  queries.push_back(c + Vec3(0.9, 0.6, 0.4));
  queries.push_back(c);
  for (double tau : {-0.6, -0.25, -0.05, 0.0, 0.15, 0.4}) {
    const std::vector<Vec3> surf =
        tau >= 0 ? boxSurface(c, h - Vec3(tau, tau, tau), 0.0, 0.01) : boxSurface(c, h, -tau, 0.01);
    expectDistanceMatchesBrute(cube, tau, surf, queries);
  }
  // Corner direction, tau > 0: distance to the shrunken corner, not (distance to box) + tau.
  const double tau = 0.2;
  const Vec3 p = c + h + Vec3(1, 1, 1);
  EXPECT_NEAR(cube.distanceToSurface(p, tau), std::sqrt(3.0) * (1 + tau), 1e-12);
  // tau < 0: the rounded corner, distance to box minus the offset.
  EXPECT_NEAR(cube.distanceToSurface(p, -0.3), std::sqrt(3.0) - 0.3, 1e-12);
  EXPECT_TRUE(std::isinf(cube.distanceToSurface(p, 0.6)));  // half-size z would be negative
}

TEST(ProceduralDistance, TorusMatchesBruteForceIncludingSpindleCase) {
  const Vec3 c{0.1, -0.2, 0.3};
  const double R = 1.0, r = 0.4;
  const Torus t(c, R, r);
  EXPECT_TRUE(t.exactDistance());
  auto queries = randomPoints(c - Vec3(2, 2, 1.5), c + Vec3(2, 2, 1.5), 40, 8);
  queries.push_back(c);                         // on the axis
  queries.push_back(c + Vec3(0, 0, 0.8));       // on the axis, above
  queries.push_back(c + Vec3(1.0, 0, 0));       // on the core circle
  queries.push_back(c + Vec3(0.1, 0.05, 0.2));  // near the axis
  for (double tau : {-0.8, -0.3, 0.0, 0.2}) {   // tau = -0.8: tube radius 1.2 > R (spindle)
    expectDistanceMatchesBrute(t, tau, torusSurface(c, R, r - tau, 0.01), queries);
  }
  // Spindle case, centre query: nearest surface points are the arc ends on the axis.
  EXPECT_NEAR(t.distanceToSurface(c, -0.8), std::sqrt(1.2 * 1.2 - 1.0), 1e-12);
}

TEST(ProceduralDistance, NewtonDefaultMatchesExactSphereNearSurface) {
  const Sphere s({0.3, 0.1, -0.2}, 2.0);
  const NewtonSphere n(s);
  EXPECT_FALSE(n.exactDistance());
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (double tau : {0.0, 0.3, -0.2}) {
    for (int i = 0; i < 200; ++i) {
      const Vec3 dir = normalize(Vec3(u(rng), u(rng), u(rng)));
      const double rad = (2.0 - tau) + 0.1 * u(rng);  // within 0.1 of the surface
      const Vec3 p = s.centre() + dir * rad;
      EXPECT_NEAR(n.distanceToSurface(p, tau), s.distanceToSurface(p, tau), 1e-9) << p;
    }
  }
}

// ----------------------------------------------------------------------------------- hydrogen

TEST(ProceduralHydrogen, MaximumDensityIsOne) {
  const Vec3 c{1, 2, 3};
  const double a = 0.7;
  for (const char* orb : {"1s", "2pz", "3dz2"}) {
    const HydrogenOrbital h(c, a, orb);
    EXPECT_NEAR(h.value(h.argMax()), 1.0, 1e-12) << orb;
    // The density depends on (rho, z) only: dense search of the meridian plane, then refine.
    auto at = [&](double rho, double z) { return h.value(c + Vec3(rho, 0, z)); };
    double best = -1, br = 0, bz = 0;
    const double step = 0.02 * a;
    for (int i = 0; i <= 1500; ++i)
      for (int j = -1500; j <= 1500; ++j) {
        const double v = at(i * step, j * step);
        ASSERT_LE(v, 1.0 + 1e-12) << orb;
        if (v > best) {
          best = v;
          br = i * step;
          bz = j * step;
        }
      }
    const double fine = 1e-4 * a;
    for (int i = -200; i <= 200; ++i)
      for (int j = -200; j <= 200; ++j) {
        const double rho = std::max(0.0, br + i * fine);
        const double v = at(rho, bz + j * fine);
        ASSERT_LE(v, 1.0 + 1e-12) << orb;
        best = std::max(best, v);
      }
    EXPECT_NEAR(best, 1.0, 1e-6) << orb;
  }
}

TEST(ProceduralHydrogen, Symmetries) {
  const Vec3 c{1, 2, 3};
  const auto pts = randomPoints({-8, -8, -8}, {8, 8, 8}, 200, 10);
  const HydrogenOrbital s1(c, 1.1, "1s"), p2(c, 1.1, "2pz"), d3(c, 1.1, "3dz2");
  for (const Vec3& q : pts) {
    const Vec3 mz{q.x, q.y, -q.z}, rot{-q.y, q.x, q.z}, inv = -q;
    for (const HydrogenOrbital* h : {&s1, &p2, &d3}) {
      const double v = h->value(c + q);
      EXPECT_NEAR(h->value(c + mz), v, 1e-12) << h->name();
      EXPECT_NEAR(h->value(c + rot), v, 1e-12) << h->name();
      EXPECT_NEAR(h->value(c + inv), v, 1e-12) << h->name();
    }
    // 1s is spherically symmetric.
    EXPECT_NEAR(s1.value(c + Vec3(length(q), 0, 0)), s1.value(c + q), 1e-12);
  }
  // 2pz vanishes in the xy plane; 3dz2 vanishes on the cone 3z^2 = r^2 (cos^2 theta = 1/3).
  EXPECT_EQ(p2.value(c + Vec3(1, 2, 0)), 0.0);
  EXPECT_NEAR(d3.value(c + Vec3(std::sqrt(2.0), 0, 1)), 0.0, 1e-15);
  // The 3dz2 torus in the xy plane: (u = -rho^2/a^2) peaks at rho = 6a with a quarter of the max.
  EXPECT_NEAR(d3.value(c + Vec3(6 * 1.1, 0, 0)), 0.25, 1e-12);
  EXPECT_THROW(HydrogenOrbital(c, 1.0, "4f"), InputError);
}

// ----------------------------------------------------------------------------- Marschner–Lobb

TEST(ProceduralMarschnerLobb, KnownValuesAndRange) {
  const MarschnerLobb ml({-1, -1, -1}, {1, 1, 1});
  // rho(0,0,0): sin 0 = 0, rho_r(0) = cos(2 pi 6 cos 0) = cos(12 pi) = 1,
  //   (1 - 0 + 0.25 (1 + 1)) / (2 (1.25)) = 1.5 / 2.5 = 0.6.
  EXPECT_NEAR(ml.value({0, 0, 0}), 0.6, 1e-12);
  // rho(0,0,1): sin(pi/2) = 1 -> (0 + 0.5) / 2.5 = 0.2;  rho(0,0,-1) = (2 + 0.5) / 2.5 = 1.
  EXPECT_NEAR(ml.value({0, 0, 1}), 0.2, 1e-12);
  EXPECT_NEAR(ml.value({0, 0, -1}), 1.0, 1e-12);
  // rho(0, 2/3, 1/3): cos(pi/3) = 1/2 -> rho_r = cos(6 pi) = 1; sin(pi/6) = 1/2
  //   -> (1 - 0.5 + 0.5) / 2.5 = 0.4.
  EXPECT_NEAR(ml.value({0, 2.0 / 3, 1.0 / 3}), 0.4, 1e-12);
  // r = 1: cos(pi/2) = 0 -> rho_r = 1 -> 0.6 at z = 0.
  EXPECT_NEAR(ml.value({1, 0, 0}), 0.6, 1e-12);
  // The box mapping: world [0,40]^3, its centre is (0,0,0) of the signal.
  const MarschnerLobb world({0, 0, 0}, {40, 40, 40});
  EXPECT_NEAR(world.value({20, 20, 20}), 0.6, 1e-12);
  EXPECT_NEAR(world.value({20, 20, 40}), 0.2, 1e-12);
  double lo = 1e9, hi = -1e9;
  for (int k = 0; k <= 60; ++k)
    for (int j = 0; j <= 60; ++j)
      for (int i = 0; i <= 60; ++i) {
        const double v = ml.value({-1 + i / 30.0, -1 + j / 30.0, -1 + k / 30.0});
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
  EXPECT_GE(lo, 0.0);
  EXPECT_LE(hi, 1.0 + 1e-15);
  EXPECT_LT(lo, 0.05);
  EXPECT_GT(hi, 0.99);
}

// -------------------------------------------------------------------------------------- blobs

TEST(ProceduralBlobs, ValueIsSumOfGaussianBumps) {
  const Blobs one({Blob{{1, 1, 1}, 2.0, 0.5}});
  EXPECT_DOUBLE_EQ(one.value({1, 1, 1}), 2.0);
  EXPECT_NEAR(one.value({2, 1, 1}), 2.0 * std::exp(-0.5), 1e-15);
  EXPECT_NEAR(one.value({2, 2, 1}), 2.0 * std::exp(-1.0), 1e-15);
  const Blobs two({Blob{{0, 0, 0}, 1.0, 1.0}, Blob{{1, 0, 0}, 0.5, 2.0}});
  EXPECT_NEAR(two.value({0.5, 0, 0}), std::exp(-0.25) + 0.5 * std::exp(-0.5), 1e-15);
  EXPECT_THROW(Blobs({}), InputError);
}

// ----------------------------------------------------------------------------------- sampling

TEST(ProceduralSample, EqualsValueAtVoxelCentres) {
  const Sphere s({0.5, 3.0, 2.0}, 1.5);
  const Vec3 spacing{0.5, 0.75, 1.25}, origin{-1, 2, 0.3};
  const Volume<float> v = sampleField(s, 7, 6, 5, spacing, origin);
  ASSERT_EQ(v.dims(), (Index3{7, 6, 5}));
  EXPECT_EQ(v.spacing(), spacing);
  EXPECT_EQ(v.origin(), origin);
  for (int64_t k = 0; k < 5; ++k)
    for (int64_t j = 0; j < 6; ++j)
      for (int64_t i = 0; i < 7; ++i) {
        const Vec3 p = origin + cmul(Vec3(double(i), double(j), double(k)), spacing);
        EXPECT_EQ(v.at(i, j, k), float(s.value(p))) << i << "," << j << "," << k;
      }
}

TEST(ProceduralSample, IdenticalWithOneAndTwoThreads) {
  const MarschnerLobb ml({0, 0, 0}, {40, 40, 40});
  Volume<float> a, b;
  {
    tbb::global_control gc(tbb::global_control::max_allowed_parallelism, 1);
    a = sampleField(ml, 41, 41, 41, {1, 1, 1});
  }
  {
    tbb::global_control gc(tbb::global_control::max_allowed_parallelism, 2);
    b = sampleField(ml, 41, 41, 41, {1, 1, 1});
  }
  ASSERT_EQ(a.size(), b.size());
  EXPECT_TRUE(a.values() == b.values());
}

// ------------------------------------------------------------------------------------ factory

TEST(ProceduralFactory, DefaultsFollowTheGrid) {
  ProceduralSpec spec;
  spec.nx = 65;
  spec.ny = 81;
  spec.nz = 65;
  spec.spacing = {1, 0.5, 2};  // extents 64, 40, 128 -> L = 40
  spec.origin = {10, 0, -5};
  const Vec3 C{10 + 32, 20, -5 + 64};
  const double L = 40;

  spec.kind = "sphere";
  ProceduralSpec d = withDefaults(spec);
  EXPECT_EQ(d.centre, C);
  EXPECT_DOUBLE_EQ(d.radius, 0.35 * L);
  FieldPtr f = makeField(spec);
  EXPECT_EQ(f->name(), "sphere");
  EXPECT_NEAR(f->value(C), 0.35 * L, 1e-12);

  spec.kind = "cube";
  f = makeField(spec);
  EXPECT_NEAR(f->value(C), 0.3 * L, 1e-12);
  EXPECT_NEAR(f->value(C + Vec3(0.3 * L, 0, 0)), 0.0, 1e-12);

  spec.kind = "torus";
  f = makeField(spec);
  EXPECT_NEAR(f->value(C + Vec3(0.25 * L, 0, 0)), 0.1 * L, 1e-12);

  spec.kind = "hydrogen";
  d = withDefaults(spec);
  EXPECT_DOUBLE_EQ(d.bohr, L / 40);
  f = makeField(spec);
  EXPECT_EQ(f->name(), "hydrogen_3dz2");
  EXPECT_NEAR(f->value(C + Vec3(0, 0, 6 * L / 40)), 1.0, 1e-12);

  spec.kind = "ml";
  f = makeField(spec);
  EXPECT_EQ(f->name(), "marschner_lobb");
  EXPECT_NEAR(f->value(C), 0.6, 1e-12);  // grid centre is the signal's origin

  spec.kind = "blobs";
  d = withDefaults(spec);
  ASSERT_EQ(d.blobs.size(), 2u);
  f = makeField(spec);
  EXPECT_NEAR(f->value(d.blobs[0].centre + Vec3(-0.2 * L, 0, 0)),
              0.5 + std::exp(-std::log(2.0) * (0.5 * 0.5) / (0.2 * 0.2)), 1e-12);

  spec.kind = "sphere";
  spec.radius = 3;
  spec.centre = {1, 2, 3};
  f = makeField(spec);
  EXPECT_NEAR(f->value({1, 2, 3}), 3.0, 1e-12);

  spec.kind = "klein_bottle";
  EXPECT_THROW(makeField(spec), InputError);
  spec.kind = "sphere";
  spec.nz = 1;
  EXPECT_THROW(makeField(spec), InputError);
  spec.nz = 8;
  spec.radius = -1;
  EXPECT_THROW(makeField(spec), InputError);
}

TEST(ProceduralFactory, EveryKindBuildsAndSamples) {
  for (const std::string& kind : proceduralKinds()) {
    ProceduralSpec spec;
    spec.kind = kind;
    spec.nx = spec.ny = spec.nz = 17;
    FieldPtr f = makeField(spec);
    ASSERT_TRUE(f) << kind;
    const Volume<float> v = sampleField(*f, spec);
    EXPECT_EQ(v.dims(), (Index3{17, 17, 17}));
    for (float x : v.values()) ASSERT_TRUE(std::isfinite(x)) << kind;
  }
}
