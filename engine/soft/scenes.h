// The two animations of thesis §5.3: two merging water droplets (§5.3.2) and the explosion of
// blobs driven by a particle system (§5.3.3).
#pragma once

#include <cstdint>
#include <vector>

#include "core/vec.h"
#include "soft/soft_field.h"

namespace voxlab::soft {

// ------------------------------------------------------------------------------- droplets

/// @brief §5.3.2: a 40^3 field, two soft objects with R = 30, tau = 0.5, separated at the start
/// by `gap_voxels` (10) between their surfaces, their centres closing linearly to coincide at
/// the last of `frames` (100) frames. The world voxel spacing is a parameter: with unit spacing
/// the thesis's numbers cannot hold (one droplet at R = 30, tau = 0.5 has radius R/2 = 15
/// voxels, so two 10 voxels apart need 70 voxels), so the default 2.5 makes the 40-voxel box
/// 97.5 units wide: droplets of radius 15 units (6 voxels), 25 units apart at the start.
struct DropletSpec {
  int64_t n = 40;          ///< voxels per axis
  double spacing = 2.5;    ///< world units per voxel
  double radius = 30;      ///< R, world units
  double tau = 0.5;        ///< iso-value used to place the droplets (their isolated radius)
  double gap_voxels = 10;  ///< surface gap at frame 0, voxels
  int frames = 100;        ///< frames of the animation
  SoftCoefficients coef{};
};

/// @brief Centre distance (world) of the two droplets at `frame` (0 ... frames-1):
/// D(f) = D0 (1 - f / (frames - 1)), D0 = 2 r_tau + gap_voxels * spacing.
double dropletSeparation(const DropletSpec& s, int frame);

/// @brief The two primitives at `frame`, on the x axis through the centre of the box
/// (the grid's origin is 0). Throws InputError for a frame outside [0, frames) or bad spec.
std::vector<Primitive> dropletPrimitives(const DropletSpec& s, int frame);

// ------------------------------------------------------------------------------- particles

/// @brief The particle-system input file of §5.3.3, field by field (defaults = the thesis's).
/// Units are voxels (metres), seconds. Particles live in [border, n - 1 - border] per axis.
struct ParticleSpec {
  int64_t nx = 50, ny = 50, nz = 50;  ///< size of volume data set
  double border = 5;                  ///< size of border
  int particles = 15;                 ///< particles
  /// Initial position: x, y relative to the centre of the data set, z absolute (= border).
  Vec3 position{0, 0, 5};
  Vec3 position_variation{0, 0, 0};  ///< +/- per axis (uniform)
  double velocity = 30;              ///< initial speed
  double velocity_variation = 10;    ///< +/- (uniform)
  double gravity = -9.81;            ///< along z
  double angle = 60;                 ///< launch angle above the horizontal, degrees
  double angle_variation = 10;       ///< +/- degrees (uniform)
  double duration = 8;               ///< simulation time, s
  double dt = 0.05;                  ///< time step, s (one frame per step: 160 frames)
  double retention = 1.0;            ///< fraction of velocity retained after hitting a wall
  /// The thesis's input file calls the retention a fraction of velocity, its text a fraction of
  /// energy; true applies it to the kinetic energy (speed * sqrt(retention)). Same at 1.0.
  bool retention_is_energy = false;
  uint64_t seed = 1;  ///< std::mt19937_64 seed of the speeds, angles, positions
};

struct ParticleState {
  Vec3 p, v;
};

/// @brief The simulated trajectories: positions and velocities at every frame t = f * dt,
/// f = 0 ... frames (frames = round(duration / dt); frame 0 is the launch).
struct ParticleRun {
  int frames = 0;                                  ///< number of steps (160 for the thesis)
  std::vector<std::vector<ParticleState>> states;  ///< [frame][particle], frames + 1 entries
  std::vector<uint64_t> bounces;                   ///< wall impacts up to each frame (cumulative)
  Vec3 lo, hi;                                     ///< the walls (border box, voxel coordinates)
};

/// @brief Runs the particle system. Particle i is launched at azimuth 2 pi i / N (neighbours
/// equally angularly spaced), speed velocity +/- variation, elevation angle +/- variation, all
/// uniform draws from one mt19937_64 in a fixed order (position x, y, z, speed, angle per
/// particle). Motion within a step is the exact constant-acceleration parabola
/// (s = ut + at^2/2, v = u + at); a wall is hit at the exact time of impact inside the step,
/// the velocity component normal to the wall is reversed (the new launch angle from the
/// horizontal and vertical components at impact and the wall's angle), the speed is scaled by
/// the retention, and the motion continues for the rest of the step. Sequential and
/// deterministic (no threads). Throws InputError for bad parameters, naming them.
ParticleRun simulateParticles(const ParticleSpec& s);

/// @brief Mechanical energy per unit mass, |v|^2 / 2 - gravity * z.
double particleEnergy(const ParticleState& st, double gravity);

}  // namespace voxlab::soft
