// Embree-backed ray casting, exact closest-point distances and Phong rendering of meshes.
#include "metrics/embree_render.h"

#include "core/triangle.h"

#include <embree3/rtcore.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/error.h"

namespace voxlab::metrics {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

thread_local std::string t_embree_error;

void embreeErrorCallback(void*, RTCError code, const char* str) {
  t_embree_error = "Embree error " + std::to_string(int(code)) + ": " + (str ? str : "");
}

/// The one Embree device of the process (created on first use, never released).
RTCDevice embreeDevice() {
  static RTCDevice device = [] {
    RTCDevice d = rtcNewDevice(nullptr);
    if (!d)
      throw std::runtime_error("Embree: cannot create device (error " +
                               std::to_string(int(rtcGetDeviceError(nullptr))) + ")");
    rtcSetDeviceErrorFunction(d, embreeErrorCallback, nullptr);
    return d;
  }();
  return device;
}

void checkDevice(const char* what) {
  RTCError e = rtcGetDeviceError(embreeDevice());
  if (e != RTC_ERROR_NONE) {
    std::string msg = t_embree_error.empty() ? "Embree error " + std::to_string(int(e)) : t_embree_error;
    t_embree_error.clear();
    throw std::runtime_error(std::string(what) + ": " + msg);
  }
}

float floatDown(double x) {
  float f = float(x);
  return double(f) > x ? std::nextafter(f, -std::numeric_limits<float>::infinity()) : f;
}
float floatUp(double x) {
  float f = float(x);
  return double(f) < x ? std::nextafter(f, std::numeric_limits<float>::infinity()) : f;
}

/// An Embree ray for [tmin, tmax] (float bounds rounded outwards) with no hit yet.
RTCRayHit rayHit(const Ray& ray) {
  RTCRayHit rh;
  rh.ray.org_x = float(ray.origin.x);
  rh.ray.org_y = float(ray.origin.y);
  rh.ray.org_z = float(ray.origin.z);
  rh.ray.tnear = std::max(0.0f, floatDown(ray.tmin));
  rh.ray.dir_x = float(ray.dir.x);
  rh.ray.dir_y = float(ray.dir.y);
  rh.ray.dir_z = float(ray.dir.z);
  rh.ray.time = 0;
  rh.ray.tfar = floatUp(ray.tmax);
  rh.ray.mask = 0xFFFFFFFFu;
  rh.ray.id = 0;
  rh.ray.flags = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  return rh;
}

}  // namespace

struct EmbreeScene::Impl {
  Mesh mesh;
  RTCScene scene = nullptr;
  mutable std::atomic<uint64_t> rays{0};

  Vec3 vertex(uint32_t prim, int k) const { return mesh.vertex(mesh.triangles[3 * size_t(prim) + size_t(k)]); }
};

namespace {

struct PointQueryData {
  const Mesh* mesh;
  Vec3 p;        // exact query point
  double slack;  // |p - float(p)|, added to the float culling radius
  double best;
  uint32_t prim = 0xffffffffu;  // nearest triangle so far
};

bool pointQueryCallback(RTCPointQueryFunctionArguments* args) {
  auto* q = static_cast<PointQueryData*>(args->userPtr);
  const uint32_t prim = args->primID;
  const uint32_t* tri = &q->mesh->triangles[3 * size_t(prim)];
  const Vec3 a = q->mesh->vertex(tri[0]), b = q->mesh->vertex(tri[1]), c = q->mesh->vertex(tri[2]);
  const double d = length(q->p - closestPointOnTriangle(q->p, a, b, c));
  if (d < q->best) {
    q->best = d;
    q->prim = prim;
    args->query->radius = floatUp(d + q->slack);
    return true;
  }
  return false;
}

}  // namespace

namespace {
std::atomic<uint64_t> g_scenes_built{0};
}  // namespace

uint64_t EmbreeScene::scenesBuilt() { return g_scenes_built.load(); }

EmbreeScene::EmbreeScene(const Mesh& mesh) : impl_(std::make_unique<Impl>()) {
  g_scenes_built.fetch_add(1);
  impl_->mesh = mesh;
  const Mesh& m = impl_->mesh;
  if (m.positions.size() % 3 != 0 || m.triangles.size() % 3 != 0)
    throw InputError("EmbreeScene: mesh arrays are not multiples of 3");
  const size_t nv = m.numVertices();
  for (uint32_t idx : m.triangles)
    if (idx >= nv)
      throw InputError("EmbreeScene: triangle index " + std::to_string(idx) + " out of range for " +
                       std::to_string(nv) + " vertices");

  impl_->scene = rtcNewScene(embreeDevice());
  checkDevice("EmbreeScene: rtcNewScene");
  try {
    build();
  } catch (...) {
    rtcReleaseScene(impl_->scene);
    impl_->scene = nullptr;
    throw;
  }
}

