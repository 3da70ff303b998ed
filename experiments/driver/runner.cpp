#include "runner.h"

#include <tbb/global_control.h>
#include <tbb/info.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <ctime>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

#include <unistd.h>

#include "check_inputs.h"
#include "columns.h"
#include "core/cancel.h"
#include "core/progress.h"
#include "core/error.h"
#include "core/image.h"
#include "core/mesh.h"
#include "io/nrrd_reader.h"
#include "io/vdb_io.h"
#include "csv.h"
#include "html_report.h"
#include "report.h"
#include "mpi/mpi_run.h"
#include "runner_internal.h"
#include "sweep.h"

namespace fs = std::filesystem;

namespace voxlab::driver {

namespace {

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

using namespace run_internal;

/// A point's image output as <base>.png and/or <base>.exr (outputs.images).
void writeImageFiles(const Image& im, const std::string& base, const Config::ImageFiles& files) {
  if (files.png) im.write(base + ".png", files.png_bits);
  if (files.exr) im.write(base + ".exr");
}

/// A point's volume output, in the run folder (never at a path a stage parameter names, which
/// every point of a sweep would overwrite).
void writeVolumeFile(const Item& item, const std::string& base, const std::string& format) {
  fs::create_directories(fs::path(base).parent_path());
  if (item.sparse && format == "vdb") return io::writeSparseVdb(*item.sparse, base + ".vdb", "volume");
  const AnyVolume v = item.volume ? *item.volume : densify(*item.sparse);
  if (format == "nrrd") return io::writeNrrd(v, base + ".nrrd", true);
  const auto* f = std::get_if<Volume<float>>(&v);
  io::writeVdb(f ? *f : toFloat(v), base + ".vdb", "volume");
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
    Params params = paramsAt(d->step, p_, name == p_.dataset);
    // Inputs of a dataset are other datasets (e.g. source.quantise of a CT scan).
    std::vector<std::pair<std::string, Item>> inputs;
    std::string key = name + "{" + params.key() + "}";
    for (const auto& in : d->step.inputs) {
      const auto& src = loadDataset(in.ref, warnings);
      inputs.push_back({in.port, src.item});
      key += in.port + "<" + src.item.id + ";";
    }
    auto it = st_.datasets.find(key);
    if (it == st_.datasets.end()) it = st_.datasets.emplace(key, load(*d, params, inputs, key)).first;
    // Every row that uses a load carries its warnings, whichever process or point loaded it.
    for (const auto& w : it->second.warnings) warnings.push_back(w);
    return it->second;
  }

  RunState::Loaded load(const DatasetConfig& d, const Params& params, std::vector<std::pair<std::string, Item>>& inputs,
                        const std::string& key) {
    const std::string& name = d.name;
    StageContext ctx(*d.step.info, params);
    RunState::Loaded loaded;
    for (auto& [port, item] : inputs) {
      if (const PortSpec* spec = d.step.info->input(port); spec && spec->kind == DataKind::Volume)
        storeAs(*spec, item, "source", loaded.columns);
      ctx.setInput(port, item);
    }
    Timer t;
    st_.stage("dataset:" + name, d.step.stage).run(ctx);
    double ms = t.ms();
    if (const PortSpec* spec = d.step.info->datasetOutput())
      if (auto o = ctx.outputs().find(spec->name); o != ctx.outputs().end()) loaded.item = o->second;
    if (!loaded.item.volume && !loaded.item.sparse && !loaded.item.mesh && !loaded.item.contours)
      throw InputError("dataset '" + name + "' produced no volume, mesh or contours");
    loaded.item.id = hex(fnv1a(key));
    loaded.columns["source.time_ms"] = fmtMs(ms);
    addStageColumns(loaded.columns, "source", ctx);
    for (const auto& w : ctx.warnings()) loaded.warnings.push_back("dataset '" + name + "': " + w);
    return loaded;
  }

  const Item* latest(DataKind k) const {
    for (auto it = produced_.rbegin(); it != produced_.rend(); ++it) {
      if (it->kind == k) return &*it;
      if (k == DataKind::Field && it->field) return &*it;
    }
    return nullptr;
  }

