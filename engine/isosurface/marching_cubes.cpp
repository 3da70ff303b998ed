#include "isosurface/marching_cubes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "core/error.h"
#include "isosurface/tiler_impl.h"

namespace voxlab::isosurface {

template <class T>
Mesh marchingCubes(const Volume<T>& vol, double threshold, const McOptions& opt, McStats* stats) {
  if (std::isnan(threshold)) throw InputError("marchingCubes: threshold is NaN");
  McStats st;
  Mesh mesh;
  if (!vol.empty()) {
    detail::CellTiler<T> tiler(vol, threshold, opt, mesh);
    tiler.tileSlabs(0, tiler.grid().cz(), st, /*trim=*/false);
    tiler.finish(st);
  }
  if (stats) *stats = st;
  return mesh;
}

Mesh marchingCubes(const AnyVolume& vol, double threshold, const McOptions& opt, McStats* stats) {
  return std::visit([&](const auto& v) { return marchingCubes(v, threshold, opt, stats); }, vol);
}

template Mesh marchingCubes<uint8_t>(const Volume<uint8_t>&, double, const McOptions&, McStats*);
template Mesh marchingCubes<int16_t>(const Volume<int16_t>&, double, const McOptions&, McStats*);
template Mesh marchingCubes<uint16_t>(const Volume<uint16_t>&, double, const McOptions&, McStats*);
template Mesh marchingCubes<float>(const Volume<float>&, double, const McOptions&, McStats*);

}  // namespace voxlab::isosurface
