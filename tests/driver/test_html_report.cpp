// index.html of a run: written at the end of `voxlab run`, self-contained, and working in a real
// browser (headless Chromium): loads without console errors, sorts its tables, and shows the
// summary table with one row per sweep point in a screenshot.
#include <gtest/gtest.h>

#include <OpenImageIO/imagebuf.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <regex>

#include "config_test_util.h"
#include "csv.h"
#include "html_report.h"

using namespace voxlab::driver;
namespace fs = std::filesystem;
using voxlab::testutil::freshDir;
using voxlab::testutil::runCli;

namespace {

const fs::path& reportRun() {
  static const fs::path dir = [] {
    fs::path d = freshDir("html", "tiny");
    EXPECT_EQ(runCli({"run", "tests/configs/tiny.yaml", "--quick", "--no-progress", "--out", d.string()}), 0);
    return d;
  }();
  return dir;
}

bool haveChromium() { return std::system("command -v chromium >/dev/null 2>&1") == 0; }

/// Runs headless Chromium on the page; returns its exit status, stdout in @p out, stderr in @p log.
int chromium(const std::string& args, const fs::path& page, const std::string& hash, std::string* out,
             std::string* log) {
  const fs::path o = page.parent_path() / "chromium.out", e = page.parent_path() / "chromium.err";
  const std::string cmd =
      "timeout 120 chromium --headless=new --no-sandbox --disable-gpu --no-first-run "
      "--user-data-dir='" +
      (page.parent_path() / "chromium-profile").string() + "' --enable-logging=stderr --v=0 " + args + " 'file://" +
      fs::absolute(page).string() + hash + "' >'" + o.string() + "' 2>'" + e.string() + "'";
  const int rc = std::system(cmd.c_str());
  *out = readFile(o.string());
  *log = readFile(e.string());
  return rc;
}

std::string consoleLines(const std::string& log) {
  std::string s;
  std::istringstream in(log);
  for (std::string line; std::getline(in, line);)
    if (line.find(":CONSOLE") != std::string::npos) s += line + "\n";
  return s;
}

}  // namespace

TEST(HtmlReport, RunWritesASelfContainedPage) {
  const fs::path page = reportRun() / "index.html";
  ASSERT_TRUE(fs::exists(page));
  const std::string html = readFile(page.string());
  for (const char* want : {"<table class=\"sortable\" id=\"summary\"", "tiny", "revision", "machine", "results written",
                           "data:image/png;base64,", "Tiny table", "mc.extract (ms, median ± MAD)",
                           "err.rms_voxels (voxels)", "sphere · mc.threshold = 0"})
    EXPECT_NE(html.find(want), std::string::npos) << want;
  // Nothing fetched from elsewhere: no scripts, styles or images by URL.
  EXPECT_EQ(html.find("src=\"http"), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
  const std::regex rowRe("<tr><td data-v=\"p000[0-9]\"");
  EXPECT_EQ(std::distance(std::sregex_iterator(html.begin(), html.end(), rowRe), std::sregex_iterator()), 6);
}

TEST(HtmlReport, ReportCommandRewritesThePageAndRejectsOtherDirectories) {
  const fs::path page = reportRun() / "index.html";
  fs::remove(page);
  EXPECT_EQ(runCli({"report", reportRun().string()}), 0);
  EXPECT_TRUE(fs::exists(page));
  std::string err;
  EXPECT_EQ(runCli({"report", freshDir("html", "empty").string()}, &err), 2);
  EXPECT_NE(err.find("not a run directory"), std::string::npos) << err;
}

TEST(HtmlReport, ChromiumLoadsSortsAndShowsEveryPoint) {
  if (!haveChromium())
    GTEST_SKIP() << "chromium not installed (scripts/install-deps.sh installs it): browser test skipped";
  const fs::path page = reportRun() / "index.html";
  ASSERT_EQ(runCli({"report", reportRun().string()}), 0);
  std::string dom, log;
  ASSERT_EQ(chromium("--dump-dom", page, "#sort=summary/mc.triangles/desc", &dom, &log), 0) << log;
  EXPECT_EQ(consoleLines(log), "") << "console messages while loading the report";
  EXPECT_NE(dom.find("data-ready=\"1\""), std::string::npos) << "the page's script did not finish";
  // Sorted by mc.triangles, descending, in the browser: read the column back from the DOM.
  const CsvTable summary = readCsv((reportRun() / "summary.csv").string());
  std::vector<long> want;
  for (size_t i = 0; i < summary.rows.size(); ++i) want.push_back(std::stol(summary.cell(i, "mc.triangles")));
  std::sort(want.rbegin(), want.rend());
  const size_t start = dom.find("id=\"summary\""), col = [&] {
    size_t n = 0;
    for (const auto& h : summary.header) {
      if (h == "mc.triangles") break;
      if (h != "message" &&
          !(h.size() > 3 && h.compare(h.size() - 3, 3, "_ms") == 0 && h.find("_median_ms") == std::string::npos))
        ++n;
    }
    return n;
  }();
  ASSERT_NE(start, std::string::npos);
  const std::string table = dom.substr(start, dom.find("</table>", start) - start);
  std::vector<long> got;
  const std::regex tr("<tr>(.*?)</tr>");
  for (auto it = std::sregex_iterator(table.begin(), table.end(), tr); it != std::sregex_iterator(); ++it) {
    const std::string row = (*it)[1];
    std::vector<std::string> cells;
    const std::regex tdRe("data-v=\"([^\"]*)\"");
    for (auto c = std::sregex_iterator(row.begin(), row.end(), tdRe); c != std::sregex_iterator(); ++c)
      cells.push_back((*c)[1]);
    if (cells.size() > col) got.push_back(std::stol(cells[col]));
  }
  EXPECT_EQ(got, want);

  // The screenshot: one green status cell per sweep point (6), counted as separate bands of the
  // ok colour down each pixel column; the text "ok" splits a band where it is crossed, so the
  // count most columns of the cell agree on is the one read.
  std::string out;
  const fs::path shot = reportRun() / "shot.png";
  ASSERT_EQ(
      chromium("--hide-scrollbars --window-size=1200,3000 --screenshot='" + shot.string() + "'", page, "", &out, &log),
      0)
      << log;
  OIIO::ImageBuf img(shot.string());
  ASSERT_TRUE(img.read(0, 0, true, OIIO::TypeDesc::UINT8)) << img.geterror();
  const auto& sp = img.spec();
  EXPECT_EQ(sp.width, 1200);
  std::map<int, int> votes;
  for (int x = 0; x < sp.width; x += 2) {
    int bands = 0;
    bool in = false;
    for (int y = 0; y < sp.height; ++y) {
      float px[4] = {0, 0, 0, 0};
      img.getpixel(x, y, px, 4);
      const bool green =
          std::abs(px[0] * 255 - 215) < 6 && std::abs(px[1] * 255 - 239) < 6 && std::abs(px[2] * 255 - 215) < 6;
      if (green && !in) ++bands;
      in = green;
    }
    if (bands > 0) ++votes[bands];
  }
  int best = 0;
  for (const auto& [bands, n] : votes)
    if (best == 0 || n > votes[best]) best = bands;
  EXPECT_EQ(best, 6) << "ok rows visible in " << shot;
}
