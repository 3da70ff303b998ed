#include "runner.h"

#include <tbb/global_control.h>
#include <tbb/info.h>

#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

#include <unistd.h>

#include "columns.h"
#include "core/error.h"
#include "core/image.h"
#include "core/mesh.h"
#include "csv.h"
#include "report.h"
#include "sweep.h"

namespace fs = std::filesystem;

namespace voxlab::driver {

namespace {

std::atomic<int> g_interrupts{0};
extern "C" void onSigint(int) {
  // First SIGINT: finish the current point, write everything, stop. Second: die now.
  if (g_interrupts.fetch_add(1) >= 1) {
    std::signal(SIGINT, SIG_DFL);
    std::raise(SIGINT);
  }
}

uint64_t fnv1a(const std::string& s) {
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}
std::string hex(uint64_t v) {
  char b[20];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(v));
  return b;
}

std::string fmtNumber(double v) { return formatValue(ParamValue(v)); }
/// Timings to the microsecond: more digits would be noise.
std::string fmtMs(double ms) {
  char b[48];
  std::snprintf(b, sizeof b, "%.3f", ms);
  return b;
}

std::string runCommand(const std::string& cmd) {
  std::string out;
  if (FILE* p = ::popen(cmd.c_str(), "r")) {
    char buf[256];
    while (std::fgets(buf, sizeof buf, p)) out += buf;
    ::pclose(p);
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

using Row = std::map<std::string, std::string>;

/// Everything cached across the points of one run.
struct RunState {
  const Config& cfg;
  std::map<std::string, std::unique_ptr<Stage>> stages;  // by step label / dataset name
  struct Loaded {
    Item item;
    Row columns;  // source.* columns of the load
  };
  std::map<std::string, Loaded> datasets;  // by provenance key
  struct Built {
    std::shared_ptr<const void> data;
    Row columns;
  };
  std::map<std::string, std::map<std::string, Built>> builds;  // label -> key -> built

  explicit RunState(const Config& c) : cfg(c) {}

  Stage& stage(const std::string& key, const std::string& name) {
    auto& s = stages[key];
    if (!s) s = Registry::create(name);
    return *s;
  }
};

/// The step's params with this point's sweep values applied ("<label>.<param>" axes; step
/// labels and dataset names are distinct, so a key names exactly one of them).
/// `current`: s is the point's own dataset, which "dataset.<param>" axes address.
Params paramsFor(const StepConfig& s, const SweepPoint& p, bool current = false) {
  Params out = s.params;
  for (const auto& [key, value] : p.values) {
    auto dot = key.find('.');
    const std::string target = key.substr(0, dot);
    if (target == s.label || (current && target == "dataset")) out.set(key.substr(dot + 1), value);
  }
  return out;
}

void addStageColumns(Row& row, const std::string& label, const StageContext& ctx) {
  for (const auto& [k, v] : ctx.timings()) row[label + "." + k] = fmtMs(v);
  for (const auto& [k, v] : ctx.counters()) row[label + "." + k] = fmtNumber(v);
  for (const auto& [k, v] : ctx.metrics()) row[label + "." + k] = fmtNumber(v);
}

class PointRunner {
 public:
  PointRunner(RunState& st, const SweepPoint& p, const std::string& out_dir, bool write_files)
      : st_(st), p_(p), out_dir_(out_dir), write_files_(write_files) {}

  Row run() {
    Row row;
    row["point"] = p_.id();
    row["dataset"] = p_.dataset;
    for (const auto& [k, v] : p_.values) row[k] = formatValue(v);
    Timer total;
    std::string where;
    std::vector<std::string> warnings;
    try {
      where = "dataset '" + p_.dataset + "'";
      const auto& ds = loadDataset(p_.dataset, warnings);
      for (const auto& [k, v] : ds.columns) row[k] = v;
      env_["dataset"] = {ds.item};
      produced_.push_back(ds.item);
      for (const auto& s : st_.cfg.steps) {
        where = "step '" + s.label + "' (" + s.stage + ")";
        runStep(s, row, warnings);
      }
      row["status"] = "ok";
    } catch (const std::exception& e) {
      row["status"] = "failed";
      warnings.insert(warnings.begin(), where + ": " + e.what());
    }
    row["total_ms"] = fmtMs(total.ms());
    std::string msg;
    for (const auto& w : warnings) msg += (msg.empty() ? "" : "; ") + capMessage(w);
    row["message"] = capMessage(msg, 3 * kMaxMessageBytes);
    return row;
  }

 private:
  const RunState::Loaded& loadDataset(const std::string& name, std::vector<std::string>& warnings) {
    const DatasetConfig* d = st_.cfg.dataset(name);
    if (!d) throw InputError("no dataset named '" + name + "'");
    Params params = paramsFor(d->step, p_, name == p_.dataset);
    // Inputs of a dataset are other datasets (e.g. source.quantise of a CT scan).
    std::vector<std::pair<std::string, Item>> inputs;
    std::string key = name + "{" + params.key() + "}";
    for (const auto& in : d->step.inputs) {
      const auto& src = loadDataset(in.ref, warnings);
      inputs.push_back({in.port, src.item});
      key += in.port + "<" + src.item.id + ";";
    }
    auto it = st_.datasets.find(key);
    if (it != st_.datasets.end()) return it->second;
    StageContext ctx(*d->step.info, params);
    for (auto& [port, item] : inputs) ctx.setInput(port, item);
    Timer t;
    st_.stage("dataset:" + name, d->step.stage).run(ctx);
    double ms = t.ms();
    RunState::Loaded loaded;
    for (const auto& spec : d->step.info->outputs) {  // the first volume, mesh or contours output
      auto o = ctx.outputs().find(spec.name);
      if (o == ctx.outputs().end()) continue;
      DataKind k = o->second.kind;
      if (k == DataKind::Volume || k == DataKind::Mesh || k == DataKind::Contours) {
        loaded.item = o->second;
        break;
      }
    }
    if (!loaded.item.volume && !loaded.item.mesh && !loaded.item.contours)
      throw InputError("dataset '" + name + "' produced no volume, mesh or contours");
    loaded.item.id = hex(fnv1a(key));
    loaded.columns["source.time_ms"] = fmtMs(ms);
    addStageColumns(loaded.columns, "source", ctx);
    for (const auto& w : ctx.warnings()) warnings.push_back("dataset '" + name + "': " + w);
    return st_.datasets.emplace(key, std::move(loaded)).first->second;
  }

  const Item* latest(DataKind k) const {
    for (auto it = produced_.rbegin(); it != produced_.rend(); ++it) {
      if (it->kind == k) return &*it;
      if (k == DataKind::Field && it->field) return &*it;
    }
    return nullptr;
  }

  Item resolve(const StepConfig& s, const PortSpec& port, std::vector<std::string>& warnings, bool& found) {
    found = true;
    for (const auto& in : s.inputs) {
      if (in.port != port.name) continue;
      auto dot = in.ref.find('.');
      std::string ref = in.ref.substr(0, dot);
      if (ref == "dataset") return env_.at("dataset").at(0);
      if (st_.cfg.dataset(ref)) return loadDataset(ref, warnings).item;
      auto it = outputs_.find(ref);
      if (it == outputs_.end()) throw InputError("input '" + port.name + "': step '" + ref + "' has not run");
      for (const auto& [pname, item] : it->second) {
        if (dot != std::string::npos && pname != in.ref.substr(dot + 1)) continue;
        if (item.kind == port.kind || (port.kind == DataKind::Field && item.field)) return item;
      }
      throw InputError("input '" + port.name + "': step '" + ref + "' produced no " + dataKindName(port.kind));
    }
    if (const Item* it = latest(port.kind)) return *it;
    found = false;
    if (!port.optional)
      throw InputError(std::string("no ") + dataKindName(port.kind) + " is available for input '" + port.name +
                       "' (connect one with inputs: {" + port.name + ": <step or dataset>})");
    return {};
  }

  void runStep(const StepConfig& s, Row& row, std::vector<std::string>& warnings) {
    Params params = paramsFor(s, p_);
    StageContext ctx(*s.info, params);
    std::string inputKey;
    for (const auto& port : s.info->inputs) {
      bool found = false;
      Item item = resolve(s, port, warnings, found);
      if (!found) continue;
      if (port.kind == DataKind::Field && !item.field) continue;
      inputKey += port.name + "<" + item.id + ";";
      ctx.setInput(port.name, std::move(item));
    }
    Stage& stage = st_.stage(s.label, s.stage);
    if (s.info->builds) {
      std::vector<std::string> buildNames;
      for (const auto& spec : s.info->params)
        if (!spec.query) buildNames.push_back(spec.name);
      std::string key = params.key(buildNames) + "|" + inputKey;
      auto& cache = st_.builds[s.label];
      auto it = cache.find(key);
      if (it == cache.end()) {
        if (cache.size() >= 4) cache.clear();  // bound memory: sweeps vary build params outermost
        StageContext bctx(*s.info, params);
        for (const auto& port : s.info->inputs)
          if (ctx.hasInput(port.name)) bctx.setInput(port.name, ctx.input(port.name));
        Timer t;
        RunState::Built b;
        b.data = stage.build(bctx);
        b.columns[s.label + ".build_ms"] = fmtMs(t.ms());
        addStageColumns(b.columns, s.label, bctx);
        for (const auto& w : bctx.warnings()) warnings.push_back(s.label + ": " + w);
        it = cache.emplace(key, std::move(b)).first;
      }
      ctx.setBuilt(it->second.data);
      for (const auto& [k, v] : it->second.columns) row[k] = v;
    }
    Timer t;
    stage.run(ctx);
    row[s.label + ".time_ms"] = fmtMs(t.ms());
    addStageColumns(row, s.label, ctx);
    for (const auto& w : ctx.warnings()) warnings.push_back(s.label + ": " + w);
    std::string id = hex(fnv1a(s.label + "{" + params.key() + "}" + inputKey));
    auto& outs = outputs_[s.label];
    for (const auto& [port, item0] : ctx.outputs()) {
      Item item = item0;
      item.id = id + ":" + port;
      outs.push_back({port, item});
      produced_.push_back(item);
      if (!write_files_) continue;
      std::string base = p_.id() + "_" + p_.dataset + "_" + s.label + (ctx.outputs().size() > 1 ? "_" + port : "");
      if (item.image && st_.cfg.write_images) item.image->write(out_dir_ + "/images/" + base + ".png");
      if (item.mesh && st_.cfg.write_meshes) writeMesh(*item.mesh, out_dir_ + "/meshes/" + base + ".ply");
    }
  }

  RunState& st_;
  const SweepPoint& p_;
  std::string out_dir_;
  bool write_files_;
  std::map<std::string, std::vector<Item>> env_;
  std::map<std::string, std::vector<std::pair<std::string, Item>>> outputs_;
  std::vector<Item> produced_;
};

std::vector<std::string> toCells(const Row& r, const std::vector<std::string>& cols) {
  std::vector<std::string> out;
  out.reserve(cols.size());
  for (const auto& c : cols) {
    auto it = r.find(c);
    out.push_back(it == r.end() ? "" : it->second);
  }
  return out;
}

std::string configKey(const Config& c) {
  YAML::Emitter e;
  e << resolvedNode(c);
  return hex(fnv1a(e.c_str()));
}

void writeResolved(const Config& c, const std::string& dir, int threads, const RunOptions& opts,
                   const std::string& extra_key = "", const std::string& extra = "") {
  YAML::Node r = resolvedNode(c);
  YAML::Node env;
  env["git_revision"] = gitRevision();
  env["compiler"] = compilerId();
  env["cpu"] = cpuModel();
  env["threads"] = threads;
  env["config_file"] = c.path;
  env["config_key"] = configKey(c);
  env["quick"] = opts.quick;
  for (const auto& s : opts.sets) env["overrides"].push_back(s);
  if (opts.shard_n > 1) env["shard"] = std::to_string(opts.shard_k) + "/" + std::to_string(opts.shard_n);
  if (!extra_key.empty()) env[extra_key] = extra;
  r["run"] = env;
  YAML::Emitter e;
  e << r;
  writeFileAtomic(dir + "/resolved.yaml", std::string(e.c_str()) + "\n");
}

/// First line of config.yaml: where the config came from (merge keeps naming it).
const std::string kConfigHeader = "# voxlab: effective config (after quick: and --set) of ";

void writeEffectiveConfig(const Config& c, const std::string& dir) {
  YAML::Emitter e;
  e << c.effective;
  writeFileAtomic(dir + "/config.yaml", kConfigHeader + c.path + "\n" + std::string(e.c_str()) + "\n");
}

bool rowLess(const std::vector<std::string>& a, const std::vector<std::string>& b) {
  if (a[0] != b[0]) return a[0] < b[0];
  return std::stol(a[1]) < std::stol(b[1]);
}

}  // namespace

std::string gitRevision() {
  std::string rev = runCommand(std::string("git -C '") + VOXLAB_SOURCE_DIR + "' rev-parse --short=12 HEAD 2>/dev/null");
  if (rev.empty()) return "unknown";
  if (!runCommand(std::string("git -C '") + VOXLAB_SOURCE_DIR + "' status --porcelain --untracked-files=no 2>/dev/null").empty())
    rev += "-dirty";
  return rev;
}

std::string cpuModel() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  return "unknown";
}

std::string compilerId() {
#if defined(__clang__)
  return std::string("clang ") + __clang_version__;
#elif defined(__GNUC__)
  return std::string("gcc ") + __VERSION__;
#else
  return "unknown";
#endif
}

RunResult runExperiment(const Config& c, const RunOptions& opts) {
  RunResult res;
  res.out_dir = opts.out_dir.empty() ? "results/" + c.experiment : opts.out_dir;
  const std::string& dir = res.out_dir;
  fs::create_directories(dir);
  const int threads = opts.threads > 0 ? opts.threads : tbb::info::default_concurrency();
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, size_t(threads));

