#include "mpi/mpi_run.h"

#include <mpi.h>
#include <tbb/global_control.h>
#include <tbb/info.h>

#include <climits>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <mutex>
#include <thread>

#include <unistd.h>

#include "columns.h"
#include "core/error.h"
#include "csv.h"
#include "runner_internal.h"

namespace fs = std::filesystem;

namespace voxlab::driver::mpi {

using namespace run_internal;

namespace {

bool g_initialised = false;
int g_rank = 0, g_size = 1;

// Messages. Worker -> 0: kNext (ready for a group), kRows (a finished point's rows and files).
// 0 -> worker: kWork (a group and its already recorded repetitions), kStop.
enum Tag : int { kNext = 1, kRows = 2, kWork = 3, kStop = 4 };

void put(std::string& b, uint64_t v) { b.append(reinterpret_cast<const char*>(&v), sizeof v); }
void put(std::string& b, const std::string& s) {
  put(b, uint64_t(s.size()));
  b += s;
}
uint64_t getU64(const std::string& b, size_t& pos) {
  if (pos + 8 > b.size()) throw std::runtime_error("MPI message truncated");
  uint64_t v;
  std::memcpy(&v, b.data() + pos, 8);
  pos += 8;
  return v;
}
std::string getStr(const std::string& b, size_t& pos) {
  const uint64_t n = getU64(b, pos);
  if (n > b.size() - pos) throw std::runtime_error("MPI message truncated");
  std::string s = b.substr(pos, n);
  pos += n;
  return s;
}

/// A finished point as a worker sends it: rows, output files (relative to the run folder), the
/// builds done since the last message and the worker's host.
struct Payload {
  Rows rows;
  std::vector<std::pair<std::string, std::string>> files;
  uint64_t builds = 0;
  std::string host;
};

std::string pack(const Payload& p) {
  std::string b;
  put(b, p.host);
  put(b, p.builds);
  put(b, uint64_t(p.rows.size()));
  for (const auto& r : p.rows) {
    put(b, uint64_t(r.size()));
    for (const auto& c : r) put(b, c);
  }
  put(b, uint64_t(p.files.size()));
  for (const auto& [name, bytes] : p.files) {
    put(b, name);
    put(b, bytes);
  }
  return b;
}

Payload unpack(const std::string& b) {
  Payload p;
  size_t pos = 0;
  p.host = getStr(b, pos);
  p.builds = getU64(b, pos);
  for (uint64_t i = 0, n = getU64(b, pos); i < n; ++i) {
    std::vector<std::string> r(getU64(b, pos));
    for (auto& c : r) c = getStr(b, pos);
    p.rows.push_back(std::move(r));
  }
  for (uint64_t i = 0, n = getU64(b, pos); i < n; ++i) {
    std::string name = getStr(b, pos);
    p.files.emplace_back(std::move(name), getStr(b, pos));
  }
  return p;
}

void send(int dest, int tag, const std::string& s) {
  if (s.size() > size_t(INT_MAX)) throw std::runtime_error("MPI message over 2 GB (an output file too large to send)");
  MPI_Send(s.data(), int(s.size()), MPI_BYTE, dest, tag, MPI_COMM_WORLD);
}

std::string receive(const MPI_Status& probed) {
  int n = 0;
  MPI_Get_count(&probed, MPI_BYTE, &n);
  std::string s(size_t(n), '\0');
  MPI_Recv(s.data(), n, MPI_BYTE, probed.MPI_SOURCE, probed.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return s;
}

/// Blocking receive that polls, so that a waiting rank does not spin a core its neighbours need.
std::string receiveFrom(int source, MPI_Status& st) {
  for (int flag = 0;;) {
    MPI_Iprobe(source, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st);
    if (flag) return receive(st);
    ::usleep(500);
  }
}

std::string rankText(int r) { return "rank " + std::to_string(r) + "/" + std::to_string(g_size); }

/// Files a point wrote under `dir` (images/, meshes/), read and removed.
std::vector<std::pair<std::string, std::string>> collectFiles(const fs::path& dir) {
  std::vector<std::pair<std::string, std::string>> out;
  if (!fs::exists(dir)) return out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    out.emplace_back(fs::relative(e.path(), dir).string(), readFile(e.path().string()));
  }
  for (const auto& [name, bytes] : out) fs::remove(dir / name);
  return out;
}

/// A group assignment: its index and the repetitions of its points already recorded.
std::string packWork(size_t group, const BuildGroup& g, const std::vector<SweepPoint>& points, const Done& done) {
  std::string b;
  put(b, uint64_t(group));
  Rows pairs;
  for (size_t i : g.points)
    for (auto it = done.lower_bound({points[i].id(), INT_MIN}); it != done.end() && it->first == points[i].id(); ++it)
      pairs.push_back({it->first, std::to_string(it->second)});
  put(b, uint64_t(pairs.size()));
  for (const auto& p : pairs) {
    put(b, p[0]);
    put(b, p[1]);
  }
  return b;
}

RunResult work(const Config& c, const RunOptions& opts) {
  const auto points = expandSweep(c);
  const auto groups = buildGroups(c, points);
  const auto columns = runColumns(c);
  const int threads = opts.threads > 0 ? opts.threads : tbb::info::default_concurrency();
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, size_t(threads));
  const fs::path tmp =
      fs::temp_directory_path() / ("voxlab-rank" + std::to_string(g_rank) + "-" + std::to_string(::getpid()));
  fs::create_directories(tmp);
  RunState state(c);
  const Provenance prov{hostName(), rankText(g_rank)};
  uint64_t sentBuilds = 0;
  for (;;) {
    send(0, kNext, "");
    MPI_Status st;
    const std::string msg = receiveFrom(0, st);
    if (st.MPI_TAG == kStop) break;
    size_t pos = 0;
    const size_t gi = size_t(getU64(msg, pos));
    Done done;
    for (uint64_t i = 0, n = getU64(msg, pos); i < n; ++i) {
      std::string id = getStr(msg, pos);
      done.insert({id, std::stoi(getStr(msg, pos))});
    }
    runGroup(
        state, points, groups.at(gi), done, tmp.string(), prov, columns, [] { return false; },
        [&](const Rows& rows) {
          Payload p{rows, collectFiles(tmp), state.builds_done - sentBuilds, prov.host};
          sentBuilds = state.builds_done;
          send(0, kRows, pack(p));
        });
  }
  std::error_code ec;
  fs::remove_all(tmp, ec);
  return {};
}

/// Rank 0: the run folder, the hand-out of groups, and its own share of the work on a thread.
class Coordinator {
 public:
  Coordinator(const Config& c, const RunOptions& opts) : run_(c, opts), state_(c) {
    std::vector<bool> mine(run_.groups.size(), false);
    for (size_t g : run_.mine) mine[g] = true;
    for (size_t g : largestFirst(run_.groups))
      if (mine[g]) order_.push_back(g);
  }

