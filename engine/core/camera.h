// Cameras for rendering and ray casting: the thesis view (rotation angles about x, y, z with
// orthographic projection) and a general eye/target/up camera, both with primary rays.
#pragma once

#include <string>

#include "core/vec.h"

namespace voxlab {

/// @brief Parallel projection (the thesis default) or perspective with a vertical fov.
enum class Projection { Orthographic, Perspective };

/// @brief A primary ray: points origin + t * dir for t in [tmin, tmax]; dir is unit length,
/// so t is a world distance.
struct Ray {
  Vec3 origin, dir;
  double tmin = 0, tmax = 0;
};

/// @brief A pinhole or parallel camera producing one ray per pixel.
///
/// Image frame: pixel (px, py) has its centre at (px + 0.5, py + 0.5); px grows to the
/// right(), py grows downwards (row 0 at the top, as in Image), i.e. against up().
/// Pixels are square. right() × up() = −forward() (a right-handed view frame).
///
/// **View angles (thesis convention).** The thesis gives views as rotations α, β, γ in
/// degrees about the x, y and z axes ("45,0,45", "0,90,0"; Reynolds et al., thesis §4.2:
/// the rotation α is followed by β, and γ "can be achieved by an image rotation", so z is
/// the viewing axis). voxlab reads this as: the volume is rotated about its bounding-box
/// centre, first by rx about x, then by ry about y, then by rz about z (right-handed
/// rotations, counter-clockwise when seen from the positive axis), i.e. by
/// R = Rz(rz)·Ry(ry)·Rx(rx), in a fixed viewer frame where x points right, y up and the
/// viewer sits on the +z side looking along −z (so, as in the thesis' Figure 4.1 set-up,
/// the data origin lies furthest from the viewer along z). In volume (world) coordinates
/// the camera is therefore forward = Rᵀ(0,0,−1), right = Rᵀ(1,0,0), up = Rᵀ(0,1,0):
///   - angles 0,0,0  → forward (0,0,−1), right (1,0,0), up (0,1,0);
///   - angles 0,90,0 → forward (1,0,0),  right (0,0,1), up (0,1,0);
///   - angles 90,0,0 → forward (0,−1,0), right (1,0,0), up (0,0,−1);
///   - angles 0,0,90 → forward (0,0,−1), right (0,−1,0), up (1,0,0): rz only rotates the
///     image (the volume turns counter-clockwise on screen), so 45,0,45 looks along
///     (0,−√½,−√½) like 45,0,0, with the image turned by 45°.
/// The thesis does not spell out the order or sense of the rotations; this is the reading
/// consistent with its §4.2 text, and every consumer should go through fromAngles.
class Camera {
 public:
  /// @brief The thesis view of a bounding box: rotation angles about its centre.
  ///
  /// Orthographic: the image's shorter side spans the diameter of the box's bounding
  /// sphere (divided by zoom), so the whole volume is visible from any angle when zoom <= 1;
  /// rays start on the plane 2r in front of the centre (tmin = 0, tmax = 3r). Perspective:
  /// the eye is placed at distance r / sin(half-fov) from the centre, the half-fov being the
  /// smaller of the vertical and horizontal ones, so the sphere just fits; zoom narrows the
  /// field of view (tan(half-fov) / zoom) without moving the eye; tmax = eye distance + r.
  /// @param angles_deg rotations (rx, ry, rz) in degrees, see the class comment
  /// @param bbox_min, bbox_max scene bounding box in world units
  /// @param w, h image size in pixels (>= 1)
  /// @param p projection
  /// @param fov_deg vertical field of view for perspective, in (0, 180)
  /// @param zoom magnification (> 0)
  /// @throws InputError for bad sizes, fov or zoom
  static Camera fromAngles(Vec3 angles_deg, Vec3 bbox_min, Vec3 bbox_max, int w, int h,
                           Projection p = Projection::Orthographic, double fov_deg = 30, double zoom = 1);

  /// @brief A camera at `eye` looking at `target`, `up` giving the image's up direction
  /// (made orthogonal to the view direction).
  ///
  /// Perspective: vertical fov `fov_deg`. Orthographic: the image height spans
  /// `ortho_height` world units (when <= 0, 2·|target − eye|·tan(fov/2), the extent a
  /// perspective camera would show at the target); rays start on the plane through the eye.
  /// tmin = 0, tmax = +inf.
  /// @throws InputError when eye == target, up is parallel to the view direction, or sizes,
  /// fov or extent are invalid
  static Camera lookAt(Vec3 eye, Vec3 target, Vec3 up, int w, int h, Projection p = Projection::Perspective,
                       double fov_deg = 30, double ortho_height = 0);

  /// @brief The primary ray through image position (px + 0.5, py + 0.5).
  /// @param px, py pixel indices (fractional values allowed for sub-pixel sampling)
  Ray ray(double px, double py) const;

  /// @brief Image position (x, y) of a world point, in continuous pixel coordinates (the
  /// pixel (i, j) covers [i, i+1) × [j, j+1)), and z its depth along forward() from the eye
  /// (ray origin plane for orthographic).
  Vec3 project(const Vec3& p_world) const;

  Vec3 forward() const { return forward_; }  ///< unit view direction
  Vec3 right() const { return right_; }      ///< unit image +x direction
  Vec3 up() const { return up_; }            ///< unit image up (−py) direction
  /// @brief Centre of projection (perspective) or centre of the ray-origin plane (orthographic).
  Vec3 eye() const { return eye_; }
  int width() const { return width_; }
  int height() const { return height_; }
  Projection projection() const { return projection_; }
  /// @brief World size of a pixel (orthographic), or of a pixel at unit distance (perspective).
  double pixelSize() const { return pixel_size_; }
  /// @brief Vertical field of view in degrees, after zoom (perspective only; 0 for orthographic).
  double fovDegrees() const;
  /// @brief One line for logs: projection, size, angles (if any), eye, forward, up, extent.
  std::string describe() const;

 private:
  Projection projection_ = Projection::Orthographic;
  int width_ = 0, height_ = 0;
  Vec3 eye_, forward_{0, 0, -1}, right_{1, 0, 0}, up_{0, 1, 0};
  double pixel_size_ = 1;  // world units per pixel (ortho) or at unit distance (perspective)
  double tmax_ = 0;
  bool has_angles_ = false;
  Vec3 angles_deg_;
};

/// @brief Parses view angles "rx,ry,rz" in degrees, e.g. "45,0,45" (spaces allowed).
/// @throws InputError quoting the text when it is not three finite comma-separated numbers
Vec3 parseAngles(const std::string& text);

}  // namespace voxlab
