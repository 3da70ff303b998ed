#include "report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include <OpenImageIO/imagebufalgo.h>

#include <yaml-cpp/yaml.h>

#include "columns.h"
#include "core/image_oiio.h"
#include "core/params.h"

namespace voxlab::driver {

namespace {
bool parseNum(const std::string& s, double& out) {
  if (s.empty()) return false;
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  return end && *end == '\0' && std::isfinite(out);
}
std::string ms3(double v) {
  char b[48];
  std::snprintf(b, sizeof b, "%.3f", v);
  return b;
}
std::string fixed(double v, int digits) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}
}  // namespace

std::vector<std::string> wrapText(const std::string& label, size_t width) {
  std::vector<std::string> words;
  std::string cur;
  for (size_t i = 0; i < label.size(); ++i) {
    if (label[i] == ' ') {
      if (!cur.empty()) words.push_back(cur);
      cur.clear();
    } else {
      cur += label[i];
    }
  }
  if (!cur.empty()) words.push_back(cur);
  std::vector<std::string> lines;
  std::string line;
  auto chars = [](const std::string& w) {  // UTF-8 code points
    size_t n = 0;
    for (unsigned char ch : w) n += (ch & 0xC0) != 0x80;
    return n;
  };
  for (const auto& w : words) {
    if (!line.empty() && chars(line) + 1 + chars(w) > width) {
      lines.push_back(line);
      line.clear();
    }
    line += (line.empty() ? "" : " ") + w;
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

std::string readableNumber(double v) {
  if (!std::isfinite(v)) return "–";
  char b[64];
  const double a = std::fabs(v);
  if (a >= 1e15 || (a != 0 && a < 1e-9)) {
    std::snprintf(b, sizeof b, "%.3e", v);
    return b;
  }
  if (a >= 1e4 || v == std::floor(v)) {
    std::snprintf(b, sizeof b, "%.0f", v);
    return b;
  }
  // fixed notation with 4 significant figures, trailing zeros dropped: 0.06782, 0.000069
  const int decimals = std::max(0, 3 - int(std::floor(std::log10(a))));
  std::snprintf(b, sizeof b, "%.*f", decimals, v);
  std::string s = b;
  if (s.find('.') != std::string::npos) {
    s.erase(s.find_last_not_of('0') + 1);
    if (s.back() == '.') s.pop_back();
  }
  return s;
}

double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string summaryColumnFor(const std::string& col) {
  return isTimingColumn(col) ? timingStatColumn(col, "median") : col;
}

CsvTable summarise(const Config& c, const CsvTable& runs) {
  CsvTable out;
  out.header = summaryColumns(c);
  const auto axes = axisColumns(c);
  std::map<std::string, std::vector<size_t>> byPoint;
  std::vector<std::string> order;
  for (size_t i = 0; i < runs.rows.size(); ++i) {
    const std::string& p = runs.rows[i][0];
    if (!byPoint.count(p)) order.push_back(p);
    byPoint[p].push_back(i);
  }
  std::sort(order.begin(), order.end());
  const size_t first = runKeyColumns().size() + axes.size();
  for (const auto& p : order) {
    const auto& idx = byPoint[p];
    std::vector<size_t> ok;
    for (size_t i : idx)
      if (runs.cell(i, "status") == "ok") ok.push_back(i);
    std::map<std::string, std::string> row;
    row["point"] = p;
    row["status"] = ok.size() == idx.size() ? "ok" : "failed";
    row["repeats_ok"] = std::to_string(ok.size());
    row["dataset"] = runs.cell(idx[0], "dataset");
    for (const auto& a : axes) row[a] = runs.cell(idx[0], a);
    std::string msg;
    for (size_t i : idx)
      if (!runs.cell(i, "message").empty()) {
        msg = runs.cell(i, "message");
        if (runs.cell(i, "status") != "ok") break;
      }
    row["message"] = msg;
    for (size_t ci = first; ci < runs.header.size(); ++ci) {
      const std::string& col = runs.header[ci];
      if (isTimingColumn(col)) {
        std::vector<double> v;
        for (size_t i : ok) {
          double d;
          if (parseNum(runs.rows[i][ci], d)) v.push_back(d);
        }
        if (v.empty()) continue;
        double med = median(v);
        std::vector<double> dev;
        for (double d : v) dev.push_back(std::fabs(d - med));
        row[timingStatColumn(col, "median")] = ms3(med);
        row[timingStatColumn(col, "min")] = ms3(*std::min_element(v.begin(), v.end()));
        row[timingStatColumn(col, "max")] = ms3(*std::max_element(v.begin(), v.end()));
        row[timingStatColumn(col, "mad")] = ms3(median(dev));
      } else if (!ok.empty()) {
        row[col] = runs.rows[ok[0]][ci];
      }
    }
    std::vector<std::string> cells;
    for (const auto& h : out.header) cells.push_back(row.count(h) ? row[h] : "");
    out.rows.push_back(std::move(cells));
  }
  return out;
}

namespace {

/// Index of the summary row matching every `where` entry, or -1.
long matchRow(const TableRow& r, const CsvTable& summary) {
  for (size_t i = 0; i < summary.rows.size(); ++i) {
    bool match = true;
    for (const auto& [k, want] : r.where)
      if (summary.cell(i, summaryColumnFor(k)) != want) match = false;
    if (match) return long(i);
  }
  return -1;
}

/// The rows without a result, then the table's notes.
void writeFooter(std::ostringstream& md, const TableConfig& t, const std::vector<std::string>& missing) {
  if (!missing.empty()) {
    md << "\nNo result (failed or not run) for:";
    for (const auto& m : missing) md << " " << m << ";";
    md << " see summary.csv.\n";
  }
  if (!t.notes.empty()) md << "\n" << t.notes << "\n";
}

/// MAD (scaled like the value) of a timing measured over two or more repetitions: the spread
/// a reader needs to judge a ratio; NaN otherwise.
double spread(const CsvTable& summary, long row, const std::string& run_column, double scale) {
  double mad, reps;
  if (row < 0 || !isTimingColumn(run_column) || !parseNum(summary.cell(size_t(row), "repeats_ok"), reps) || reps < 2 ||
      !parseNum(summary.cell(size_t(row), timingStatColumn(run_column, "mad")), mad))
    return std::nan("");
  // min == max: one measurement repeated on every row (a cached build), not a spread of zero
  if (summary.cell(size_t(row), timingStatColumn(run_column, "min")) ==
      summary.cell(size_t(row), timingStatColumn(run_column, "max")))
    return std::nan("");
  return mad * scale;
}

/// A value and its spread in one column format: "0.067820 ± 0.000191", "–" for none.
std::string cellText(const NumberFormat& f, double v, double mad) {
  if (!std::isfinite(v)) return "–";
  return f.format(v) + (std::isfinite(mad) ? " ± " + f.format(mad) : "");
}

/// The header line of the table's facts: config, experiment, and where and when it was measured.
void writeHeading(std::ostringstream& md, const Config& c, const TableConfig& t, const std::string& provenance) {
  md << "# " << (t.title.empty() ? t.name : t.title) << "\n\n";
  md << "Regenerated by `voxlab run " << c.path << "`; experiment `" << c.experiment << "`.";
  if (!provenance.empty()) md << " " << provenance;
  md << "\n\n";
}

std::string renderMatrix(const Config& c, const TableConfig& t, const CsvTable& summary,
                         const std::string& provenance) {
  std::ostringstream md;
  writeHeading(md, c, t, provenance);
  // every cell first, so each column gets one number format
  std::vector<std::vector<std::pair<double, double>>> cells(t.rows.size());
  std::vector<std::string> missing;
  for (size_t ri = 0; ri < t.rows.size(); ++ri) {
    const TableRow& r = t.rows[ri];
    const long i = matchRow(r, summary);
    const bool ok = i >= 0 && summary.cell(size_t(i), "status") == "ok";
    if (!ok) missing.push_back(r.label);
    for (const auto& col : t.columns) {
      std::string name = col.column;
      for (size_t pos; (pos = name.find('$')) != std::string::npos;) name.replace(pos, 1, r.step);
      const double scale = std::isnan(r.scale) ? t.scale : r.scale;
      double d;
      if (ok && parseNum(summary.cell(size_t(i), summaryColumnFor(name)), d))
        cells[ri].push_back({d * scale, spread(summary, i, name, scale)});
      else cells[ri].push_back({std::nan(""), std::nan("")});
    }
  }
  std::vector<NumberFormat> formats;
  for (size_t ci = 0; ci < t.columns.size(); ++ci) {
    std::vector<double> v;
    for (const auto& row : cells) v.push_back(row[ci].first);
    formats.push_back(columnFormat(v));
  }
  md << "| row |";
  for (const auto& col : t.columns) md << " " << col.header << " |";
  md << "\n|---|";
  for (size_t i = 0; i < t.columns.size(); ++i) md << "---:|";
  md << "\n";
  for (size_t ri = 0; ri < t.rows.size(); ++ri) {
    md << "| " << t.rows[ri].label << " |";
    for (size_t ci = 0; ci < t.columns.size(); ++ci)
      md << " " << cellText(formats[ci], cells[ri][ci].first, cells[ri][ci].second) << " |";
    md << "\n";
  }
  writeFooter(md, t, missing);
  return md.str();
}

}  // namespace

NumberFormat givenDigitsFormat(const std::vector<double>& values) {
  NumberFormat f;
  for (double v : values) {
    if (!std::isfinite(v)) continue;
    int d = 0;
    while (d < 6 && std::fabs(v * std::pow(10.0, d) - std::round(v * std::pow(10.0, d))) >
                        1e-6 * std::max(1.0, std::fabs(v) * std::pow(10.0, d)))
      ++d;
    f.decimals = std::max(f.decimals, d);
  }
  return f;
}

NumberFormat columnFormat(const std::vector<double>& values) {
  NumberFormat f;
  double lo = std::numeric_limits<double>::infinity(), hi = 0;
  bool integral = true;
  for (double v : values) {
    if (!std::isfinite(v)) continue;
    const double a = std::fabs(v);
    if (a != 0) lo = std::min(lo, a);
    hi = std::max(hi, a);
    integral = integral && v == std::floor(v);
  }
  if (hi >= 1e15 || (std::isfinite(lo) && (lo < 1e-6 || (!integral && hi / lo > 1e7)))) {
    f.scientific = true;
    return f;
  }
  if (integral || !std::isfinite(lo)) return f;
  // three significant figures on the smallest value; at most 9 decimals
  f.decimals = std::clamp(2 - int(std::floor(std::log10(lo))), 0, 9);
  return f;
}

std::string NumberFormat::format(double v) const {
  if (!std::isfinite(v)) return "–";
  char b[64];
  if (scientific) std::snprintf(b, sizeof b, "%.3e", v);
  else std::snprintf(b, sizeof b, "%.*f", decimals, v);
  return b;
}

RunProvenance runProvenance(const std::string& dir_s) {
  namespace fs = std::filesystem;
  const fs::path dir(dir_s);
  RunProvenance p{"unknown", "unknown", "unknown"};
  YAML::Node run;
  try {
    if (fs::exists(dir / "resolved.yaml")) run = YAML::LoadFile((dir / "resolved.yaml").string())["run"];
  } catch (const YAML::Exception&) {  // a damaged resolved.yaml leaves the facts unknown
  }
  auto get = [&](const char* k) { return run && run[k] ? run[k].as<std::string>() : std::string("unknown"); };
  p.machine = get("cpu") + ", " + get("threads") + " threads";
  p.revision = get("git_revision");
  // When the rows were made: the first and last `started` of runs.csv.
  if (!fs::exists(dir / "runs.csv")) return p;
  const CsvTable runs = readCsv((dir / "runs.csv").string());
  std::string first, last;
  for (size_t i = 0; i < runs.rows.size(); ++i) {
    const std::string& s = runs.cell(i, "started");
    if (s.empty()) continue;
    if (first.empty() || s < first) first = s;
    if (s > last) last = s;
  }
  // no `started` column (runs made before it): the date is not guessed from a file time, which
  // a copy or a git checkout resets
  p.date = first.empty() ? "date not recorded" : first.substr(0, 19) + "Z – " + last.substr(0, 19) + "Z";
  return p;
}

std::string RunProvenance::sentence() const {
  return "Measured on " + machine + ", " + date + "; revision " + revision + ".";
}

std::string renderTable(const Config& c, const TableConfig& t, const CsvTable& summary, const std::string& provenance) {
  if (!t.columns.empty()) return renderMatrix(c, t, summary, provenance);
  struct Val {
    double ours = std::nan(""), published = std::nan(""), mad = std::nan("");
  };
  std::map<std::string, Val> vals;
  std::vector<std::string> missing;
  std::vector<std::string> units;  // first appearance order: one Markdown table each
  for (const auto& r : t.rows) {
    Val v;
    v.published = r.published;
    const std::string col = summaryColumnFor(r.column);
    const long i = matchRow(r, summary);
    double d;
    if (i >= 0 && summary.cell(size_t(i), "status") == "ok" && parseNum(summary.cell(size_t(i), col), d)) {
      const double scale = std::isnan(r.scale) ? t.scale : r.scale;
      v.ours = d * scale;
      v.mad = spread(summary, i, r.column, scale);
    }
    if (std::isnan(v.ours)) missing.push_back(r.label);
    vals[r.label] = v;
    if (std::find(units.begin(), units.end(), r.unit) == units.end()) units.push_back(r.unit);
  }
  std::ostringstream md;
  writeHeading(md, c, t, provenance);
  md << "Ratios are to each row's baseline row (ours to ours, published to published); timings are medians ± MAD "
        "over the repetitions.\n";
  for (const auto& unit : units) {
    std::vector<const TableRow*> rows;
    std::vector<double> pub, ours;
    for (const auto& r : t.rows)
      if (r.unit == unit) {
        rows.push_back(&r);
        pub.push_back(vals[r.label].published);
        ours.push_back(vals[r.label].ours);
      }
    const NumberFormat fp = givenDigitsFormat(pub), fo = columnFormat(ours);
    // the table's published unit applies where the rows take the table's unit
    const std::string pu = unit == t.unit && !t.published_unit.empty() ? t.published_unit : unit;
    if (units.size() > 1) md << "\n## " << (unit.empty() ? "without unit" : unit) << "\n";
    md << "\n| row | published" << (pu.empty() ? "" : " (" + pu + ")") << " | ours"
       << (unit.empty() ? "" : " (" + unit + ")") << " | published ratio | our ratio |\n|---|---:|---:|---:|---:|\n";
    for (const TableRow* r : rows) {
      const Val& v = vals[r->label];
      std::string pr = "–", orat = "–";
      if (!r->baseline.empty()) {
        const Val& b = vals[r->baseline];
        if (std::isfinite(v.published) && std::isfinite(b.published) && b.published != 0)
          pr = fixed(v.published / b.published, 3);
        if (std::isfinite(v.ours) && std::isfinite(b.ours) && b.ours != 0) orat = fixed(v.ours / b.ours, 3);
      }
      md << "| " << r->label << " | " << fp.format(v.published) << " | " << cellText(fo, v.ours, v.mad) << " | " << pr
         << " | " << orat << " |\n";
    }
  }
  writeFooter(md, t, missing);
  return md.str();
}

namespace {

/// The image a table row shows: images/<point>_<dataset>_<step>.png (.exr when only EXR is
/// written), the step being the label before the first '.' of the row's column (or, for steps
/// with several outputs, the first images/<point>_<dataset>_<step>_<port>.png/.exr); empty when
/// there is none.
std::string rowImage(const std::string& dir, const std::string& point, const std::string& dataset,
                     const std::string& step) {
  namespace fs = std::filesystem;
  const std::string base = point + "_" + dataset + "_" + step;
  for (const char* ext : {".png", ".exr"}) {
    const fs::path exact = fs::path(dir) / "images" / (base + ext);
    if (fs::exists(exact)) return exact.string();
  }
  std::vector<std::string> found;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(fs::path(dir) / "images", ec)) {
    const std::string n = e.path().filename().string();
    if (n.rfind(base + "_", 0) == 0 && (e.path().extension() == ".png" || e.path().extension() == ".exr"))
      found.push_back(e.path().string());
  }
  // by port, a port's PNG before its EXR
  std::sort(found.begin(), found.end(), [](const std::string& a, const std::string& b) {
    const fs::path pa(a), pb(b);
    if (pa.stem() != pb.stem()) return pa.stem() < pb.stem();
    return pa.extension() == ".png" && pb.extension() != ".png";
  });
  return found.empty() ? "" : found.front();
}

}  // namespace

bool writeContactSheet(const Config& c, const TableConfig& t, const CsvTable& summary, const std::string& dir,
                       int thumb) {
  struct Tile {
    std::string label;
    Image img;
  };
  std::vector<Tile> tiles;
  for (const auto& r : t.rows) {
    const long i = matchRow(r, summary);
    if (i < 0 || r.column.empty()) continue;
    const std::string path = rowImage(dir, summary.cell(size_t(i), "point"), summary.cell(size_t(i), "dataset"),
                                      r.column.substr(0, r.column.find('.')));
    if (path.empty()) continue;
    std::string label = r.label;  // OIIO's text renderer here draws ASCII only: "·" -> "|"
    for (size_t pos; (pos = label.find("\xC2\xB7")) != std::string::npos;) label.replace(pos, 2, "|");
    tiles.push_back({label, Image::read(path)});
  }
  if (tiles.empty()) return false;
  const int n = int(tiles.size());
  const int cols = std::min(n, n <= 4 ? n : (n <= 9 ? 3 : (n <= 16 ? 4 : 6)));
  const int rows = (n + cols - 1) / cols;
  const int fs = 13, line_h = 16, pad = 6;
  const size_t wrap = size_t(std::max(12, thumb / 7));
  int label_lines = 1;
  for (const auto& tl : tiles) label_lines = std::max<int>(label_lines, int(wrapText(tl.label, wrap).size()));
  const int title_h = 2 * line_h + pad;
  const int cell_w = thumb + 2 * pad, cell_h = thumb + label_lines * line_h + 2 * pad;
  const int W = cols * cell_w, H = title_h + rows * cell_h;
  OIIO::ImageBuf sheet(OIIO::ImageSpec(W, H, 4, OIIO::TypeDesc::FLOAT));
  const float bg[4] = {0.12f, 0.12f, 0.12f, 1.0f};
  OIIO::ImageBufAlgo::fill(sheet, bg);
  const std::string font = std::filesystem::exists("/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf")
                               ? "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"
                               : "";
  const float white[4] = {1, 1, 1, 1}, grey[4] = {0.8f, 0.8f, 0.8f, 1};
  bool text_ok =
      OIIO::ImageBufAlgo::render_text(sheet, pad, line_h, t.title.empty() ? t.name : t.title, fs, font, white);
  OIIO::ImageBufAlgo::render_text(sheet, pad, 2 * line_h, "voxlab run " + c.path + " (" + c.experiment + ")", fs - 2,
                                  font, grey);
  for (int k = 0; k < n; ++k) {
    const int cx = (k % cols) * cell_w + pad, cy = title_h + (k / cols) * cell_h + pad;
    const OIIO::ImageBuf& src = imageBuf(tiles[size_t(k)].img);
    const OIIO::ImageSpec& sp = src.spec();
    const double s = double(thumb) / double(std::max(sp.width, sp.height));
    const int tw = std::max(1, int(std::lround(sp.width * s))), th = std::max(1, int(std::lround(sp.height * s)));
    OIIO::ImageBuf rgba = OIIO::ImageBufAlgo::channels(src, 4, {0, 1, 2, 3});
    OIIO::ImageBuf small = OIIO::ImageBufAlgo::resize(rgba, "", 0, OIIO::ROI(0, tw, 0, th, 0, 1, 0, 4), 1);
    // straight alpha composited over the sheet's background
    for (int y = 0; y < th; ++y)
      for (int x = 0; x < tw; ++x) {
        float px[4];
        small.getpixel(x, y, px, 4);
        const float a = std::clamp(px[3], 0.0f, 1.0f);
        for (int ch = 0; ch < 3; ++ch) px[ch] = std::clamp(px[ch], 0.0f, 1.0f) * a + bg[ch] * (1 - a);
        px[3] = 1;
        sheet.setpixel(cx + (thumb - tw) / 2 + x, cy + (thumb - th) / 2 + y, px, 4);
      }
    const auto lines = wrapText(tiles[size_t(k)].label, wrap);
    for (size_t l = 0; l < lines.size(); ++l)
      text_ok &=
          OIIO::ImageBufAlgo::render_text(sheet, cx, cy + thumb + int(l + 1) * line_h - 3, lines[l], fs, font, white);
  }
  (void)text_ok;  // without a usable font the sheet is written without labels
  imageFromBuf(sheet, t.name + " contact sheet").write(dir + "/" + t.name + "_sheet.png");
  return true;
}

}  // namespace voxlab::driver
