#include "journal.h"

#include <algorithm>
#include <filesystem>

#include "core/error.h"
#include "csv.h"

namespace voxlab::driver {

bool rowLess(const std::vector<std::string>& a, const std::vector<std::string>& b) {
  if (a[0] != b[0]) return a[0].size() != b[0].size() ? a[0].size() < b[0].size() : a[0] < b[0];
  return std::stol(a[1]) < std::stol(b[1]);
}

RunsJournal::RunsJournal(std::string path, std::vector<std::string> header, bool resume)
    : path_(std::move(path)), header_(std::move(header)) {
  if (resume && std::filesystem::exists(path_)) {
    const std::string text = readFile(path_);
    CsvTable old = parseCsv(text);
    if (old.header != header_)
      throw InputError(
          path_ + ": cannot resume: its columns differ from this config's (delete the directory or drop --resume)");
    // A row is complete only when its line ended: the last one of a killed run may be torn.
    if (!text.empty() && text.back() != '\n' && !old.rows.empty()) old.rows.pop_back();
    for (auto& r : old.rows)
      if (r.size() == header_.size()) kept_.push_back(std::move(r));
  }
  rows_ = kept_;
  std::sort(rows_.begin(), rows_.end(), rowLess);
  writeFileAtomic(path_, formatCsv({header_, rows_}));
  open("ab");
}

RunsJournal::~RunsJournal() {
  if (file_) std::fclose(file_);
}

void RunsJournal::open(const char* mode) {
  file_ = std::fopen(path_.c_str(), mode);
  if (!file_) throw IoError(path_ + ": cannot open for appending");
}

void RunsJournal::append(const std::vector<std::string>& row) {
  std::string line = formatCsv({row, {}});
  std::lock_guard<std::mutex> lock(mutex_);
  rows_.push_back(row);
  if (std::fwrite(line.data(), 1, line.size(), file_) != line.size() || std::fflush(file_) != 0)
    throw IoError(path_ + ": write failed (disk full or read-only?)");
}

void RunsJournal::finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::sort(rows_.begin(), rows_.end(), rowLess);
  if (file_) std::fclose(file_);
  file_ = nullptr;
  writeFileAtomic(path_, formatCsv({header_, rows_}));
  open("ab");
}

}  // namespace voxlab::driver
