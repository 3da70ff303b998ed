// The view parameters every renderer declares (view angles, image size, projection, field of
// view, zoom) and the camera they give: one schema and one reading for dsr.*, shade.*, cut.*,
// vr.* and metric.mesh_render.
#pragma once

#include <cstdint>
#include <vector>

#include "core/camera.h"
#include "core/params.h"

namespace voxlab {

/// A renderer's documented defaults. Each family keeps the view its thesis figures use, so a
/// config that leaves the view out renders what it always rendered: dsr.*, shade.* and cut.*
/// look along the thesis's §4 view (90, 0, 0) at 300 x 300; vr.* at the §3 view (45, 45, 45),
/// 400 x 400; metric.mesh_render at (45, 0, 45), 300 x 300, up to 16384 pixels a side.
struct ViewDefaults {
  Vec3 view;
  int64_t size = 300;       ///< default width and height, pixels
  int64_t max_size = 8192;  ///< largest width or height accepted, pixels
};

/// The projection parameter's names.
const EnumNames<Projection>& projectionNames();

/// view, width, height, projection, fov, zoom with the given defaults (build parameters; wrap
/// them in query() where the stage renders many views from one build).
std::vector<ParamSpec> viewParams(const ViewDefaults& d);

/// The camera of the view parameters framing the box [lo, hi] (Camera::fromAngles).
Camera cameraFromParams(const Params& p, Vec3 lo, Vec3 hi);

}  // namespace voxlab
