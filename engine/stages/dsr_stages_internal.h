// What the DSR family's stage adapters share (dsr_stages.cpp, shade_stages.cpp, cut_stages.cpp):
// the view, shading and threshold parameters, the camera and shading read from them, the float
// copy of the volume every renderer builds once, the cutting planes in box terms, and the
// outputs.
//
// Every renderer outputs `image` (RGBA + Z) and `geometry` (RGB = unit outward normal, A = hit,
// Z = depth) and attaches its camera, box and threshold to `geometry` as item attributes, so
// metric.surface_image (metric_stages.cpp) needs no copy of the view parameters.
#pragma once

#include <algorithm>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "core/camera.h"
#include "core/error.h"
#include "core/image.h"
#include "core/keyed_cache.h"
#include "core/sparse_volume.h"
#include "core/stage.h"
#include "core/view_params.h"
#include "dsr/dsr.h"

namespace voxlab::dsr_stages_internal {

// --- shared parameters ---------------------------------------------------------------------

/// The view parameters of the surface renderers: query parameters (one build, many views).
inline std::vector<ParamSpec> surfaceViewParams() {
  std::vector<ParamSpec> ps = viewParams(ViewDefaults{{90, 0, 0}, 300});
  for (auto& p : ps) p = query(p);
  return ps;
}
inline std::vector<ParamSpec> shadingParams() {
  return {query(pBool("depth_cue", true, "eq. 4.5 depth cueing towards Idc")),
          query(pDouble("idc", 0, 0, 1, "", "depth cue intensity Idc (eq. 4.5)")),
          query(pDouble("ka", 0.2, 0, 1, "", "ambient coefficient (Ia = 1)")),
          query(pDouble("kd", 0.7, 0, 1, "", "diffuse coefficient (Ip = 1)")),
          query(pDouble("ks", 0.3, 0, 1, "", "specular coefficient")),
          query(pDouble("shininess", 20, 0, 1e4, "", "specular exponent n")),
          query(pVec3("colour", {1, 1, 1}, "", "surface colour (pixel = I x colour)"))};
}
inline const EnumNames<dsr::Intersection>& intersectionNames() {
  static const EnumNames<dsr::Intersection> n = {{"linear", dsr::Intersection::linear},
                                                 {"exact", dsr::Intersection::exact}};
  return n;
}

inline ParamSpec thresholdParam() {
  auto p = pDoubleOpt("threshold", -1e30, 1e30, "data units", "iso-value tau; a voxel >= tau is inside (as for iso.*)");
  p.required = true;
  return query(p);
}

struct View {
  Camera cam;
  Vec3 angles, lo, hi;
  bool perspective;
  double fov, zoom;
};

inline View viewOf(const Params& p, Vec3 lo, Vec3 hi) {
  return View{cameraFromParams(p, lo, hi),
              p.getVec3("view"),
              lo,
              hi,
              p.getEnum("projection", projectionNames()) == Projection::Perspective,
              p.getDouble("fov"),
              p.getDouble("zoom")};
}

inline dsr::Shading shadingOf(const Params& p) {
  dsr::Shading s;
  s.depth_cue = p.getBool("depth_cue");
  s.Idc = p.getDouble("idc");
  s.light.ka = p.getDouble("ka");
  s.light.kd = p.getDouble("kd");
  s.light.ks = p.getDouble("ks");
  s.light.n = p.getDouble("shininess");
  s.colour = p.getVec3("colour");
  return s;
}

/// Attributes that let metric.surface_image rebuild the camera.
inline std::map<std::string, double> viewAttrs(const View& v, double tau, double voxel, bool has_normals) {
  return {{"view_x", v.angles.x},
          {"view_y", v.angles.y},
          {"view_z", v.angles.z},
          {"width", double(v.cam.width())},
          {"height", double(v.cam.height())},
          {"perspective", v.perspective ? 1.0 : 0.0},
          {"fov", v.fov},
          {"zoom", v.zoom},
          {"lo_x", v.lo.x},
          {"lo_y", v.lo.y},
          {"lo_z", v.lo.z},
          {"hi_x", v.hi.x},
          {"hi_y", v.hi.y},
          {"hi_z", v.hi.z},
          {"threshold", tau},
          {"voxel", voxel},
          {"has_normals", has_normals ? 1.0 : 0.0}};
}

inline void outputRender(StageContext& ctx, dsr::RenderResult r, const std::map<std::string, double>& attrs) {
  Item g;
  g.kind = DataKind::Image;
  g.image = std::make_shared<const Image>(std::move(r.geometry));
  g.attrs = attrs;
  ctx.output("geometry", std::move(g));
  ctx.outputImage("image", std::move(r.image));
}

/// A threshold's bit volume and the time building it took.
struct TimedBits {
  std::shared_ptr<const dsr::TransverseBits> bits;
  double ms = 0;
};

/// The float copy of the volume every renderer builds once, or, for a sparse input of a stage
/// that reads one (dsr.render, cut.*), the slot table of its tree instead (then `vol` is empty).
struct FloatVolume {
  Volume<float> vol;
  std::shared_ptr<const dsr::SparseCells> sparse;
  float lo = 0, hi = 0;  ///< value range, for the threshold-range warning
  /// Bit volumes of the last four thresholds (keyed by the threshold's exact bits).
  mutable KeyedCache<TimedBits> bits{4};

