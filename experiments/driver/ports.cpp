#include "ports.h"

#include <algorithm>
#include <set>

#include "sweep.h"

namespace voxlab::driver {
namespace ports_internal {

/// Kind of a dataset: that of its stage's first volume, mesh or contours output.
DataKind datasetKind(const DatasetConfig& d) {
  const PortSpec* out = d.step.info ? d.step.info->datasetOutput() : nullptr;
  return out ? out->kind : DataKind::Volume;
}

bool fits(DataKind have, DataKind want) {
  return have == want || (want == DataKind::Field && have == DataKind::Volume);
}

/// The reference the runner's latest-of-kind rule binds for an unnamed input of step `index`
/// (outputs in port-name order, as a step's outputs are stored; the point's dataset first);
/// empty when nothing earlier has that kind. A field is looked for in the dataset only.
std::string latestOfKind(const Config& c, size_t index, DataKind kind, const DatasetConfig& dataset) {
  // Analytic fields come with the sources (steps' volumes carry none), so a field binds the dataset's.
  if (kind == DataKind::Field) return datasetKind(dataset) == DataKind::Volume ? "dataset" : "";
  for (size_t j = index; j-- > 0;) {
    const StepConfig& s = c.steps[j];
    if (!s.info) continue;
    std::vector<const PortSpec*> outs;
    for (const auto& o : s.info->outputs) outs.push_back(&o);
    std::sort(outs.begin(), outs.end(), [](auto* a, auto* b) { return a->name < b->name; });
    for (auto it = outs.rbegin(); it != outs.rend(); ++it)
      if (fits((*it)->kind, kind)) return s.info->outputs.size() > 1 ? s.label + "." + (*it)->name : s.label;
  }
  return fits(datasetKind(dataset), kind) ? "dataset" : "";
}

/// The step's parameters at a sweep point ("<label>.<param>" axes).
Params paramsAtPoint(const StepConfig& s, const SweepPoint& p) {
  Params out = s.params;
  for (const auto& [key, value] : p.values) {
    const auto dot = key.find('.');
    if (key.substr(0, dot) == s.label) out.set(key.substr(dot + 1), value);
  }
  return out;
}

bool named(const StepConfig& s, const std::string& port) {
  return std::any_of(s.inputs.begin(), s.inputs.end(), [&](const InputRef& r) { return r.port == port; });
}

}  // namespace ports_internal

void checkPortBindings(const Config& c, Diagnostics& diags) {
  using namespace ports_internal;
  std::set<std::string> seen;  // one diagnostic per distinct problem, however many points share it
  auto error = [&](const SourceLoc& loc, const std::string& msg) {
    if (seen.insert(loc.file + ":" + std::to_string(loc.line) + ":" + msg).second) diags.error(loc, msg);
  };
  std::set<std::string> visited;
  for (const SweepPoint& p : expandSweep(c)) {
    const DatasetConfig* ds = c.dataset(p.dataset);
    if (!ds) continue;
    for (size_t i = 0; i < c.steps.size(); ++i) {
      const StepConfig& s = c.steps[i];
      if (!s.info) continue;
      const Params params = paramsAtPoint(s, p);
      if (!visited.insert(p.dataset + "|" + s.label + "|" + params.key()).second) continue;
      const std::string where = "stage '" + s.stage + "' (step '" + s.label + "')";
      for (const auto& r : s.inputs) {
        const PortSpec* port = s.info->input(r.port);
        if (port && r.ref == "dataset" && !fits(datasetKind(*ds), port->kind))
          error(r.loc, where + ": input '" + r.port + "' expects a " + dataKindName(port->kind) + ", but dataset '" +
                           p.dataset + "' is a " + dataKindName(datasetKind(*ds)));
      }
      for (const auto& port : s.info->inputs) {
        if (named(s, port.name) || !port.requiredBy(params)) continue;
        const std::string connect = "; connect one with inputs: {" + port.name + ": <step or dataset>}";
        if (!port.bindsUnnamed())
          error(s.loc, where + ": input '" + port.name + "' is required when " + port.required_when +
                           " and has no default" + connect);
        else if (latestOfKind(c, i, port.kind, *ds).empty())
          error(s.loc, where + ": input '" + port.name + "' needs a " + dataKindName(port.kind) +
                           ", and neither dataset '" + p.dataset + "' nor an earlier step produces one" + connect);
      }
    }
  }
}

YAML::Node defaultBindingsNode(const Config& c, size_t index) {
  using namespace ports_internal;
  YAML::Node n(YAML::NodeType::Map);
  const StepConfig& s = c.steps[index];
  if (!s.info || c.datasets.empty()) return n;
  for (const auto& port : s.info->inputs) {
    if (named(s, port.name) || !port.bindsUnnamed()) continue;
    const std::string ref = latestOfKind(c, index, port.kind, c.datasets.front());
    if (!ref.empty()) n[port.name] = ref;
  }
  return n;
}

}  // namespace voxlab::driver
