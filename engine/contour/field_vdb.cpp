#include "contour/field_vdb.h"

#include <openvdb/tools/Dense.h>
#include <openvdb/tools/Prune.h>

#include "core/error.h"
#include "io/vdb_grid.h"

namespace voxlab::contour {

VdbFieldInfo storeThroughVdb(Volume<float>& vol, const std::vector<char>& active, float band, const std::string& path) {
  io::initVdb();
  auto grid = openvdb::FloatGrid::create(-band);  // background: outside
  grid->setName("contour_field");
  grid->setTransform(io::volumeTransform(vol.spacing(), vol.origin()));
  {
    auto acc = grid->getAccessor();
    const int64_t nx = vol.nx(), ny = vol.ny(), nz = vol.nz();
    const float* d = vol.data();
    for (int64_t k = 0; k < nz; ++k)
      for (int64_t j = 0; j < ny; ++j)
        for (int64_t i = 0; i < nx; ++i) {
          size_t v = size_t((k * ny + j) * nx + i);
          const openvdb::Coord c{int(i), int(j), int(k)};
          if (active[v]) acc.setValueOn(c, d[v]);
          else if (d[v] >= 0) acc.setValueOff(c, d[v] == 0 ? 0.f : band);  // inside, outside the band: only the sign
        }
  }
  openvdb::tools::prune(grid->tree());
  VdbFieldInfo info;
  info.active_voxels = grid->activeVoxelCount();
  info.bytes = grid->memUsage();
  const openvdb::CoordBBox bbox(openvdb::Coord(0, 0, 0),
                                openvdb::Coord(int(vol.nx() - 1), int(vol.ny() - 1), int(vol.nz() - 1)));
  openvdb::tools::Dense<float, openvdb::tools::LayoutXYZ> dense(bbox, vol.data());
  openvdb::tools::copyToDense(*grid, dense);
  if (!path.empty()) io::writeVdbGrids({grid}, path);
  return info;
}

}  // namespace voxlab::contour