  /// The item connected to `port`: the named reference, else (for a required port or one
  /// documenting that default) the latest item of its kind; other optional ports stay unconnected.
  Item resolve(const StepConfig& s, const PortSpec& port, const Params& params, std::vector<std::string>& warnings,
               bool& found) {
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
      // Name what the step did make: an output can depend on its parameters (e.g. vox.distance
      // with storage: sparse makes only `volume`).
      std::string made;
      for (const auto& [pname, item] : it->second) made += (made.empty() ? "" : ", ") + pname;
      const std::string which = dot != std::string::npos ? " '" + in.ref.substr(dot + 1) + "'" : "";
      throw InputError("input '" + port.name + "': step '" + ref + "' produced no " + dataKindName(port.kind) + which +
                       " with its parameters (it made: " + (made.empty() ? "nothing" : made) + ")");
    }
    found = false;
    if (!port.bindsUnnamed()) {
      if (port.requiredBy(params))
        throw InputError("input '" + port.name + "' is required when " + port.required_when +
                         " and has no default: name it (inputs: {" + port.name + ": <step or dataset>})");
      return {};
    }
    if (const Item* it = latest(port.kind)) {
      found = true;
      return *it;
    }
    if (port.requiredBy(params))
      throw InputError(std::string("no ") + dataKindName(port.kind) + " is available for input '" + port.name +
                       "' (connect one with inputs: {" + port.name + ": <step or dataset>})");
    return {};
  }

  /// Gives a volume input the storage its port reads: a sparse item for a dense-only port is
  /// densified once per item (the cost on every row that uses it); a dense item for a sparse-only
  /// port is refused (no stage needs one yet, and a dense volume has no background to choose).
  void storeAs(const PortSpec& port, Item& item, const std::string& label, Row& row) {
    if (port.storage == Storage::either) return;
    if (port.storage == Storage::sparse) {
      if (!item.sparse) throw InputError("input '" + port.name + "' reads a sparse volume; it was given a dense one");
      return;
    }
    if (item.volume || !item.sparse) return;
    auto it = st_.densified.find(item.id);
    if (it == st_.densified.end()) {
      if (st_.densified.size() >= 2) st_.densified.clear();
      RunState::Densified d;
      d.volume = std::make_shared<const AnyVolume>(densify(*item.sparse, &d.stats));
      it = st_.densified.emplace(item.id, std::move(d)).first;
    }
    item.volume = it->second.volume;
    const double ms = row.count(label + ".densify_ms") ? std::stod(row[label + ".densify_ms"]) : 0;
    const double bytes = row.count(label + ".densify_bytes") ? std::stod(row[label + ".densify_bytes"]) : 0;
    row[label + ".densify_ms"] = fmtMs(ms + it->second.stats.ms);
    row[label + ".densify_bytes"] = fmtNumber(bytes + double(it->second.stats.bytes));
  }

