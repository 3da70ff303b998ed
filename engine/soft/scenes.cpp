// The droplets (§5.3.2) and the explosion particle system (§5.3.3).
#include "soft/scenes.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>
#include <string>

#include "core/error.h"

namespace voxlab::soft {
namespace {

void check(bool ok, const std::string& msg) {
  if (!ok) throw InputError(msg);
}

/// Uniform in [-1, 1) from 53 bits of one mt19937_64 draw (portable, unlike the standard
/// distributions, whose algorithms are implementation-defined).
double uniformPm1(std::mt19937_64& g) { return double(g() >> 11) * 0x1.0p-53 * 2.0 - 1.0; }

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = 3.14159265358979323846;

/// Smallest t >= 0 with x0 + v t + a t^2 / 2 = w where the particle is moving towards the wall
/// (sign(v + a t) == dir, dir = +1 for the upper wall, -1 for the lower), or +inf.
double hitTime(double x0, double v, double a, double w, int dir) {
  const double c = x0 - w;  // (a/2) t^2 + v t + c = 0
  double roots[2];
  int n = 0;
  if (a == 0.0) {
    if (v != 0.0) roots[n++] = -c / v;
  } else {
    const double A = 0.5 * a, disc = v * v - 4 * A * c;
    if (disc < 0) return kInf;
    const double sq = std::sqrt(disc);
    const double qq = -0.5 * (v + (v >= 0 ? sq : -sq));  // stable quadratic roots
    if (qq != 0.0) {
      roots[n++] = qq / A;
      roots[n++] = c / qq;
    } else {
      roots[n++] = 0.0;  // v = 0 and c = 0
    }
  }
  double best = kInf;
  for (int r = 0; r < n; ++r) {
    double t = roots[r];
    if (t < -1e-12) continue;
    t = std::max(t, 0.0);
    const double vel = v + a * t;
    if ((dir > 0 && vel > 0) || (dir < 0 && vel < 0)) best = std::min(best, t);
  }
  return best;
}

}  // namespace

// ------------------------------------------------------------------------------- droplets

double dropletSeparation(const DropletSpec& s, int frame) {
  check(s.n >= 2, "dims: the droplet field needs at least 2 voxels per axis");
  check(s.spacing > 0, "spacing: must be > 0");
  check(s.radius > 0, "radius: the radius of influence R must be > 0");
  check(s.gap_voxels >= 0, "gap: the initial gap must be >= 0 voxels");
  check(s.frames >= 2, "frames: the animation needs at least 2 frames");
  check(frame >= 0 && frame < s.frames,
        "frame: " + std::to_string(frame) + " outside [0, " + std::to_string(s.frames - 1) + "]");
  const double r_tau = softIsoRadius(s.coef, s.radius, 1.0, s.tau);
  const double d0 = 2 * r_tau + s.gap_voxels * s.spacing;
  return d0 * (1.0 - double(frame) / double(s.frames - 1));
}

std::vector<Primitive> dropletPrimitives(const DropletSpec& s, int frame) {
  const double d = dropletSeparation(s, frame);
  const double c = 0.5 * double(s.n - 1) * s.spacing;
  Primitive a{PrimitiveKind::Soft, {c - 0.5 * d, c, c}, 1.0, 1.0, s.radius};
  Primitive b{PrimitiveKind::Soft, {c + 0.5 * d, c, c}, 1.0, 1.0, s.radius};
  return {a, b};
}

// ------------------------------------------------------------------------------- particles

double particleEnergy(const ParticleState& st, double gravity) { return 0.5 * dot(st.v, st.v) - gravity * st.p.z; }

ParticleRun simulateParticles(const ParticleSpec& s) {
  check(s.nx >= 2 && s.ny >= 2 && s.nz >= 2, "dims: the volume needs at least 2 voxels per axis");
  check(s.border >= 0, "border: must be >= 0");
  check(2 * s.border < double(std::min({s.nx, s.ny, s.nz}) - 1), "border: leaves no room inside the volume");
  check(s.particles >= 1, "particles: need at least one particle");
  check(s.dt > 0 && std::isfinite(s.dt), "dt: the time step must be > 0");
  check(s.duration >= 0 && std::isfinite(s.duration), "duration: must be >= 0");
  check(s.retention >= 0 && s.retention <= 1, "retention: the fraction retained must lie in [0, 1]");
  check(s.velocity_variation >= 0 && s.angle_variation >= 0, "velocity_variation, angle_variation: must be >= 0");
  check(s.position_variation.x >= 0 && s.position_variation.y >= 0 && s.position_variation.z >= 0,
        "position_variation: must be >= 0");
  check(std::isfinite(s.gravity), "gravity: must be finite");

  ParticleRun run;
  run.lo = {s.border, s.border, s.border};
  run.hi = {double(s.nx - 1) - s.border, double(s.ny - 1) - s.border, double(s.nz - 1) - s.border};
  run.frames = int(std::llround(s.duration / s.dt));
  const Vec3 centre{0.5 * double(s.nx - 1), 0.5 * double(s.ny - 1), 0.0};
  const double deg = kPi / 180.0;

  std::mt19937_64 rng(s.seed);
  std::vector<ParticleState> st(size_t(s.particles));
  for (int i = 0; i < s.particles; ++i) {
    Vec3 p = centre + s.position;
    p.x += s.position_variation.x * uniformPm1(rng);
    p.y += s.position_variation.y * uniformPm1(rng);
    p.z += s.position_variation.z * uniformPm1(rng);
    const double speed = s.velocity + s.velocity_variation * uniformPm1(rng);
    const double theta = (s.angle + s.angle_variation * uniformPm1(rng)) * deg;
    const double phi = 2.0 * kPi * double(i) / double(s.particles);
    for (int a = 0; a < 3; ++a)
      if (p[a] < run.lo[a] || p[a] > run.hi[a]) {
        std::ostringstream os;
        os << "position: particle " << i << " starts at " << p << ", outside the border box [" << run.lo << ", "
           << run.hi << "]";
        throw InputError(os.str());
      }
    const double hv = speed * std::cos(theta), vv = speed * std::sin(theta);
    st[size_t(i)] = {p, {hv * std::cos(phi), hv * std::sin(phi), vv}};
  }
  const double keep = s.retention_is_energy ? std::sqrt(s.retention) : s.retention;
  const Vec3 acc{0, 0, s.gravity};

  run.states.push_back(st);
  run.bounces.push_back(0);
  uint64_t bounces = 0;
  for (int f = 1; f <= run.frames; ++f) {
    for (ParticleState& q : st) {
      double remaining = s.dt;
      for (int guard = 0; remaining > 0 && guard < 64; ++guard) {
        double t_hit = kInf;
        int axis = -1, dir = 0;
        for (int a = 0; a < 3; ++a) {
          for (int d : {-1, 1}) {
            const double t = hitTime(q.p[a], q.v[a], acc[a], d > 0 ? run.hi[a] : run.lo[a], d);
            if (t < t_hit) {
              t_hit = t;
              axis = a;
              dir = d;
            }
          }
        }
        const double t = std::min(t_hit, remaining);
        for (int a = 0; a < 3; ++a) {
          q.p[a] += q.v[a] * t + 0.5 * acc[a] * t * t;
          q.v[a] += acc[a] * t;
        }
        remaining -= t;
        if (t_hit <= t) {  // impact: reflect the normal component, keep the retained fraction
          q.p[axis] = dir > 0 ? run.hi[axis] : run.lo[axis];
          q.v[axis] = -q.v[axis];
          q.v *= keep;
          ++bounces;
        }
      }
      for (int a = 0; a < 3; ++a) {  // a particle at rest on a wall (retention 0) stays there
        if (q.p[a] < run.lo[a]) {
          q.p[a] = run.lo[a];
          q.v[a] = std::max(q.v[a], 0.0);
        }
        if (q.p[a] > run.hi[a]) {
          q.p[a] = run.hi[a];
          q.v[a] = std::min(q.v[a], 0.0);
        }
      }
    }
    run.states.push_back(st);
    run.bounces.push_back(bounces);
  }
  return run;
}

}  // namespace voxlab::soft
