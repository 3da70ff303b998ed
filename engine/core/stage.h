// Named stages and their static registry (LLVM Registry.h style intrusive list). A stage is
// the thin adapter between the driver and one algorithm: it declares its parameters, ports and
// result columns, reads its params, calls the algorithm and reports counters and metrics.
#pragma once

#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/field.h"
#include "core/params.h"
#include "core/volume.h"

namespace voxlab {

class Mesh;
class Image;
class SparseVolume;
struct ContourStack;

enum class DataKind { Volume, Field, Mesh, Image, Contours };
const char* dataKindName(DataKind k);

/// @brief One piece of data flowing between stages. `id` identifies its provenance (the chain
/// of stages and parameters that made it) so equal inputs can share cached build results.
struct Item {
  DataKind kind = DataKind::Volume;
  std::string id;
  std::shared_ptr<const AnyVolume> volume;
  std::shared_ptr<const SparseVolume> sparse;  ///< a Volume item stored sparse (then `volume` is null)
  FieldPtr field;
  std::shared_ptr<const Mesh> mesh;
  std::shared_ptr<const Image> image;
  std::shared_ptr<const ContourStack> contours;  ///< planar contour slices (core/contours.h)
  /// Scalars describing the item, e.g. a mesh's "threshold" (the iso-value it was cut at).
  std::map<std::string, double> attrs;
};

/// How a volume port stores its data. An input declares what the stage reads: a dense-only
/// input gets a sparse item densified by the driver (and the conversion's time and bytes in the
/// step's `densify_ms` / `densify_bytes` columns); a sparse-only input gets a dense item
/// sparsified. An output declares what the stage produces.
enum class Storage { dense, sparse, either };
const char* storageName(Storage s);
/// The choices of a producer's `storage` parameter (vox.distance, contour.field): its volume
/// output dense, or sparse without ever a dense volume.
const EnumNames<Storage>& storageParamNames();

/// An input or output port. An input the config does not name binds the latest item of its
/// kind when the port is required or documents that default (`binds_latest`); any other
/// optional input stays unconnected unless named.
struct PortSpec {
  PortSpec(std::string name_, DataKind kind_, bool optional_ = false, std::string doc_ = "", bool binds_latest_ = false,
           std::string required_when_ = "")
      : name(std::move(name_)),
        kind(kind_),
        optional(optional_),
        doc(std::move(doc_)),
        binds_latest(binds_latest_),
        required_when(std::move(required_when_)) {}
  std::string name;
  DataKind kind;
  bool optional = false;
  std::string doc;
  bool binds_latest = false;         ///< optional input whose documented default is the latest item of its kind
  std::string required_when;         ///< "param=value": the optional input is required when this mode is chosen
                                     ///< (and must then be named unless binds_latest)
  Storage storage = Storage::dense;  ///< volume ports: dense, sparse or either (see Storage)

  /// Whether the input must be connected for a step with these parameters.
  bool requiredBy(const Params& p) const;
  /// Whether the input, when the config does not name it, binds the latest item of its kind.
  bool bindsUnnamed() const { return !optional || binds_latest; }
};

/// A volume port with the given storage, e.g. stored(Storage::either, {"volume", DataKind::Volume}).
inline PortSpec stored(Storage s, PortSpec p) {
  p.storage = s;
  return p;
}

/// A result column a stage reports: "<label>.<name>" in the CSVs.
struct ColumnSpec {
  std::string name;  ///< timings end in _ms, sizes in _bytes
  std::string doc;
  /// Relative tolerance `voxlab compare` allows between two runs (0: must be equal). Only for
  /// values that legitimately differ in the last digits across CPUs or libraries.
  double tolerance = 0;
};

struct StageInfo {
  std::string name;    ///< family.method
  std::string doc;     ///< one paragraph
  std::string thesis;  ///< section it implements, e.g. "§2.2.3"
  /// Repository path of the file that registers it, e.g. "engine/stages/dsr_stages.cpp" (set by
  /// the registry from VOXLAB_REGISTER_STAGE's __FILE__), so a stage name leads to its code.
  std::string source;
  std::vector<ParamSpec> params;
  std::vector<PortSpec> inputs;
  std::vector<PortSpec> outputs;
  std::vector<ColumnSpec> timings;
  std::vector<ColumnSpec> counters;
  std::vector<ColumnSpec> metrics;
  /// True when the stage overrides Stage::build (an acceleration structure built once per
  /// build point); the driver then reports "<label>.build_ms".
  bool builds = false;
  /// Checks the files a step with these params would read, without reading their data
  /// (`voxlab check`): throws InputError naming the problem; returns what the headers say
  /// (e.g. "dims", "type", "index_to_world"), recorded in resolved.yaml. Null: nothing to check.
  using InputProbe = std::map<std::string, std::string> (*)(const Params&);
  InputProbe probe = nullptr;

  std::string family() const { return name.substr(0, name.find('.')); }
  const ParamSpec* param(const std::string& n) const;
  const PortSpec* input(const std::string& n) const;
  const PortSpec* output(const std::string& n) const;
  /// The first output holding a volume, mesh or contours (in declaration order): what a dataset
  /// made by this stage is; null when it has none.
  const PortSpec* datasetOutput() const;
};

/// @brief What a stage sees while it runs: its params, inputs, and where results go.
class StageContext {
 public:
  StageContext(const StageInfo& info, const Params& params) : info_(info), params_(params) {}

  const Params& params() const { return params_; }
  const StageInfo& info() const { return info_; }

