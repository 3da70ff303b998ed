// Procedural sources: analytic scalar fields with exact values and gradients, and their sampling
// onto a regular grid. The sphere, cube and torus are signed distances (cf. "an artificial data
// set of a sphere", thesis §4.4.3); the hydrogen orbital density stands in
// for the AVS Hydrogen data set used throughout the thesis; the blobs are Blinn's blobby
// objects (thesis §5.2.1, eq. 5.1); Marschner–Lobb is the standard reconstruction test signal.
//
// All fields live in world coordinates and follow the thesis convention that the inside is
// f > tau (eq. 2.3).
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "core/field.h"
#include "core/vec.h"
#include "core/volume.h"

namespace voxlab::sources {

/// @brief Ball: f(p) = radius - |p - centre| (signed distance, positive inside).
/// distanceToSurface is exact for any tau: the surface f = tau is the sphere of radius
/// radius - tau (a point when tau == radius, empty — infinite distance — when tau > radius).
class Sphere final : public AnalyticField {
 public:
  /// @param centre world position of the centre. @param radius world radius, > 0.
  Sphere(Vec3 centre, double radius);
  std::string name() const override { return "sphere"; }
  double value(const Vec3& p) const override;
  Vec3 gradient(const Vec3& p) const override;
  double distanceToSurface(const Vec3& p, double tau) const override;
  bool exactDistance() const override { return true; }

  const Vec3& centre() const { return c_; }
  double radius() const { return r_; }

 private:
  Vec3 c_;
  double r_;
};

/// @brief Axis-aligned box: f(p) = -sdf_box(p), the exact Euclidean box signed distance negated
/// (positive inside). The iso-surface f = tau is the box of half-size half_size - tau for
/// tau >= 0 (empty once a half-size becomes negative) and the rounded box offset outwards by
/// -tau for tau < 0. distanceToSurface is exact in both cases:
///  - tau >= 0: |sdf_{h - tau}(p)| (exact box distance with the shrunken half-size);
///  - tau <  0: |sdf_h(p) + tau| (the offset of a convex body by L = -tau).
class Cube final : public AnalyticField {
 public:
  /// @param centre world centre. @param half_size half edge lengths per axis, each > 0.
  Cube(Vec3 centre, Vec3 half_size);
  /// @brief Cube with equal half edge lengths.
  Cube(Vec3 centre, double half_size) : Cube(centre, Vec3(half_size, half_size, half_size)) {}
  std::string name() const override { return "cube"; }
  double value(const Vec3& p) const override;
  Vec3 gradient(const Vec3& p) const override;
  double distanceToSurface(const Vec3& p, double tau) const override;
  bool exactDistance() const override { return true; }

  /// @brief Exact Euclidean signed distance to the box (negative inside) of half-size h.
  static double boxSdf(const Vec3& q_local, const Vec3& h);

 private:
  Vec3 c_, h_;
};

/// @brief Torus around the z axis through centre: f(p) = minor - sqrt((rho - major)^2 + z^2)
/// with rho = sqrt(x^2 + y^2) relative to the centre (signed distance to the tube, positive
/// inside). The surface f = tau is the tube of radius minor - tau about the core circle;
/// distanceToSurface is exact, including the self-intersecting (spindle) case
/// minor - tau > major, where only the part of the tube with rho >= 0 belongs to the surface.
class Torus final : public AnalyticField {
 public:
  /// @param centre world centre. @param major core-circle radius, >= 0.
  /// @param minor tube radius, > 0.
  Torus(Vec3 centre, double major, double minor);
  std::string name() const override { return "torus"; }
  double value(const Vec3& p) const override;
  Vec3 gradient(const Vec3& p) const override;
  double distanceToSurface(const Vec3& p, double tau) const override;
  bool exactDistance() const override { return true; }

 private:
  Vec3 c_;
  double R_, r_;
};

/// @brief Probability density |psi_{n,l,m}|^2 of a real hydrogen orbital, scaled so its maximum
/// over space is exactly 1. With t = |p - centre| / a0 and (x, y, z) relative to the centre:
///  - "1s":   exp(-2t)                                   (max at t = 0)
///  - "2pz":  (z/a0)^2 exp(-t) / (4 e^-2)                 (max on the z axis at t = 2)
///  - "3dz2": ((3z^2 - r^2)/a0^2)^2 exp(-2t/3) / (5184 e^-4) (max on the z axis at t = 6)
/// The maxima are analytic (independent of any grid). "3dz2" — lobes along z and a torus in
/// the xy plane — resembles the AVS Hydrogen data set. Distance: the default Newton projection.
class HydrogenOrbital final : public AnalyticField {
 public:
  /// @param centre world position of the nucleus. @param bohr Bohr radius a0 in world units, > 0.
  /// @param orbital "1s", "2pz" or "3dz2"; anything else throws InputError.
  HydrogenOrbital(Vec3 centre, double bohr, const std::string& orbital = "3dz2");
  std::string name() const override { return "hydrogen_" + orbital_; }
  double value(const Vec3& p) const override;
  Vec3 gradient(const Vec3& p) const override;

  /// @brief The unnormalised maximum the density is divided by (analytic, see class comment).
  double unnormalisedMax() const { return max_; }
  /// @brief A world position where the normalised density equals 1.
  Vec3 argMax() const;