  RunResult run() {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, size_t(run_.threads));
    std::thread local([this] { workLocally(); });
    serveWorkers();
    local.join();
    RunResult res;
    res.out_dir = run_.dir;
    for (size_t g : run_.mine) res.points += run_.groups[g].points.size();
    res.rows = rows_;
    res.failed = failed_;
    res.skipped = skipped_;
    run_.builds = state_.builds_done + remote_builds_;
    res.builds = run_.builds;
    run_.ranks = g_size;
    res.interrupted = interrupted();
    run_.close();
    if (failure_) std::rethrow_exception(failure_);
    return res;
  }

 private:
  /// The next group to hand out, or -1 when none is left (or the run is stopping).
  long take() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (failure_ || interrupted() || next_ >= order_.size()) return -1;
    return long(order_[next_++]);
  }

  void record(const Rows& rows) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& r : rows) {
      run_.journal->append(r);
      ++rows_;
      if (r[2] != "ok") ++failed_;
    }
  }

  void fail(std::exception_ptr e) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!failure_) failure_ = e;
  }

  void workLocally() {
    const Provenance prov{hostName(), rankText(0)};
    try {
      for (long g; (g = take()) >= 0;) {
        auto out = runGroup(state_, run_.points, run_.groups[size_t(g)], run_.done, run_.dir, prov, run_.columns,
                            interrupted, [this](const Rows& rows) { record(rows); });
        std::lock_guard<std::mutex> lock(mutex_);
        skipped_ += out.skipped;
      }
    } catch (...) { fail(std::current_exception()); }
  }

  void serveWorkers() {
    for (int active = g_size - 1; active > 0;) {
      MPI_Status st;
      const std::string msg = receiveFrom(MPI_ANY_SOURCE, st);
      if (st.MPI_TAG == kRows) {
        try {
          storeFromWorker(unpack(msg));
        } catch (...) { fail(std::current_exception()); }
        continue;
      }
      const long g = take();
      if (g < 0) {
        send(st.MPI_SOURCE, kStop, "");
        --active;
      } else {
        send(st.MPI_SOURCE, kWork, packWork(size_t(g), run_.groups[size_t(g)], run_.points, run_.done));
        std::lock_guard<std::mutex> lock(mutex_);
        for (size_t i : run_.groups[size_t(g)].points)
          for (int r = 0; r < run_.cfg.repeats; ++r) skipped_ += run_.done.count({run_.points[i].id(), r});
      }
    }
  }

  void storeFromWorker(const Payload& p) {
    for (const auto& [name, bytes] : p.files) {
      const fs::path rel(name);
      if (rel.is_absolute() || name.find("..") != std::string::npos)
        throw std::runtime_error("a rank sent an output file outside the run folder: " + name);
      writeFileAtomic(run_.dir + "/" + name, bytes);
    }
    record(p.rows);
    std::lock_guard<std::mutex> lock(mutex_);
    remote_builds_ += p.builds;
    run_.hosts.insert(p.host);
  }

  OpenRun run_;
  RunState state_;
  std::vector<size_t> order_;
  size_t next_ = 0, rows_ = 0, failed_ = 0, skipped_ = 0, remote_builds_ = 0;
  std::mutex mutex_;
  std::exception_ptr failure_;
};