  void runStep(const StepConfig& s, Row& row, std::vector<std::string>& warnings) {
    Params params = paramsAt(s, p_);
    StageContext ctx(*s.info, params);
    std::string inputKey;
    for (const auto& port : s.info->inputs) {
      bool found = false;
      Item item = resolve(s, port, params, warnings, found);
      if (!found) continue;
      if (port.kind == DataKind::Field && !item.field) continue;
      if (port.kind == DataKind::Volume) storeAs(port, item, s.label, row);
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
        for (const auto& w : bctx.warnings()) b.warnings.push_back(s.label + ": " + w);
        it = cache.emplace(key, std::move(b)).first;
        ++st_.builds_done;
      }
      for (const auto& w : it->second.warnings) warnings.push_back(w);
      ctx.setBuilt(it->second.data);
      for (const auto& [k, v] : it->second.columns) row[k] = v;
    }
    Timer t;
    setProgressContext(p_.id() + " " + s.label);  // names the stage's progress line on a terminal
    stage.run(ctx);
    row[s.label + ".time_ms"] = fmtMs(t.ms() - ctx.diagnosticMs());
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
      if (item.image) writeImageFiles(*item.image, out_dir_ + "/images/" + base, st_.cfg.images);
      if (item.mesh && st_.cfg.write_meshes) writeMesh(*item.mesh, out_dir_ + "/meshes/" + base + ".ply");
      if ((item.volume || item.sparse) && st_.cfg.write_volumes != "none")
        writeVolumeFile(item, out_dir_ + "/volumes/" + base, st_.cfg.write_volumes);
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

/// What resolved.yaml's run: section records beyond the environment.
struct RunFacts {
  int threads = 1;
  std::string shard = "0/1";    ///< K/N of the sweep's build groups
  int ranks = 1;                ///< MPI ranks that took part
  std::set<std::string> hosts;  ///< every host that made rows
  size_t builds = 0;            ///< stage builds done (cache misses), summed over processes
  std::string merged_from;
};

void writeResolved(const Config& c, const std::string& dir, const RunOptions& opts, const RunFacts& f) {
  YAML::Node r = resolvedNode(c);
  if (YAML::Node facts = inputFactsNode(c); facts.size()) r["inputs"] = facts;  // headers and orientation
  YAML::Node env;
  env["git_revision"] = gitRevision();
  env["compiler"] = compilerId();
  env["cpu"] = cpuModel();
  env["threads"] = f.threads;
  env["config_file"] = c.path;
  env["config_key"] = configKey(c);
  env["quick"] = opts.quick;
  for (const auto& s : opts.sets) env["overrides"].push_back(s);
  env["shard"] = f.shard;
  if (f.ranks > 1) env["ranks"] = f.ranks;
  for (const auto& h : f.hosts) env["hosts"].push_back(h);
  env["builds"] = f.builds;
  if (!f.merged_from.empty()) env["merged_from"] = f.merged_from;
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

/// UTC wall-clock time to the microsecond, ISO 8601 (the `started` column: fine enough to lay
/// the rows of ranks and shards on one time line, and to measure the driver between points).
std::string utcNow() {
  using namespace std::chrono;
  const auto now = system_clock::now();
  const std::time_t t = system_clock::to_time_t(now);
  const long us = long(duration_cast<microseconds>(now.time_since_epoch()).count() % 1000000);
  std::tm tm{};
  ::gmtime_r(&t, &tm);
  char b[48];
  std::snprintf(b, sizeof b, "%04d-%02d-%02dT%02d:%02d:%02d.%06ldZ", tm.tm_year + 1900, tm.tm_mon + 1, tm.tm_mday,
                tm.tm_hour, tm.tm_min, tm.tm_sec, us);
  return b;
}

std::atomic<int> g_interrupts{0};
extern "C" void onSigint(int) {
  // First SIGINT: end the current point (its long loops stop: failed, "interrupted"), write
  // everything, stop. Second: die now.
  cancelRequest().store(true);
  if (g_interrupts.fetch_add(1) >= 1) {
    std::signal(SIGINT, SIG_DFL);
    std::raise(SIGINT);
  }
}

std::string shardText(int k, int n) { return std::to_string(k) + "/" + std::to_string(n); }

/// The repetitions of a point still to record; none: the point (warm-ups included) is skipped.
bool pointDone(const Config& c, const SweepPoint& p, const Done& done) {
  for (int r = 0; r < c.repeats; ++r)
    if (!done.count({p.id(), r})) return false;
  return true;
}

}  // namespace

std::string gitRevision() {
  std::string rev = runCommand(std::string("git -C '") + VOXLAB_SOURCE_DIR + "' rev-parse --short=12 HEAD 2>/dev/null");
  if (rev.empty()) return "unknown";
  if (!runCommand(std::string("git -C '") + VOXLAB_SOURCE_DIR + "' status --porcelain --untracked-files=no 2>/dev/null")
           .empty())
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

namespace run_internal {

Stage& RunState::stage(const std::string& key, const std::string& name) {
  auto& s = stages[key];
  if (!s) s = Registry::create(name);
  return *s;
}

bool interrupted() { return g_interrupts.load() > 0; }

InterruptScope::InterruptScope() {
  g_interrupts = 0;
  cancelRequest().store(false);
  old = std::signal(SIGINT, onSigint);
}
InterruptScope::~InterruptScope() {
  std::signal(SIGINT, old);
  cancelRequest().store(false);
}

GroupOutput runGroup(RunState& st, const std::vector<SweepPoint>& points, const BuildGroup& g, const Done& done,
                     const std::string& files_dir, const Provenance& prov, const std::vector<std::string>& columns,
                     const std::function<bool()>& stop, const std::function<void(const Rows&)>& emit) {
  GroupOutput out;
  const Config& c = st.cfg;
  for (size_t idx : g.points) {
    const SweepPoint& p = points[idx];
    if (pointDone(c, p, done)) {
      out.skipped += size_t(c.repeats);
      continue;
    }
    if (stop()) break;
    Rows made;
    bool first_recorded = true;
    for (int r = -c.warmups; r < c.repeats; ++r) {
      if (r >= 0 && done.count({p.id(), r})) {
        ++out.skipped;
        first_recorded = false;
        continue;
      }
      const std::string started = utcNow();
      PointRunner pr(st, p, files_dir, r >= 0 && first_recorded);
      Row row = pr.run();
      if (r < 0) continue;  // warm-up
      first_recorded = false;
      row["repeat"] = std::to_string(r);
      row["host"] = prov.host;
      row["worker"] = prov.worker;
      row["started"] = started;
      if (row["status"] != "ok") ++out.failed;
      made.push_back(toCells(row, columns));
    }
    emit(made);
    out.rows += made.size();
  }
  return out;
}

OpenRun::OpenRun(const Config& c, const RunOptions& o) : cfg(c), opts(o) {
  dir = o.out_dir.empty() ? "runs/" + c.experiment : o.out_dir;
  threads = o.threads > 0 ? o.threads : tbb::info::default_concurrency();
  lock = std::make_unique<RunFolderLock>(dir);
  columns = runColumns(c);
  if (o.resume && fs::exists(dir + "/resolved.yaml")) {
    YAML::Node r = YAML::LoadFile(dir + "/resolved.yaml");
    if (r["run"] && r["run"]["config_key"] && r["run"]["config_key"].as<std::string>() != configKey(c))
      throw InputError(dir +
                       ": cannot resume: the config changed since that run (delete the directory or drop --resume)");
  }
  journal = std::make_unique<RunsJournal>(dir + "/runs.csv", columns, o.resume);
  for (const auto& r : journal->kept()) done.insert({r[0], std::stoi(r[1])});
  points = expandSweep(c);
  groups = buildGroups(c, points);
  mine = shardGroups(groups, o.shard_k, o.shard_n);
  hosts.insert(hostName());
  writeEffectiveConfig(c, dir);
  RunFacts f;
  f.threads = threads;
  f.shard = shardText(o.shard_k, o.shard_n);
  f.hosts = hosts;
  writeResolved(c, dir, o, f);
}

void OpenRun::close() {
  journal->finish();
  RunFacts f;
  f.threads = threads;
  f.shard = shardText(opts.shard_k, opts.shard_n);
  f.ranks = ranks;
  f.hosts = hosts;
  f.builds = builds;
  writeResolved(cfg, dir, opts, f);
  writeReports(cfg, dir);
}

}  // namespace run_internal

namespace {

/// The progress line on a terminal: point i of n, elapsed, ETA.
class Progress {
 public:
  Progress(bool on, size_t total) : on_(on && ::isatty(2)), total_(total) {}
  ~Progress() {
    if (on_) std::fprintf(stderr, "\r\033[K");
  }
  void point(const std::string& what) {
    ++finished_;
    if (!on_) return;
    double el = clock_.ms() / 1000.0;
    double eta = el / double(finished_) * double(total_ > finished_ ? total_ - finished_ : 0);
    std::fprintf(stderr, "\r\033[K[%zu/%zu] %s  elapsed %.1fs  eta %.1fs", finished_, total_, what.c_str(), el, eta);
  }

 private:
  bool on_;
  size_t total_, finished_ = 0;
  Timer clock_;
};

}  // namespace

RunResult runExperiment(const Config& c, const RunOptions& opts) {
  if (mpi::size() > 1) return mpi::runOverRanks(c, opts);
  InterruptScope scope;  // before the folder opens: a SIGINT from then on ends the run cleanly
  OpenRun run(c, opts);
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, size_t(run.threads));
  RunResult res;
  res.out_dir = run.dir;
  for (size_t g : run.mine) res.points += run.groups[g].points.size();
  RunState state(c);
  const Provenance prov{hostName(), opts.shard_n > 1 ? "shard " + shardText(opts.shard_k, opts.shard_n) : "local"};
  Progress progress(opts.progress, res.points);
  TerminalProgress stage_progress(opts.progress && ::isatty(2));  // long stages' percent (core/progress.h)
  for (size_t gi : run.mine) {
    if (interrupted()) break;
    auto out = runGroup(state, run.points, run.groups[gi], run.done, run.dir, prov, run.columns, interrupted,
                        [&](const Rows& rows) {
                          for (const auto& r : rows) run.journal->append(r);
                          if (!rows.empty()) progress.point(rows[0][0] + " " + rows[0][4]);
                        });
    res.rows += out.rows;
    res.failed += out.failed;
    res.skipped += out.skipped;
  }
  run.builds = state.builds_done;
  res.builds = run.builds;
  res.interrupted = interrupted();
  run.close();
  return res;
}

void writeReports(const Config& c, const std::string& dir) {
  CsvTable runs = readCsv(dir + "/runs.csv");
  CsvTable summary = summarise(c, runs);
  writeFileAtomic(dir + "/summary.csv", formatCsv(summary));
  for (const auto& ch : c.charts) writeChart(c, ch, summary, dir);
  const std::string provenance = runProvenance(dir).sentence();
  for (const auto& t : c.tables) writeFileAtomic(dir + "/" + t.name + ".md", renderTable(c, t, summary, provenance));
  if (c.images.any())
    for (const auto& t : c.tables) writeContactSheet(c, t, summary, dir);
  try {
    writeHtmlReport(c, dir);
  } catch (const std::exception& e) {  // the CSVs are written; the page is a convenience
    std::fprintf(stderr, "voxlab: warning: index.html not written: %s\n", e.what());
  }
}

namespace {

struct ShardDir {
  std::string dir;
  int k = 0, n = 1;
  YAML::Node run;
  CsvTable rows;
};

ShardDir readShard(const std::string& d, const std::vector<std::string>& columns) {
  ShardDir s;
  s.dir = d;
  if (!fs::exists(d + "/resolved.yaml")) throw InputError(d + ": no resolved.yaml: not a voxlab run folder");
  s.run = YAML::LoadFile(d + "/resolved.yaml")["run"];
  const std::string shard = s.run && s.run["shard"] ? s.run["shard"].as<std::string>() : "";
  if (!parseShard(shard, s.k, s.n)) throw InputError(d + "/resolved.yaml: no valid run.shard (K/N): not a shard");
  s.rows = readCsv(d + "/runs.csv");
  if (s.rows.header != columns) throw InputError(d + "/runs.csv: columns differ from the config's");
  return s;
}

/// Refuses a shard set that is not one whole sweep: mixed N, a shard twice, shards missing, or
/// a shard whose run did not finish (unless `partial`).
void checkShardSet(const std::vector<ShardDir>& shards, const std::vector<size_t>& expected_rows, bool partial) {
  const int n = shards[0].n;
  std::map<int, std::string> byK;
  for (const auto& s : shards) {
    if (s.n != n)
      throw InputError("merge: " + s.dir + " is shard " + shardText(s.k, s.n) + " but " + shards[0].dir + " is " +
                       shardText(shards[0].k, n) + ": not one shard set");
    if (!byK.emplace(s.k, s.dir).second)
      throw InputError("merge: shard " + shardText(s.k, n) + " given twice (" + byK[s.k] + ", " + s.dir + ")");
  }
  if (partial) return;
  std::string missing;
  for (int k = 0; k < n; ++k)
    if (!byK.count(k)) missing += (missing.empty() ? "" : ", ") + shardText(k, n);
  if (!missing.empty())
    throw InputError("merge: incomplete shard set: missing shard " + missing + " (run them, or pass --partial)");
  for (const auto& s : shards)
    if (s.rows.rows.size() < expected_rows[size_t(s.k)])
      throw InputError("merge: shard " + shardText(s.k, n) + " (" + s.dir + ") is incomplete: " +
                       std::to_string(s.rows.rows.size()) + " of " + std::to_string(expected_rows[size_t(s.k)]) +
                       " rows (finish it with --resume, or pass --partial)");
}

}  // namespace

RunResult mergeRuns(const std::vector<std::string>& shard_dirs, const std::string& out_dir, bool partial) {
  if (shard_dirs.empty()) throw InputError("merge: no shard directories given");
  const std::string text = readFile(shard_dirs[0] + "/config.yaml");
  for (const auto& d : shard_dirs)
    if (readFile(d + "/config.yaml") != text)
      throw InputError(d + ": its config.yaml differs from " + shard_dirs[0] + "'s: not shards of one experiment");
  const std::optional<Config> cfg = loadRunConfig(shard_dirs[0]);  // paths resolved as the shards had them
  const auto columns = runColumns(*cfg);
  std::vector<ShardDir> shards;
  for (const auto& d : shard_dirs) shards.push_back(readShard(d, columns));
  const auto points = expandSweep(*cfg);
  const auto groups = buildGroups(*cfg, points);
  std::vector<size_t> expected(size_t(shards[0].n), 0);
  for (int k = 0; k < shards[0].n; ++k)
    for (size_t g : shardGroups(groups, k, shards[0].n))
      expected[size_t(k)] += groups[g].points.size() * size_t(cfg->repeats);
  checkShardSet(shards, expected, partial);

  RunFolderLock lock(out_dir);
  std::vector<std::vector<std::string>> rows;
  std::set<std::pair<std::string, std::string>> seen;
  RunResult res;
  RunFacts facts;
  facts.shard = "0/1";
  for (const auto& s : shards) {
    for (const auto& r : s.rows.rows) {
      if (!seen.insert({r[0], r[1]}).second)
        throw InputError(s.dir + "/runs.csv: point " + r[0] + " repeat " + r[1] + " appears in two shards");
      if (r[2] != "ok") ++res.failed;
      rows.push_back(r);
    }
    if (s.run["hosts"])
      for (const auto& h : s.run["hosts"]) facts.hosts.insert(h.as<std::string>());
    if (s.run["builds"]) facts.builds += s.run["builds"].as<size_t>();
    if (s.run["threads"]) facts.threads = std::max(facts.threads, s.run["threads"].as<int>());
    for (const char* sub : {"images", "meshes", "volumes"}) {
      if (!fs::exists(s.dir + "/" + sub)) continue;
      fs::create_directories(out_dir + "/" + sub);
      for (const auto& f : fs::directory_iterator(s.dir + "/" + sub))
        fs::copy_file(f.path(), out_dir + "/" + sub + "/" + f.path().filename().string(),
                      fs::copy_options::overwrite_existing);
    }
    facts.merged_from += (facts.merged_from.empty() ? "" : ", ") + s.dir;
  }
  std::sort(rows.begin(), rows.end(), rowLess);
  res.rows = rows.size();
  res.builds = facts.builds;
  res.out_dir = out_dir;
  writeFileAtomic(out_dir + "/config.yaml", text);
  writeFileAtomic(out_dir + "/runs.csv", formatCsv({columns, rows}));
  writeResolved(*cfg, out_dir, RunOptions{}, facts);
  writeReports(*cfg, out_dir);
  return res;
}

}  // namespace voxlab::driver
