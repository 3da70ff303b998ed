// Sweeps beyond one process: build groups (each build once whatever the shard count), shards of
// contiguous groups, merge refusing incomplete shard sets, runs.csv streamed row by row (a torn
// line and a SIGKILL are resumed), provenance columns, run-folder locking and exit statuses.
#include <gtest/gtest.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include "columns.h"
#include "core/error.h"
#include "config.h"
#include "csv.h"
#include "driver/config_test_util.h"
#include "io/volume_io.h"
#include "mpi/mpi_run.h"
#include "run_folder.h"
#include "schedule.h"
#include "sweep.h"

using namespace voxlab::driver;
using voxlab::testutil::freshDir;
using voxlab::testutil::runCli;
namespace fs = std::filesystem;

namespace {

// Two octree builds (shell off / on) x 12 thresholds (query): the build-heavy sweep.
const char* kOctreeSweep = R"(
experiment: tests/octree_sweep
datasets:
  sphere: {stage: source.sphere, params: {dims: [20, 20, 20], radius: 7}}
steps:
  - {stage: iso.octree, label: oct, params: {threshold: 0}}
  - {stage: metric.mesh_topology, label: topo}
sweep:
  grid:
    oct.shell: [false, true]
    oct.threshold: [-3, -2.5, -2, -1.5, -1, -0.5, 0, 0.5, 1, 1.5, 2, 2.5]
repeats: 1
outputs: {images: false}
)";

Config load(const std::string& text) {
  Diagnostics d;
  auto c = loadConfigText(text, "inline.yaml", {}, d);
  EXPECT_TRUE(c) << d.str();
  return *c;
}

fs::path writeConfig(const fs::path& dir, const std::string& text) {
  fs::path p = dir / "c.yaml";
  std::ofstream(p) << text;
  return p;
}

size_t resolvedBuilds(const fs::path& dir) {
  return YAML::LoadFile((dir / "resolved.yaml").string())["run"]["builds"].as<size_t>();
}

std::string stable(const fs::path& p) { return voxlab::testutil::stableCsv(p); }
std::string text(const fs::path& p) { return voxlab::testutil::fileBytes(p); }

}  // namespace

TEST(Sweep, PointIdsArePaddedToTheSweepSoTheySortAsNumbers) {
  std::string values;
  for (int i = 0; i < 10001; ++i) values += (i ? ", " : "") + std::to_string(i % 7);
  Config c = load(
      "experiment: t\ndatasets:\n  a: {stage: source.sphere}\nsteps:\n"
      "  - {stage: iso.marching_cubes, label: mc, params: {threshold: 0}}\n"
      "sweep:\n  grid:\n    mc.threshold: [" +
      values + "]\n");
  auto pts = expandSweep(c);
  ASSERT_EQ(pts.size(), 10001u);
  EXPECT_EQ(pts[7].id(), "p00007");
  EXPECT_EQ(pts[10000].id(), "p10000");
  EXPECT_LT(pts[9999].id(), pts[10000].id());
  EXPECT_EQ(expandSweep(load(kOctreeSweep))[3].id(), "p0003");  // small sweeps keep four digits
}

TEST(Schedule, BuildGroupsShareEveryBuildAndShardsNeverSplitThem) {
  Config c = load(kOctreeSweep);
  auto pts = expandSweep(c);
  auto groups = buildGroups(c, pts);
  ASSERT_EQ(groups.size(), 2u);  // oct.threshold is a query parameter of the last building step
  EXPECT_EQ(groups[0].points.size(), 12u);
  EXPECT_EQ(groups[1].points.front(), 12u);
  for (int n : {1, 2, 3, 5}) {
    std::vector<int> owner(groups.size(), -1);
    for (int k = 0; k < n; ++k) {
      auto mine = shardGroups(groups, k, n);
      for (size_t i = 1; i < mine.size(); ++i)
        EXPECT_EQ(mine[i], mine[i - 1] + 1) << "shard " << k << "/" << n << " not contiguous";
      for (size_t g : mine) {
        EXPECT_EQ(owner[g], -1) << "group " << g << " in two shards";
        owner[g] = k;
      }
    }
    for (int o : owner) EXPECT_GE(o, 0);
  }
}