  const auto columns = runColumns(c);
  std::vector<std::vector<std::string>> rows;
  std::set<std::pair<std::string, int>> done;
  const std::string runsPath = dir + "/runs.csv";
  if (opts.resume && fs::exists(runsPath)) {
    CsvTable old = readCsv(runsPath);
    if (old.header != columns)
      throw InputError(runsPath + ": cannot resume: its columns differ from this config's (delete the directory or drop --resume)");
    if (fs::exists(dir + "/resolved.yaml")) {
      YAML::Node r = YAML::LoadFile(dir + "/resolved.yaml");
      if (r["run"] && r["run"]["config_key"] && r["run"]["config_key"].as<std::string>() != configKey(c))
        throw InputError(dir + ": cannot resume: the config changed since that run (delete the directory or drop --resume)");
    }
    for (auto& r : old.rows) {
      if (r.size() != columns.size() || r[2] != "ok") continue;  // failed points run again
      done.insert({r[0], std::stoi(r[1])});
      rows.push_back(r);
    }
  }
  writeEffectiveConfig(c, dir);
  writeResolved(c, dir, threads, opts);

  auto points = expandSweep(c);
  std::vector<const SweepPoint*> mine;
  for (const auto& p : points)
    if (int(p.index % size_t(opts.shard_n)) == opts.shard_k) mine.push_back(&p);
  res.points = mine.size();

