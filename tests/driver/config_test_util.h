// Running shipped experiment configs in their --quick variants from tests, and reading results.
#pragma once

#include <fcntl.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "cli.h"
#include "columns.h"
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
inline driver::CsvTable runQuick(const std::string& config, const std::string& name,
                                 std::vector<std::string> extra = {}) {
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

/// A Markdown table without its "Measured on <machine>, <dates>; revision <rev>." sentence (the
/// only part that differs between two runs of a config without timing rows), as text.
inline std::string stableTable(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return std::regex_replace(ss.str(), std::regex(" Measured on [^\n]*; revision [^ \n]*\\."), "");
}

/// A numeric cell (expects it present).
inline double num(const driver::CsvTable& t, size_t row, const std::string& col) {
  const std::string& s = t.cell(row, col);
  EXPECT_FALSE(s.empty()) << col;
  return s.empty() ? -1 : std::stod(s);
}

/// A CSV file without its timing and provenance columns (the only ones that may differ between
/// two runs of one config), as text.
inline std::string stableCsv(const std::filesystem::path& p) {
  driver::CsvTable t = driver::readCsv(p.string()), o;
  std::vector<size_t> keep;
  for (size_t i = 0; i < t.header.size(); ++i)
    if (!driver::isVolatileColumn(t.header[i])) {
      keep.push_back(i);
      o.header.push_back(t.header[i]);
    }
  for (const auto& r : t.rows) {
    o.rows.emplace_back();
    for (size_t i : keep) o.rows.back().push_back(r[i]);
  }
  return driver::formatCsv(o);
}

/// Starts the voxlab binary with @p args in a child process (output to /dev/null), for tests
/// that signal or kill a run; returns its pid.
inline pid_t spawnVoxlab(std::vector<std::string> args) {
  const pid_t pid = ::fork();
  if (pid != 0) return pid;
  const int devnull = ::open("/dev/null", O_WRONLY);
  ::dup2(devnull, 1);
  ::dup2(devnull, 2);
  std::vector<char*> argv = {const_cast<char*>(VOXLAB_BIN)};
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  ::execv(VOXLAB_BIN, argv.data());
  ::_exit(127);
}

/// A file's bytes ("" when it is missing).
inline std::string fileBytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace voxlab::testutil