TEST(Schedule, ShardsBalanceEstimatedCost) {
  // Without a building step every point is a group; the big dataset's points weigh more.
  Config c = load(R"(
experiment: t
datasets:
  big: {stage: source.sphere, params: {dims: [64, 64, 64]}}
  small: {stage: source.sphere, params: {dims: [8, 8, 8]}}
steps:
  - {stage: iso.marching_cubes, label: mc, params: {threshold: 0}}
sweep:
  grid:
    mc.threshold: [0, 1, 2, 3]
)");
  auto groups = buildGroups(c, expandSweep(c));
  ASSERT_EQ(groups.size(), 8u);
  EXPECT_GT(groups[0].cost, 100 * groups[7].cost);
  auto first = shardGroups(groups, 0, 2), second = shardGroups(groups, 1, 2);
  EXPECT_EQ(first.size(), 2u);   // half of the big dataset's points ...
  EXPECT_EQ(second.size(), 6u);  // ... against the other half and every small one
  auto order = largestFirst(groups);
  EXPECT_EQ(order.front(), 0u);
  EXPECT_EQ(order.back(), 7u);
}

TEST(Schedule, ShardTextsAndSlurmVariables) {
  int k = -1, n = -1;
  EXPECT_TRUE(parseShard("1/3", k, n));
  EXPECT_EQ(k, 1);
  EXPECT_EQ(n, 3);
  for (const char* bad : {"1/2/3", "3/3", "-1/2", "1/0", "1/2x", "", "a/b"}) EXPECT_FALSE(parseShard(bad, k, n)) << bad;
  std::string why;
  ::unsetenv("SLURM_ARRAY_TASK_ID");
  EXPECT_FALSE(slurmShard(k, n, why));
  EXPECT_NE(why.find("SLURM_ARRAY_TASK_ID"), std::string::npos);
  ::setenv("SLURM_ARRAY_TASK_ID", "7", 1);
  ::setenv("SLURM_ARRAY_TASK_MIN", "5", 1);
  ::setenv("SLURM_ARRAY_TASK_COUNT", "4", 1);
  ASSERT_TRUE(slurmShard(k, n, why)) << why;
  EXPECT_EQ(k, 2);
  EXPECT_EQ(n, 4);
  ::setenv("SLURM_ARRAY_TASK_ID", "9", 1);  // past the array's last task
  EXPECT_FALSE(slurmShard(k, n, why));
  for (const char* v : {"SLURM_ARRAY_TASK_ID", "SLURM_ARRAY_TASK_MIN", "SLURM_ARRAY_TASK_COUNT"}) ::unsetenv(v);
}

TEST(ScaleOut, BuildHeavySweepBuildsOnceWhateverTheShardCount) {
  auto dir = freshDir("scaleout", "builds");
  auto cfg = writeConfig(dir, kOctreeSweep).string();
  std::string err;
  ASSERT_EQ(runCli({"run", cfg, "--no-progress", "--out", (dir / "single").string()}, &err), 0) << err;
  EXPECT_EQ(resolvedBuilds(dir / "single"), 2u);
  for (int n : {2, 3}) {
    std::vector<std::string> merge = {"merge", "--out", (dir / ("merged" + std::to_string(n))).string()};
    size_t builds = 0;
    for (int k = 0; k < n; ++k) {
      auto out = dir / ("s" + std::to_string(k) + "of" + std::to_string(n));
      ASSERT_EQ(runCli({"run", cfg, "--no-progress", "--shard", std::to_string(k) + "/" + std::to_string(n), "--out",
                        out.string()},
                       &err),
                0)
          << err;
      builds += resolvedBuilds(out);
      merge.push_back(out.string());
    }
    EXPECT_EQ(builds, 2u) << n << " shards";
    ASSERT_EQ(runCli(merge, &err), 0) << err;
    EXPECT_EQ(resolvedBuilds(dir / ("merged" + std::to_string(n))), 2u);
    EXPECT_EQ(stable(dir / "single/runs.csv"), stable(dir / ("merged" + std::to_string(n)) / "runs.csv"));
    EXPECT_EQ(stable(dir / "single/summary.csv"), stable(dir / ("merged" + std::to_string(n)) / "summary.csv"));
  }
}

