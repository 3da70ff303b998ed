#include "core/stage.h"

#include "core/sparse_volume.h"

#include <algorithm>
#include <stdexcept>

#include "core/error.h"
#include "core/image.h"
#include "core/mesh.h"
#include "core/contours.h"

namespace voxlab {

const char* dataKindName(DataKind k) {
  switch (k) {
    case DataKind::Volume: return "volume";
    case DataKind::Field: return "field";
    case DataKind::Mesh: return "mesh";
    case DataKind::Image: return "image";
    case DataKind::Contours: return "contours";
  }
  return "?";
}

const EnumNames<Storage>& storageParamNames() {
  static const EnumNames<Storage> n = {{"dense", Storage::dense}, {"sparse", Storage::sparse}};
  return n;
}

const char* storageName(Storage s) {
  switch (s) {
    case Storage::dense: return "dense";
    case Storage::sparse: return "sparse";
    case Storage::either: return "dense or sparse";
  }
  return "?";
}

const ParamSpec* StageInfo::param(const std::string& n) const {
  for (const auto& p : params)
    if (p.name == n) return &p;
  return nullptr;
}
bool PortSpec::requiredBy(const Params& p) const {
  if (!optional) return true;
  if (required_when.empty()) return false;
  const auto eq = required_when.find('=');
  const std::string param = required_when.substr(0, eq);
  return p.has(param) && formatValue(p.raw(param)) == required_when.substr(eq + 1);
}

const PortSpec* StageInfo::input(const std::string& n) const {
  for (const auto& p : inputs)
    if (p.name == n) return &p;
  return nullptr;
}
const PortSpec* StageInfo::output(const std::string& n) const {
  for (const auto& p : outputs)
    if (p.name == n) return &p;
  return nullptr;
}
const PortSpec* StageInfo::datasetOutput() const {
  for (const auto& p : outputs)
    if (p.kind == DataKind::Volume || p.kind == DataKind::Mesh || p.kind == DataKind::Contours) return &p;
  return nullptr;
}

const Item& StageContext::input(const std::string& port) const {
  auto it = inputs_.find(port);
  if (it == inputs_.end()) throw InputError("stage '" + info_.name + "': input '" + port + "' is not connected");
  return it->second;
}
const AnyVolume& StageContext::volume(const std::string& port) const {
  const Item& it = input(port);
  if (!it.volume) throw InputError("stage '" + info_.name + "': input '" + port + "' holds no volume");
  return *it.volume;
}
const SparseVolume& StageContext::sparse(const std::string& port) const {
  const Item& it = input(port);
  if (!it.sparse) throw InputError("stage '" + info_.name + "': input '" + port + "' holds no sparse volume");
  return *it.sparse;
}
bool StageContext::isSparse(const std::string& port) const { return hasInput(port) && input(port).sparse != nullptr; }
const Mesh& StageContext::mesh(const std::string& port) const {
  const Item& it = input(port);
  if (!it.mesh) throw InputError("stage '" + info_.name + "': input '" + port + "' holds no mesh");
  return *it.mesh;
}
const Image& StageContext::image(const std::string& port) const {
  const Item& it = input(port);
  if (!it.image) throw InputError("stage '" + info_.name + "': input '" + port + "' holds no image");
  return *it.image;
}
const ContourStack& StageContext::contours(const std::string& port) const {
  const Item& it = input(port);
  if (!it.contours) throw InputError("stage '" + info_.name + "': input '" + port + "' holds no contours");
  return *it.contours;
}
FieldPtr StageContext::field(const std::string& port) const {
  auto it = inputs_.find(port);
  return it == inputs_.end() ? nullptr : it->second.field;
}

void StageContext::output(const std::string& port, Item item) {
  if (!info_.output(port)) throw std::logic_error("stage '" + info_.name + "' has no output port '" + port + "'");
  outputs_[port] = std::move(item);
}
void StageContext::outputVolume(const std::string& port, AnyVolume v, FieldPtr field) {
  Item it;
  it.kind = DataKind::Volume;
  it.volume = std::make_shared<const AnyVolume>(std::move(v));
  it.field = std::move(field);
  output(port, std::move(it));
}
void StageContext::outputSparse(const std::string& port, SparseVolume v) {
  Item it;
  it.kind = DataKind::Volume;
  it.sparse = std::make_shared<const SparseVolume>(std::move(v));
  output(port, std::move(it));
}
void StageContext::outputMesh(const std::string& port, Mesh m, std::map<std::string, double> attrs) {
  Item it;
  it.kind = DataKind::Mesh;
  it.mesh = std::make_shared<const Mesh>(std::move(m));
  it.attrs = std::move(attrs);
  output(port, std::move(it));
}
void StageContext::outputContours(const std::string& port, ContourStack c, std::map<std::string, double> attrs) {
  Item it;
  it.kind = DataKind::Contours;
  it.contours = std::make_shared<const ContourStack>(std::move(c));
  it.attrs = std::move(attrs);
  output(port, std::move(it));
}
void StageContext::outputImage(const std::string& port, Image img) {
  Item it;
  it.kind = DataKind::Image;
  it.image = std::make_shared<const Image>(std::move(img));
  output(port, std::move(it));
}

namespace {
template <class L>
bool declared(const L& list, const std::string& n) {
  return std::any_of(list.begin(), list.end(), [&](const ColumnSpec& c) { return c.name == n; });
}
}  // namespace

void StageContext::counter(const std::string& name, double value) {
  if (!declared(info_.counters, name))
    throw std::logic_error("stage '" + info_.name + "' reports undeclared counter '" + name + "'");
  counters_[name] = value;
}
void StageContext::metric(const std::string& name, double value) {
  if (!declared(info_.metrics, name))
    throw std::logic_error("stage '" + info_.name + "' reports undeclared metric '" + name + "'");
  metrics_[name] = value;
}
void StageContext::timing(const std::string& name, double ms) {
  if (!declared(info_.timings, name))
    throw std::logic_error("stage '" + info_.name + "' reports undeclared timing '" + name + "'");
  timings_[name] = ms;
}

namespace {
StageEntry*& head() {
  static StageEntry* h = nullptr;
  return h;
}
const std::vector<StageInfo>& sortedInfos() {
  static const std::vector<StageInfo>* cache = [] {
    auto* v = new std::vector<StageInfo>();
    for (StageEntry* e = head(); e; e = e->next) {
      v->push_back(e->info());
      if (e->file) v->back().source = repoRelativeSource(e->file);
    }
    std::sort(v->begin(), v->end(), [](const StageInfo& a, const StageInfo& b) { return a.name < b.name; });
    return v;
  }();
  return *cache;
}
}  // namespace

std::string repoRelativeSource(const char* file) {
  const std::string f = file ? file : "";
  size_t best = std::string::npos;
  for (const char* top : {"engine/", "experiments/", "tests/"}) {
    for (size_t k = f.rfind(top); k != std::string::npos; k = k ? f.rfind(top, k - 1) : std::string::npos) {
      if (k == 0 || f[k - 1] == '/') {
        if (best == std::string::npos || k > best) best = k;
        break;
      }
    }
  }
  return best == std::string::npos ? f : f.substr(best);
}

void Registry::add(StageEntry* e) {
  e->next = head();
  head() = e;
}

std::vector<const StageInfo*> Registry::all() {
  std::vector<const StageInfo*> out;
  for (const auto& i : sortedInfos()) out.push_back(&i);
  return out;
}

const StageInfo* Registry::find(const std::string& name) {
  for (const auto& i : sortedInfos())
    if (i.name == name) return &i;
  return nullptr;
}

std::unique_ptr<Stage> Registry::create(const std::string& name) {
  for (StageEntry* e = head(); e; e = e->next)
    if (e->info().name == name) return e->create();
  throw std::logic_error("no stage named '" + name + "'");
}

}  // namespace voxlab
