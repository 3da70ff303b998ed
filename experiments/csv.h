// Minimal RFC 4180 CSV tables with atomic writes (temp file + rename).
#pragma once

#include <map>
#include <string>
#include <vector>

namespace voxlab::driver {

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
/// Writes `content` to `path` atomically: a crash or SIGINT leaves either the old or the new file.
void writeFileAtomic(const std::string& path, const std::string& content);
std::string readFile(const std::string& path);  ///< throws InputError

}  // namespace voxlab::driver
