// Internals of the run loop shared by the single-process runner and the MPI coordinator and
// workers (experiments/mpi/): the per-process caches, one build group's execution, and the run
// folder's opening and closing.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "config.h"
#include "core/sparse_volume.h"
#include "journal.h"
#include "run_folder.h"
#include "runner.h"
#include "schedule.h"
#include "sweep.h"

namespace voxlab::driver::run_internal {

using Row = std::map<std::string, std::string>;
using Rows = std::vector<std::vector<std::string>>;
/// (point id, repetition) already recorded as ok (resume).
using Done = std::set<std::pair<std::string, int>>;

/// Everything cached across the points one process runs.
struct RunState {
  const Config& cfg;
  std::map<std::string, std::unique_ptr<Stage>> stages;  // by step label / dataset name
  struct Loaded {
    Item item;
    Row columns;                        // source.* columns of the load
    std::vector<std::string> warnings;  // repeated on every row that uses the load
  };
  std::map<std::string, Loaded> datasets;  // by provenance key
  struct Built {
    std::shared_ptr<const void> data;
    Row columns;
    std::vector<std::string> warnings;  // repeated on every row that uses the build
  };
  std::map<std::string, std::map<std::string, Built>> builds;  // label -> key -> built
  /// Dense copies of sparse items for dense-only inputs, by item id, with what the conversion
  /// cost (reported on every row that uses it, whichever point made it: the rows do not depend on
  /// which process ran which point first). Bounded: a sweep's points share few sparse items.
  struct Densified {
    std::shared_ptr<const AnyVolume> volume;
    ConversionStats stats;
  };
  std::map<std::string, Densified> densified;
  size_t builds_done = 0;  ///< stage builds this process ran (cache misses)

  explicit RunState(const Config& c) : cfg(c) {}
  Stage& stage(const std::string& key, const std::string& name);
};

/// Where and by whom rows are made: recorded in the host / worker columns.
struct Provenance {
  std::string host;
  std::string worker;  ///< "local", "rank 2/3" or "shard 1/4"
};

/// What a group left: the rows themselves go to `emit` as each point ends.
struct GroupOutput {
  size_t rows = 0, failed = 0, skipped = 0;
};

/// Runs every (point, repetition) of the group that `done` does not hold, in sweep order, with
/// images and meshes (first recorded repetition) under files_dir. `emit` gets the rows of each point as soon as the point is done. Stops between points when `stop` says so (the rows made so far are emitted).
GroupOutput runGroup(RunState& st, const std::vector<SweepPoint>& points, const BuildGroup& g, const Done& done,
                     const std::string& files_dir, const Provenance& prov, const std::vector<std::string>& columns,
                     const std::function<bool()>& stop, const std::function<void(const Rows&)>& emit);

/// A run folder being written by this process (the only writer: it holds the lock).
struct OpenRun {
  const Config& cfg;
  RunOptions opts;
  std::string dir;
  int threads = 1;
  std::vector<std::string> columns;
  std::vector<SweepPoint> points;
  std::vector<BuildGroup> groups;
  std::vector<size_t> mine;  ///< the groups this run covers (its shard)
  Done done;
  std::set<std::string> hosts;
  size_t builds = 0;
  int ranks = 1;
  std::unique_ptr<RunFolderLock> lock;
  std::unique_ptr<RunsJournal> journal;

  OpenRun(const Config& c, const RunOptions& o);
  /// Sorted runs.csv, final resolved.yaml (hosts, builds), summary, charts and tables.
  void close();
};

/// First SIGINT seen (finish the current point, then stop).
bool interrupted();
/// Installs the SIGINT handler for the lifetime of the object.
struct InterruptScope {
  InterruptScope();
  ~InterruptScope();
  void (*old)(int) = nullptr;
};

}  // namespace voxlab::driver::run_internal