TEST(ScaleOut, MergeRefusesAnIncompleteShardSetUnlessPartial) {
  auto dir = freshDir("scaleout", "merge");
  auto cfg = writeConfig(dir, kOctreeSweep).string();
  std::string err;
  for (int k = 0; k < 2; ++k)
    ASSERT_EQ(runCli({"run", cfg, "--no-progress", "--shard", std::to_string(k) + "/3", "--out",
                      (dir / std::to_string(k)).string()},
                     &err),
              0);
  EXPECT_EQ(runCli({"merge", "--out", (dir / "m").string(), (dir / "0").string(), (dir / "1").string()}, &err), 2);
  EXPECT_NE(err.find("missing shard 2/3"), std::string::npos) << err;
  EXPECT_EQ(
      runCli({"merge", "--partial", "--out", (dir / "p").string(), (dir / "0").string(), (dir / "1").string()}, &err),
      0)
      << err;

  ASSERT_EQ(runCli({"run", cfg, "--no-progress", "--shard", "2/3", "--out", (dir / "2").string()}, &err), 0);
  // An unfinished shard: its last row lost (shard 1/3 holds no group: 2 groups over 3 shards).
  CsvTable t = readCsv((dir / "2/runs.csv").string());
  ASSERT_FALSE(t.rows.empty());
  t.rows.pop_back();
  writeFileAtomic((dir / "2/runs.csv").string(), formatCsv(t));
  EXPECT_EQ(
      runCli({"merge", "--out", (dir / "m").string(), (dir / "0").string(), (dir / "1").string(), (dir / "2").string()},
             &err),
      2);
  EXPECT_NE(err.find("shard 2/3"), std::string::npos) << err;
  EXPECT_NE(err.find("incomplete"), std::string::npos) << err;
  // Shards of different splits are not one set.
  ASSERT_EQ(runCli({"run", cfg, "--no-progress", "--shard", "0/2", "--out", (dir / "x").string()}, &err), 0);
  EXPECT_EQ(
      runCli({"merge", "--partial", "--out", (dir / "m").string(), (dir / "0").string(), (dir / "x").string()}, &err),
      2);
  EXPECT_NE(err.find("not one shard set"), std::string::npos) << err;
}

TEST(ScaleOut, RowsRecordHostWorkerAndStartAndResolvedListsHosts) {
  auto dir = freshDir("scaleout", "prov");
  std::string err;
  ASSERT_EQ(
      runCli({"run", "tests/configs/tiny.yaml", "--quick", "--no-progress", "--shard", "1/2", "--out", dir.string()},
             &err),
      0);
  CsvTable t = readCsv((dir / "runs.csv").string());
  ASSERT_FALSE(t.rows.empty());
  for (size_t i = 0; i < t.rows.size(); ++i) {
    EXPECT_EQ(t.cell(i, "host"), hostName());
    EXPECT_EQ(t.cell(i, "worker"), "shard 1/2");
    EXPECT_EQ(t.cell(i, "started").size(), 27u) << t.cell(i, "started");  // 2026-12-19T21:03:04.123456Z
  }
  auto run = YAML::LoadFile((dir / "resolved.yaml").string())["run"];
  EXPECT_EQ(run["hosts"][0].as<std::string>(), hostName());
  EXPECT_EQ(run["shard"].as<std::string>(), "1/2");
  // Provenance stays out of the summary, which is the same whatever ran it.
  EXPECT_EQ(readCsv((dir / "summary.csv").string()).column("worker"), -1);
}

TEST(ScaleOut, TornLastLineIsDroppedAndRunAgainOnResume) {
  auto full = freshDir("scaleout", "torn_full"), part = freshDir("scaleout", "torn_part");
  ASSERT_EQ(runCli({"run", "tests/configs/tiny.yaml", "--no-progress", "--out", full.string()}), 0);
  ASSERT_EQ(runCli({"run", "tests/configs/tiny.yaml", "--no-progress", "--out", part.string()}), 0);
  std::string csv = text(part / "runs.csv");
  csv.resize(csv.size() * 2 / 3);  // cut inside a row, as a kill during a write would
  ASSERT_NE(csv.back(), '\n');
  std::ofstream(part / "runs.csv", std::ios::binary | std::ios::trunc) << csv;
  std::string err;
  ASSERT_EQ(runCli({"run", "tests/configs/tiny.yaml", "--no-progress", "--resume", "--out", part.string()}, &err), 0)
      << err;
  EXPECT_EQ(stable(full / "runs.csv"), stable(part / "runs.csv"));
}

