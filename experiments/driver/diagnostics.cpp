#include "diagnostics.h"

#include <algorithm>
#include <ostream>
#include <sstream>

namespace voxlab::driver {

std::string Diagnostic::str() const {
  std::string s = loc.file;
  if (loc.line > 0) s += ":" + std::to_string(loc.line) + ":" + std::to_string(loc.column);
  s += severity == Severity::error ? ": error: " : (severity == Severity::warning ? ": warning: " : ": note: ");
  return s + message;
}

void Diagnostics::error(const SourceLoc& loc, std::string msg) {
  // One value can be checked twice (a --set that pins a swept key): report it once.
  for (const auto& d : diags_)
    if (d.severity == Diagnostic::Severity::error && d.loc.file == loc.file && d.loc.line == loc.line &&
        d.loc.column == loc.column && d.message == msg)
      return;
  diags_.push_back({Diagnostic::Severity::error, loc, std::move(msg)});
}
void Diagnostics::warning(const SourceLoc& loc, std::string msg) {
  diags_.push_back({Diagnostic::Severity::warning, loc, std::move(msg)});
}
void Diagnostics::note(const SourceLoc& loc, std::string msg) {
  diags_.push_back({Diagnostic::Severity::note, loc, std::move(msg)});
}
bool Diagnostics::hasErrors() const { return errorCount() > 0; }
size_t Diagnostics::errorCount() const {
  return size_t(std::count_if(diags_.begin(), diags_.end(),
                              [](const Diagnostic& d) { return d.severity == Diagnostic::Severity::error; }));
}
void Diagnostics::print(std::ostream& os) const {
  for (const auto& d : diags_) os << d.str() << '\n';
}
std::string Diagnostics::str() const {
  std::ostringstream os;
  print(os);
  return os.str();
}

size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string didYouMean(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  size_t bestD = std::max<size_t>(2, word.size() / 3) + 1;
  for (const auto& c : candidates) {
    size_t d = editDistance(word, c);
    if (d < bestD) {
      bestD = d;
      best = c;
    }
  }
  return best.empty() ? "" : " (did you mean '" + best + "'?)";
}

}  // namespace voxlab::driver
