#include "contour/field_vdb.h"

#include <openvdb/openvdb.h>
#include <openvdb/tools/Dense.h>
#include <openvdb/tools/Prune.h>

#include <mutex>

#include "core/error.h"

namespace voxlab::contour {

VdbFieldInfo storeThroughVdb(Volume<float>& vol, const std::vector<char>& active, float band, const std::string& path) {
  static std::once_flag once;
  std::call_once(once, [] { openvdb::initialize(); });
  auto grid = openvdb::FloatGrid::create(-band);  // background: outside
  grid->setName("contour_field");
  const Vec3& s = vol.spacing();
  const Vec3& o = vol.origin();
  const openvdb::math::Mat4d m(s.x, 0.0, 0.0, 0.0, 0.0, s.y, 0.0, 0.0, 0.0, 0.0, s.z, 0.0, o.x, o.y, o.z, 1.0);
  grid->setTransform(openvdb::math::Transform::createLinearTransform(m));
  {
    auto acc = grid->getAccessor();
    const int64_t nx = vol.nx(), ny = vol.ny(), nz = vol.nz();
    const float* d = vol.data();
    for (int64_t k = 0; k < nz; ++k)
      for (int64_t j = 0; j < ny; ++j)
        for (int64_t i = 0; i < nx; ++i) {
          size_t v = size_t((k * ny + j) * nx + i);
          const openvdb::Coord c{int(i), int(j), int(k)};
          if (active[v])
            acc.setValueOn(c, d[v]);
          else if (d[v] >= 0)
            acc.setValueOff(c, d[v] == 0 ? 0.f : band);  // inside, outside the band: only the sign
        }
  }
  openvdb::tools::prune(grid->tree());
  VdbFieldInfo info;
  info.active_voxels = grid->activeVoxelCount();
  info.bytes = grid->memUsage();
  const openvdb::CoordBBox bbox(openvdb::Coord(0, 0, 0), openvdb::Coord(int(vol.nx() - 1), int(vol.ny() - 1), int(vol.nz() - 1)));
  openvdb::tools::Dense<float, openvdb::tools::LayoutXYZ> dense(bbox, vol.data());
  openvdb::tools::copyToDense(*grid, dense);
  if (!path.empty()) {
    try {
      openvdb::io::File file(path);
      file.write({grid});
      file.close();
    } catch (const openvdb::Exception& e) {
      throw InputError(path + ": cannot write OpenVDB file (" + e.what() + ")");
    }
  }
  return info;
}

}  // namespace voxlab::contour
