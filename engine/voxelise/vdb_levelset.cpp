// Narrow-band level set export (see vdb_levelset.h). The only OpenVDB unit of engine/voxelise.
#include "voxelise/vdb_levelset.h"

#include <openvdb/tools/SignedFloodFill.h>

#include "core/error.h"
#include "io/vdb_grid.h"

namespace voxlab::voxelise {

int64_t writeLevelSetVdb(const Volume<float>& sdf, const Volume<uint8_t>& band, bool inside_positive, float background,
                         const std::string& path, const std::string& grid_name) {
  io::initVdb();
  if (sdf.dims() != band.dims()) throw InputError(path + ": band and distance volumes differ in size");
  auto grid = openvdb::FloatGrid::create(background);
  grid->setName(grid_name);
  grid->setGridClass(openvdb::GRID_LEVEL_SET);
  grid->setTransform(io::volumeTransform(sdf.spacing(), sdf.origin()));
  auto acc = grid->getAccessor();
  const float sg = inside_positive ? -1.f : 1.f;
  for (int64_t k = 0; k < sdf.nz(); ++k)
    for (int64_t j = 0; j < sdf.ny(); ++j)
      for (int64_t i = 0; i < sdf.nx(); ++i)
        if (band.at(i, j, k)) acc.setValue(openvdb::Coord(int(i), int(j), int(k)), sg * sdf.at(i, j, k));
  openvdb::tools::signedFloodFill(grid->tree());
  const int64_t active = int64_t(grid->activeVoxelCount());
  io::writeVdbGrids({grid}, path);
  return active;
}

}  // namespace voxlab::voxelise
