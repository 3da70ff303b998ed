// The §5.3 animations: the droplets merge (two surfaces at the first frame, one at the last),
// the particle system is deterministic, conserves energy on an elastic bounce and keeps its
// particles inside the border.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>

#include "core/error.h"
#include "isosurface/marching_cubes.h"
#include "metrics/mesh_topology.h"
#include "soft/scenes.h"

using namespace voxlab;

// What this file takes from the metrics (voxlab::metrics).
using voxlab::metrics::meshTopology;
using voxlab::metrics::TopologyReport;
using namespace voxlab::soft;

namespace {

uint64_t dropletComponents(const DropletSpec& s, int frame) {
  SoftField f(dropletPrimitives(s, frame), s.coef);
  Volume<float> v = sampleSoftField(f, s.n, s.n, s.n, {s.spacing, s.spacing, s.spacing}, {0, 0, 0});
  Mesh m = isosurface::marchingCubes(v, s.tau);
  TopologyReport t = meshTopology(m);
  EXPECT_TRUE(t.watertight) << "frame " << frame;
  return t.components;
}

}  // namespace

TEST(SoftDroplets, TheThesisSetUp) {
  DropletSpec s;
  EXPECT_EQ(s.n, 40);
  EXPECT_EQ(s.radius, 30);
  EXPECT_EQ(s.tau, 0.5);
  EXPECT_EQ(s.frames, 100);
  // Isolated droplets of radius R/2 = 15, surfaces 10 voxels (25 units) apart at frame 0.
  EXPECT_NEAR(dropletSeparation(s, 0), 30 + 10 * 2.5, 1e-9);
  EXPECT_EQ(dropletSeparation(s, 99), 0.0);
  auto p = dropletPrimitives(s, 0);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0].kind, PrimitiveKind::Soft);
  EXPECT_NEAR(p[1].centre.x - p[0].centre.x, 55, 1e-12);
  EXPECT_EQ(p[0].centre.y, 0.5 * 39 * 2.5);
  // Both droplets and their surfaces lie inside the box at frame 0.
  EXPECT_GT(p[0].centre.x - 15, 0);
  EXPECT_LT(p[1].centre.x + 15, 39 * 2.5);
  EXPECT_THROW(dropletSeparation(s, 100), InputError);
  EXPECT_THROW(dropletSeparation(s, -1), InputError);
}

TEST(SoftDroplets, MergeFromTwoComponentsToOne) {
  DropletSpec s;
  EXPECT_EQ(dropletComponents(s, 0), 2u);
  EXPECT_EQ(dropletComponents(s, 99), 1u);
  // Exactly one change of topology on the way: once merged they stay merged.
  int first_merged = -1;
  for (int f = 0; f < s.frames; f += 3) {
    uint64_t c = dropletComponents(s, f);
    if (c == 1 && first_merged < 0) first_merged = f;
    if (first_merged >= 0) EXPECT_EQ(c, 1u) << f;
    else EXPECT_EQ(c, 2u) << f;
  }
  EXPECT_GT(first_merged, 0);
}

TEST(SoftParticles, TheThesisInputFile) {
  ParticleSpec s;
  EXPECT_EQ(s.nx, 50);
  EXPECT_EQ(s.border, 5);
  EXPECT_EQ(s.particles, 15);
  EXPECT_EQ(s.position, Vec3(0, 0, 5));
  EXPECT_EQ(s.velocity, 30);
  EXPECT_EQ(s.velocity_variation, 10);
  EXPECT_EQ(s.gravity, -9.81);
  EXPECT_EQ(s.angle, 60);
  EXPECT_EQ(s.angle_variation, 10);
  EXPECT_EQ(s.duration, 8);
  EXPECT_EQ(s.dt, 0.05);
  EXPECT_EQ(s.retention, 1.0);
  ParticleRun r = simulateParticles(s);
  EXPECT_EQ(r.frames, 160);
  ASSERT_EQ(r.states.size(), 161u);
  // Launch: all at the centre of the base, speeds and angles within their intervals, azimuths
  // equally spaced.
  for (size_t i = 0; i < 15; ++i) {
    const auto& q = r.states[0][i];
    EXPECT_EQ(q.p, Vec3(24.5, 24.5, 5));
    const double speed = length(q.v), h = std::hypot(q.v.x, q.v.y);
    EXPECT_GE(speed, 20 - 1e-12);
    EXPECT_LE(speed, 40 + 1e-12);
    const double theta = std::atan2(q.v.z, h) * 180 / M_PI;
    EXPECT_GE(theta, 50 - 1e-9);
    EXPECT_LE(theta, 70 + 1e-9);
    const double phi = std::atan2(q.v.y, q.v.x);
    EXPECT_NEAR(std::remainder(phi - 2 * M_PI * double(i) / 15, 2 * M_PI), 0, 1e-9) << i;
  }
  EXPECT_GT(r.bounces.back(), 0u);
}

