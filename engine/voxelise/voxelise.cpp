// Mesh voxelisation (thesis §5.4–5.6): scan-converted state field, eq. 5.4 narrow band,
// point–triangle distances with plane culling, naive and dense modes. See voxelise.h; each phase
// is a function of its own (voxelise_internal.h).
#include "voxelise/voxelise.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/stage.h"  // Timer
#include "voxelise/voxelise_internal.h"

namespace voxlab::voxelise {

void cubicGridForMesh(const Mesh& mesh, int64_t n, double padding, VoxeliseOptions& opt) {
  if (mesh.empty()) throw InputError("voxelise: the mesh has no triangles");
  if (n < 4) throw InputError("voxelise: resolution must be at least 4");
  const auto [lo, hi] = mesh.bounds();
  const Vec3 ext = hi - lo;
  const double longest = std::max({ext.x, ext.y, ext.z});
  const double span = double(n - 1) - 2 * padding;
  if (!(span > 0)) throw InputError("voxelise: padding leaves no voxels for the mesh");
  const double h = longest > 0 ? longest / span : 1.0;
  const Vec3 centre = (lo + hi) * 0.5;
  opt.dims = {n, n, n};
  opt.spacing = {h, h, h};
  opt.origin = centre - Vec3(h, h, h) * (double(n - 1) / 2);
}

namespace voxelise_internal {

void checkInput(const Mesh& mesh, const VoxeliseOptions& o) {
  if (mesh.empty()) throw InputError("voxelise: the mesh has no triangles (empty mesh)");
  if (o.dims[0] < 1 || o.dims[1] < 1 || o.dims[2] < 1) throw InputError("voxelise: grid dimensions must be positive");
  if (!(o.spacing.x > 0 && o.spacing.y > 0 && o.spacing.z > 0)) throw InputError("voxelise: spacing must be positive");
  for (float v : mesh.positions)
    if (!std::isfinite(v)) throw InputError("voxelise: the mesh has non-finite vertex coordinates");
}

}  // namespace voxelise_internal

VoxeliseResult voxeliseMesh(const Mesh& mesh, const VoxeliseOptions& o) {
  using namespace voxelise_internal;
  checkInput(mesh, o);
  const int64_t nx = o.dims[0], ny = o.dims[1], nz = o.dims[2];
  const size_t nvox = size_t(checkedVolumeBytes(nx, ny, nz, sizeof(float), "voxelise") / int64_t(sizeof(float)));
  const Grid g{nx, ny, nz, o.origin, o.spacing, nvox};
  VoxeliseResult res;
  VoxeliseStats& st = res.stats;
  st.triangles = mesh.numTriangles();
  st.voxels = nvox;

  Timer timer;
  const std::unique_ptr<int8_t[]> S = stateField(mesh, o, g, st);
  st.state_ms = timer.ms();

  timer.reset();
  const std::vector<uint32_t> band = bandVoxels(S.get(), g, o.band);
  st.band_voxels = band.size();
  st.band_ms = timer.ms();

  timer.reset();
  const std::vector<float> dist = bandDistances(mesh, o, g, band, st);
  st.distance_ms = timer.ms();

  assembleVolumes(S.get(), band, dist, o, g, res);
  if (o.band == BandMode::Dense) {
    timer.reset();
    denseFarField(mesh, S.get(), o, g, res);
    st.far_ms = timer.ms();
  }
  return res;
}

}  // namespace voxlab::voxelise
