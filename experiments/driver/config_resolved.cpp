// resolved.yaml: the config as it ran, every parameter given (defaults included), every
// path resolved and every default binding named.
#include "config.h"
#include "ports.h"

namespace voxlab::driver {

YAML::Node paramValueNode(const ParamValue& v) {
  YAML::Node n;
  struct V {
    YAML::Node& n;
    void operator()(std::monostate) const { n = YAML::Node(YAML::NodeType::Null); }
    void operator()(bool b) const { n = b; }
    void operator()(int64_t i) const { n = i; }
    void operator()(double d) const { n = formatValue(ParamValue(d)); }
    void operator()(const std::string& s) const { n = s; }
    void operator()(const Vec3& p) const {
      n = YAML::Node(YAML::NodeType::Sequence);
      for (int i = 0; i < 3; ++i) n.push_back(formatValue(ParamValue(p[i])));
      n.SetStyle(YAML::EmitterStyle::Flow);
    }
    void operator()(const std::vector<int64_t>& l) const {
      n = YAML::Node(YAML::NodeType::Sequence);
      for (auto x : l) n.push_back(x);
      n.SetStyle(YAML::EmitterStyle::Flow);
    }
    void operator()(const std::vector<double>& l) const {
      n = YAML::Node(YAML::NodeType::Sequence);
      for (auto x : l) n.push_back(formatValue(ParamValue(x)));
      n.SetStyle(YAML::EmitterStyle::Flow);
    }
    void operator()(const std::vector<std::string>& l) const {
      n = YAML::Node(YAML::NodeType::Sequence);
      for (const auto& x : l) n.push_back(x);
      n.SetStyle(YAML::EmitterStyle::Flow);
    }
  };
  std::visit(V{n}, v);
  return n;
}

YAML::Node resolvedNode(const Config& c) {
  YAML::Node r;
  r["experiment"] = c.experiment;
  if (!c.title.empty()) r["title"] = c.title;
  auto stepNode = [](const StepConfig& s, bool with_label) {
    YAML::Node n;
    n["stage"] = s.stage;
    if (with_label) n["label"] = s.label;
    YAML::Node p(YAML::NodeType::Map);
    for (const auto& spec : s.info->params) p[spec.name] = paramValueNode(s.params.raw(spec.name));
    n["params"] = p;
    if (!s.inputs.empty())
      for (const auto& in : s.inputs) n["inputs"][in.port] = in.ref;
    return n;
  };
  for (const auto& d : c.datasets) r["datasets"][d.name] = stepNode(d.step, false);
  for (size_t i = 0; i < c.steps.size(); ++i) {
    YAML::Node n = stepNode(c.steps[i], true);
    if (YAML::Node d = defaultBindingsNode(c, i); d.size()) n["default_inputs"] = d;
    r["steps"].push_back(n);
  }
  auto axisNode = [](const Axis& a) {
    YAML::Node vals(YAML::NodeType::Sequence);
    for (const auto& v : a.values) vals.push_back(paramValueNode(v));
    vals.SetStyle(YAML::EmitterStyle::Flow);
    return vals;
  };
  for (const auto& a : c.grid) r["sweep"]["grid"][a.key] = axisNode(a);
  for (const auto& g : c.zips) {
    YAML::Node gn(YAML::NodeType::Map);
    for (const auto& a : g) gn[a.key] = axisNode(a);
    r["sweep"]["zip"].push_back(gn);
  }
  r["repeats"] = c.repeats;
  r["warmups"] = c.warmups;
  r["outputs"]["meshes"] = c.write_meshes;
  r["outputs"]["images"] = c.images.name();
  if (c.images.png) r["outputs"]["png_bits"] = c.images.png_bits;
  r["outputs"]["volumes"] = c.write_volumes;
  for (const auto& ch : c.charts) {
    YAML::Node n;
    n["name"] = ch.name;
    if (!ch.xs.empty()) {
      for (const auto& x : ch.xs) n["x"].push_back(x);
    } else {
      n["x"] = ch.x;
    }
    for (const auto& l : ch.labels) n["labels"].push_back(l);
    if (ch.ys.size() > 1) {
      for (const auto& y : ch.ys) n["y"].push_back(y);
    } else {
      n["y"] = ch.y;
      n["series"] = ch.series;
    }
    n["logx"] = ch.logx;
    n["logy"] = ch.logy;
    n["lines"] = ch.lines;
    for (const auto& [k, v] : ch.where) n["where"][k] = v;
    if (!ch.facet.empty()) n["facet"] = ch.facet;
    for (const auto& k : ch.pareto_by) n["pareto_by"].push_back(k);
    n["error_bars"] = ch.error_bars;
    r["outputs"]["chart"].push_back(n);
  }
  return r;
}

}  // namespace voxlab::driver
