// Compiler-style diagnostics for configs: "file:line:col: error: message", collected so that
// every error of a config is reported before anything runs.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace voxlab::driver {

struct SourceLoc {
  std::string file;
  int line = 0;    ///< 1-based; 0 = unknown
  int column = 0;  ///< 1-based
};

struct Diagnostic {
  enum class Severity { error, warning, note } severity = Severity::error;
  SourceLoc loc;
  std::string message;
  std::string str() const;
};

class Diagnostics {
 public:
  void error(const SourceLoc& loc, std::string msg);
  void warning(const SourceLoc& loc, std::string msg);
  void note(const SourceLoc& loc, std::string msg);
  bool hasErrors() const;
  size_t errorCount() const;
  const std::vector<Diagnostic>& all() const { return diags_; }
  void print(std::ostream& os) const;
  std::string str() const;

 private:
  std::vector<Diagnostic> diags_;
};

/// Levenshtein edit distance (for "did you mean").
size_t editDistance(const std::string& a, const std::string& b);
/// " (did you mean 'x'?)" for the closest candidate within a small distance, else "".
std::string didYouMean(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace voxlab::driver