 private:
  enum class Kind { s1, p2z, d3z2 };
  Vec3 c_;
  double a_;
  std::string orbital_;
  Kind kind_;
  double max_;
};

/// @brief Marschner–Lobb test signal over the cube [-1,1]^3, mapped affinely onto the world box
/// [bbox_min, bbox_max] (usually the grid's voxel-centre box):
///   rho(x,y,z) = (1 - sin(pi z/2) + alpha (1 + rho_r(sqrt(x^2 + y^2)))) / (2 (1 + alpha)),
///   rho_r(r) = cos(2 pi f_M cos(pi r / 2)),
/// with f_M = 6 and alpha = 0.25 by default. Values lie in [0, 1]; the usual iso-value is 0.5.
/// Exact gradient (chain rule through the box mapping); Newton distance.
class MarschnerLobb final : public AnalyticField {
 public:
  /// @param bbox_min world point mapped to (-1,-1,-1). @param bbox_max world point mapped to
  /// (1,1,1); each component must exceed bbox_min's. @param fm f_M. @param alpha alpha.
  MarschnerLobb(Vec3 bbox_min, Vec3 bbox_max, double fm = 6.0, double alpha = 0.25);
  std::string name() const override { return "marschner_lobb"; }
  double value(const Vec3& p) const override;
  Vec3 gradient(const Vec3& p) const override;

  /// @brief The signal in its own [-1,1]^3 coordinates.
  double valueUnit(const Vec3& u) const;
  /// @brief World -> [-1,1]^3.
  Vec3 toUnit(const Vec3& p) const;

 private:
  Vec3 lo_, scale_;  // u = (p - lo) * scale - 1, scale = 2 / (max - min)
  double fm_, alpha_;
};

/// @brief One Blinn blob: strength b, decay a, centre c (world).
struct Blob {
  Vec3 centre;
  double strength = 1.0;
  double decay = 1.0;
};

/// @brief Blinn's blobby field D(p) = sum_i b_i exp(-a_i |p - c_i|^2) (thesis §5.2.1, eq. 5.1,
/// following Blinn's Gaussian bumps: the thesis text calls them Gaussian with "standard
/// deviation a_i" although its printed exponent reads -a_i r_i). Exact gradient; Newton distance.
class Blobs final : public AnalyticField {
 public:
  /// @param blobs at least one blob; decays must be > 0.
  explicit Blobs(std::vector<Blob> blobs);
  std::string name() const override { return "blobs"; }
  double value(const Vec3& p) const override;
  Vec3 gradient(const Vec3& p) const override;
  const std::vector<Blob>& blobs() const { return blobs_; }

 private:
  std::vector<Blob> blobs_;
};

/// @brief Samples f at every voxel centre origin + (i, j, k) * spacing into a float volume.
/// Parallel over z slices with tbb::parallel_for; every voxel is computed independently, so the
/// result does not depend on the number of threads.
/// @param f field to sample. @param nx,ny,nz grid dimensions (> 0).
/// @param spacing world voxel spacing. @param origin world position of voxel (0, 0, 0).
Volume<float> sampleField(const AnalyticField& f, int64_t nx, int64_t ny, int64_t nz, Vec3 spacing,
                          Vec3 origin = {0, 0, 0});

/// @brief Parameters of a procedural source on a grid. NaN (the default) means "use the
/// documented default"; L below is the smallest world extent of the voxel-centre box,
/// L = min over axes of (n - 1) * spacing, and C is the centre of that box.
struct ProceduralSpec {
  static constexpr double kUnset = std::numeric_limits<double>::quiet_NaN();

  /// "sphere", "cube", "torus", "hydrogen", "marschner_lobb" (also "marschner-lobb", "ml"),
  /// or "blobs".
  std::string kind = "sphere";
  int64_t nx = 64, ny = 64, nz = 64;  ///< grid dimensions, each >= 2
  Vec3 spacing{1, 1, 1};              ///< world voxel spacing
  Vec3 origin{0, 0, 0};               ///< world position of voxel (0, 0, 0)
  /// Centre of sphere/cube/torus/hydrogen; default C. Any NaN component selects C.
  Vec3 centre{kUnset, kUnset, kUnset};
  double radius = kUnset;        ///< sphere radius; default 0.35 L
  double half_size = kUnset;     ///< cube half edge; default 0.3 L
  double major_radius = kUnset;  ///< torus core radius; default 0.25 L
  double minor_radius = kUnset;  ///< torus tube radius; default 0.1 L
  std::string orbital = "3dz2";  ///< hydrogen orbital: "1s", "2pz", "3dz2"
  /// Hydrogen Bohr radius a0 (world); default L / (2k) with k = 3, 10, 20 for 1s, 2pz, 3dz2, so
  /// the density where the lobe axis meets a face of the smallest extent is about 0.25 %,
  /// 0.8 %, 1.1 % of the peak.
  double bohr = kUnset;
  double ml_fm = 6.0;      ///< Marschner–Lobb f_M (its box is always the voxel-centre box)
  double ml_alpha = 0.25;  ///< Marschner–Lobb alpha
  /// Blobs; when empty the default is two blobs at C -/+ (0.15 L, 0, 0), strength 1, decay
  /// ln 2 / (0.2 L)^2 (each falls to 1/2 at 0.2 L; at tau = 0.5 they merge into a peanut).
  std::vector<Blob> blobs;
};

/// @brief The spec with every default filled in (what makeField actually builds), for logging.
/// Throws InputError for an unknown kind or orbital or a grid dimension < 2.
ProceduralSpec withDefaults(const ProceduralSpec& spec);

/// @brief Builds the field a spec describes (defaults applied as documented on ProceduralSpec).
FieldPtr makeField(const ProceduralSpec& spec);

/// @brief The accepted `kind` names (canonical spellings).
std::vector<std::string> proceduralKinds();

/// @brief sampleField on the spec's grid.
Volume<float> sampleField(const AnalyticField& f, const ProceduralSpec& grid);

}  // namespace voxlab::sources
