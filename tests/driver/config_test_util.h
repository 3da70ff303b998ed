// Running shipped experiment configs in their --quick variants from tests, and reading results.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "cli.h"
#include "csv.h"

namespace voxlab::testutil {

/// Runs `voxlab run config --quick ...` into a fresh temporary directory named @p name and
/// returns its summary.csv (the run must exit 0).
inline driver::CsvTable runQuick(const std::string& config, const std::string& name, std::vector<std::string> extra = {}) {
  namespace fs = std::filesystem;
  fs::path out = fs::temp_directory_path() / ("voxlab_thesis_" + std::to_string(::getpid())) / name;
  fs::remove_all(out);
  std::vector<std::string> args = {"voxlab", "run", config, "--quick", "--no-progress", "--out", out.string()};
  for (auto& e : extra) args.push_back(e);
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  std::ostringstream o, e;
  const int rc = driver::cliMain(int(argv.size()), argv.data(), o, e);
  EXPECT_EQ(rc, 0) << e.str();
  return driver::readCsv((out / "summary.csv").string());
}

/// A numeric cell (expects it present).
inline double num(const driver::CsvTable& t, size_t row, const std::string& col) {
  const std::string& s = t.cell(row, col);
  EXPECT_FALSE(s.empty()) << col;
  return s.empty() ? -1 : std::stod(s);
}

}  // namespace voxlab::testutil
