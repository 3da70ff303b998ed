// Overrides of a config before it is read: its own `quick:` section (with --quick) and the
// command line's --set key.path=value, applied to the YAML document so that every later check
// sees the overridden values and points at where they came from.
#include <sstream>

#include "config_internal.h"

namespace voxlab::driver::config_internal {

namespace {

std::vector<std::string> splitDots(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string p;
  while (std::getline(ss, p, '.')) out.push_back(p);
  return out;
}
std::string joinDots(const std::vector<std::string>& v, size_t from, size_t to) {
  std::string s;
  for (size_t i = from; i < to; ++i) s += (i > from ? "." : "") + v[i];
  return s;
}

std::string defaultLabel(const YAML::Node& step) {
  if (step["label"] && step["label"].IsScalar()) return step["label"].Scalar();
  if (step["stage"] && step["stage"].IsScalar()) {
    std::string s = step["stage"].Scalar();
    return s.substr(s.find('.') + 1);
  }
  return "";
}

/// An override of a swept key wins over the sweep: a grid axis becomes that one value; in a zip
/// group the tuples whose entry equals the value are kept (so `--set dataset=cthead` keeps
/// CThead's own threshold), or, if none does, the list becomes that value for every tuple.
/// `dataset` when not swept restricts the run to the given dataset(s). Returns true if the
/// key was a sweep axis.
bool pinSweep(YAML::Node root, const std::string& key, const YAML::Node& value) {
  YAML::Node sweep = root["sweep"];
  bool found = false;
  auto one = [&] {
    if (value.IsSequence() && key == "dataset") return YAML::Clone(value);
    YAML::Node l(YAML::NodeType::Sequence);
    l.push_back(value);
    return l;
  };
  if (sweep && sweep.IsMap()) {
    YAML::Node grid = sweep["grid"];
    if (grid && grid.IsMap() && grid[key]) {
      grid.remove(key);
      grid[key] = one();
      found = true;
    }
    std::vector<YAML::Node> groups;
    YAML::Node zip = sweep["zip"];
    if (zip && zip.IsSequence())
      for (size_t i = 0; i < zip.size(); ++i) groups.push_back(zip[i]);
    else if (zip && zip.IsMap()) groups.push_back(zip);
    for (auto& g : groups) {
      if (!g.IsMap() || !g[key] || !g[key].IsSequence()) continue;
      found = true;
      YAML::Node list = g[key];
      // `dataset` may name several datasets: keep the tuples of any of them.
      std::set<std::string> want;
      if (value.IsSequence() && key == "dataset")
        for (const auto& v : value) want.insert(dumpNode(v));
      else want.insert(dumpNode(value));
      std::vector<size_t> keep;
      for (size_t i = 0; i < list.size(); ++i)
        if (want.count(dumpNode(list[i]))) keep.push_back(i);
      // Entries are replaced (remove, then insert), never assigned through: lists may be YAML
      // aliases of one anchored node, and assigning through one would change them all.
      if (keep.empty()) {
        g.remove(key);
        g[key] = one();
        continue;
      }
      std::vector<std::pair<std::string, YAML::Node>> lists;
      for (auto it = g.begin(); it != g.end(); ++it) lists.push_back({it->first.Scalar(), it->second});
      std::vector<std::pair<std::string, YAML::Node>> subs;
      for (auto& [k, l] : lists) {
        if (!l.IsSequence() || l.size() <= 1) continue;
        YAML::Node sub(YAML::NodeType::Sequence);
        for (size_t i : keep)
          if (i < l.size()) sub.push_back(YAML::Clone(l[i]));
        subs.push_back({k, sub});
      }
      for (auto& [k, sub] : subs) {
        g.remove(k);
        g[k] = sub;
      }
    }
  }
  if (!found && key == "dataset") {
    root["sweep"]["grid"]["dataset"] = one();
    found = true;
  }
  return found;
}

/// Applies one override `path = value` to the tree (see README "Overrides").
bool applyOverride(Loader& L, YAML::Node root, const std::string& path, const YAML::Node& value) {
  auto comps = splitDots(path);
  if (comps.empty() || comps[0].empty()) return false;
  if (path == "dataset") return pinSweep(root, path, value);
  // <dataset>.<param> and <step label>.<param> shorthands.
  if (comps.size() >= 2 && comps[0] != "datasets" && comps[0] != "steps") {
    YAML::Node ds = root["datasets"];
    if (ds && ds.IsMap() && ds[comps[0]]) {
      YAML::Node d = ds[comps[0]];
      if (!d["params"] || !d["params"].IsMap()) d["params"] = YAML::Node(YAML::NodeType::Map);
      d["params"][joinDots(comps, 1, comps.size())] = value;
      pinSweep(root, path, value);
      return true;
    }
    YAML::Node steps = root["steps"];
    if (steps && steps.IsSequence()) {
      for (size_t i = 0; i < steps.size(); ++i) {
        YAML::Node s = steps[i];
        if (s.IsMap() && defaultLabel(s) == comps[0]) {
          if (!s["params"] || !s["params"].IsMap()) s["params"] = YAML::Node(YAML::NodeType::Map);
          s["params"][joinDots(comps, 1, comps.size())] = value;
          pinSweep(root, path, value);
          return true;
        }
      }
    }
  }
  // Generic path: descend through existing keys, longest dotted prefix first.
  YAML::Node cur = root;
  size_t i = 0;
  while (i < comps.size()) {
    bool descended = false;
    if (cur.IsMap()) {
      for (size_t j = comps.size(); j > i; --j) {
        std::string k = joinDots(comps, i, j);
        if (cur[k] && j < comps.size() && (cur[k].IsMap() || cur[k].IsSequence())) {
          cur.reset(cur[k]);
          i = j;
          descended = true;
          break;
        }
      }
    } else if (cur.IsSequence()) {
      // steps.<label>: address a list element by its label
      for (size_t e = 0; e < cur.size(); ++e) {
        if (defaultLabel(cur[e]) == comps[i]) {
          YAML::Node el = cur[e];
          cur.reset(el);
          ++i;
          descended = true;
          break;
        }
      }
      if (!descended) return false;
    }
    if (!descended) break;
  }
  if (i >= comps.size() || (!cur.IsMap() && cur.IsDefined() && !cur.IsNull())) return false;
  cur[joinDots(comps, i, comps.size())] = value;
  return true;
}

}  // namespace

void applyOverrides(Loader& L, YAML::Node root, const LoadOptions& opts) {
  Diagnostics& diags = L.diags();
  const std::string& path = L.path();
  // quick: overrides first, so --set can still change a quick value.
  if (opts.quick) {
    const YAML::Node q = root["quick"];
    if (!q) {
      diags.warning({path, 1, 1}, "--quick given but the config has no 'quick:' section; running it in full");
    } else if (!q.IsMap()) {
      L.error(q, "'quick' must be a map of key.path: value overrides");
    } else {
      std::vector<std::pair<std::string, YAML::Node>> qs;
      for (auto it = q.begin(); it != q.end(); ++it) qs.push_back({it->first.Scalar(), it->second});
      for (const auto& [k, v] : qs)
        if (!applyOverride(L, root, k, v)) L.error(v, "quick: cannot apply override '" + k + "'");
    }
  }
  for (const auto& s : opts.sets) {
    auto eq = s.find('=');
    SourceLoc where{"--set " + s, 0, 0};
    if (eq == std::string::npos || eq == 0) {
      diags.error(where, "expected key.path=value");
      continue;
    }
    YAML::Node v;
    try {
      v = YAML::Load(s.substr(eq + 1));
    } catch (const YAML::ParserException& e) {
      diags.error(where, "malformed YAML value: " + e.msg);
      continue;
    }
    if (v.IsNull()) v = YAML::Node(std::string());
    L.addOverride(v, where);
    if (!applyOverride(L, root, s.substr(0, eq), v))
      diags.error(where, "cannot apply override '" + s.substr(0, eq) + "'");
  }
}

}  // namespace voxlab::driver::config_internal
