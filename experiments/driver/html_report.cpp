#include "html_report.h"

#include <yaml-cpp/yaml.h>

#include <OpenImageIO/strutil.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <map>
#include <sstream>

#include "columns.h"
#include "config.h"
#include "core/error.h"
#include "csv.h"
#include "report.h"

namespace voxlab::driver {

namespace {

namespace fs = std::filesystem;

std::string esc(const std::string& s) {
  std::string o;
  for (char ch : s) {
    switch (ch) {
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '&': o += "&amp;"; break;
      case '"': o += "&quot;"; break;
      default: o += ch;
    }
  }
  return o;
}

bool number(const std::string& s, double& out) {
  if (s.empty()) return false;
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  return end && *end == '\0' && std::isfinite(out);
}

/// A table cell: the shown text and the value the sort uses.
std::string td(const std::string& shown, const std::string& sort_value, const std::string& cls = "") {
  return "<td" + (cls.empty() ? "" : " class=\"" + cls + "\"") + " data-v=\"" + esc(sort_value) + "\">" + shown +
         "</td>";
}

/// Numbers in one format: integers as integers, everything else to 4 significant figures.
std::string numberCell(const std::string& raw) {
  double v;
  if (!number(raw, v)) return td(esc(raw), raw);
  return td(readableNumber(v), raw, "num");
}

std::string dataUri(const fs::path& p, size_t& budget, const std::string& mime) {
  std::error_code ec;
  const auto size = fs::file_size(p, ec);
  if (ec || size > budget) return "";
  budget -= size;
  return "data:" + mime + ";base64," + OIIO::Strutil::base64_encode(readFile(p.string()));
}

/// Inline image, or a relative link once the embedding budget is spent.
std::string img(const fs::path& dir, const fs::path& file, size_t& budget, const std::string& alt) {
  std::string src = dataUri(file, budget, "image/png");
  if (src.empty()) src = fs::relative(file, dir).generic_string();
  return "<img loading=\"lazy\" src=\"" + src + "\" alt=\"" + esc(alt) + "\">";
}

struct Run {
  fs::path dir;
  Config config;
  YAML::Node resolved;
  CsvTable summary;
};

/// Inline Markdown of the generated tables: `code` spans and **bold**.
std::string inlineMd(const std::string& s) {
  std::string o, e = esc(s);
  bool code = false, bold = false;
  for (size_t i = 0; i < e.size(); ++i) {
    if (e[i] == '`') {
      o += code ? "</code>" : "<code>";
      code = !code;
    } else if (!code && e.compare(i, 2, "**") == 0) {
      o += bold ? "</b>" : "<b>";
      bold = !bold;
      ++i;
    } else {
      o += e[i];
    }
  }
  if (code) o += "</code>";
  if (bold) o += "</b>";
  return o;
}

std::vector<std::string> pipeCells(const std::string& line) {
  std::vector<std::string> cells;
  std::string cur;
  for (size_t i = 1; i < line.size(); ++i) {
    if (line[i] == '\\' && i + 1 < line.size() && line[i + 1] == '|') {
      cur += '|';
      ++i;
    } else if (line[i] == '|') {
      cells.push_back(cur);
      cur.clear();
    } else {
      cur += line[i];
    }
  }
  for (auto& c : cells) {
    c.erase(0, c.find_first_not_of(' '));
    c.erase(c.find_last_not_of(' ') + 1);
  }
  return cells;
}

/// The Markdown the driver writes (<table>.md: heading, paragraphs, one pipe table) as HTML.
std::string markdownTable(const std::string& md, const std::string& id) {
  std::ostringstream o;
  std::istringstream in(md);
  std::string line;
  bool in_table = false, header_done = false;
  while (std::getline(in, line)) {
    if (line.rfind("|", 0) == 0) {
      const auto cells = pipeCells(line);
      if (!in_table) {
        o << "<div class=\"scroll\"><table class=\"sortable\" id=\"" << esc(id) << "\"><thead><tr>";
        for (const auto& c : cells) o << "<th>" << inlineMd(c) << "</th>";
        o << "</tr></thead><tbody>\n";
        in_table = true;
        continue;
      }
      if (!header_done) {  // the |---| separator
        header_done = true;
        continue;
      }
      o << "<tr>";
      for (size_t i = 0; i < cells.size(); ++i) {
        double v;
        std::string raw = cells[i].substr(0, cells[i].find(" ± "));  // a timing sorts by its median
        raw.erase(std::remove(raw.begin(), raw.end(), ','), raw.end());
        o << (i > 0 && number(raw, v) ? td(esc(cells[i]), raw, "num") : td(inlineMd(cells[i]), cells[i]));
      }
      o << "</tr>\n";
      continue;
    }
    if (in_table) {
      o << "</tbody></table></div>\n";
      in_table = false;
    }
    if (line.rfind("# ", 0) == 0) continue;  // the section heading already names the table
    if (!line.empty()) o << "<p>" << inlineMd(line) << "</p>\n";
  }
  if (in_table) o << "</tbody></table></div>\n";
  return o.str();
}

std::string axesCaption(const Run& r, size_t row) {
  std::string s = r.summary.cell(row, "dataset");
  for (const auto& a : axisColumns(r.config)) s += " · " + a + " = " + r.summary.cell(row, a);
  return s;
}

/// summary.csv as a sortable table: each timing once (median ± MAD), units in the headers,
/// the schema's doc as the header's tooltip.
std::string summaryTable(const Run& r) {
  const CsvTable& t = r.summary;
  struct Col {
    std::string name, header, tip;
    bool timing;
  };
  std::vector<Col> cols;
  for (const auto& h : t.header) {
    std::string stat;
    const std::string run = runColumnOf(h, &stat);
    if (h == "message" || (!stat.empty() && stat != "median")) continue;
    const std::string unit = columnUnit(run);
    std::string header = run;
    if (!stat.empty()) header = run.substr(0, run.size() - 3) + " (ms, median ± MAD)";
    else if (!unit.empty()) header += " (" + unit + ")";
    cols.push_back({h, header, columnDoc(r.config, run), !stat.empty()});
  }
  std::ostringstream o;
  o << "<div class=\"scroll\"><table class=\"sortable\" id=\"summary\"><thead><tr>";
  for (const auto& c : cols)
    o << "<th data-col=\"" << esc(c.name) << "\" title=\"" << esc(c.tip) << "\">" << esc(c.header) << "</th>";
  o << "</tr></thead><tbody>\n";
  for (size_t i = 0; i < t.rows.size(); ++i) {
    o << "<tr>";
    for (const auto& c : cols) {
      const std::string& v = t.cell(i, c.name);
      if (c.name == "status") {
        o << td(esc(v), v, v == "ok" ? "ok" : "failed");
      } else if (c.timing) {
        double med, mad;
        const std::string run = runColumnOf(c.name);
        double reps = 0;
        if (number(v, med) && number(t.cell(i, timingStatColumn(run, "mad")), mad) &&
            number(t.cell(i, "repeats_ok"), reps) && reps >= 2)
          o << td(readableNumber(med) + " <span class=\"pm\">± " + readableNumber(mad) + "</span>", v, "num");
        else o << numberCell(v);
      } else {
        o << numberCell(v);
      }
    }
    o << "</tr>\n";
  }
  o << "</tbody></table></div>\n";
  std::vector<std::string> notes;
  for (size_t i = 0; i < t.rows.size(); ++i)
    if (!t.cell(i, "message").empty()) notes.push_back(t.cell(i, "point") + ": " + t.cell(i, "message"));
  if (!notes.empty()) {
    o << "<details><summary>Messages (" << notes.size() << ")</summary><ul>";
    for (const auto& n : notes) o << "<li>" << esc(n) << "</li>";
    o << "</ul></details>\n";
  }
  return o.str();
}

/// images/<point>_<dataset>_<label>[_<port>].png grouped by what follows the dataset, each
/// captioned with the point's sweep values.
std::string imageGrids(const Run& r, size_t& budget) {
  const fs::path images = r.dir / "images";
  if (!fs::is_directory(images)) return "";
  std::map<std::string, size_t> row_of;
  for (size_t i = 0; i < r.summary.rows.size(); ++i) row_of[r.summary.cell(i, "point")] = i;
  std::map<std::string, std::vector<std::pair<std::string, fs::path>>> groups;
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(images))
    if (e.path().extension() == ".png") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    const std::string n = f.stem().string();
    const size_t us = n.find('_');
    auto it = row_of.find(n.substr(0, us));
    if (us == std::string::npos || it == row_of.end()) {
      groups["other"].push_back({n, f});
      continue;
    }
    const std::string ds = r.summary.cell(it->second, "dataset");
    std::string rest = n.substr(us + 1);
    if (rest.rfind(ds + "_", 0) == 0) rest = rest.substr(ds.size() + 1);
    groups[rest].push_back({n.substr(0, us) + " · " + axesCaption(r, it->second), f});
  }
  std::ostringstream o;
  for (const auto& [name, items] : groups) {
    o << "<h3>" << esc(name) << " <span class=\"dim\">(" << items.size()
      << " images)</span></h3>\n<div class=\"grid\">\n";
    for (const auto& [caption, file] : items)
      o << "<figure>" << img(r.dir, file, budget, caption) << "<figcaption>" << esc(caption)
        << "</figcaption></figure>\n";
    o << "</div>\n";
  }
  return o.str();
}

