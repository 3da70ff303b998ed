// Input probes over the sweep: each (step, parameter set) once, errors located at the config key.
#include "check_inputs.h"

#include <functional>
#include <set>

#include "core/error.h"
#include "sweep.h"

namespace voxlab::driver {
namespace {

/// One probe call: a dataset or step with the parameters a sweep point gives it.
struct ProbeCall {
  const StepConfig* step;
  Params params;
  SourceLoc where;  ///< the key that names the input file
};

std::string paramsKey(const StepConfig& s, const Params& p) {
  YAML::Emitter e;
  e << YAML::Flow << YAML::BeginSeq << s.label;
  for (const auto& spec : s.info->params) e << paramValueNode(p.raw(spec.name));
  e << YAML::EndSeq;
  return e.c_str();
}

SourceLoc markOf(const YAML::Node& n, const SourceLoc& fallback) {
  if (!n.IsDefined() || n.Mark().is_null()) return fallback;
  return {fallback.file, n.Mark().line + 1, n.Mark().column + 1};
}

/// Where the step's `path` comes from at this point: the sweep axis that set it, else its
/// `params: path:` entry, else the step itself.
SourceLoc pathLoc(const Config& c, const StepConfig& s, const YAML::Node& node, bool current) {
  for (const auto* a : c.axes()) {
    if (a->param != "path") continue;
    if ((a->target == s.label && !a->current_dataset) || (current && a->current_dataset)) return a->loc;
  }
  const YAML::Node params = node.IsDefined() && node.IsMap() ? node["params"] : YAML::Node();
  return markOf(params.IsDefined() && params.IsMap() ? params["path"] : YAML::Node(), s.loc);
}

/// Every distinct probe call of the config, in dataset then step order.
std::vector<ProbeCall> probeCalls(const Config& c) {
  std::vector<ProbeCall> calls;
  std::set<std::string> seen;
  const YAML::Node root = c.effective;
  const YAML::Node ds_nodes = root.IsMap() ? root["datasets"] : YAML::Node();
  const YAML::Node step_nodes = root.IsMap() ? root["steps"] : YAML::Node();
  auto add = [&](const StepConfig& s, const YAML::Node& node, const SweepPoint& p, bool current) {
    if (!s.info || !s.info->probe) return;
    Params params = paramsAt(s, p, current);
    if (!seen.insert(paramsKey(s, params)).second) return;
    calls.push_back({&s, std::move(params), pathLoc(c, s, node, current)});
  };
  for (const auto& p : expandSweep(c)) {
    for (const auto& d : c.datasets)
      add(d.step, ds_nodes.IsDefined() && ds_nodes.IsMap() ? ds_nodes[d.name] : YAML::Node(), p, p.dataset == d.name);
    for (size_t i = 0; i < c.steps.size(); ++i)
      add(c.steps[i],
          step_nodes.IsDefined() && step_nodes.IsSequence() && i < step_nodes.size() ? step_nodes[i] : YAML::Node(), p,
          false);
  }
  return calls;
}

}  // namespace

void checkInputs(const Config& c, Diagnostics& diags) {
  for (const auto& call : probeCalls(c)) {
    try {
      call.step->info->probe(call.params);
    } catch (const InputError& e) {
      diags.error(call.where, "'" + call.step->label + "' (" + call.step->stage + "): " + e.what());
    }
  }
}

YAML::Node inputFactsNode(const Config& c) {
  YAML::Node out(YAML::NodeType::Map);
  for (const auto& call : probeCalls(c)) {
    std::map<std::string, std::string> facts;
    try {
      facts = call.step->info->probe(call.params);
    } catch (const InputError&) { continue; }
    if (facts.empty()) continue;
    YAML::Node f(YAML::NodeType::Map);
    if (call.params.has("path")) f["path"] = call.params.getString("path");
    for (const auto& [k, v] : facts) f[k] = v;
    out[call.step->label].push_back(f);
  }
  return out;
}

}  // namespace voxlab::driver