  g_interrupts = 0;
  auto oldHandler = std::signal(SIGINT, onSigint);
  const bool tty = opts.progress && ::isatty(2);
  RunState state(c);
  Timer clock;
  size_t finished = 0;
  for (const SweepPoint* p : mine) {
    if (g_interrupts.load()) {
      res.interrupted = true;
      break;
    }
    if (tty) {
      double el = clock.ms() / 1000.0;
      double eta = finished ? el / double(finished) * double(mine.size() - finished) : 0.0;
      std::fprintf(stderr, "\r\033[K[%zu/%zu] %s %s  elapsed %.1fs  eta %.1fs", finished + 1, mine.size(),
                   p->id().c_str(), p->dataset.c_str(), el, eta);
    }
    bool first_recorded = true;
    for (int r = -c.warmups; r < c.repeats; ++r) {
      if (r >= 0 && done.count({p->id(), r})) {
        ++res.skipped;
        first_recorded = false;
        continue;
      }
      PointRunner pr(state, *p, dir, r >= 0 && first_recorded);
      Row row = pr.run();
      if (r < 0) continue;  // warm-up
      first_recorded = false;
      row["repeat"] = std::to_string(r);
      if (row["status"] != "ok") ++res.failed;
      rows.push_back(toCells(row, columns));
      ++res.rows;
    }
    ++finished;
    std::sort(rows.begin(), rows.end(), rowLess);
    writeFileAtomic(runsPath, formatCsv({columns, rows}));
  }
  if (tty) std::fprintf(stderr, "\r\033[K");
  std::signal(SIGINT, oldHandler);
  if (g_interrupts.load()) res.interrupted = true;
  std::sort(rows.begin(), rows.end(), rowLess);
  writeFileAtomic(runsPath, formatCsv({columns, rows}));
  writeReports(c, dir);
  return res;
}