/// Rank 0 could not open the run folder: release the workers before reporting it.
void stopWorkers() {
  for (int active = g_size - 1; active > 0;) {
    MPI_Status st;
    const std::string msg = receiveFrom(MPI_ANY_SOURCE, st);
    if (st.MPI_TAG != kNext) continue;
    send(st.MPI_SOURCE, kStop, "");
    --active;
  }
}

}  // namespace

bool built() { return true; }

void initIfLaunched(int* argc, char*** argv) {
  if (!launchedByMpi()) return;
  int provided = 0;
  MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided);
  g_initialised = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &g_rank);
  MPI_Comm_size(MPI_COMM_WORLD, &g_size);
}

void finalize() {
  if (g_initialised) MPI_Finalize();
  g_initialised = false;
}

int rank() { return g_rank; }
int size() { return g_size; }

RunResult runOverRanks(const Config& c, const RunOptions& opts) {
  if (g_rank != 0) {
    try {
      return work(c, opts);
    } catch (const std::exception& e) {
      // Rank 0 waits for this rank's requests: only aborting the job ends it. The rows recorded
      // so far stay in runs.csv, and --resume completes the run.
      std::fprintf(stderr, "voxlab: %s: error: %s (aborting the job; --resume completes the run)\n",
                   rankText(g_rank).c_str(), e.what());
      MPI_Abort(MPI_COMM_WORLD, 3);
    }
  }
  InterruptScope scope;  // before the folder opens: a SIGINT from then on ends the run cleanly
  std::unique_ptr<Coordinator> coord;
  try {
    coord = std::make_unique<Coordinator>(c, opts);
  } catch (...) {
    stopWorkers();
    throw;
  }
  return coord->run();
}

}  // namespace voxlab::driver::mpi
