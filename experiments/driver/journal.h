// runs.csv as a journal: rows are appended and flushed one by one as points finish (constant
// I/O per point however long the sweep), and the file is rewritten once, sorted by point and
// repetition, when the run ends or is interrupted. A process killed mid-row leaves a torn last
// line, which the next --resume drops (and runs again).
#pragma once

#include <cstdio>
#include <mutex>
#include <string>
#include <vector>

namespace voxlab::driver {

class RunsJournal {
 public:
  using Rows = std::vector<std::vector<std::string>>;
  /// Starts runs.csv afresh with `header`, or, when `resume` and the file exists, keeps its
  /// complete rows (returned by kept()) and appends after them. Throws InputError when the
  /// columns differ, IoError when the file cannot be written.
  RunsJournal(std::string path, std::vector<std::string> header, bool resume);
  ~RunsJournal();
  RunsJournal(const RunsJournal&) = delete;
  RunsJournal& operator=(const RunsJournal&) = delete;

  const Rows& kept() const { return kept_; }
  /// Appends one row and flushes it to the file (thread-safe).
  void append(const std::vector<std::string>& row);
  /// Every row so far (kept and appended), sorted by point then repetition, written atomically.
  void finish();

 private:
  void open(const char* mode);
  std::string path_;
  std::vector<std::string> header_;
  Rows kept_, rows_;
  std::FILE* file_ = nullptr;
  std::mutex mutex_;
};

/// Point ids first (zero-padded, so text order is numeric order), then the repetition number.
bool rowLess(const std::vector<std::string>& a, const std::vector<std::string>& b);

}  // namespace voxlab::driver