void EmbreeScene::build() {
  const Mesh& m = impl_->mesh;
  const size_t nv = m.numVertices(), nt = m.numTriangles();
  RTCDevice dev = embreeDevice();
  rtcSetSceneFlags(impl_->scene, RTC_SCENE_FLAG_ROBUST | RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION);
  rtcSetSceneBuildQuality(impl_->scene, RTC_BUILD_QUALITY_HIGH);
  if (nt > 0) {
    RTCGeometry geom = rtcNewGeometry(dev, RTC_GEOMETRY_TYPE_TRIANGLE);
    rtcSetGeometryBuildQuality(geom, RTC_BUILD_QUALITY_HIGH);
    auto* vb = static_cast<float*>(
        rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), nv));
    auto* ib = static_cast<unsigned*>(
        rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), nt));
    if (!vb || !ib) {
      rtcReleaseGeometry(geom);
      checkDevice("EmbreeScene: geometry buffers");
      throw std::runtime_error("EmbreeScene: cannot allocate geometry buffers");
    }
    std::memcpy(vb, m.positions.data(), m.positions.size() * sizeof(float));
    std::memcpy(ib, m.triangles.data(), m.triangles.size() * sizeof(unsigned));
    rtcCommitGeometry(geom);
    rtcAttachGeometry(impl_->scene, geom);
    rtcReleaseGeometry(geom);
  }
  rtcCommitScene(impl_->scene);
  checkDevice("EmbreeScene: building the BVH");
}

EmbreeScene::~EmbreeScene() {
  if (impl_ && impl_->scene) rtcReleaseScene(impl_->scene);
}

const Mesh& EmbreeScene::mesh() const { return impl_->mesh; }

uint64_t EmbreeScene::raysCast() const { return impl_->rays.load(std::memory_order_relaxed); }

