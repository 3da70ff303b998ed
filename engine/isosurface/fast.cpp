#include "isosurface/fast.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "core/error.h"
#include "isosurface/tiler_impl.h"

namespace voxlab::isosurface {

namespace {

struct Chunk {
  Mesh mesh;
  McStats st;
  std::vector<detail::PlaneVertex> lo, hi;  ///< vertices on the bottom / top plane's x and y edges
  std::vector<uint32_t> remap;              ///< local vertex -> global vertex
  uint32_t first_new = 0;                   ///< global index of this chunk's first own vertex
};

template <class T>
Mesh run(const Volume<T>& vol, double tau, const FastOptions& opt, FastStats& fs) {
  Mesh out;
  const CellGrid g = CellGrid::of(vol, opt.mc.shell);
  if (g.empty()) return out;
  const int64_t cs = std::max(1, opt.chunk_slabs);
  const int64_t nchunks = (g.cz() + cs - 1) / cs;
  std::vector<Chunk> chunks(static_cast<size_t>(nchunks));
  McOptions mo = opt.mc;
  // One tiler per thread, restarted for each chunk: its caches are reused without clearing.
  // What a chunk produces depends only on the chunk, never on the thread that tiles it.
  Mesh scratch;
  tbb::enumerable_thread_specific<std::unique_ptr<detail::CellTiler<T>>> tilers;
  tbb::parallel_for(tbb::blocked_range<int64_t>(0, nchunks, 1), [&](const tbb::blocked_range<int64_t>& r) {
    for (int64_t c = r.begin(); c != r.end(); ++c) {
      Chunk& ch = chunks[size_t(c)];
      const int64_t k0 = c * cs, k1 = std::min(g.cz(), k0 + cs);
      auto& slot = tilers.local();
      if (!slot) slot = std::make_unique<detail::CellTiler<T>>(vol, tau, mo, scratch);
      detail::CellTiler<T>& tiler = *slot;
      tiler.restart(ch.mesh);
      tiler.recordPlanes(k0, k1, c > 0 ? &ch.lo : nullptr, c + 1 < nchunks ? &ch.hi : nullptr);
      tiler.tileSlabs(k0, k1, ch.st, /*trim=*/true);
      tiler.finish(ch.st, /*mesh_normals=*/false);
    }
  });
  // Join: a chunk's bottom-plane vertices are the previous chunk's top-plane vertices.
  const size_t plane = size_t(g.gx * g.gy);
  std::vector<uint32_t> top(plane * 2, detail::kNoVertex);
  uint64_t next = 0;
  for (int64_t c = 0; c < nchunks; ++c) {
    Chunk& ch = chunks[size_t(c)];
    ch.remap.assign(ch.mesh.numVertices(), detail::kNoVertex);
    for (const auto& [key, idx] : ch.lo) {
      const uint32_t gidx = top[size_t(key)];
      if (gidx == detail::kNoVertex) throw std::logic_error("fastExtract: unmatched boundary vertex");
      ch.remap[idx] = gidx;
      ++fs.merged_vertices;
    }
    if (c > 0)
      for (const auto& kv : chunks[size_t(c - 1)].hi) top[size_t(kv.first)] = detail::kNoVertex;
    ch.first_new = uint32_t(next);
    for (auto& m : ch.remap)
      if (m == detail::kNoVertex) m = uint32_t(next++);
    if (next >= uint64_t(detail::kNoVertex)) throw InputError("fastExtract: the mesh exceeds 2^32 - 1 vertices");
    for (const auto& [key, idx] : ch.hi) top[size_t(key)] = ch.remap[idx];
  }
  // Copy in parallel: each chunk knows where its vertices and triangles go.
  std::vector<size_t> tri_off(size_t(nchunks) + 1, 0);
  for (int64_t c = 0; c < nchunks; ++c)
    tri_off[size_t(c) + 1] = tri_off[size_t(c)] + chunks[size_t(c)].mesh.triangles.size();
  const bool normals = opt.mc.normals == McOptions::Normals::gradient;
  out.positions.resize(size_t(next) * 3);
  if (normals) out.normals.resize(size_t(next) * 3);
  out.triangles.resize(tri_off.back());
  tbb::parallel_for(tbb::blocked_range<int64_t>(0, nchunks, 1), [&](const tbb::blocked_range<int64_t>& r) {
    for (int64_t c = r.begin(); c != r.end(); ++c) {
      const Chunk& ch = chunks[size_t(c)];
      for (size_t v = 0; v < ch.remap.size(); ++v) {
        const uint32_t gi = ch.remap[v];
        if (gi < ch.first_new) continue;  // merged into the previous chunk's vertex
        std::copy_n(&ch.mesh.positions[3 * v], 3, &out.positions[size_t(gi) * 3]);
        if (normals) std::copy_n(&ch.mesh.normals[3 * v], 3, &out.normals[size_t(gi) * 3]);
      }
      uint32_t* dst = out.triangles.data() + tri_off[size_t(c)];
      for (uint32_t t : ch.mesh.triangles) *dst++ = ch.remap[t];
    }
  });
  uint64_t chunk_bytes = 0;
  for (const Chunk& ch : chunks) {
    chunk_bytes += ch.mesh.bytes() + (ch.lo.size() + ch.hi.size()) * sizeof(detail::PlaneVertex) + ch.remap.size() * 4;
    fs.mc.work_bytes = std::max(fs.mc.work_bytes, ch.st.work_bytes);
    fs.mc.cells_visited += ch.st.cells_visited;
    fs.mc.transverse_cells += ch.st.transverse_cells;
    fs.mc.ambiguous_cells += ch.st.ambiguous_cells;
  }
  fs.chunks = uint64_t(nchunks);
  fs.chunk_bytes = chunk_bytes;
  if (opt.mc.normals == McOptions::Normals::mesh) out.computeVertexNormals();
  fs.mc.triangles = out.numTriangles();
  fs.mc.vertices = out.numVertices();
  return out;
}

}  // namespace

Mesh fastExtract(const AnyVolume& vol, double tau, const FastOptions& opt, FastStats* stats) {
  if (std::isnan(tau)) throw InputError("fastExtract: threshold is NaN");
  FastStats fs;
  Mesh m = std::visit([&](const auto& v) { return v.empty() ? Mesh{} : run(v, tau, opt, fs); }, vol);
  if (stats) *stats = fs;
  return m;
}

}  // namespace voxlab::isosurface