std::string runFacts(const Run& r) {
  const YAML::Node run = r.resolved["run"];
  auto get = [&](const char* k) { return run && run[k] ? run[k].as<std::string>() : std::string("unknown"); };
  const RunProvenance prov = runProvenance(r.dir.string());
  std::string overrides;
  if (run && run["overrides"])
    for (const auto& s : run["overrides"])
      overrides += (overrides.empty() ? "" : " ") + std::string("--set ") + s.as<std::string>();
  std::ostringstream o;
  o << "<table class=\"facts\">";
  auto row = [&](const std::string& k, const std::string& v) {
    o << "<tr><th>" << k << "</th><td>" << esc(v) << "</td></tr>";
  };
  row("experiment", r.config.experiment);
  row("config",
      get("config_file") + (get("quick") == "true" ? " (--quick)" : "") + (overrides.empty() ? "" : " " + overrides));
  row("results written", prov.date);
  row("revision", prov.revision);
  row("machine", prov.machine);
  row("compiler", get("compiler"));
  row("points", std::to_string(r.summary.rows.size()) + " sweep points × " + std::to_string(r.config.repeats) +
                    " repeats (" + std::to_string(r.config.warmups) + " warm-ups)");
  o << "</table>\n";
  return o.str();
}

const char* kStyle = R"(
body{font:15px/1.45 system-ui,-apple-system,"DejaVu Sans",sans-serif;margin:0 auto;max-width:1400px;padding:1em 2em;color:#222}
h1{font-size:1.6em;margin-bottom:.2em} h2{border-bottom:1px solid #ccc;margin-top:1.6em} .dim{color:#777;font-weight:normal}
table{border-collapse:collapse;margin:.6em 0;font-size:13px} th,td{border:1px solid #ddd;padding:3px 7px}
th{background:#f2f2f2;position:sticky;top:0} table.sortable th{cursor:pointer} table.sortable th:hover{background:#e4e4f4}
th.asc::after{content:" \25B2"} th.desc::after{content:" \25BC"} td.num{text-align:right;font-variant-numeric:tabular-nums;white-space:nowrap}
td.ok{background:#d7efd7} td.failed{background:#f6d0d0} .pm{color:#888;font-size:90%} .facts th{text-align:left}
.scroll{overflow-x:auto;max-width:100%} pre{background:#f7f7f7;padding:.8em;overflow:auto;font-size:12px}
.grid{display:flex;flex-wrap:wrap;gap:10px} figure{margin:0;width:220px} figure img{width:220px;image-rendering:pixelated;background:#222}
figcaption{font-size:12px;color:#444} .chart img{max-width:100%;border:1px solid #eee}
)";

/// Click a header to sort (numbers by value, text alphabetically); `#sort=<table>/<column>/desc`
/// in the URL sorts on load.
const char* kScript = R"(
(function(){
  function key(td){var v=td?td.getAttribute('data-v'):'';var n=parseFloat(v);return (v!==''&&isFinite(n)&&String(n)!=='NaN'&&/^[-+0-9.eE]+$/.test(v))?{n:n}:{s:v||''};}
  function cmp(a,b){if(a.n!==undefined&&b.n!==undefined)return a.n-b.n;if(a.n!==undefined)return -1;if(b.n!==undefined)return 1;return a.s<b.s?-1:a.s>b.s?1:0;}
  function sortBy(table,col,desc){
    var body=table.tBodies[0];var rows=Array.prototype.slice.call(body.rows);
    rows.sort(function(r1,r2){var c=cmp(key(r1.cells[col]),key(r2.cells[col]));return desc?-c:c;});
    rows.forEach(function(r){body.appendChild(r);});
    Array.prototype.forEach.call(table.tHead.rows[0].cells,function(th,i){th.className=i===col?(desc?'desc':'asc'):'';});
  }
  Array.prototype.forEach.call(document.querySelectorAll('table.sortable'),function(t){
    Array.prototype.forEach.call(t.tHead.rows[0].cells,function(th,i){
      th.addEventListener('click',function(){sortBy(t,i,th.className==='asc');});
    });
  });
  var m=/#sort=([^/]+)\/([^/]+)(\/desc)?/.exec(decodeURIComponent(location.hash));
  if(m){var t=document.getElementById(m[1]);if(t){Array.prototype.forEach.call(t.tHead.rows[0].cells,function(th,i){
    if(th.getAttribute('data-col')===m[2]||th.textContent===m[2])sortBy(t,i,!!m[3]);});}}
  document.body.setAttribute('data-ready','1');
})();
)";

}  // namespace

Config loadRunConfig(const std::string& dir_s) {
  const fs::path dir(dir_s);
  if (!fs::exists(dir / "config.yaml") || !fs::exists(dir / "runs.csv"))
    throw InputError(dir_s + ": not a run directory (no config.yaml and runs.csv)");
  const std::string text = readFile((dir / "config.yaml").string());
  // The first line names the config file the run came from (tables quote it); its relative file
  // parameters resolve against that file's folder, as they did for the run, and the --set
  // values (already in the text; applying them again changes nothing) against the working
  // directory.
  const std::string header = "# voxlab: effective config (after quick: and --set) of ";
  LoadOptions lo;
  std::string source;
  if (text.rfind(header, 0) == 0) {
    source = text.substr(header.size(), text.find('\n') - header.size());
    lo.base_dir = fs::path(source).parent_path().string();
  }
  try {
    const YAML::Node run =
        fs::exists(dir / "resolved.yaml") ? YAML::LoadFile((dir / "resolved.yaml").string())["run"] : YAML::Node();
    if (run && run["overrides"])
      for (const auto& s : run["overrides"]) lo.sets.push_back(s.as<std::string>());
  } catch (const YAML::Exception& e) { throw InputError((dir / "resolved.yaml").string() + ": " + e.what()); }
  Diagnostics diags;
  auto c = loadConfigText(text, (dir / "config.yaml").string(), lo, diags);
  if (!c) throw InputError((dir / "config.yaml").string() + ": " + diags.str());
  if (!source.empty()) c->path = source;
  return std::move(*c);
}

std::string writeHtmlReport(const std::string& dir_s, const HtmlReportOptions& opts) {
  return writeHtmlReport(loadRunConfig(dir_s), dir_s, opts);
}

std::string writeHtmlReport(const Config& config, const std::string& dir_s, const HtmlReportOptions& opts) {
  Run r;
  r.dir = fs::path(dir_s);
  if (!fs::exists(r.dir / "config.yaml") || !fs::exists(r.dir / "runs.csv"))
    throw InputError(dir_s + ": not a run directory (no config.yaml and runs.csv)");
  const std::string config_text = readFile((r.dir / "config.yaml").string());
  r.config = config;
  r.summary = fs::exists(r.dir / "summary.csv") ? readCsv((r.dir / "summary.csv").string())
                                                : summarise(r.config, readCsv((r.dir / "runs.csv").string()));
  if (fs::exists(r.dir / "resolved.yaml")) r.resolved = YAML::LoadFile((r.dir / "resolved.yaml").string());
  size_t budget = opts.embed_budget_bytes;

  std::ostringstream o;
  const std::string title = r.config.title.empty() ? r.config.experiment : r.config.title;
  o << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" << esc(title) << "</title>\n<style>"
    << kStyle << "</style></head>\n<body>\n<h1>" << esc(title) << "</h1>\n";
  if (!r.config.description.empty()) o << "<p>" << esc(r.config.description) << "</p>\n";
  o << runFacts(r);
  for (const auto& t : r.config.tables) {
    const fs::path md = r.dir / (t.name + ".md");
    if (!fs::exists(md)) continue;
    o << "<h2 id=\"t-" << esc(t.name) << "\">" << esc(t.title.empty() ? t.name : t.title) << "</h2>\n";
    o << markdownTable(readFile(md.string()), "table-" + t.name);
    if (fs::exists(r.dir / (t.name + "_sheet.png")))
      o << "<div class=\"chart\">" << img(r.dir, r.dir / (t.name + "_sheet.png"), budget, t.name + " contact sheet")
        << "</div>\n";
  }
  if (!r.config.charts.empty()) o << "<h2>Charts</h2>\n";
  for (const auto& ch : r.config.charts) {
    const fs::path png = r.dir / (ch.name + ".png");
    if (fs::exists(png))
      o << "<div class=\"chart\">" << img(r.dir, png, budget, ch.title.empty() ? ch.name : ch.title) << "</div>\n";
  }
  o << "<h2>All points <span class=\"dim\">(summary.csv; click a header to sort)</span></h2>\n" << summaryTable(r);
  const std::string grids = imageGrids(r, budget);
  if (!grids.empty()) o << "<h2>Images</h2>\n" << grids;
  o << "<h2>Config</h2>\n<details><summary>config.yaml (effective: after quick: and --set)</summary><pre>"
    << esc(config_text) << "</pre></details>\n";
  o << "<script>" << kScript << "</script>\n</body></html>\n";
  const std::string out = (r.dir / "index.html").string();
  writeFileAtomic(out, o.str());
  return out;
}

}  // namespace voxlab::driver
