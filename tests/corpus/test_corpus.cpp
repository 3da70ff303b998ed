// The bad-input corpus (tests/corpus/cases.tsv): every hostile input runs through the real
// `voxlab` binary in its own process (tests/corpus/run_case.sh), so a crash, a hang or a silent
// success fails its case; each must exit with the table's status and print the table's message.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

namespace fs = std::filesystem;

namespace {

struct CorpusCase {
  std::string name, command;
  int exit = 0;
  std::string message;
};

/// Test names show the case, not the bytes of the struct (ctest lists them by name).
void PrintTo(const CorpusCase& c, std::ostream* os) { *os << c.name; }

const std::string kCorpus = std::string(VOXLAB_TEST_DIR) + "/corpus";

std::vector<CorpusCase> loadCases() {
  std::vector<CorpusCase> out;
  std::ifstream in(kCorpus + "/cases.tsv");
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string part; std::getline(ss, part, '\t');) f.push_back(part);
    if (f.size() != 4) continue;  // a malformed row is caught by CorpusTable below
    out.push_back({f[0], f[1], std::stoi(f[2]), f[3]});
  }
  return out;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class Corpus : public ::testing::TestWithParam<CorpusCase> {};

}  // namespace

TEST(CorpusTable, EveryRowIsWellFormedAndHasItsConfig) {
  std::ifstream in(kCorpus + "/cases.tsv");
  int rows = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    ++rows;
    EXPECT_EQ(std::count(line.begin(), line.end(), '\t'), 3) << line;
    const std::string name = line.substr(0, line.find('\t'));
    EXPECT_TRUE(fs::exists(kCorpus + "/cases/" + name + ".yaml")) << name;
  }
  EXPECT_GE(rows, 30);
  EXPECT_EQ(size_t(rows), loadCases().size());
}

TEST_P(Corpus, ExitsWithItsStatusAndMessage) {
  // run_case.sh is the one implementation (CI also runs it on the sanitizer build's binary).
  const CorpusCase& c = GetParam();
  const std::string log =
      (fs::temp_directory_path() / ("voxlab_corpus_" + std::to_string(::getpid()) + "_" + c.name + ".log")).string();
  const std::string cmd =
      "bash '" + kCorpus + "/run_case.sh' '" + std::string(VOXLAB_BIN) + "' '" + c.name + "' > '" + log + "' 2>&1";
  const int status = std::system(cmd.c_str());
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << slurp(log);
  fs::remove(log);
}

INSTANTIATE_TEST_SUITE_P(BadInput, Corpus, ::testing::ValuesIn(loadCases()),
                         [](const ::testing::TestParamInfo<CorpusCase>& i) { return i.param.name; });