TEST(ScaleOut, SigkillThenResumeGivesTheUninterruptedRun) {
  auto full = freshDir("scaleout", "kill_full"), part = freshDir("scaleout", "kill_part");
  const std::vector<std::string> args = {
      "run", "tests/configs/tiny.yaml", "--set", "repeats=30", "--threads", "1", "--no-progress"};
  auto with = [&](std::vector<std::string> a, const fs::path& out) {
    a.push_back("--out");
    a.push_back(out.string());
    return a;
  };
  ASSERT_EQ(runCli(with(args, full)), 0);
  const pid_t pid = voxlab::testutil::spawnVoxlab(with(args, part));
  ASSERT_GT(pid, 0);
  // Rows are appended as points finish: kill once some are there, mid-run.
  for (int i = 0; i < 1500; ++i) {
    if (fs::exists(part / "runs.csv") && readCsv((part / "runs.csv").string()).rows.size() >= 30) break;
    ::usleep(10000);
  }
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run ended before it could be killed";
  const size_t before = readCsv((part / "runs.csv").string()).rows.size();
  EXPECT_GE(before, 30u);
  EXPECT_LT(before, 180u);
  std::string out, err;
  ASSERT_EQ(runCli(with({"run", "tests/configs/tiny.yaml", "--set", "repeats=30", "--threads", "1", "--no-progress",
                         "--resume"},
                        part),
                   &err),
            0)
      << err;
  EXPECT_EQ(stable(full / "runs.csv"), stable(part / "runs.csv"));
  EXPECT_EQ(voxlab::testutil::stableTable(full / "tiny_table.md"),
            voxlab::testutil::stableTable(part / "tiny_table.md"));
  for (const auto& e : fs::directory_iterator(part))
    EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << e.path();
}

TEST(RunFolder, ASecondRunOnOneFolderIsRefusedWhileTheFirstHoldsIt) {
  auto dir = freshDir("scaleout", "lock");
  std::string err;
  {
    RunFolderLock held(dir.string());
    EXPECT_EQ(runCli({"run", "tests/configs/tiny.yaml", "--quick", "--no-progress", "--out", dir.string()}, &err), 2);
    EXPECT_NE(err.find("another voxlab run (pid " + std::to_string(::getpid())), std::string::npos) << err;
    EXPECT_FALSE(fs::exists(dir / "runs.csv"));
  }
  EXPECT_EQ(runCli({"run", "tests/configs/tiny.yaml", "--quick", "--no-progress", "--out", dir.string()}, &err), 0)
      << err;
}

TEST(RunFolder, ForeignFoldersEmptyOutAndUnwritableFoldersAreRefused) {
  auto dir = freshDir("scaleout", "foreign");
  std::ofstream(dir / "notes.txt") << "someone's files";
  std::string err;
  EXPECT_EQ(runCli({"run", "tests/configs/tiny.yaml", "--quick", "--no-progress", "--out", dir.string()}, &err), 2);
  EXPECT_NE(err.find("not a voxlab run folder"), std::string::npos) << err;
  EXPECT_EQ(runCli({"run", "tests/configs/tiny.yaml", "--quick", "--no-progress", "--out", ""}, &err), 2);
  EXPECT_NE(err.find("--out is empty"), std::string::npos) << err;
  EXPECT_EQ(runCli({"run", "tests/configs/tiny.yaml", "--quick", "--no-progress", "--shard", "1/2/3"}, &err), 2);
  // /proc refuses new directories even to root: an I/O failure, not a config error.
  EXPECT_EQ(runCli({"run", "tests/configs/tiny.yaml", "--quick", "--no-progress", "--out", "/proc/voxlab-run"}, &err),
            3);
  EXPECT_NE(err.find("/proc/voxlab-run"), std::string::npos) << err;
}

// ---- MPI: mpirun -n 3 (as root with --allow-run-as-root; --oversubscribe on a 2-core machine) ----

