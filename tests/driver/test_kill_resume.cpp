// SIGKILL at an arbitrary moment, then --resume: the run finishes with the same results (timing
// columns aside) as a run that was never interrupted.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>

#include "columns.h"
#include "driver/config_test_util.h"

using namespace voxlab;
using namespace voxlab::driver;
namespace fs = std::filesystem;

namespace {
/// Rows of a CSV without its timing columns, sorted (a resumed run appends in its own order).
std::vector<std::vector<std::string>> resultRows(const fs::path& csv) {
  const CsvTable t = readCsv(csv.string());
  std::vector<std::vector<std::string>> rows;
  for (const auto& r : t.rows) {
    std::vector<std::string> keep;
    for (size_t i = 0; i < t.header.size() && i < r.size(); ++i)
      if (!isTimingColumn(t.header[i])) keep.push_back(t.header[i] + "=" + r[i]);
    rows.push_back(keep);
  }
  std::sort(rows.begin(), rows.end());
  return rows;
}
}  // namespace

TEST(DriverRun, SigkillThenResumeGivesTheUninterruptedResults) {
  const fs::path whole = testutil::freshDir("kill", "whole"), killed = testutil::freshDir("kill", "killed");
  const std::vector<std::string> args = {"tests/configs/tiny.yaml", "--set", "repeats=20", "--threads", "1", "--no-progress"};
  auto run = [&](const fs::path& out, bool resume) {
    std::vector<std::string> a = {"run"};
    a.insert(a.end(), args.begin(), args.end());
    a.insert(a.end(), {"--out", out.string()});
    if (resume) a.push_back("--resume");
    std::string err;
    EXPECT_EQ(testutil::runCli(a, &err), 0) << err;
  };
  run(whole, false);

  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const int devnull = ::open("/dev/null", O_WRONLY);
    ::dup2(devnull, 1);
    ::dup2(devnull, 2);
    const std::string out = killed.string();
    ::execl(VOXLAB_BIN, VOXLAB_BIN, "run", "tests/configs/tiny.yaml", "--set", "repeats=20", "--threads", "1",
            "--no-progress", "--out", out.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Kill it once the first point is on disk (mid-run: more points are still to come).
  for (int i = 0; i < 1500 && !fs::exists(killed / "runs.csv"); ++i) ::usleep(20000);
  ::usleep(30000);
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run ended before the kill; make it longer";
  run(killed, true);
  EXPECT_EQ(resultRows(killed / "runs.csv"), resultRows(whole / "runs.csv"));
  EXPECT_EQ(resultRows(killed / "summary.csv"), resultRows(whole / "summary.csv"));
}
