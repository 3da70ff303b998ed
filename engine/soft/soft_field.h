// Soft objects (thesis §5.2): scalar fields built from a list of primitives and sampled onto a
// regular grid, evaluating each primitive only where it has influence.
//
// Three primitive kinds, as §5.2.1 lists them:
//  - Blinn's blobs  D = b exp(-a r), r = |p - c| (eq. 5.1 as printed). Blinn's own Gaussian
//    bump b exp(-a r^2), which source.blobs uses, is the option BlobDistance::Squared.
//  - Wyvill et al.'s soft objects  D = b C(r), C(r) = a r^6/R^6 + b r^4/R^4 + c r^2/R^2 + 1 for
//    r < R and 0 beyond, with the coefficients a = -4/9, b = 17/9, c = -22/9 (the thesis prints
//    -0.444*, 1.888*, 2.444*: repeating decimals, and c has lost its sign — with +22/9, C(R) =
//    44/9 rather than the zero the text says C drops to). C(R/2) = 1/2 exactly.
//  - superquadrics  D = b exp(-a r) with Barr's superellipsoid inside-outside function
//    r = (|dx|^(2/e2) + |dy|^(2/e2))^(e2/e1) + |dz|^(2/e1) (the thesis's a_i, b_i in that
//    formula are the exponents e2, e1; at e1 = e2 = 1, r = |p - c|^2, Blinn's Gaussian bump).
//
// Only soft objects have a finite radius of influence, so only they are evaluated in a bounding
// box clipped to r < R (the "finite-radius saving"); blobs and superquadrics are evaluated at
// every voxel, as the thesis says of the blobby model.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/field.h"
#include "core/sparse_volume.h"
#include "core/vec.h"
#include "core/volume.h"

namespace voxlab::soft {

enum class PrimitiveKind { Blob, Soft, Superquadric };

/// @brief "blob", "soft", "superquadric" -> kind; anything else throws InputError naming `param`.
PrimitiveKind parsePrimitiveKind(const std::string& s, const std::string& param = "kinds");
const char* primitiveKindName(PrimitiveKind k);

/// @brief Blinn blob exponent: the thesis's printed e^{-a r} or Blinn's Gaussian e^{-a r^2}.
enum class BlobDistance { Distance, Squared };

/// @brief Wyvill et al.'s polynomial coefficients (defaults as documented above).
struct SoftCoefficients {
  double a = -4.0 / 9.0;
  double b = 17.0 / 9.0;
  double c = -22.0 / 9.0;
};

/// @brief One primitive.
struct Primitive {
  PrimitiveKind kind = PrimitiveKind::Soft;
  Vec3 centre{0, 0, 0};   ///< world position
  double strength = 1.0;  ///< b: height (blob, superquadric) or weight of C (soft)
  double decay = 1.0;     ///< a: rate of decay (blob, superquadric), > 0
  double radius = 1.0;    ///< R: radius of influence (soft), > 0
  double e1 = 1.0;        ///< superquadric north-south exponent (thesis b_i), > 0
  double e2 = 1.0;        ///< superquadric east-west exponent (thesis a_i), > 0
};

/// @brief The sum of the primitives' fields, as an AnalyticField (inside is value > tau).
/// Summation is in primitive order in double, the same order sampleSoftField uses, so the
/// sampled volume equals a direct evaluation of value() at every voxel centre.
class SoftField final : public AnalyticField {
 public:
  /// Throws InputError for a non-finite centre or strength, or a non-positive decay, radius or
  /// exponent (the message names the primitive and the parameter).
  explicit SoftField(std::vector<Primitive> prims, SoftCoefficients coef = {},
                     BlobDistance blob = BlobDistance::Distance);
  std::string name() const override { return "soft_objects"; }
  double value(const Vec3& p) const override;
  /// Exact for blobs and soft objects; superquadrics by central differences.
  Vec3 gradient(const Vec3& p) const override;

  /// @brief One primitive's contribution at p (0 outside a soft object's radius).
  double contribution(const Primitive& q, const Vec3& p) const;
  /// @brief C(r) for r^2 / R^2 = s (no cut-off): a s^3 + b s^2 + c s + 1.
  double wyvill(double s) const { return ((coef_.a * s + coef_.b) * s + coef_.c) * s + 1.0; }

  const std::vector<Primitive>& primitives() const { return prims_; }
  const SoftCoefficients& coefficients() const { return coef_; }
  BlobDistance blobDistance() const { return blob_; }

 private:
  std::vector<Primitive> prims_;
  SoftCoefficients coef_;
  BlobDistance blob_;
};

/// @brief Work done by sampleSoftField.
struct SampleStats {
  uint64_t voxels = 0;                 ///< nx * ny * nz
  uint64_t primitive_evaluations = 0;  ///< (voxel, primitive) pairs whose contribution was computed
  uint64_t all_pairs = 0;              ///< voxels * primitives: the blobby model's cost
  uint64_t box_voxels = 0;             ///< voxels of the soft objects' clipped bounding boxes (distance tests)
};

/// @brief Samples the field at every voxel centre origin + (i, j, k) * spacing. Soft objects are
/// visited only over the voxels of their bounding box, and evaluated only where r^2 < R^2;
/// other primitives at every voxel. Parallel over z slices; each voxel's sum runs in primitive
/// order, so the result (and the stats) do not depend on the number of threads.
Volume<float> sampleSoftField(const SoftField& f, int64_t nx, int64_t ny, int64_t nz, Vec3 spacing, Vec3 origin,
                              SampleStats* stats = nullptr);

/// @brief The same samples as sampleSoftField, sparse: only the 8^3 blocks the soft objects'
/// boxes meet are visited, voxels with a contribution (r^2 < R^2) active with the same value,
/// every other voxel 0 (the background). Memory follows the objects, not the box (particle
/// clouds in a large domain). Deterministic for any thread count; the same stats.
/// @throws InputError when a primitive is not a soft object (blobs and superquadrics reach every voxel)
SparseVolume sampleSoftFieldSparse(const SoftField& f, int64_t nx, int64_t ny, int64_t nz, Vec3 spacing, Vec3 origin,
                                   SampleStats* stats = nullptr);

/// @brief The same field by direct evaluation of f.value() at every voxel (all pairs); the
/// reference sampleSoftField must equal.
Volume<float> sampleDirect(const SoftField& f, int64_t nx, int64_t ny, int64_t nz, Vec3 spacing, Vec3 origin);

/// @brief The radius r at which one soft object of strength b reaches tau: b C(r) = tau, by
/// bisection on [0, R] (R/2 for b = 1, tau = 1/2). Throws InputError when tau is not in (0, b).
double softIsoRadius(const SoftCoefficients& coef, double R, double strength, double tau);

}  // namespace voxlab::soft