EmbreeScene::Hit EmbreeScene::intersect(const Ray& ray) const {
  impl_->rays.fetch_add(1, std::memory_order_relaxed);
  Hit h;
  h.t = kInf;

  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  RTCRayHit rh = rayHit(ray);
  rtcIntersect1(impl_->scene, &ctx, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return h;

  // Embree chose the triangle; recompute the hit in double against its plane.
  h.hit = true;
  h.prim = rh.hit.primID;
  const Vec3 v0 = impl_->vertex(h.prim, 0), v1 = impl_->vertex(h.prim, 1), v2 = impl_->vertex(h.prim, 2);
  const Vec3 e1 = v1 - v0, e2 = v2 - v0;
  const Vec3 n = cross(e1, e2);
  const double nn = dot(n, n);
  const double denom = dot(n, ray.dir);
  h.t = double(rh.ray.tfar);
  if (std::fabs(denom) > 1e-9 * std::sqrt(nn) * length(ray.dir)) h.t = dot(n, v0 - ray.origin) / denom;
  h.p = ray.origin + ray.dir * h.t;
  h.ng = n / std::sqrt(nn);
  const Vec3 w = h.p - v0;
  h.u = dot(cross(w, e2), n) / nn;
  h.v = dot(cross(e1, w), n) / nn;
  return h;
}

double EmbreeScene::closestDistance(Vec3 p) const {
  uint32_t prim = 0;
  return closestDistance(p, kInf, prim);
}

double EmbreeScene::closestDistance(Vec3 p, double radius) const {
  uint32_t prim = 0;
  return closestDistance(p, radius, prim);
}

double EmbreeScene::closestDistance(Vec3 p, double radius, uint32_t& prim) const {
  if (impl_->mesh.empty()) return kInf;
  RTCPointQuery query;
  query.x = float(p.x);
  query.y = float(p.y);
  query.z = float(p.z);
  query.time = 0;
  const double slack = length(p - Vec3(query.x, query.y, query.z));
  query.radius = std::isfinite(radius) ? floatUp(radius + slack) : std::numeric_limits<float>::infinity();
  RTCPointQueryContext ctx;
  rtcInitPointQueryContext(&ctx);
  PointQueryData data{&impl_->mesh, p, slack, kInf};
  rtcPointQuery(impl_->scene, &query, &ctx, pointQueryCallback, &data);
  if (!(data.best <= radius)) return kInf;
  prim = data.prim;
  return data.best;
}

namespace {
struct CrossingContext {
  RTCIntersectContext ctx;  // first member: Embree passes &ctx back to the filter
  const Mesh* mesh;
  Vec3 dir;
  std::vector<uint32_t> prims;
  int sum = 0;
};

void crossingFilter(const RTCFilterFunctionNArguments* args) {
  auto* c = reinterpret_cast<CrossingContext*>(args->context);
  const uint32_t prim = RTCHitN_primID(args->hit, args->N, 0);
  args->valid[0] = 0;  // reject: keep traversing for every hit
  if (std::find(c->prims.begin(), c->prims.end(), prim) != c->prims.end()) return;  // spatial-split duplicates
  c->prims.push_back(prim);
  const uint32_t* t = &c->mesh->triangles[3 * size_t(prim)];
  const Vec3 a = c->mesh->vertex(t[0]), b = c->mesh->vertex(t[1]), d = c->mesh->vertex(t[2]);
  const double s = dot(cross(b - a, d - a), c->dir);
  if (s < 0) c->sum += 1;
  else if (s > 0) c->sum -= 1;
}
}  // namespace

int EmbreeScene::signedCrossings(const Ray& ray) const {
  impl_->rays.fetch_add(1, std::memory_order_relaxed);
  if (impl_->mesh.empty()) return 0;
  CrossingContext c;
  rtcInitIntersectContext(&c.ctx);
  c.ctx.filter = crossingFilter;
  c.mesh = &impl_->mesh;
  c.dir = ray.dir;
  RTCRayHit rh = rayHit(ray);
  rtcIntersect1(impl_->scene, &c.ctx, &rh);
  return c.sum;
}

Vec3 EmbreeScene::shadingNormal(const Hit& hit) const {
  const Mesh& m = impl_->mesh;
  if (!hit.hit) return {0, 0, 0};
  if (m.normals.size() == m.positions.size() && !m.normals.empty()) {
    const size_t t = 3 * size_t(hit.prim);
    const Vec3 n = m.normal(m.triangles[t]) * (1 - hit.u - hit.v) + m.normal(m.triangles[t + 1]) * hit.u +
                   m.normal(m.triangles[t + 2]) * hit.v;
    const double l = length(n);
    if (l > 0 && std::isfinite(l)) return n / l;
  }
  return hit.ng;
}

Image renderScene(const EmbreeScene& scene, const Camera& camera, const RenderOptions& opt, uint64_t* rays) {
  const int w = camera.width(), h = camera.height();
  Image img(w, h, true);
  const Vec3 light = normalize(opt.light_dir);
  const float inf = std::numeric_limits<float>::infinity();
  std::atomic<uint64_t> cast{0};
  tbb::parallel_for(tbb::blocked_range<int>(0, h), [&](const tbb::blocked_range<int>& rows) {
    uint64_t local = 0;
    for (int y = rows.begin(); y != rows.end(); ++y)
      for (int x = 0; x < w; ++x) {
        const Ray ray = camera.ray(x, y);
        const EmbreeScene::Hit hit = scene.intersect(ray);
        ++local;
        float* px = img.pixel(x, y);
        if (!hit.hit) {
          px[0] = float(opt.background.x);
          px[1] = float(opt.background.y);
          px[2] = float(opt.background.z);
          px[3] = 0.0f;
          px[4] = inf;
          continue;
        }
        // Thesis eq. 4.6 (§4.3.1, after Foley et al.): I' = Ia·ka + Ip·(kd·cosθ + ks·cosⁿα),
        // θ between the light direction L and the normal N, α between the reflection R of L
        // and the view vector V (Phong). Here Ia·ka = ambient, Ip·kd = diffuse, Ip·ks =
        // specular, n = shininess; the surface colour tints the ambient and diffuse terms
        // and the highlight is white. Depth cueing (eq. 4.5) is not applied (s0 = 1).
        const Vec3 V = -ray.dir;
        Vec3 N = scene.shadingNormal(hit);
        if (opt.two_sided && dot(hit.ng, V) < 0) N = -N;  // facing decided by the true surface
        const Vec3 L = opt.headlight ? V : light;
        const double cos_theta = std::max(0.0, dot(N, L));
        double spec = 0;
        if (cos_theta > 0 && opt.specular != 0) {
          const Vec3 R = N * (2 * dot(N, L)) - L;
          spec = std::pow(std::max(0.0, dot(R, V)), opt.shininess);
        }
        const double k = opt.ambient + opt.diffuse * cos_theta;
        px[0] = float(opt.colour.x * k + opt.specular * spec);
        px[1] = float(opt.colour.y * k + opt.specular * spec);
        px[2] = float(opt.colour.z * k + opt.specular * spec);
        px[3] = 1.0f;
        px[4] = float(hit.t);
      }
    cast.fetch_add(local, std::memory_order_relaxed);
  });
  if (rays) *rays = cast.load();
  return img;
}

Image renderMesh(const Mesh& mesh, const Camera& camera, const RenderOptions& opt, uint64_t* rays) {
  EmbreeScene scene(mesh);
  return renderScene(scene, camera, opt, rays);
}

}  // namespace voxlab::metrics