namespace {

std::string mpirun() {
  for (const char* p : {"/usr/bin/mpirun", "/usr/local/bin/mpirun"})
    if (fs::exists(p)) return std::string(p) + " --allow-run-as-root --oversubscribe --bind-to none";
  return "";
}

int shell(const std::string& cmd) {
  const int rc = std::system((cmd + " >/dev/null 2>&1").c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : 128;
}

}  // namespace

TEST(Mpi, RanksGiveTheSingleProcessRunByteForByte) {
  if (!voxlab::driver::mpi::built() || mpirun().empty())
    GTEST_SKIP() << "voxlab built without MPI, or no mpirun (openmpi-bin)";
  auto dir = freshDir("scaleout", "mpi");
  std::string err;
  ASSERT_EQ(runCli({"run", "tests/configs/tiny.yaml", "--no-progress", "--out", (dir / "single").string()}, &err), 0)
      << err;
  ASSERT_EQ(shell(mpirun() + " -n 3 " VOXLAB_BIN " run tests/configs/tiny.yaml --threads 1 --no-progress --out " +
                  (dir / "ranks").string()),
            0);
  EXPECT_EQ(stable(dir / "single/runs.csv"), stable(dir / "ranks/runs.csv"));
  EXPECT_EQ(stable(dir / "single/summary.csv"), stable(dir / "ranks/summary.csv"));
  EXPECT_EQ(voxlab::testutil::stableTable(dir / "single/tiny_table.md"),
            voxlab::testutil::stableTable(dir / "ranks/tiny_table.md"));
  int images = 0;
  for (const auto& e : fs::directory_iterator(dir / "single/images")) {
    EXPECT_EQ(text(e.path()), text(dir / "ranks/images" / e.path().filename())) << e.path();
    ++images;
  }
  EXPECT_EQ(images, 6);
  std::set<std::string> workers;
  CsvTable t = readCsv((dir / "ranks/runs.csv").string());
  for (size_t i = 0; i < t.rows.size(); ++i) workers.insert(t.cell(i, "worker"));
  EXPECT_GE(workers.size(), 2u) << "one rank did all the work";
  for (const auto& w : workers) EXPECT_EQ(w.rfind("rank ", 0), 0u) << w;
  EXPECT_EQ(YAML::LoadFile((dir / "ranks/resolved.yaml").string())["run"]["ranks"].as<int>(), 3);
}

TEST(Mpi, BuildHeavySweepBuildsOnceWhateverTheRankCount) {
  if (!voxlab::driver::mpi::built() || mpirun().empty())
    GTEST_SKIP() << "voxlab built without MPI, or no mpirun (openmpi-bin)";
  auto dir = freshDir("scaleout", "mpi_builds");
  auto cfg = writeConfig(dir, kOctreeSweep).string();
  for (int n : {2, 3}) {
    auto out = dir / ("n" + std::to_string(n));
    ASSERT_EQ(shell(mpirun() + " -n " + std::to_string(n) + " " VOXLAB_BIN " run " + cfg +
                    " --threads 1 --no-progress --out " + out.string()),
              0);
    EXPECT_EQ(resolvedBuilds(out), 2u) << n << " ranks";
    EXPECT_EQ(readCsv((out / "runs.csv").string()).rows.size(), 24u);
  }
}

TEST(Mpi, AKilledJobLeavesAFolderThatResumeCompletes) {
  if (!voxlab::driver::mpi::built() || mpirun().empty())
    GTEST_SKIP() << "voxlab built without MPI, or no mpirun (openmpi-bin)";
  auto dir = freshDir("scaleout", "mpi_kill");
  std::string err;
  const std::string sets = " --set repeats=30 --threads 1 --no-progress";
  ASSERT_EQ(runCli({"run", "tests/configs/tiny.yaml", "--set", "repeats=30", "--threads", "1", "--no-progress", "--out",
                    (dir / "full").string()}),
            0);
  pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::setpgid(0, 0);
    const std::string cmd = "exec " + mpirun() + " -n 3 " VOXLAB_BIN " run tests/configs/tiny.yaml" + sets + " --out " +
                            (dir / "part").string() + " >/dev/null 2>&1";
    ::execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  for (int i = 0; i < 3000; ++i) {
    if (fs::exists(dir / "part/runs.csv") && readCsv((dir / "part/runs.csv").string()).rows.size() >= 30) break;
    ::usleep(10000);
  }
  ::kill(-pid, SIGKILL);  // the whole job: mpirun and every rank
  int status = 0;
  ::waitpid(pid, &status, 0);
  const size_t before = readCsv((dir / "part/runs.csv").string()).rows.size();
  EXPECT_GE(before, 30u);
  EXPECT_LT(before, 180u) << "the job finished before it could be killed";
  // A rank the launcher did not take down with it still holds the folder: wait until it is free.
  for (int i = 0; i < 300; ++i) {
    try {
      RunFolderLock probe((dir / "part").string());
      break;
    } catch (const voxlab::InputError&) { ::usleep(100000); }
  }
  ASSERT_EQ(runCli({"run", "tests/configs/tiny.yaml", "--set", "repeats=30", "--threads", "1", "--no-progress",
                    "--resume", "--out", (dir / "part").string()},
                   &err),
            0)
      << err;
  EXPECT_EQ(stable(dir / "full/runs.csv"), stable(dir / "part/runs.csv"));
}

namespace {
/// A tiny tmpfs of its own (root only): the disk a run fills up or finds read-only.
struct SmallDisk {
  fs::path dir;
  bool ok = false;
  explicit SmallDisk(const std::string& name, const char* options) {
    dir = freshDir("scaleout", name);
    ok = shell(std::string("mount -t tmpfs -o ") + options + " tmpfs " + dir.string()) == 0;
  }
  ~SmallDisk() {
    if (ok) shell("umount " + dir.string());
  }
};

void expectNoTemporaryFiles(const fs::path& dir) {
  for (const auto& e : fs::recursive_directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << e.path();
}
}  // namespace

TEST(RunFolder, AFullDiskIsAnIoFailureAndLeavesNoTemporaryFiles) {
  SmallDisk disk("full_disk", "size=40k");
  if (!disk.ok) GTEST_SKIP() << "cannot mount a tmpfs here (needs root)";
  std::string err;
  EXPECT_EQ(runCli({"run", "tests/configs/tiny.yaml", "--no-progress", "--out", (disk.dir / "run").string()}, &err), 3);
  EXPECT_NE(err.find("disk full"), std::string::npos) << err;
  expectNoTemporaryFiles(disk.dir);
}

TEST(RunFolder, AReadOnlyDiskIsAnIoFailure) {
  SmallDisk disk("ro_disk", "size=4m");
  if (!disk.ok) GTEST_SKIP() << "cannot mount a tmpfs here (needs root)";
  std::string err;
  ASSERT_EQ(runCli({"run", "tests/configs/tiny.yaml", "--quick", "--no-progress", "--out", (disk.dir / "run").string()},
                   &err),
            0);
  ASSERT_EQ(shell("mount -o remount,ro " + disk.dir.string()), 0);
  EXPECT_EQ(runCli({"run", "tests/configs/tiny.yaml", "--quick", "--no-progress", "--resume", "--out",
                    (disk.dir / "run").string()},
                   &err),
            3);
  EXPECT_FALSE(err.empty());
  expectNoTemporaryFiles(disk.dir);
}

TEST(Outputs, EveryPointWritesItsOwnVolumesInTheRunFolder) {
  // Two cell sizes of one contour field: two volumes, never one path overwritten by each point.
  auto dir = freshDir("scaleout", "volumes");
  for (const char* format : {"vdb", "nrrd"}) {
    const std::string cfg = writeConfig(dir, std::string(R"(
experiment: tests/volumes
datasets:
  case: {stage: contour.synthetic, params: {case: 1_2_3}}
steps:
  - {stage: contour.field, label: field, params: {cell_size: 4}}
sweep:
  grid:
    field.cell_size: [4, 6]
outputs: {images: false, volumes: )") + format + "}\n")
                                .string();
    const fs::path out = dir / format;
    std::string err;
    ASSERT_EQ(runCli({"run", cfg, "--no-progress", "--out", out.string()}, &err), 0) << err;
    const fs::path a = out / "volumes" / (std::string("p0000_case_field.") + format);
    const fs::path b = out / "volumes" / (std::string("p0001_case_field.") + format);
    ASSERT_TRUE(fs::exists(a)) << a;
    ASSERT_TRUE(fs::exists(b)) << b;
    auto va = voxlab::io::readVolume(a.string()), vb = voxlab::io::readVolume(b.string());
    EXPECT_NE(voxlab::dimsOf(va)[0], voxlab::dimsOf(vb)[0]);  // cell size 4 against 6
  }
  std::string err;
  EXPECT_EQ(runCli({"check", writeConfig(dir,
                                         "experiment: t\ndatasets:\n  a: {stage: source.sphere}\nsteps:\n"
                                         "  - {stage: iso.marching_cubes, label: mc}\noutputs: {volumes: tiff}\n")
                                 .string()},
                   &err),
            2);
  EXPECT_NE(err.find("outputs.volumes: expected one of none, vdb, nrrd"), std::string::npos) << err;
}