void writeReports(const Config& c, const std::string& dir) {
  CsvTable runs = readCsv(dir + "/runs.csv");
  CsvTable summary = summarise(c, runs);
  writeFileAtomic(dir + "/summary.csv", formatCsv(summary));
  for (const auto& ch : c.charts) writeChart(c, ch, summary, dir);
  for (const auto& t : c.tables) writeFileAtomic(dir + "/" + t.name + ".md", renderTable(c, t, summary));
  if (c.write_images)
    for (const auto& t : c.tables) writeContactSheet(c, t, summary, dir);
}

RunResult mergeRuns(const std::vector<std::string>& shard_dirs, const std::string& out_dir) {
  if (shard_dirs.empty()) throw InputError("merge: no shard directories given");
  const std::string text = readFile(shard_dirs[0] + "/config.yaml");
  for (const auto& d : shard_dirs)
    if (readFile(d + "/config.yaml") != text)
      throw InputError(d + ": its config.yaml differs from " + shard_dirs[0] + "'s: not shards of one experiment");
  Diagnostics diags;
  auto cfg = loadConfigText(text, shard_dirs[0] + "/config.yaml", {}, diags);
  if (!cfg) throw InputError("merge: " + diags.str());
  if (text.rfind(kConfigHeader, 0) == 0) cfg->path = text.substr(kConfigHeader.size(), text.find('\n') - kConfigHeader.size());
  const auto columns = runColumns(*cfg);
  std::vector<std::vector<std::string>> rows;
  std::set<std::pair<std::string, std::string>> seen;
  RunResult res;
  for (const auto& d : shard_dirs) {
    CsvTable t = readCsv(d + "/runs.csv");
    if (t.header != columns) throw InputError(d + "/runs.csv: columns differ from the config's");
    for (auto& r : t.rows) {
      if (!seen.insert({r[0], r[1]}).second) throw InputError(d + "/runs.csv: point " + r[0] + " repeat " + r[1] + " appears in two shards");
      if (r[2] != "ok") ++res.failed;
      rows.push_back(r);
    }
    for (const char* sub : {"images", "meshes"}) {
      if (!fs::exists(d + "/" + sub)) continue;
      fs::create_directories(out_dir + "/" + sub);
      for (const auto& f : fs::directory_iterator(d + "/" + sub))
        fs::copy_file(f.path(), out_dir + "/" + sub + "/" + f.path().filename().string(), fs::copy_options::overwrite_existing);
    }
  }
  std::sort(rows.begin(), rows.end(), rowLess);
  res.rows = rows.size();
  res.out_dir = out_dir;
  fs::create_directories(out_dir);
  writeFileAtomic(out_dir + "/config.yaml", text);
  writeFileAtomic(out_dir + "/runs.csv", formatCsv({columns, rows}));
  RunOptions o;
  std::string joined;
  for (const auto& d : shard_dirs) joined += (joined.empty() ? "" : ", ") + d;
  writeResolved(*cfg, out_dir, tbb::info::default_concurrency(), o, "merged_from", joined);
  writeReports(*cfg, out_dir);
  return res;
}

}  // namespace voxlab::driver
