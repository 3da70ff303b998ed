// soft.* stages (thesis §5.2–5.3): soft-object fields from a list of primitives, the merging
// droplets and the particle-system explosion. Each outputs a float volume with its analytic
// field (so metric.mesh_vs_analytic measures extracted surfaces against the exact field).
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <string>

#include "core/counters.h"
#include "core/error.h"
#include "core/sparse_reader.h"
#include "core/stage.h"
#include "soft/scenes.h"
#include "soft/soft_field.h"

namespace voxlab {
namespace {

using soft::Primitive;
using soft::PrimitiveKind;

std::vector<ParamSpec> coefficientParams() {
  return {pDouble("coef_a", -4.0 / 9.0, -1e6, 1e6, "", "Wyvill's a (r^6/R^6 term); the thesis's -0.444..."),
          pDouble("coef_b", 17.0 / 9.0, -1e6, 1e6, "", "Wyvill's b (r^4/R^4 term); the thesis's 1.888..."),
          pDouble("coef_c", -22.0 / 9.0, -1e6, 1e6, "",
                  "Wyvill's c (r^2/R^2 term); the thesis prints 2.444... without the sign C(R) = 0 needs"),
          pBool("verify", true,
                "also evaluate every primitive at every voxel (all pairs) and report the largest "
                "difference from the finite-radius sampling (direct_max_abs_diff) and its time"),
          pInt("time_repeats", 1, 1, 1000, "",
               "sample (and verify) this many times and report the fastest: the driver loads a dataset once per "
               "distinct parameters, so its timings are otherwise single measurements")};
}

const EnumNames<soft::BlobDistance>& blobExponentNames() {
  static const EnumNames<soft::BlobDistance> n = {{"distance", soft::BlobDistance::Distance},
                                                  {"squared", soft::BlobDistance::Squared}};
  return n;
}
/// What a particle's retention after a wall impact scales (soft.particles).
enum class RetentionOf { velocity, energy };
const EnumNames<RetentionOf>& retentionNames() {
  static const EnumNames<RetentionOf> n = {{"velocity", RetentionOf::velocity}, {"energy", RetentionOf::energy}};
  return n;
}
const EnumNames<PrimitiveKind>& particlePrimitiveNames() {
  static const EnumNames<PrimitiveKind> n = {{"soft", PrimitiveKind::Soft}, {"blob", PrimitiveKind::Blob}};
  return n;
}

soft::SoftCoefficients coefficientsOf(const Params& p) {
  return {p.getDouble("coef_a"), p.getDouble("coef_b"), p.getDouble("coef_c")};
}

/// What sampling a field did, and the field's size.
struct FieldReport : soft::SampleStats {
  uint64_t primitives = 0;
  uint64_t bytes = 0;  ///< memory of the output volume (dense array or sparse tree)
};

const CounterTable<FieldReport>& fieldCounters() {
  using S = soft::SampleStats;
  using R = const FieldReport&;
  static const CounterTable<FieldReport> t = {
      {"voxels", "number of voxels", &S::voxels},
      {"volume_bytes", "bytes of the volume in memory (dense: the array; storage sparse: the tree)",
       &FieldReport::bytes},
      {"primitives", "primitives in the field", &FieldReport::primitives},
      {"primitive_evaluations", "(voxel, primitive) contributions computed (soft objects only within R)",
       &S::primitive_evaluations},
      {"all_pairs_evaluations", "voxels x primitives: the cost without the finite radius", &S::all_pairs},
      {"evaluations_saved", "all_pairs_evaluations - primitive_evaluations",
       [](R r) { return double(r.all_pairs - r.primitive_evaluations); }},
      {"box_voxels", "voxels of the soft objects' bounding boxes (distance tests)", &S::box_voxels}};
  return t;
}
const std::vector<ColumnSpec> kFieldMetrics = {
    {"value_min", "smallest voxel value"},
    {"value_max", "largest voxel value"},
    {"saved_fraction", "evaluations_saved / all_pairs_evaluations"},
    {"direct_max_abs_diff", "largest |sampled - direct evaluation| over the voxels (verify: true; 0 expected)"},
};

StageInfo fieldInfo(std::string name, std::string doc, std::string thesis, std::vector<ParamSpec> params) {
  StageInfo i;
  i.name = std::move(name);
  i.doc = std::move(doc);
  i.thesis = std::move(thesis);
  i.params = std::move(params);
  for (auto& c : coefficientParams()) i.params.push_back(c);
  i.params.push_back(pEnum("storage", Storage::dense, storageParamNames(),
                           "dense: every voxel sampled; sparse (soft objects only: their support is bounded): only "
                           "the 8^3 blocks their radii reach, into an OpenVDB tree, the same values, 0 elsewhere"));
  i.outputs = {stored(Storage::either, {"volume", DataKind::Volume, false,
                                        "the sampled field (float), with its analytic field; sparse with storage: "
                                        "sparse"})};
  i.timings = {{"field_ms", "finite-radius sampling of the field (fastest of time_repeats)"},
               {"direct_ms", "all-pairs direct evaluation (verify: true; fastest of time_repeats)"}};
  i.counters = fieldCounters().columns();
  i.metrics = kFieldMetrics;
  return i;
}

/// The largest |sampled - direct evaluation| over the active voxels of a sparse field (every
/// other voxel is 0 by construction: outside every radius).
double sparseDirectDiff(const soft::SoftField& f, const SparseVolume& sv) {
  const SparseLeaves leaves(sv);
  const Vec3 org = sv.origin(), h = sv.spacing();
  std::vector<double> leaf_max(leaves.size(), 0.0);
  tbb::parallel_for(size_t(0), leaves.size(), [&](size_t q) {
    SparseLeafVoxels vox;
    leaves.activeVoxels(q, vox);
    for (size_t m = 0; m < vox.index.size(); ++m) {
      const auto& c = vox.index[m];
      const Vec3 p(org.x + double(c[0]) * h.x, org.y + double(c[1]) * h.y, org.z + double(c[2]) * h.z);
      leaf_max[q] = std::max(leaf_max[q], std::fabs(double(float(f.value(p))) - vox.value[m]));
    }
  });
  return leaf_max.empty() ? 0.0 : *std::max_element(leaf_max.begin(), leaf_max.end());
}

/// storage: sparse: samples into a tree, verifies at its active voxels, outputs it with its field.
void sampleSparseAndReport(StageContext& ctx, std::shared_ptr<const soft::SoftField> f, int64_t nx, int64_t ny,
                           int64_t nz, Vec3 spacing, Vec3 origin) {
  FieldReport st;
  st.primitives = f->primitives().size();
  const int64_t reps = ctx.params().getInt("time_repeats");
  std::unique_ptr<SparseVolume> sv;
  double best = 1e300;
  for (int64_t r = 0; r < reps; ++r) {
    Timer t;
    sv = std::make_unique<SparseVolume>(soft::sampleSoftFieldSparse(*f, nx, ny, nz, spacing, origin, &st));
    best = std::min(best, t.ms());
  }
  ctx.timing("field_ms", best);
  if (ctx.params().getBool("verify")) {
    Timer td;
    ctx.metric("direct_max_abs_diff", sparseDirectDiff(*f, *sv));
    ctx.timing("direct_ms", td.ms());
  }
  st.bytes = uint64_t(sv->bytes());
  fieldCounters().report(ctx, st);
  ctx.metric("saved_fraction",
             st.all_pairs ? double(st.all_pairs - st.primitive_evaluations) / double(st.all_pairs) : 0);
  auto [lo, hi] = sv->range();
  if (uint64_t(sv->activeVoxels()) < st.voxels) lo = std::min(lo, 0.0), hi = std::max(hi, 0.0);  // the background
  ctx.metric("value_min", lo);
  ctx.metric("value_max", hi);
  Item it;
  it.kind = DataKind::Volume;
  it.sparse = std::make_shared<const SparseVolume>(std::move(*sv));
  it.field = std::move(f);
  ctx.output("volume", std::move(it));
}

/// Samples the field, reports the shared columns and outputs the volume with its field.
void sampleAndReport(StageContext& ctx, std::shared_ptr<const soft::SoftField> f, int64_t nx, int64_t ny, int64_t nz,
                     Vec3 spacing, Vec3 origin) {
  if (ctx.params().getEnum("storage", storageParamNames()) == Storage::sparse)
    return sampleSparseAndReport(ctx, std::move(f), nx, ny, nz, spacing, origin);
  FieldReport st;
  st.primitives = f->primitives().size();
  const int64_t reps = ctx.params().getInt("time_repeats");
  Volume<float> vol;
  double best = 1e300;
  for (int64_t r = 0; r < reps; ++r) {
    Timer t;
    vol = soft::sampleSoftField(*f, nx, ny, nz, spacing, origin, &st);
    best = std::min(best, t.ms());
  }
  ctx.timing("field_ms", best);
  if (ctx.params().getBool("verify")) {
    Volume<float> ref;
    double best_d = 1e300;
    for (int64_t r = 0; r < reps; ++r) {
      Timer td;
      ref = soft::sampleDirect(*f, nx, ny, nz, spacing, origin);
      best_d = std::min(best_d, td.ms());
    }
    ctx.timing("direct_ms", best_d);
    double mx = 0;
    for (size_t i = 0; i < ref.values().size(); ++i)
      mx = std::max(mx, std::fabs(double(ref.values()[i]) - double(vol.values()[i])));
    ctx.metric("direct_max_abs_diff", mx);
  }
  st.bytes = vol.bytes();
  fieldCounters().report(ctx, st);
  ctx.metric("saved_fraction",
             st.all_pairs ? double(st.all_pairs - st.primitive_evaluations) / double(st.all_pairs) : 0);
  auto [lo, hi] = std::minmax_element(vol.values().begin(), vol.values().end());
  ctx.metric("value_min", *lo);
  ctx.metric("value_max", *hi);
  ctx.outputVolume("volume", AnyVolume(std::move(vol)), std::move(f));
}

std::array<int64_t, 3> dimsOf3(const Params& p) {
  auto d = p.getIntList("dims");
  if (d.size() != 3) throw InputError("dims: expected three sizes nx, ny, nz");
  return {d[0], d[1], d[2]};
}

Vec3 positiveSpacing(const Params& p) {
  Vec3 s = p.getVec3("spacing");
  if (!(s.x > 0 && s.y > 0 && s.z > 0)) throw InputError("spacing: must be positive in every axis");
  return s;
}

// --- soft.field ---------------------------------------------------------------------------

/// A per-primitive list: empty = the default for all, one value = the same for all, or n.
std::vector<double> perPrimitive(const Params& p, const std::string& name, size_t n, double def) {
  auto v = p.getDoubleList(name);
  if (v.empty()) return std::vector<double>(n, def);
  if (v.size() == 1) return std::vector<double>(n, v[0]);
  if (v.size() != n)
    throw InputError(name + ": expected 1 or " + std::to_string(n) + " values (one per centre), got " +
                     std::to_string(v.size()));
  return v;
}

class SoftFieldStage : public Stage {
 public:
  static StageInfo info() {
    return fieldInfo(
        "soft.field",
        "Field of a list of primitives sampled at the voxel centres: Blinn's blobs b exp(-a r) (eq. 5.1; "
        "blob_exponent: squared gives Blinn's Gaussian b exp(-a r^2)), Wyvill et al.'s soft objects b C(r) with "
        "radius of influence R, and superquadrics b exp(-a r_sq) with Barr's inside-outside function of exponents "
        "e1, e2. Soft objects are evaluated only at the voxels within R (the finite-radius saving, counted against "
        "all pairs); blobs and superquadrics everywhere. Lists hold one value per primitive, one value for all, or "
        "nothing for the default.",
        "§5.2.1",
        {lengthOf(3, pIntList("dims", {64, 64, 64}, 1, 1e5, "voxels", "nx, ny, nz")),
         positive(pVec3("spacing", {1, 1, 1}, "world units", "voxel spacing")),
         pVec3("origin", {0, 0, 0}, "world units", "world position of voxel (0, 0, 0)"),
         pDoubleList("centres", {20, 32, 32, 44, 32, 32}, "world units", "x, y, z of each primitive, flattened"),
         pStringList("kinds", {"soft"}, "per primitive: blob, soft or superquadric"),
         pDoubleList("strengths", {}, "", "b per primitive (default 1)"),
         pDoubleList("decays", {}, "1/world units", "a per blob / superquadric (default 0.1)"),
         pDoubleList("radii", {}, "world units", "R per soft object (default 20)"),
         pDoubleList("exponents", {}, "", "e1, e2 per superquadric, flattened (default 1, 1); or one pair for all"),
         pEnum("blob_exponent", soft::BlobDistance::Distance, blobExponentNames(),
               "Blinn blobs: exp(-a r) as eq. 5.1 prints it, or Blinn's Gaussian exp(-a r^2)")});
  }
  void run(StageContext& ctx) override {
    const Params& p = ctx.params();
    auto c = p.getDoubleList("centres");
    if (c.empty() || c.size() % 3) throw InputError("centres: expected x, y, z triples (at least one)");
    const size_t n = c.size() / 3;
    auto kinds = p.getStringList("kinds");
    if (kinds.size() != 1 && kinds.size() != n)
      throw InputError("kinds: expected 1 or " + std::to_string(n) + " kinds (one per centre), got " +
                       std::to_string(kinds.size()));
    auto b = perPrimitive(p, "strengths", n, 1.0);
    auto a = perPrimitive(p, "decays", n, 0.1);
    auto R = perPrimitive(p, "radii", n, 20.0);
    auto e = p.getDoubleList("exponents");
    if (!e.empty() && e.size() != 2 && e.size() != 2 * n)
      throw InputError("exponents: expected an e1, e2 pair for all or one per centre (" + std::to_string(2 * n) +
                       " values), got " + std::to_string(e.size()));
    std::vector<Primitive> prims(n);
    for (size_t i = 0; i < n; ++i) {
      Primitive& q = prims[i];
      q.kind = soft::parsePrimitiveKind(kinds.size() == 1 ? kinds[0] : kinds[i]);
      q.centre = {c[3 * i], c[3 * i + 1], c[3 * i + 2]};
      q.strength = b[i];
      q.decay = a[i];
      q.radius = R[i];
      if (e.size() == 2) {
        q.e1 = e[0];
        q.e2 = e[1];
      }
      if (e.size() == 2 * n) {
        q.e1 = e[2 * i];
        q.e2 = e[2 * i + 1];
      }
    }
    auto f = std::make_shared<const soft::SoftField>(std::move(prims), coefficientsOf(p),
                                                     p.getEnum("blob_exponent", blobExponentNames()));
    auto d = dimsOf3(p);
    sampleAndReport(ctx, f, d[0], d[1], d[2], positiveSpacing(p), p.getVec3("origin"));
  }
};
VOXLAB_REGISTER_STAGE(SoftFieldStage);

// --- soft.droplets ------------------------------------------------------------------------

class DropletsStage : public Stage {
 public:
  static StageInfo info() {
    StageInfo i = fieldInfo(
        "soft.droplets",
        "The two merging water droplets of §5.3.2: two Wyvill soft objects (R = 30) in a 40^3 field, their "
        "surfaces at tau = 0.5 first 10 voxels apart, centres closing linearly to coincide at the last of 100 "
        "frames; 'frame' selects the frame. The world spacing (default 2.5) is ours: at unit spacing two "
        "droplets of radius R/2 = 15 voxels do not fit 10 voxels apart in 40 voxels.",
        "§5.3.2",
        {pInt("size", 40, 2, 4096, "voxels", "voxels per axis of the cubic field"),
         pDouble("spacing", 2.5, 1e-6, 1e6, "world units", "world units per voxel"),
         pDouble("radius", 30, 1e-6, 1e6, "world units", "radius of influence R of both droplets"),
         pDouble("tau", 0.5, 1e-9, 1 - 1e-9, "", "iso-value the droplets are placed for (their isolated radius)"),
         pDouble("gap", 10, 0, 1e6, "voxels", "gap between the isolated droplets' surfaces at frame 0"),
         pInt("frames", 100, 2, 1e6, "", "frames of the animation"),
         pInt("frame", 0, 0, 1e6, "", "the frame to sample, 0 ... frames - 1")});
    i.metrics.push_back({"separation_world", "distance between the droplet centres"});
    return i;
  }
  void run(StageContext& ctx) override {
    const Params& p = ctx.params();
    soft::DropletSpec s;
    s.n = p.getInt("size");
    s.spacing = p.getDouble("spacing");
    s.radius = p.getDouble("radius");
    s.tau = p.getDouble("tau");
    s.gap_voxels = p.getDouble("gap");
    s.frames = int(p.getInt("frames"));
    s.coef = coefficientsOf(p);
    const int frame = int(p.getInt("frame"));
    auto f = std::make_shared<const soft::SoftField>(soft::dropletPrimitives(s, frame), s.coef);
    ctx.metric("separation_world", soft::dropletSeparation(s, frame));
    sampleAndReport(ctx, f, s.n, s.n, s.n, {s.spacing, s.spacing, s.spacing}, {0, 0, 0});
  }
};
VOXLAB_REGISTER_STAGE(DropletsStage);

// --- soft.particles -----------------------------------------------------------------------

class ParticlesStage : public Stage {
 public:
  static StageInfo info() {
    StageInfo i = fieldInfo(
        "soft.particles",
        "The explosion of §5.3.3: the particle system with the thesis's input file (50^3, border 5, 15 "
        "particles launched from the centre of the base at 30 +/- 10 and 60 +/- 10 degrees, equally spaced in "
        "azimuth, gravity -9.81, 8 s in 0.05 s steps, velocity retained on a bounce 1.0), exact parabolic "
        "motion with exact wall impacts, seeded; a blob centred on every particle at 'frame' (t = frame * dt). "
        "Blob: a Wyvill soft object of radius R (default 10: surface radius 5 = the border at tau = 0.5) or "
        "a Blinn blob.",
        "§5.3.3",
        {lengthOf(3, pIntList("dims", {50, 50, 50}, 2, 1e5, "voxels", "size of the volume data set")),
         pDouble("border", 5, 0, 1e6, "voxels", "size of the border: the walls the particles bounce off"),
         pInt("particles", 15, 1, 1e6, "", "number of particles"),
         pVec3("position", {0, 0, 5}, "voxels", "initial position: x, y from the centre, z absolute (= border)"),
         pVec3("position_variation", {0, 0, 0}, "voxels", "initial position variation per axis (+/-, uniform)"),
         pDouble("velocity", 30, 0, 1e6, "voxels/s", "initial speed"),
         pDouble("velocity_variation", 10, 0, 1e6, "voxels/s", "initial speed variation (+/-, uniform)"),
         pDouble("gravity", -9.81, -1e6, 1e6, "voxels/s^2", "acceleration along z"),
         pDouble("angle", 60, -90, 90, "deg", "launch angle above the horizontal"),
         pDouble("angle_variation", 10, 0, 90, "deg", "launch angle variation (+/-, uniform)"),
         pDouble("duration", 8, 0, 1e6, "s", "simulation time"),
         pDouble("dt", 0.05, 1e-6, 1e6, "s", "time step = frame interval"),
         pDouble("retention", 1.0, 0, 1, "", "fraction retained after hitting a wall"),
         pEnum("retention_of", RetentionOf::velocity, retentionNames(),
               "what the retention scales: speed (the input file) or kinetic energy (the text); equal at 1.0"),
         pInt("seed", 1, 0, 4294967295.0, "", "std::mt19937_64 seed of speeds, angles and positions"),
         pInt("frame", 0, 0, 1e7, "", "frame whose particles carry the blobs, 0 ... duration/dt"),
         pEnum("primitive", PrimitiveKind::Soft, particlePrimitiveNames(),
               "blob at each particle: Wyvill soft object or Blinn blob"),
         pDouble("radius", 10, 1e-6, 1e6, "voxels", "R of the soft objects"),
         pDouble("strength", 1, -1e6, 1e6, "", "b of every blob"),
         pDouble("decay", 0.1386, 1e-9, 1e6, "1/voxels", "a of the Blinn blobs (default ln 2 / 5: 1/2 at r = 5)"),
         pEnum("blob_exponent", soft::BlobDistance::Distance, blobExponentNames(),
               "Blinn blobs: exp(-a r) or exp(-a r^2)")});
    i.timings.insert(i.timings.begin(), ColumnSpec{"simulate_ms", "particle simulation up to the frame"});
    counters().appendTo(i.counters);
    i.metrics.push_back({"time_s", "simulated time of the frame"});
    i.metrics.push_back(
        {"energy_drift_max", "largest |E - E0| / |E0| of a particle up to this frame (E = v^2/2 - g z)"});
    i.metrics.push_back({"min_wall_clearance", "smallest distance of a particle to a wall at this frame, voxels"});
    return i;
  }
  /// The simulation up to the frame.
  struct Report {
    double particles, steps, bounces, bounces_total, particles_outside;
  };
  static const CounterTable<Report>& counters() {
    static const CounterTable<Report> t = {
        {"particles", "particles simulated", &Report::particles},
        {"steps", "time steps of the whole simulation (duration / dt)", &Report::steps},
        {"bounces", "wall impacts from the launch up to this frame", &Report::bounces},
        {"bounces_total", "wall impacts over the whole simulation", &Report::bounces_total},
        {"particles_outside", "particles outside the border box at any frame up to this one (0)",
         &Report::particles_outside}};
    return t;
  }
  void run(StageContext& ctx) override {
    const Params& p = ctx.params();
    soft::ParticleSpec s;
    auto d = dimsOf3(p);
    s.nx = d[0];
    s.ny = d[1];
    s.nz = d[2];
    s.border = p.getDouble("border");
    s.particles = int(p.getInt("particles"));
    s.position = p.getVec3("position");
    s.position_variation = p.getVec3("position_variation");
    s.velocity = p.getDouble("velocity");
    s.velocity_variation = p.getDouble("velocity_variation");
    s.gravity = p.getDouble("gravity");
    s.angle = p.getDouble("angle");
    s.angle_variation = p.getDouble("angle_variation");
    s.duration = p.getDouble("duration");
    s.dt = p.getDouble("dt");
    s.retention = p.getDouble("retention");
    s.retention_is_energy = p.getEnum("retention_of", retentionNames()) == RetentionOf::energy;
    s.seed = uint64_t(p.getInt("seed"));
    const int frame = int(p.getInt("frame"));
    Timer t;
    soft::ParticleRun run = soft::simulateParticles(s);
    ctx.timing("simulate_ms", t.ms());
    if (frame > run.frames)
      throw InputError("frame: " + std::to_string(frame) + " outside [0, " + std::to_string(run.frames) + "]");
    double drift = 0;
    uint64_t outside = 0;
    for (int f = 0; f <= frame; ++f)
      for (size_t i = 0; i < run.states[size_t(f)].size(); ++i) {
        const auto& q = run.states[size_t(f)][i];
        const double e0 = soft::particleEnergy(run.states[0][i], s.gravity);
        drift = std::max(drift, std::fabs(soft::particleEnergy(q, s.gravity) - e0) / std::max(std::fabs(e0), 1e-300));
        bool in = true;
        for (int a = 0; a < 3; ++a) in &= q.p[a] >= run.lo[a] && q.p[a] <= run.hi[a];
        outside += in ? 0 : 1;
      }
    double clearance = 1e300;
    std::vector<Primitive> prims;
    const PrimitiveKind kind = p.getEnum("primitive", particlePrimitiveNames());
    for (const auto& q : run.states[size_t(frame)]) {
      for (int a = 0; a < 3; ++a) clearance = std::min({clearance, q.p[a] - run.lo[a], run.hi[a] - q.p[a]});
      Primitive pr;
      pr.kind = kind;
      pr.centre = q.p;  // voxel coordinates = world (unit spacing, origin 0)
      pr.strength = p.getDouble("strength");
      pr.decay = p.getDouble("decay");
      pr.radius = p.getDouble("radius");
      prims.push_back(pr);
    }
    counters().report(ctx, {double(s.particles), double(run.frames), double(run.bounces[size_t(frame)]),
                            double(run.bounces.back()), double(outside)});
    ctx.metric("time_s", double(frame) * s.dt);
    ctx.metric("energy_drift_max", drift);
    ctx.metric("min_wall_clearance", clearance);
    auto f = std::make_shared<const soft::SoftField>(std::move(prims), coefficientsOf(p),
                                                     p.getEnum("blob_exponent", blobExponentNames()));
    sampleAndReport(ctx, f, s.nx, s.ny, s.nz, {1, 1, 1}, {0, 0, 0});
  }
};
VOXLAB_REGISTER_STAGE(ParticlesStage);

}  // namespace
}  // namespace voxlab
