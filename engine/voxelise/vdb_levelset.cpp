// Narrow-band level set export (see vdb_levelset.h). The only OpenVDB unit of engine/voxelise.
#include "voxelise/vdb_levelset.h"

#include <openvdb/openvdb.h>
#include <openvdb/tools/SignedFloodFill.h>

#include <mutex>

#include "core/error.h"

namespace voxlab::voxelise {

int64_t writeLevelSetVdb(const Volume<float>& sdf, const Volume<uint8_t>& band, bool inside_positive,
                         float background, const std::string& path, const std::string& grid_name) {
  static std::once_flag once;
  std::call_once(once, [] { openvdb::initialize(); });
  if (sdf.dims() != band.dims()) throw InputError(path + ": band and distance volumes differ in size");
  auto grid = openvdb::FloatGrid::create(background);
  grid->setName(grid_name);
  grid->setGridClass(openvdb::GRID_LEVEL_SET);
  const Vec3& s = sdf.spacing();
  const Vec3& o = sdf.origin();
  const openvdb::math::Mat4d m(s.x, 0.0, 0.0, 0.0, 0.0, s.y, 0.0, 0.0, 0.0, 0.0, s.z, 0.0, o.x, o.y, o.z, 1.0);
  grid->setTransform(openvdb::math::Transform::createLinearTransform(m));
  auto acc = grid->getAccessor();
  const float sg = inside_positive ? -1.f : 1.f;
  for (int64_t k = 0; k < sdf.nz(); ++k)
    for (int64_t j = 0; j < sdf.ny(); ++j)
      for (int64_t i = 0; i < sdf.nx(); ++i)
        if (band.at(i, j, k)) acc.setValue(openvdb::Coord(int(i), int(j), int(k)), sg * sdf.at(i, j, k));
  openvdb::tools::signedFloodFill(grid->tree());
  const int64_t active = int64_t(grid->activeVoxelCount());
  try {
    openvdb::io::File file(path);
    file.write({grid});
    file.close();
  } catch (const openvdb::Exception& e) {
    throw InputError(path + ": cannot write OpenVDB file (" + e.what() + ")");
  }
  return active;
}

}  // namespace voxlab::voxelise
