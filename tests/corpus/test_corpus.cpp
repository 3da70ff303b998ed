// The bad-input corpus (tests/corpus/cases.tsv): every hostile input runs through the real
// `voxlab` binary in its own process, so a crash, a hang or a silent success fails its case, and
// must exit with the table's status and print the table's message.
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
  const CorpusCase& c = GetParam();
  const fs::path dir = fs::temp_directory_path() / ("voxlab_corpus_" + std::to_string(::getpid())) / c.name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::string yaml = slurp(kCorpus + "/cases/" + c.name + ".yaml");
  for (size_t at; (at = yaml.find("@DATA@")) != std::string::npos;) yaml.replace(at, 6, kCorpus + "/data");
  std::ofstream(dir / "c.yaml") << yaml;

  std::istringstream words(c.command);
  std::string sub, rest, w;
  words >> sub;
  while (words >> w) rest += " " + w;
  std::string cmd = "timeout -s KILL 120 '" + std::string(VOXLAB_BIN) + "' " + sub + " '" + (dir / "c.yaml").string() + "'";
  if (sub == "run") cmd += " --no-progress --threads 1 --out '" + (dir / "out").string() + "'";
  cmd += rest + " >'" + (dir / "stdout").string() + "' 2>'" + (dir / "stderr").string() + "'";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status)) << cmd;
  const int rc = WEXITSTATUS(status);
  const std::string err = slurp(dir / "stderr"), csv = slurp(dir / "out" / "runs.csv");
  EXPECT_EQ(rc, c.exit) << cmd << "\nstderr:\n" << err.substr(0, 2000);
  EXPECT_TRUE(err.find(c.message) != std::string::npos || csv.find(c.message) != std::string::npos)
      << "expected '" << c.message << "'\nstderr:\n" << err.substr(0, 2000) << "\nruns.csv:\n" << csv.substr(0, 2000);
  // Messages stay bounded whatever the input.
  EXPECT_LT(err.size(), 8000u);
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(BadInput, Corpus, ::testing::ValuesIn(loadCases()),
                         [](const ::testing::TestParamInfo<CorpusCase>& i) { return i.param.name; });
