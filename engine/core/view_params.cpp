#include "core/view_params.h"

namespace voxlab {

const EnumNames<Projection>& projectionNames() {
  static const EnumNames<Projection> n = {{"orthographic", Projection::Orthographic},
                                          {"perspective", Projection::Perspective}};
  return n;
}

std::vector<ParamSpec> viewParams(const ViewDefaults& d) {
  const double max = double(d.max_size);
  return {pVec3("view", d.view, "deg", "rotation angles about x, y, z (thesis convention, see README)"),
          pInt("width", d.size, 1, max, "pixels", "image width"),
          pInt("height", d.size, 1, max, "pixels", "image height"),
          pEnum("projection", Projection::Orthographic, projectionNames(), "projection"),
          pDouble("fov", 30, 1, 179, "deg", "vertical field of view (perspective)"),
          pDouble("zoom", 1, 0.01, 100, "", "magnification; 1 fits the bounding sphere of the viewed box")};
}

Camera cameraFromParams(const Params& p, Vec3 lo, Vec3 hi) {
  return Camera::fromAngles(p.getVec3("view"), lo, hi, int(p.getInt("width")), int(p.getInt("height")),
                            p.getEnum("projection", projectionNames()), p.getDouble("fov"), p.getDouble("zoom"));
}

}  // namespace voxlab
