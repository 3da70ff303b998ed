// Build groups and their distribution over shards and MPI ranks.
//
// A build group is the set of sweep points that share their dataset load and every stage build:
// they differ only in query parameters of the last building step or in parameters of the steps
// after it. A group is never split, so a sweep does each build once whatever the number of ranks
// or shards (build once, query many). Without a building step every point is its own group.
#pragma once

#include <string>
#include <vector>

#include "sweep.h"

namespace voxlab::driver {

struct Config;

struct BuildGroup {
  std::vector<size_t> points;  ///< sweep indices, ascending
  double cost = 0;             ///< estimated: dataset voxels x recorded and warm-up runs (+ builds)
};

/// Groups in the order of their first point.
std::vector<BuildGroup> buildGroups(const Config& c, const std::vector<SweepPoint>& points);

/// Shard k of n: a contiguous run of groups (in group order) whose estimated costs are balanced;
/// the n shards cover every group exactly once. Returns group indices.
std::vector<size_t> shardGroups(const std::vector<BuildGroup>& groups, int k, int n);

/// Group indices by decreasing estimated cost (ties: first point first): the order in which the
/// MPI coordinator hands them out.
std::vector<size_t> largestFirst(const std::vector<BuildGroup>& groups);

/// Parses "K/N" (0 <= K < N); false on anything else, trailing characters included.
bool parseShard(const std::string& text, int& k, int& n);
/// The shard of a Slurm array task from SLURM_ARRAY_TASK_ID / _MIN / _COUNT (/ _STEP): false with
/// `why` set when the variables are absent or inconsistent.
bool slurmShard(int& k, int& n, std::string& why);

}  // namespace voxlab::driver
