// The run loop: sweep points x repetitions in build groups (each build once), stage execution
// with build caching, failures recorded per point, runs.csv streamed row by row, resume,
// sharding (contiguous build groups balanced by estimated cost) and MPI ranks.
#pragma once

#include <string>

#include "config.h"

namespace voxlab::driver {

struct RunOptions {
  std::string out_dir;  ///< default runs/<experiment> (untracked; results/ is for committed runs)
  int threads = 0;      ///< 0 = all cores
  bool resume = false;
  int shard_k = 0, shard_n = 1;  ///< this run covers shard K of N (contiguous build groups)
  bool progress = true;          ///< on stderr, only when it is a TTY
  std::string config_text;       ///< the config as given (saved as config.yaml for merge)
  std::vector<std::string> sets;
  bool quick = false;
};

struct RunResult {
  size_t points = 0, rows = 0, failed = 0, skipped = 0;
  size_t builds = 0;  ///< stage builds done (over every rank)
  bool interrupted = false;
  std::string out_dir;
};

/// @brief Runs every (shard-selected) sweep point of `c` and writes runs.csv, summary.csv,
/// resolved.yaml, images, meshes, chart and tables under opts.out_dir. Under mpirun (built with
/// MPI) the ranks share the sweep and rank 0 writes the folder. Throws InputError (config, run
/// folder held by another run) and IoError (results cannot be written).
RunResult runExperiment(const Config& c, const RunOptions& opts);

/// @brief Joins shard outputs (each a run directory) into `out_dir` and regenerates the
/// summary, chart and tables. Throws InputError when the shards are not of one experiment or
/// not one whole shard set (missing or unfinished shards), unless `partial`.
RunResult mergeRuns(const std::vector<std::string>& shard_dirs, const std::string& out_dir, bool partial = false);

/// Regenerates summary.csv, chart and tables of a run directory from its runs.csv.
void writeReports(const Config& c, const std::string& out_dir);

/// Environment facts recorded in resolved.yaml.
std::string gitRevision();
std::string cpuModel();
std::string compilerId();

}  // namespace voxlab::driver