  /// The box rendered: the volume's, or the densified box of the sparse input.
  dsr::CellFrame frame() const { return sparse ? sparse->frame() : dsr::frameOf(vol); }
  /// The bit volume of `tau` in the layout `traversal` reads.
  std::pair<std::shared_ptr<const dsr::TransverseBits>, double> bitsFor(double tau, dsr::Traversal traversal) const {
    char key[40];  // the exact bits, with -0 read as 0 (they are the same threshold), and the layout
    std::snprintf(key, sizeof key, "%a/%d", tau == 0 ? 0.0 : tau, int(traversal));
    const auto tb = bits.get(key, [&] {
      Timer t;
      const std::vector<double> taus{tau};
      TimedBits b{sparse ? std::make_shared<const dsr::TransverseBits>(*sparse, taus, traversal)
                         : std::make_shared<const dsr::TransverseBits>(vol, taus, traversal),
                  0};
      b.ms = t.ms();
      return b;
    });
    return {tb->bits, tb->ms};
  }
};

inline std::shared_ptr<const FloatVolume> buildFloat(StageContext& ctx) {
  auto f = std::make_shared<FloatVolume>();
  f->vol = toFloat(ctx.volume());
  std::tie(f->lo, f->hi) = f->vol.range();
  if (f->vol.nx() < 2 || f->vol.ny() < 2 || f->vol.nz() < 2)
    throw InputError("surface rendering needs at least 2 voxels along every axis");
  return f;
}

/// For a `Storage::either` input: the slot table of a sparse volume (no dense copy), else the
/// float copy.
inline std::shared_ptr<const FloatVolume> buildFloatOrSparse(StageContext& ctx) {
  if (!ctx.isSparse()) return buildFloat(ctx);
  auto f = std::make_shared<FloatVolume>();
  f->sparse =
      std::make_shared<const dsr::SparseCells>(dsr::sparseCells(std::make_shared<const SparseVolume>(ctx.sparse())));
  f->lo = f->sparse->lo;
  f->hi = f->sparse->hi;
  const dsr::CellFrame fr = f->sparse->frame();
  if (fr.n[0] < 2 || fr.n[1] < 2 || fr.n[2] < 2)
    throw InputError("surface rendering needs at least 2 voxels along every axis");
  return f;
}

inline double minSpacing(const Volume<float>& v) { return std::min({v.spacing().x, v.spacing().y, v.spacing().z}); }
inline double minSpacing(const dsr::CellFrame& f) { return std::min({f.spacing.x, f.spacing.y, f.spacing.z}); }

/// Planes given as flattened (nx, ny, nz, offset) in box terms: the plane through
/// centre + offset·r·n̂ (r = half the box diagonal) with the side n̂ points to cut away.
inline std::vector<dsr::Plane> planesOf(const std::vector<double>& flat, Vec3 lo, Vec3 hi, const std::string& what) {
  if (flat.size() % 4)
    throw InputError(what + ": planes needs 4 numbers per plane (nx, ny, nz, offset), got " +
                     std::to_string(flat.size()));
  const Vec3 c = (lo + hi) * 0.5;
  const double r = 0.5 * length(hi - lo);
  std::vector<dsr::Plane> out;
  for (size_t k = 0; k < flat.size(); k += 4) {
    const Vec3 n = normalize(Vec3{flat[k], flat[k + 1], flat[k + 2]});
    if (n == Vec3{0, 0, 0}) throw InputError(what + ": plane " + std::to_string(k / 4) + " has a zero normal");
    out.push_back({-n, flat[k + 3] * r + dot(n, c)});
  }
  return out;
}
inline ParamSpec planesParam() {
  return query(pDoubleList("planes", {}, "",
                           "cutting planes, flattened (nx, ny, nz, offset): the plane through centre + offset x r x n "
                           "(r = half the box diagonal) cuts away the side n points to (§4.5.3); empty = no cut"));
}

// --- dsr.render ----------------------------------------------------------------------------

}  // namespace voxlab::dsr_stages_internal
