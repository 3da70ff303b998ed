// Reference ray casting of triangle meshes with Embree: exact ray hits, exact closest
// distances, and a Phong-shaded render (thesis §4.3.1) used as ground truth for images.
// Embree headers stay in the .cpp (pimpl).
#pragma once

#include <cstdint>
#include <memory>

#include "core/camera.h"
#include "core/image.h"
#include "core/mesh.h"
#include "core/vec.h"

namespace voxlab::metrics {

/// @brief An Embree BVH over one mesh (robust traversal, high-quality build).
///
/// The mesh is copied. intersect() and closestDistance() are const and safe to call from
/// many threads at once. All Embree scenes share one RTCDevice per process.
class EmbreeScene {
 public:
  /// @brief Builds the BVH. @param mesh triangles in world coordinates (may be empty)
  /// @throws std::runtime_error when Embree reports an error
  explicit EmbreeScene(const Mesh& mesh);
  ~EmbreeScene();
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  /// @brief Nearest intersection of a ray.
  struct Hit {
    bool hit = false;
    double t = 0;         ///< distance along the (unit) ray direction; +inf without a hit
    Vec3 p;               ///< hit point origin + t * dir
    Vec3 ng;              ///< geometric unit normal, outward by the winding (CCW seen from outside)
    uint32_t prim = 0;    ///< triangle index
    double u = 0, v = 0;  ///< barycentrics: p = (1-u-v) v0 + u v1 + v v2
  };

  /// @brief Casts one ray (counts it in raysCast()). Embree finds the triangle; t, p, ng and
  /// the barycentrics are then recomputed in double precision from that triangle's plane,
  /// so an analytic surface made of triangles is hit at its exact distance.
  /// @param ray unit direction; only hits with t in [tmin, tmax] count
  Hit intersect(const Ray& ray) const;

  /// @brief Unsigned distance from p to the nearest point of the mesh (+inf for an empty
  /// mesh), via rtcPointQuery with an exact point–triangle closest-point callback in double.
  double closestDistance(Vec3 p) const;
  /// @brief As closestDistance(p), searching only within `radius` (+inf when nothing is nearer):
  /// a known upper bound makes the query cheap.
  double closestDistance(Vec3 p, double radius) const;
  /// @brief As closestDistance(p, radius), also giving the index of the nearest triangle in
  /// `prim` (unchanged when nothing is within the radius).
  double closestDistance(Vec3 p, double radius, uint32_t& prim) const;

  /// @brief Signed crossing count of a ray: over the triangles it hits with t in (tmin, tmax),
  /// each counted once, +1 where it enters (dot(ccw normal, dir) < 0) and −1 where it leaves.
  /// For a closed mesh (as a chain) and a ray to infinity this is minus the winding number at
  /// the origin. Degenerate rays (through an edge or vertex) may double count: take a majority.
  int signedCrossings(const Ray& ray) const;

  /// @brief Shading normal at a hit: the interpolated vertex normals (normalised) when the
  /// mesh has one normal per vertex, else the geometric normal.
  Vec3 shadingNormal(const Hit& hit) const;

  /// @brief BVHs built by this process so far (a deterministic count for tests of caching).
  static uint64_t scenesBuilt();
  /// @brief Rays cast through intersect() so far.
  uint64_t raysCast() const;

  const Mesh& mesh() const;

 private:
  void build();  // fills the Embree scene from impl_->mesh
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// @brief Material and light for renderMesh (thesis eq. 4.6 coefficients).
struct RenderOptions {
  Vec3 colour{0.9, 0.85, 0.75};  ///< surface colour (tints the ambient and diffuse terms)
  Vec3 background{0, 0, 0};      ///< colour of pixels that miss (alpha 0)
  double ambient = 0.1;          ///< Ia·ka
  double diffuse = 0.7;          ///< Ip·kd
  double specular = 0.2;         ///< Ip·ks (white highlight)
  double shininess = 20;         ///< n
  bool headlight = true;         ///< light at the eye (along −ray direction); else light_dir
  bool two_sided = true;         ///< light back faces as if their normal faced the viewer
  Vec3 light_dir{1, 1, 1};       ///< direction towards a parallel light when !headlight (normalised)
};

/// @brief Phong-shaded image of a mesh with a depth channel.
///
/// One ray per pixel centre; rows in parallel (tbb::parallel_for), each pixel independent,
/// so the image does not depend on the number of threads. Hit pixels: shaded colour,
/// alpha 1, Z = world distance along the ray from its origin. Misses: background colour,
/// alpha 0, Z = +inf.
/// @param mesh triangles in world coordinates
/// @param camera view and image size
/// @param opt material and light
/// @param rays if not null, receives the number of rays cast (width × height)
Image renderMesh(const Mesh& mesh, const Camera& camera, const RenderOptions& opt = {}, uint64_t* rays = nullptr);

/// @brief As renderMesh, on a prebuilt scene (rays receives the rays cast by this call).
Image renderScene(const EmbreeScene& scene, const Camera& camera, const RenderOptions& opt = {},
                  uint64_t* rays = nullptr);

}  // namespace voxlab::metrics
