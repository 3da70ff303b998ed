// Per-pixel accuracy of a surface render (thesis §4.4.3; stage metric.surface_image): the depth
// along each pixel's ray and the normal of a render's `geometry` image (RGB = unit outward
// normal, A = hit, Z = depth; the format of engine/dsr/shading.h) against ground truth, in the
// volume's box of voxel centres only.
//
// Ground truth, one pixel a ray of the render's camera, clipped to the box:
//  - fieldTruth / trilinearTruth: march the function along the ray in steps of `step` (world
//    units), bisect the first sign change of f − τ (60 halvings); normal −∇f (inside is f >= τ);
//    trilinear uses the volume's own interpolant, so it isolates a method's intersection rule
//    from the reconstruction error;
//  - meshTruth: the first Embree hit on a mesh, with its geometric normal (compared unsigned).
#pragma once

#include <cstdint>
#include <vector>

#include "core/camera.h"
#include "core/field.h"
#include "core/image.h"
#include "core/mesh.h"
#include "core/volume.h"

namespace voxlab::metrics {

/// Ground truth per pixel (row-major, the camera's width × height).
struct SurfaceTruth {
  std::vector<uint8_t> hit;  ///< 1 where the pixel's ray meets the true surface
  std::vector<double> t;     ///< its depth along the ray (world units)
  std::vector<Vec3> n;       ///< its unit outward normal
};

/// @brief Truth by marching the analytic field (step in world units).
SurfaceTruth fieldTruth(const AnalyticField& f, double tau, const Camera& cam, Vec3 lo, Vec3 hi, double step);
/// @brief Truth by marching the trilinear interpolant of `vol` (gradient by central differences
/// of 1e-5 voxels of the interpolant, per world unit).
SurfaceTruth trilinearTruth(const Volume<float>& vol, double tau, const Camera& cam, Vec3 lo, Vec3 hi, double step);
/// @brief Truth from Embree hits on `mesh` (geometric normals).
SurfaceTruth meshTruth(const Mesh& mesh, const Camera& cam, Vec3 lo, Vec3 hi);

/// @brief The comparison of one render with its truth. Depth errors in voxels (|Z − t| / voxel);
/// normal errors in degrees, a zero normal counting 90°. The depth_* / normal_* statistics are
/// set only when there is something to compare (has_depth / has_normal).
struct SurfaceImageStats {
  uint64_t pixels = 0, truth_hits = 0, method_hits = 0, compared = 0, holes = 0, false_hits = 0, normals_compared = 0;
  double hole_fraction = 0;  ///< holes / truth hits
  bool has_depth = false, has_normal = false;
  double depth_mean = 0, depth_rms = 0, depth_p95 = 0, depth_max = 0;
  double normal_mean = 0, normal_p95 = 0, normal_max = 0;
};

/// @param has_normals the render stores normals (depth-only shading has none)
/// @param unsigned_normals compare |cos| (mesh truth: its winding is not trusted)
SurfaceImageStats compareSurfaceImage(const Image& geometry, const SurfaceTruth& truth, double voxel, bool has_normals,
                                      bool unsigned_normals);

}  // namespace voxlab::metrics
