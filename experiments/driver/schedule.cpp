#include "schedule.h"

#include <algorithm>
#include <cstdlib>
#include <map>
#include <numeric>

#include "config.h"

namespace voxlab::driver {

namespace {

/// Index of the last step that builds, or -1.
int lastBuildingStep(const Config& c) {
  int last = -1;
  for (size_t i = 0; i < c.steps.size(); ++i)
    if (c.steps[i].info && c.steps[i].info->builds) last = int(i);
  return last;
}

bool isQueryParam(const StageInfo& info, const std::string& name) {
  for (const auto& p : info.params)
    if (p.name == name) return p.query;
  return false;
}

/// Whether a sweep axis can change a load or a build: dataset axes always do; a step's axis does
/// unless the step runs after the last building step, or it is that step's query parameter.
bool affectsBuilds(const Config& c, const std::string& key, int last) {
  const auto dot = key.find('.');
  const std::string target = key.substr(0, dot);
  for (size_t i = 0; i < c.steps.size(); ++i) {
    if (c.steps[i].label != target) continue;
    if (int(i) > last) return false;
    return !(int(i) == last && isQueryParam(*c.steps[i].info, key.substr(dot + 1)));
  }
  return true;  // a dataset, or "dataset.<param>"
}

/// Voxels of a point's dataset from its `dims` parameter (or that of the dataset it derives
/// from); 1 when the source does not say (meshes, files whose size is read at load time).
double datasetVoxels(const Config& c, const SweepPoint& p, const std::string& name, int depth = 0) {
  const DatasetConfig* d = c.dataset(name);
  if (!d || depth > 16) return 1;
  Params params = paramsAt(d->step, p, name == p.dataset);
  if (params.has("dims") && std::holds_alternative<std::vector<int64_t>>(params.raw("dims"))) {
    double v = 1;
    for (int64_t n : params.getIntList("dims")) v *= double(std::max<int64_t>(n, 1));
    return v;
  }
  for (const auto& in : d->step.inputs) return datasetVoxels(c, p, in.ref, depth + 1);
  return 1;
}

}  // namespace

std::vector<BuildGroup> buildGroups(const Config& c, const std::vector<SweepPoint>& points) {
  const int last = lastBuildingStep(c);
  const double runs = double(std::max(c.repeats, 0) + std::max(c.warmups, 0));
  std::vector<BuildGroup> groups;
  std::map<std::string, size_t> byKey;
  for (const auto& p : points) {
    std::string key = std::to_string(p.index);
    if (last >= 0) {
      key = p.dataset;
      for (const auto& [k, v] : p.values)
        if (affectsBuilds(c, k, last)) key += "\n" + k + "=" + formatValue(v);
    }
    auto [it, fresh] = byKey.emplace(key, groups.size());
    if (fresh) groups.emplace_back();
    BuildGroup& g = groups[it->second];
    const double voxels = datasetVoxels(c, p, p.dataset);
    if (fresh && last >= 0) g.cost += voxels;  // the builds, once per group
    g.points.push_back(p.index);
    g.cost += voxels * runs;
  }
  return groups;
}

std::vector<size_t> shardGroups(const std::vector<BuildGroup>& groups, int k, int n) {
  // Cut the cumulative cost at the multiples of total/n: shard k takes the groups whose cost
  // midpoint falls in [k, k+1) * total/n. Each group lands in exactly one shard.
  double total = 0;
  for (const auto& g : groups) total += g.cost;
  std::vector<size_t> mine;
  double before = 0;
  for (size_t i = 0; i < groups.size(); ++i) {
    const double mid = before + groups[i].cost / 2;
    before += groups[i].cost;
    int owner = total > 0 ? int(mid / total * n) : int(i % size_t(n));
    owner = std::clamp(owner, 0, n - 1);
    if (owner == k) mine.push_back(i);
  }
  return mine;
}

std::vector<size_t> largestFirst(const std::vector<BuildGroup>& groups) {
  std::vector<size_t> order(groups.size());
  std::iota(order.begin(), order.end(), size_t(0));
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return groups[a].cost > groups[b].cost; });
  return order;
}

bool parseShard(const std::string& text, int& k, int& n) {
  int used = 0;
  if (std::sscanf(text.c_str(), "%d/%d%n", &k, &n, &used) != 2 || used != int(text.size())) return false;
  return n >= 1 && k >= 0 && k < n;
}

bool slurmShard(int& k, int& n, std::string& why) {
  auto env = [](const char* name, long& v) {
    const char* s = std::getenv(name);
    if (!s || !*s) return false;
    char* end = nullptr;
    v = std::strtol(s, &end, 10);
    return *end == '\0';
  };
  long id = 0, count = 0, min = 0, step = 1;
  if (!env("SLURM_ARRAY_TASK_ID", id) || !env("SLURM_ARRAY_TASK_COUNT", count)) {
    why =
        "--shard auto needs SLURM_ARRAY_TASK_ID and SLURM_ARRAY_TASK_COUNT (run it as a Slurm array task, "
        "e.g. sbatch --array=0-7 scripts/slurm/sweep.sbatch CONFIG)";
    return false;
  }
  env("SLURM_ARRAY_TASK_MIN", min);
  if (!env("SLURM_ARRAY_TASK_STEP", step) || step < 1) step = 1;
  const long rel = id - min;
  if (count < 1 || rel < 0 || rel % step != 0 || rel / step >= count) {
    why = "inconsistent Slurm array variables: task " + std::to_string(id) + ", min " + std::to_string(min) +
          ", step " + std::to_string(step) + ", count " + std::to_string(count);
    return false;
  }
  k = int(rel / step);
  n = int(count);
  return true;
}

}  // namespace voxlab::driver