  bool hasInput(const std::string& port) const { return inputs_.count(port) > 0; }
  const Item& input(const std::string& port) const;
  const AnyVolume& volume(const std::string& port = "volume") const;
  /// The sparse volume of an input that holds one (Storage::sparse or either ports).
  const SparseVolume& sparse(const std::string& port = "volume") const;
  bool isSparse(const std::string& port = "volume") const;
  const Mesh& mesh(const std::string& port = "mesh") const;
  const Image& image(const std::string& port = "image") const;
  const ContourStack& contours(const std::string& port = "contours") const;
  /// The analytic field behind an input volume, or null when it has none.
  FieldPtr field(const std::string& port = "field") const;

  void setInput(const std::string& port, Item item) { inputs_[port] = std::move(item); }
  void output(const std::string& port, Item item);
  void outputVolume(const std::string& port, AnyVolume v, FieldPtr field = nullptr);
  void outputSparse(const std::string& port, SparseVolume v);
  void outputMesh(const std::string& port, Mesh m, std::map<std::string, double> attrs = {});
  void outputImage(const std::string& port, Image img);
  void outputContours(const std::string& port, ContourStack c, std::map<std::string, double> attrs = {});
  const std::map<std::string, Item>& outputs() const { return outputs_; }

  /// Deterministic work counters (the test oracle) and accuracy metrics.
  void counter(const std::string& name, double value);
  void metric(const std::string& name, double value);
  void timing(const std::string& name, double ms);
  /// A diagnostic's time (a brute-force check, a reference render): reported in its own
  /// column `name` and left out of the stage's `<label>.time_ms`.
  void diagnostic(const std::string& name, double ms) {
    timing(name, ms);
    diagnostic_ms_ += ms;
  }
  double diagnosticMs() const { return diagnostic_ms_; }
  void warn(const std::string& message) { warnings_.push_back(message); }
  const std::map<std::string, double>& counters() const { return counters_; }
  const std::map<std::string, double>& metrics() const { return metrics_; }
  const std::map<std::string, double>& timings() const { return timings_; }
  const std::vector<std::string>& warnings() const { return warnings_; }

  /// Result of the stage's build phase for these build parameters (see Stage::build); stages
  /// read it typed through BuildingStage.
  const std::shared_ptr<const void>& built() const { return built_; }
  void setBuilt(std::shared_ptr<const void> b) { built_ = std::move(b); }

 private:
  const StageInfo& info_;
  const Params& params_;
  std::map<std::string, Item> inputs_;
  std::map<std::string, Item> outputs_;
  std::map<std::string, double> counters_, metrics_, timings_;
  double diagnostic_ms_ = 0;
  std::vector<std::string> warnings_;
  std::shared_ptr<const void> built_;
};

/// @brief A stage implementation. Stages with an acceleration structure override build():
/// the driver calls it once per distinct set of build (non-query) parameters and inputs,
/// and then run() for every query point with ctx.built() set.
class Stage {
 public:
  virtual ~Stage() = default;
  virtual std::shared_ptr<const void> build(StageContext& ctx) { return nullptr; }
  virtual void run(StageContext& ctx) = 0;
};

/// The part of a BuildingStage that does not depend on its build result's type.
class BuildingStageBase : public Stage {};

/// @brief A stage with a build phase whose result is a B: buildOnce() makes it once per build
/// point, runWith() receives it for every query point. build() and run() are the only places a
/// B becomes untyped and typed again, so a stage cannot read its build result as another type.
template <class B>
class BuildingStage : public BuildingStageBase {
 public:
  using Built = B;
  virtual std::shared_ptr<const B> buildOnce(StageContext& ctx) = 0;
  virtual void runWith(StageContext& ctx, const B& built) = 0;

  std::shared_ptr<const void> build(StageContext& ctx) final { return buildOnce(ctx); }
  void run(StageContext& ctx) final {
    if (!ctx.built()) throw std::logic_error("stage '" + ctx.info().name + "' runs before its build");
    runWith(ctx, *static_cast<const B*>(ctx.built().get()));
  }
};

struct StageEntry {
  StageInfo (*info)();
  std::unique_ptr<Stage> (*create)();
  const char* file = nullptr;  ///< __FILE__ of the registration
  StageEntry* next = nullptr;
};

/// @brief "engine/stages/x.cpp" from a compiler's __FILE__ ("../engine/stages/x.cpp" in a build
/// folder, or an absolute path): the path from the last engine/, experiments/ or tests/ folder.
std::string repoRelativeSource(const char* file);

/// @brief The static registry of all linked stages.
class Registry {
 public:
  static void add(StageEntry* e);
  /// All stages sorted by name.
  static std::vector<const StageInfo*> all();
  static const StageInfo* find(const std::string& name);
  static std::unique_ptr<Stage> create(const std::string& name);
};

template <class T>
struct StageRegistration {
  StageEntry entry{&T::info, [] { return std::unique_ptr<Stage>(new T()); }};
  explicit StageRegistration(const char* file) {
    entry.file = file;
    Registry::add(&entry);
  }
};

#define VOXLAB_CONCAT_(a, b) a##b
#define VOXLAB_CONCAT(a, b) VOXLAB_CONCAT_(a, b)
/// Registers stage class `Type` (which has `static StageInfo info()`).
#define VOXLAB_REGISTER_STAGE(Type) \
  static ::voxlab::StageRegistration<Type> VOXLAB_CONCAT(voxlab_stage_reg_, __LINE__)(__FILE__)

/// Wall-clock stopwatch in milliseconds.
class Timer {
 public:
  Timer() : t0_(std::chrono::steady_clock::now()) {}
  double ms() const {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0_).count();
  }
  void reset() { t0_ = std::chrono::steady_clock::now(); }

 private:
  std::chrono::steady_clock::time_point t0_;
};

}  // namespace voxlab
