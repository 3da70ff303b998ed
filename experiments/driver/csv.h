// Minimal RFC 4180 CSV tables with atomic writes (temp file + rename).
#pragma once

#include <map>
#include <string>
#include <vector>

#include <stdexcept>

namespace voxlab::driver {

/// @brief A result file could not be written (disk full, read-only file system, permissions):
/// not the config's fault, so the CLI gives it an exit status of its own (3).
class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;

  int column(const std::string& name) const;  ///< -1 if absent
  const std::string& cell(size_t row, const std::string& col) const;
};

std::string csvEscape(const std::string& s);
std::string formatCsv(const CsvTable& t);
CsvTable parseCsv(const std::string& text);
CsvTable readCsv(const std::string& path);  ///< throws InputError
/// Writes `content` to `path` atomically: a crash or SIGINT leaves either the old or the new file,
/// and a failed write leaves no temporary file. Throws IoError.
void writeFileAtomic(const std::string& path, const std::string& content);
std::string readFile(const std::string& path);  ///< throws InputError

}  // namespace voxlab::driver