TEST(SoftParticles, SameSeedSameTrajectoriesDifferentSeedDifferent) {
  ParticleSpec s;
  ParticleRun a = simulateParticles(s), b = simulateParticles(s);
  ASSERT_EQ(a.states.size(), b.states.size());
  for (size_t f = 0; f < a.states.size(); ++f)
    for (size_t i = 0; i < a.states[f].size(); ++i) {
      ASSERT_EQ(a.states[f][i].p, b.states[f][i].p);
      ASSERT_EQ(a.states[f][i].v, b.states[f][i].v);
    }
  EXPECT_EQ(a.bounces, b.bounces);
  s.seed = 2;
  ParticleRun c = simulateParticles(s);
  EXPECT_NE(a.states[0][0].v, c.states[0][0].v);
}

TEST(SoftParticles, FrameVolumesIdenticalWithOneAndTwoThreads) {
  ParticleSpec s;
  ParticleRun r = simulateParticles(s);
  std::vector<Primitive> prims;
  for (const auto& q : r.states[80]) prims.push_back({PrimitiveKind::Soft, q.p, 1.0, 1.0, 10.0});
  SoftField f(prims);
  Volume<float> a, b;
  SampleStats sa, sb;
  {
    tbb::global_control gc(tbb::global_control::max_allowed_parallelism, 1);
    a = sampleSoftField(f, 50, 50, 50, {1, 1, 1}, {0, 0, 0}, &sa);
  }
  {
    tbb::global_control gc(tbb::global_control::max_allowed_parallelism, 2);
    b = sampleSoftField(f, 50, 50, 50, {1, 1, 1}, {0, 0, 0}, &sb);
  }
  EXPECT_EQ(a.values(), b.values());
  EXPECT_EQ(sa.primitive_evaluations, sb.primitive_evaluations);
  EXPECT_LT(sa.primitive_evaluations, sa.all_pairs);
}

TEST(SoftParticles, ElasticBounceConservesEnergy) {
  ParticleSpec s;  // retention 1.0
  ParticleRun r = simulateParticles(s);
  ASSERT_GT(r.bounces.back(), 20u);
  for (size_t i = 0; i < 15; ++i) {
    const double e0 = particleEnergy(r.states[0][i], s.gravity);
    for (size_t f = 1; f < r.states.size(); ++f)
      ASSERT_NEAR(particleEnergy(r.states[f][i], s.gravity), e0, 1e-9 * e0) << "particle " << i << " frame " << f;
  }
  // With less retained, energy only falls, and a bounce loses it.
  s.retention = 0.8;
  ParticleRun d = simulateParticles(s);
  for (size_t i = 0; i < 15; ++i) {
    double prev = particleEnergy(d.states[0][i], s.gravity);
    for (size_t f = 1; f < d.states.size(); ++f) {
      double e = particleEnergy(d.states[f][i], s.gravity);
      ASSERT_LE(e, prev + 1e-9 * prev);
      prev = e;
    }
    EXPECT_LT(prev, particleEnergy(d.states[0][i], s.gravity));
  }
  // Retention of energy: the speed after an impact is sqrt(retention) of the speed before.
  s.retention = 0.64;
  s.retention_is_energy = true;
  ParticleRun e = simulateParticles(s);
  s.retention = 0.8;
  s.retention_is_energy = false;
  ParticleRun v = simulateParticles(s);
  EXPECT_EQ(e.states.back()[3].p, v.states.back()[3].p);
}

TEST(SoftParticles, ParticlesStayInsideTheBorder) {
  for (uint64_t seed : {1u, 2u, 3u, 99u}) {
    ParticleSpec s;
    s.seed = seed;
    s.velocity = 60;  // faster: more impacts, ceiling included
    ParticleRun r = simulateParticles(s);
    for (const auto& frame : r.states)
      for (const auto& q : frame)
        for (int a = 0; a < 3; ++a) {
          ASSERT_GE(q.p[a], 5.0) << seed;
          ASSERT_LE(q.p[a], 44.0) << seed;
        }
  }
}

TEST(SoftParticles, BadInputIsRejected) {
  ParticleSpec s;
  s.retention = 1.5;
  EXPECT_THROW(simulateParticles(s), InputError);
  s = {};
  s.dt = 0;
  EXPECT_THROW(simulateParticles(s), InputError);
  s = {};
  s.position = {0, 0, 2};  // below the border
  try {
    simulateParticles(s);
    ADD_FAILURE();
  } catch (const InputError& e) { EXPECT_NE(std::string(e.what()).find("position"), std::string::npos); }
  s = {};
  s.border = 30;
  EXPECT_THROW(simulateParticles(s), InputError);
}
