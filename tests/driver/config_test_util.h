// Running shipped experiment configs in their --quick variants from tests, and reading results.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli.h"
#include "csv.h"

namespace voxlab::testutil {

/// Runs `voxlab <args...>` in-process; returns its exit status (its stderr in @p err).
inline int runCli(std::vector<std::string> args, std::string* err = nullptr) {
  args.insert(args.begin(), "voxlab");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  std::ostringstream o, e;
  const int rc = driver::cliMain(int(argv.size()), argv.data(), o, e);
  if (err) *err = e.str();
  return rc;
}

/// A fresh temporary directory for one test run.
inline std::filesystem::path freshDir(const std::string& group, const std::string& name) {
  namespace fs = std::filesystem;
  fs::path d = fs::temp_directory_path() / ("voxlab_" + group + "_" + std::to_string(::getpid())) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

/// Runs `voxlab run config --quick ...` into a fresh temporary directory named @p name and
/// returns its summary.csv (the run must exit 0).
inline driver::CsvTable runQuick(const std::string& config, const std::string& name, std::vector<std::string> extra = {}) {
  const std::filesystem::path out = freshDir("thesis", name);
  std::vector<std::string> args = {"run", config, "--quick", "--no-progress", "--out", out.string()};
  for (auto& e : extra) args.push_back(e);
  std::string err;
  EXPECT_EQ(runCli(args, &err), 0) << err;
  return driver::readCsv((out / "summary.csv").string());
}

/// Writes @p yaml to a config file and runs it (not quick); returns @p csv ("summary.csv" or
/// "runs.csv") and the exit status in @p rc_out (then a non-zero exit is not a failure).
inline driver::CsvTable runYaml(const std::string& yaml, const std::string& group, const std::string& name,
                                const std::string& csv = "summary.csv", int* rc_out = nullptr) {
  namespace fs = std::filesystem;
  const fs::path dir = freshDir(group, name);
  const fs::path cfg = dir / "c.yaml";
  std::ofstream(cfg) << yaml;
  std::string err;
  const int rc = runCli({"run", cfg.string(), "--no-progress", "--out", (dir / "out").string()}, &err);
  if (rc_out) *rc_out = rc;
  else EXPECT_EQ(rc, 0) << err;
  return driver::readCsv((dir / "out" / csv).string());
}

/// A numeric cell (expects it present).
inline double num(const driver::CsvTable& t, size_t row, const std::string& col) {
  const std::string& s = t.cell(row, col);
  EXPECT_FALSE(s.empty()) << col;
  return s.empty() ? -1 : std::stod(s);
}

}  // namespace voxlab::testutil
