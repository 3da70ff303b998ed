// source.* stages: volume readers (raw slice stacks, NRRD, NIfTI, VDB), the procedural fields
// with their exact functions, and the thesis's 8-bit pre-processing g (§2.5.2).
#include <cmath>
#include <map>
#include <sstream>

#include "core/counters.h"
#include "core/error.h"
#include "core/mesh.h"
#include "core/mesh_file.h"
#include "core/mesh_import.h"
#include "metrics/mesh_topology.h"
#include "core/stage.h"
#include "io/nifti_reader.h"
#include "io/nrrd_reader.h"
#include "io/orientation.h"
#include "io/raw_reader.h"
#include "io/vdb_io.h"
#include "sources/noise.h"
#include "sources/procedural.h"
#include "sources/quantise.h"

namespace voxlab {

// What this file takes from the metrics (voxlab::metrics).
using metrics::meshTopology;
using metrics::TopologyReport;
namespace {

/// The size of a loaded or generated volume, dense or sparse.
struct VolumeSize {
  double voxels, bytes;
};
const CounterTable<VolumeSize>& sourceCounters() {
  static const CounterTable<VolumeSize> t = {
      {"voxels", "number of voxels (of a sparse volume: its active voxels)", &VolumeSize::voxels},
      {"volume_bytes", "bytes of the volume in memory (of a sparse volume: its tree)", &VolumeSize::bytes}};
  return t;
}
const std::vector<ColumnSpec> kSourceMetrics = {
    {"value_min", "smallest voxel value"},
    {"value_max", "largest voxel value"},
};

const EnumNames<io::ReadOptions::NonFinite>& nonFiniteNames() {
  using N = io::ReadOptions::NonFinite;
  static const EnumNames<N> n = {{"error", N::error}, {"replace", N::replace}};
  return n;
}

/// The voxel types a raw file may hold, by their config names (voxelTypeName).
const EnumNames<VoxelType>& voxelTypeNames() {
  static const EnumNames<VoxelType> n = [] {
    EnumNames<VoxelType> v;
    for (VoxelType t : {VoxelType::u8, VoxelType::i16, VoxelType::u16, VoxelType::f32})
      v.emplace_back(voxelTypeName(t), t);
    return v;
  }();
  return n;
}

/// A raw file's byte order.
enum class Endian { little, big };
const EnumNames<Endian>& endianNames() {
  static const EnumNames<Endian> n = {{"little", Endian::little}, {"big", Endian::big}};
  return n;
}

std::vector<ParamSpec> nonFiniteParams() {
  return {
      pEnum("non_finite", io::ReadOptions::NonFinite::error, nonFiniteNames(),
            "NaN/Inf voxels: an error naming the first one, or replaced by 'replacement'"),
      pDouble("replacement", 0.0, -1e30, 1e30, "", "value substituted for NaN/Inf voxels when non_finite: replace")};
}

io::ReadOptions readOptions(const Params& p) {
  io::ReadOptions o;
  o.non_finite = p.getEnum("non_finite", nonFiniteNames());
  o.replacement = p.getDouble("replacement");
  return o;
}

StageInfo sourceInfo(std::string name, std::string doc, std::string thesis, std::vector<ParamSpec> params) {
  StageInfo i;
  i.name = std::move(name);
  i.doc = std::move(doc);
  i.thesis = std::move(thesis);
  i.params = std::move(params);
  i.outputs = {{"volume", DataKind::Volume, false, "the loaded or generated volume"}};
  i.counters = sourceCounters().columns();
  i.metrics = kSourceMetrics;
  return i;
}

/// Geometry columns of volumes read from files: the canonical index-to-world (io/orientation.h)
/// is origin + (i, j, k) * spacing, so these six numbers are the whole matrix.
const std::vector<ColumnSpec> kGeometryMetrics = {
    {"origin_x", "world x (LPS) of voxel (0, 0, 0) of the canonical volume"},
    {"origin_y", "world y (LPS) of voxel (0, 0, 0)"},
    {"origin_z", "world z (LPS) of voxel (0, 0, 0)"},
    {"spacing_x", "voxel spacing along x (world units)"},
    {"spacing_y", "voxel spacing along y"},
    {"spacing_z", "voxel spacing along z"},
};

/// A file source: the common columns plus the geometry, and a probe for `voxlab check`.
StageInfo fileSourceInfo(std::string name, std::string doc, std::vector<ParamSpec> params,
                         StageInfo::InputProbe probe) {
  StageInfo i = sourceInfo(std::move(name), std::move(doc), "", std::move(params));
  for (const auto& m : kGeometryMetrics) i.metrics.push_back(m);
  i.probe = probe;
  return i;
}

std::string triple(double a, double b, double c) {
  std::ostringstream os;
  os << a << ' ' << b << ' ' << c;
  return os.str();
}

/// What `voxlab check` and resolved.yaml record of a NRRD or NIfTI header.
std::map<std::string, std::string> headerFacts(const io::VolumeHeader& h) {
  const auto& o = h.orientation;
  return {{"dims", triple(double(h.dims[0]), double(h.dims[1]), double(h.dims[2]))},
          {"type", h.type},
          {"spacing", triple(o.spacing().x, o.spacing().y, o.spacing().z)},
          {"index_to_world", io::affineText(o.file)},
          {"canonical_index_to_world", io::affineText(o.canonical)}};
}

void report(StageContext& ctx, AnyVolume v, FieldPtr field = nullptr);

/// A volume read from a file: its geometry columns, then the common ones.
void reportFile(StageContext& ctx, AnyVolume v) {
  const Vec3 o = std::visit([](const auto& x) { return x.origin(); }, v);
  const Vec3 s = std::visit([](const auto& x) { return x.spacing(); }, v);
  const char* axes[3] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a) {
    ctx.metric(std::string("origin_") + axes[a], o[a]);
    ctx.metric(std::string("spacing_") + axes[a], s[a]);
  }
  report(ctx, std::move(v));
}

void report(StageContext& ctx, AnyVolume v, FieldPtr field) {
  auto [lo, hi] = rangeOf(v);
  auto d = dimsOf(v);
  sourceCounters().report(
      ctx, {double(d[0] * d[1] * d[2]), double(d[0] * d[1] * d[2] * int64_t(voxelTypeBytes(typeOf(v))))});
  ctx.metric("value_min", lo);
  ctx.metric("value_max", hi);
  ctx.outputVolume("volume", std::move(v), std::move(field));
}

Vec3 spacingOf(const Params& p) {
  Vec3 s = p.getVec3("spacing");
  if (!(s.x > 0 && s.y > 0 && s.z > 0)) throw InputError("spacing must be positive in every axis");
  return s;
}

// --- readers ----------------------------------------------------------------------------------

class RawSource : public Stage {
 public:
  static StageInfo info() {
    auto params = std::vector<ParamSpec>{
        pRequiredFile("path",
                      "raw file, or a printf slice pattern with one file per z slice (e.g. "
                      "../shared/data/volumes/cthead/CThead.%d)"),
        lengthOf(3, pIntList("dims", {}, 1, 1e6, "voxels", "nx, ny, nz")),
        pEnum("type", VoxelType::u8, voxelTypeNames(), "voxel type"),
        pEnum("endian", Endian::little, endianNames(), "byte order of the file (the UNC CThead is big)"),
        pInt("header_bytes", 0, 0, 1e12, "bytes", "bytes skipped at the start of each file"),
        pInt("slice_first", 1, -1e9, 1e9, "", "number of the first slice file (pattern paths)"),
        pInt("slice_step", 1, 1, 1e9, "", "step between slice file numbers (pattern paths)"),
        positive(pVec3("spacing", {1, 1, 1}, "world units", "voxel spacing x, y, z")),
        pVec3("origin", {0, 0, 0}, "world units", "world position of voxel (0, 0, 0)"),
    };
    params[1].required = true;
    params[1].def = std::monostate{};
    for (auto& p : nonFiniteParams()) params.push_back(p);
    StageInfo i =
        fileSourceInfo("source.raw",
                       "Raw volume: one file, or a stack of slice files named by a printf pattern (UNC CThead: "
                       "113 big-endian uint16 256x256 files). Every file's size is checked against dims, type "
                       "and header before reading. World frame: LPS, index axes along +x, +y, +z.",
                       params, &probe);
    i.thesis = "§2.6 data sets";
    return i;
  }
  static std::map<std::string, std::string> probe(const Params& p) {
    const io::RawOptions o = options(p);
    io::probeRaw(o);
    io::Affine a;  // raw data is stored canonically: index axes along +x, +y, +z
    for (int r = 0; r < 3; ++r) a.m[size_t(r)][size_t(r)] = o.spacing[r], a.m[size_t(r)][3] = o.origin[r];
    const std::string m = io::affineText(a);
    return {{"dims", triple(double(o.nx), double(o.ny), double(o.nz))},
            {"type", voxelTypeName(o.type)},
            {"spacing", triple(o.spacing.x, o.spacing.y, o.spacing.z)},
            {"index_to_world", m},
            {"canonical_index_to_world", m}};
  }
  static io::RawOptions options(const Params& p) {
    io::RawOptions o;
    o.path = p.getString("path");
    auto dims = p.getIntList("dims");
    if (dims.size() != 3) throw InputError("source.raw: dims must list three sizes nx, ny, nz");
    o.nx = dims[0];
    o.ny = dims[1];
    o.nz = dims[2];
    o.type = p.getEnum("type", voxelTypeNames());
    o.big_endian = p.getEnum("endian", endianNames()) == Endian::big;
    o.header_bytes = p.getInt("header_bytes");
    o.slice_first = int(p.getInt("slice_first"));
    o.slice_step = int(p.getInt("slice_step"));
    o.spacing = spacingOf(p);
    o.origin = p.getVec3("origin");
    o.read = readOptions(p);
    return o;
  }
  void run(StageContext& ctx) override { reportFile(ctx, io::readRaw(options(ctx.params()))); }
};
VOXLAB_REGISTER_STAGE(RawSource);

class NrrdSource : public Stage {
 public:
  static StageInfo info() {
    auto params = std::vector<ParamSpec>{pRequiredFile(
        "path", ".nrrd (attached header) or .nhdr (detached; data file: NAME, pattern min max step, or LIST)")};
    for (auto& p : nonFiniteParams()) params.push_back(p);
    return fileSourceInfo("source.nrrd",
                          "NRRD volume: attached or detached header, multi-file data, raw or gzip encoding. 'space "
                          "directions' (else 'spacings') and 'space origin', converted from the file's 'space' into "
                          "LPS; flipped or permuted axes are reordered into the canonical frame (i, j, k along +x, +y, "
                          "+z), oblique directions refused.",
                          params, [](const Params& p) { return headerFacts(io::probeNrrd(p.getString("path"))); });
  }
  void run(StageContext& ctx) override {
    reportFile(ctx, io::readNrrd(ctx.params().getString("path"), readOptions(ctx.params())));
  }
};
VOXLAB_REGISTER_STAGE(NrrdSource);

class NiftiSource : public Stage {
 public:
  static StageInfo info() {
    auto params = std::vector<ParamSpec>{pRequiredFile("path", ".nii or .nii.gz file")};
    for (auto& p : nonFiniteParams()) params.push_back(p);
    return fileSourceInfo("source.nifti",
                          "NIfTI-1 or NIfTI-2 volume (.nii, .nii.gz), either byte order, header read by niftilib; "
                          "index-to-world from the sform (sform_code > 0), else the qform, else pixdim, converted from "
                          "RAS into LPS; flipped or permuted axes reordered into the canonical frame, oblique "
                          "transforms refused; scl_slope/scl_inter applied (converting to float).",
                          params, [](const Params& p) { return headerFacts(io::probeNifti(p.getString("path"))); });
  }
  void run(StageContext& ctx) override {
    reportFile(ctx, io::readNifti(ctx.params().getString("path"), readOptions(ctx.params())));
  }
};
VOXLAB_REGISTER_STAGE(NiftiSource);

class VdbSource : public Stage {
 public:
  static StageInfo info() {
    StageInfo i = fileSourceInfo(
        "source.vdb",
        "OpenVDB FloatGrid read as it is stored: a sparse volume (the tree, its transform and background; no "
        "dense copy). Stages that read dense volumes get the active-voxel bounding box densified by the driver "
        "(reported in their densify_ms / densify_bytes columns). voxels and volume_bytes count the active voxels "
        "and the tree's memory; origin_* is the world position of the active box's minimum corner (the densified "
        "volume's origin).",
        {pRequiredFile("path", ".vdb file"), pString("grid", "", "grid name; empty = the first FloatGrid")}, &probe);
    i.outputs = {stored(Storage::sparse, {"volume", DataKind::Volume, false, "the grid, sparse"})};
    return i;
  }
  static std::map<std::string, std::string> probe(const Params& p) {
    const std::string path = p.getString("path"), grid = p.getString("grid");
    std::string names;
    for (const auto& g : io::listVdbGrids(path)) {
      if (g.is_float && (grid.empty() || g.name == grid)) return {{"grid", g.name}, {"type", "float"}};
      names += (names.empty() ? "" : ", ") + g.name + " (" + g.type + ")";
    }
    throw InputError(path + ": no FloatGrid" + (grid.empty() ? std::string() : " named '" + grid + "'") +
                     " (grids: " + (names.empty() ? "none" : names) + ")");
  }
  void run(StageContext& ctx) override {
    SparseVolume v = io::readSparseVdb(ctx.params().getString("path"), ctx.params().getString("grid"));
    const auto [lo, hi] = v.range();
    Index3 blo, bhi;
    v.activeBounds(blo, bhi);
    const Vec3 s = v.spacing(), o = v.origin();
    const char* axes[3] = {"x", "y", "z"};
    for (int a = 0; a < 3; ++a) {
      ctx.metric(std::string("origin_") + axes[a], o[a] + double(blo[size_t(a)]) * s[a]);
      ctx.metric(std::string("spacing_") + axes[a], s[a]);
    }
    sourceCounters().report(ctx, {double(v.activeVoxels()), double(v.bytes())});
    ctx.metric("value_min", lo);
    ctx.metric("value_max", hi);
    ctx.outputSparse("volume", std::move(v));
  }
};
VOXLAB_REGISTER_STAGE(VdbSource);

// --- procedural ---------------------------------------------------------------------------

std::vector<ParamSpec> gridParams(int64_t n) {
  return {lengthOf(3, pIntList("dims", {n, n, n}, 2, 4096, "voxels", "grid size nx, ny, nz")),
          positive(pVec3("spacing", {1, 1, 1}, "world units", "voxel spacing")),
          pVec3("origin", {0, 0, 0}, "world units", "world position of voxel (0, 0, 0)")};
}

sources::ProceduralSpec gridSpec(const Params& p, const std::string& kind) {
  sources::ProceduralSpec s;
  s.kind = kind;
  auto d = p.getIntList("dims");
  if (d.size() != 3) throw InputError("dims must list three sizes nx, ny, nz");
  s.nx = d[0];
  s.ny = d[1];
  s.nz = d[2];
  s.spacing = spacingOf(p);
  s.origin = p.getVec3("origin");
  return s;
}

double opt(const Params& p, const std::string& n) {
  return p.has(n) ? p.getDouble(n) : sources::ProceduralSpec::kUnset;
}

template <class Derived>
class ProceduralSource : public Stage {
 public:
  void run(StageContext& ctx) override {
    sources::ProceduralSpec spec = Derived::spec(ctx.params());
    FieldPtr f = sources::makeField(spec);
    Volume<float> v = sources::sampleField(*f, spec);
    report(ctx, AnyVolume(std::move(v)), f);
  }
  static StageInfo make(const char* name, const char* doc, const char* thesis, std::vector<ParamSpec> extra,
                        int64_t n) {
    auto params = gridParams(n);
    for (auto& e : extra) params.push_back(e);
    return sourceInfo(name, doc, thesis, params);
  }
};

#define VOXLAB_CENTRE_PARAM \
  pVec3("centre", {std::nan(""), std::nan(""), std::nan("")}, "world units", "centre; NaN = the grid centre")

class SphereSource : public ProceduralSource<SphereSource> {
 public:
  static StageInfo info() {
    return make("source.sphere",
                "Sphere as a signed distance field f = R - |p - c| (inside positive, world units); the exact "
                "surface distance is known for every threshold.",
                "§2.6 (sphere data set)",
                {VOXLAB_CENTRE_PARAM,
                 pDoubleOpt("radius", 0, 1e9, "world units", "radius R; unset = 0.35 x the smallest extent")},
                64);
  }
  static sources::ProceduralSpec spec(const Params& p) {
    auto s = gridSpec(p, "sphere");
    s.centre = p.getVec3("centre");
    s.radius = opt(p, "radius");
    return s;
  }
};
VOXLAB_REGISTER_STAGE(SphereSource);

class CubeSource : public ProceduralSource<CubeSource> {
 public:
  static StageInfo info() {
    return make("source.cube",
                "Axis-aligned cube as the negated exact box distance (inside positive); tau > 0 gives a smaller cube, "
                "tau < 0 a rounded one; exact surface distance.",
                "§2.6 (cube data set)",
                {VOXLAB_CENTRE_PARAM,
                 pDoubleOpt("half_size", 0, 1e9, "world units", "half edge; unset = 0.3 x the smallest extent")},
                64);
  }
  static sources::ProceduralSpec spec(const Params& p) {
    auto s = gridSpec(p, "cube");
    s.centre = p.getVec3("centre");
    s.half_size = opt(p, "half_size");
    return s;
  }
};
VOXLAB_REGISTER_STAGE(CubeSource);

class TorusSource : public ProceduralSource<TorusSource> {
 public:
  static StageInfo info() {
    return make("source.torus",
                "Torus about the z axis, f = r - sqrt((sqrt(x^2+y^2) - R)^2 + z^2) (inside positive); genus 1, "
                "Euler characteristic 0; exact surface distance.",
                "",
                {VOXLAB_CENTRE_PARAM,
                 pDoubleOpt("major_radius", 0, 1e9, "world units", "core radius R; unset = 0.25 x the smallest extent"),
                 pDoubleOpt("minor_radius", 0, 1e9, "world units", "tube radius r; unset = 0.1 x the smallest extent")},
                64);
  }
  static sources::ProceduralSpec spec(const Params& p) {
    auto s = gridSpec(p, "torus");
    s.centre = p.getVec3("centre");
    s.major_radius = opt(p, "major_radius");
    s.minor_radius = opt(p, "minor_radius");
    return s;
  }
};
VOXLAB_REGISTER_STAGE(TorusSource);

class HydrogenSource : public ProceduralSource<HydrogenSource> {
 public:
  static StageInfo info() {
    return make(
        "source.hydrogen",
        "Hydrogen-atom orbital probability density |psi_nlm|^2 normalised to a peak of 1 (like the AVS "
        "'hydrogen' data set of the thesis); surface distance by Newton projection.",
        "§2.6, §3.6 (hydrogen data set)",
        {VOXLAB_CENTRE_PARAM, pEnum("orbital", "3dz2", {"1s", "2pz", "3dz2"}, "orbital"),
         pDoubleOpt("bohr", 0, 1e9, "world units", "Bohr radius a0; unset = L/(2k), k = 3, 10, 20 for 1s, 2pz, 3dz2")},
        64);
  }
  static sources::ProceduralSpec spec(const Params& p) {
    auto s = gridSpec(p, "hydrogen");
    s.centre = p.getVec3("centre");
    s.orbital = p.getString("orbital");
    s.bohr = opt(p, "bohr");
    return s;
  }
};
VOXLAB_REGISTER_STAGE(HydrogenSource);

class MarschnerLobbSource : public ProceduralSource<MarschnerLobbSource> {
 public:
  static StageInfo info() {
    return make(
        "source.marschner_lobb",
        "Marschner-Lobb reconstruction test signal over [-1, 1]^3 mapped onto the grid (standard 41^3), "
        "values in [0, 1]; exact gradient.",
        "", {pDouble("fm", 6.0, 0, 1e3, "", "modulation frequency f_M"), pDouble("alpha", 0.25, 0, 1e3, "", "alpha")},
        41);
  }
  static sources::ProceduralSpec spec(const Params& p) {
    auto s = gridSpec(p, "marschner_lobb");
    s.ml_fm = p.getDouble("fm");
    s.ml_alpha = p.getDouble("alpha");
    return s;
  }
};
VOXLAB_REGISTER_STAGE(MarschnerLobbSource);

class BlobsSource : public ProceduralSource<BlobsSource> {
 public:
  static StageInfo info() {
    return make("source.blobs",
                "Blinn blobs D(p) = sum b_i exp(-a_i |p - c_i|^2). Without centres: two blobs at C -/+ (0.15 L, 0, 0) "
                "that merge into a peanut at tau = 0.5.",
                "§5.2.1",
                {pDoubleList("centres", {}, "world units", "x, y, z of each blob, flattened; empty = the default pair"),
                 pDoubleList("strengths", {}, "", "b_i per blob (default 1)"),
                 pDoubleList("decays", {}, "1/world units^2", "a_i per blob (default ln 2 / (0.2 L)^2)")},
                64);
  }
  static sources::ProceduralSpec spec(const Params& p) {
    auto s = gridSpec(p, "blobs");
    auto c = p.getDoubleList("centres");
    auto b = p.getDoubleList("strengths");
    auto a = p.getDoubleList("decays");
    if (c.size() % 3) throw InputError("source.blobs: centres must hold x, y, z triples");
    size_t n = c.size() / 3;
    if ((!b.empty() && b.size() != n) || (!a.empty() && a.size() != n))
      throw InputError("source.blobs: strengths and decays need one value per centre");
    if (n && a.empty()) {
      auto d = sources::withDefaults(s);
      a.assign(n, d.blobs.empty() ? 1.0 : d.blobs[0].decay);
    }
    for (size_t i = 0; i < n; ++i) {
      sources::Blob bl;
      bl.centre = {c[3 * i], c[3 * i + 1], c[3 * i + 2]};
      bl.strength = b.empty() ? 1.0 : b[i];
      bl.decay = a[i];
      s.blobs.push_back(bl);
    }
    return s;
  }
};
VOXLAB_REGISTER_STAGE(BlobsSource);

class NoiseSource : public Stage {
 public:
  static StageInfo info() {
    auto params = gridParams(32);
    params.push_back(pInt("seed", 1, 0, 4294967295.0, "", "std::mt19937 seed"));
    params.push_back(pInt("upsample", 1, 1, 1024, "voxels",
                          "1 = white noise; u > 1 = noise on a grid u times coarser, "
                          "trilinearly upsampled (features about u voxels wide)"));
    return sourceInfo("source.noise",
                      "Deterministic uniform noise in [0, 1) (float), white or trilinearly upsampled: saddle-heavy "
                      "data for testing ambiguity handling and topology. No analytic surface.",
                      "§2.2.4", params);
  }
  void run(StageContext& ctx) override {
    const Params& p = ctx.params();
    auto d = p.getIntList("dims");
    if (d.size() != 3) throw InputError("dims must list three sizes nx, ny, nz");
    Volume<float> v = sources::noiseVolume(d[0], d[1], d[2], uint32_t(p.getInt("seed")), int(p.getInt("upsample")),
                                           spacingOf(p), p.getVec3("origin"));
    report(ctx, AnyVolume(std::move(v)));
  }
};
VOXLAB_REGISTER_STAGE(NoiseSource);

// --- pre-processing ----------------------------------------------------------------------------

class QuantiseSource : public Stage {
 public:
  static StageInfo info() {
    StageInfo i = sourceInfo(
        "source.quantise",
        "The thesis's pre-processing g: [r, s] -> {0..255}, linear with rounding and clamping, to make 8-bit data "
        "from 12-bit or float volumes. The analytic field, if any, is mapped the same way.",
        "§2.5.2",
        {pDoubleOpt("r", -1e30, 1e30, "", "value mapped to 0; unset = the data minimum"),
         pDoubleOpt("s", -1e30, 1e30, "", "value mapped to 255; unset = the data maximum")});
    i.inputs = {{"volume", DataKind::Volume, false, "volume to quantise"}};
    return i;
  }
  void run(StageContext& ctx) override {
    const Params& p = ctx.params();
    double r = p.has("r") ? p.getDouble("r") : std::nan(""), s = p.has("s") ? p.getDouble("s") : std::nan("");
    sources::QuantiseMap map;
    Volume<uint8_t> q = sources::quantise(ctx.volume(), r, s, &map);
    FieldPtr f = ctx.input("volume").field;
    report(ctx, AnyVolume(std::move(q)), f ? sources::quantiseField(f, map) : nullptr);
  }
};
VOXLAB_REGISTER_STAGE(QuantiseSource);

// --- meshes -----------------------------------------------------------------------------------

class MeshSource : public Stage {
 public:
  static StageInfo info() {
    StageInfo i;
    i.name = "source.mesh";
    i.doc =
        "Triangle mesh from a file (PLY, OBJ, OFF, STL parsed by OpenMesh) as the file stores it: the indexed "
        "list unchanged (non-manifold vertices not split, duplicate and degenerate faces kept and counted, "
        "with a warning; polygons fanned from their first vertex), optionally "
        "scaled about the origin and then translated: the input of the voxeliser, the contour slicer and "
        "the mesh metrics (ground truth for reconstructions).";
    i.thesis = "§5.4, §6.13";
    i.params = {pRequiredFile("path", "mesh file, e.g. ../shared/data/meshes/femur.off"),
                pDouble("scale", 1.0, 1e-12, 1e12, "", "uniform scale applied to every vertex (about the origin)"),
                pVec3("translate", {0, 0, 0}, "world units", "offset added after scaling")};
    i.outputs = {{"mesh", DataKind::Mesh, false, "the mesh in world coordinates"}};
    i.probe = [](const Params& p) -> std::map<std::string, std::string> {
      // voxlab check: the file exists, its text coordinates are finite, an ASCII OFF's faces
      // name existing vertices and a PLY header is complete (the importer's own pre-read checks).
      checkMeshFileBeforeRead(p.getString("path"));
      return {};
    };
    i.counters = counters().columns();
    return i;
  }
  struct Report {
    const MeshFileCounts& fc;
    const TopologyReport& topo;
  };
  static const CounterTable<Report>& counters() {
    using R = const Report&;
    static const CounterTable<Report> t = {
        {"vertices", "vertices as stored in the file", [](R r) { return double(r.fc.vertices); }},
        {"faces", "faces (polygons) as stored in the file", [](R r) { return double(r.fc.faces); }},
        {"triangles", "triangles after fanning the polygons", [](R r) { return double(r.fc.triangles); }},
        {"duplicate_faces", "triangles repeating the vertex set of an earlier one",
         [](R r) { return double(r.topo.duplicate_triangles); }},
        {"degenerate_faces", "triangles with a repeated vertex index",
         [](R r) { return double(r.topo.degenerate_triangles); }}};
    return t;
  }
  void run(StageContext& ctx) override {
    const Params& p = ctx.params();
    MeshFileCounts fc;
    Mesh m = readMeshFile(p.getString("path"), &fc);
    const TopologyReport topo = meshTopology(m);
    if (topo.duplicate_triangles || topo.degenerate_triangles)
      ctx.warn(std::to_string(topo.duplicate_triangles) + " duplicate and " +
               std::to_string(topo.degenerate_triangles) + " degenerate triangles kept as stored");
    double sc = p.getDouble("scale");
    Vec3 t = p.getVec3("translate");
    if (sc != 1.0 || t != Vec3{0, 0, 0}) {
      for (size_t v = 0; v < m.numVertices(); ++v)
        for (int a = 0; a < 3; ++a) m.positions[3 * v + a] = float(m.positions[3 * v + a] * sc + t[a]);
    }
    counters().report(ctx, {fc, topo});
    ctx.outputMesh("mesh", std::move(m));
  }
};
VOXLAB_REGISTER_STAGE(MeshSource);

}  // namespace
}  // namespace voxlab
