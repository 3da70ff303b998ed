// The outputs of a config: which files a run writes (meshes, images, volumes), its charts and
// its tables, every named column checked against the columns the run will have.
#include <algorithm>

#include "config_internal.h"

namespace voxlab::driver::config_internal {

namespace {

const std::vector<std::string> kOutputKeys = {"meshes", "images", "png_bits", "volumes", "chart", "charts"};
const std::vector<std::string> kChartKeys = {"name", "x",     "y",     "series", "labels",    "title",     "logx",
                                             "logy", "lines", "where", "facet",  "pareto_by", "error_bars"};
const std::vector<std::string> kTableKeys = {"name",  "title",    "notes", "unit",   "published_unit",
                                             "scale", "baseline", "rows",  "columns"};
const std::vector<std::string> kRowKeys = {"label",    "where", "column", "published",
                                           "baseline", "scale", "step",   "unit"};

/// The figure keys of a chart: facet, pareto_by, error_bars.
void readChartFigure(Loader& L, const YAML::Node& ch, ChartConfig& cc, const ColumnCheck& checkColumn) {
  if (const YAML::Node f = ch["facet"]) cc.facet = checkColumn(f, "outputs.chart.facet");
  if (const YAML::Node p = ch["pareto_by"]) {
    if (p.IsScalar()) cc.pareto_by.push_back(checkColumn(p, "outputs.chart.pareto_by"));
    else if (p.IsSequence())
      for (const auto& k : p) cc.pareto_by.push_back(checkColumn(k, "outputs.chart.pareto_by"));
    else L.error(p, "outputs.chart.pareto_by: expected a column name or a list of them");
  }
  if (const YAML::Node e = ch["error_bars"]) {
    const std::string v = e.IsScalar() ? e.Scalar() : "";
    if (v != "minmax" && v != "mad" && v != "none")
      L.error(e, "outputs.chart.error_bars: expected minmax, mad or none, found " + describeNode(e));
    else cc.error_bars = v;
  }
}

/// `outputs.images` (png, exr, both, none; true = png, false = none) and `outputs.png_bits`
/// (8 or 16, only where PNGs are written).
void readImageFiles(Loader& L, const YAML::Node& o, Config::ImageFiles& out) {
  if (const YAML::Node n = o["images"]) {
    const std::string v = n.IsScalar() ? n.Scalar() : "";
    bool b = false;
    if (v == "png" || v == "exr" || v == "both" || v == "none") {
      out.png = v == "png" || v == "both";
      out.exr = v == "exr" || v == "both";
    } else if (YAML::convert<bool>::decode(n, b)) {
      out.png = b;
      out.exr = false;
    } else {
      L.error(
          n, "outputs.images: expected png, exr, both or none (or true = png, false = none), found " + describeNode(n));
    }
  }
  if (const YAML::Node n = o["png_bits"]) {
    const std::string v = n.IsScalar() ? n.Scalar() : "";
    if (v != "8" && v != "16") L.error(n, "outputs.png_bits: expected 8 or 16, found " + describeNode(n));
    else if (!out.png) L.error(n, "outputs.png_bits: no PNG is written (outputs.images: " + out.name() + ")");
    else out.png_bits = std::stoi(v);
  }
}

/// A ratio to a baseline row is only meaningful in one unit.
void checkRowUnits(Loader& L, const YAML::Node& t, const TableConfig& tc) {
  const YAML::Node rows = t["rows"];
  const bool aligned = rows.size() == tc.rows.size();  // else a bad row was left out: point at the table
  for (size_t i = 0; i < tc.rows.size(); ++i) {
    const TableRow& row = tc.rows[i];
    for (const auto& b : tc.rows)
      if (!row.baseline.empty() && b.label == row.baseline && b.unit != row.unit)
        L.error(aligned ? rows[i] : t, "table '" + tc.name + "': row '" + row.label + "' (" +
                                           (row.unit.empty() ? "no unit" : row.unit) + ") has its ratio taken to '" +
                                           b.label + "' (" + (b.unit.empty() ? "no unit" : b.unit) +
                                           "): a baseline must be in the row's unit");
  }
}

/// One chart of `outputs.chart(s)`, the `index`-th, appended to `c.charts`.
void readChart(Loader& L, const YAML::Node& ch, size_t index, const ColumnCheck& checkColumn, Config& c) {
  if (!ch.IsMap()) {
    L.error(ch, "outputs.chart must be a map with x, y and series (or a list of such maps)");
    return;
  }
  L.checkKeys(ch, kChartKeys, "outputs.chart");
  ChartConfig cc;
  if (index > 0) cc.name = "chart_" + std::to_string(index + 1);
  if (ch["name"] && ch["name"].IsScalar()) cc.name = ch["name"].Scalar();
  if (ch["name"]) checkFileName(L, ch["name"], "chart name", cc.name);
  for (const auto& other : c.charts)
    if (other.name == cc.name)
      L.error(ch["name"] ? ch["name"] : ch, "outputs.chart: two charts named '" + cc.name + "'");
  if (ch["x"] && ch["x"].IsSequence()) {
    for (const auto& x : ch["x"]) cc.xs.push_back(checkColumn(x, "outputs.chart.x"));
    if (cc.xs.empty()) L.error(ch["x"], "outputs.chart.x: empty list");
    else cc.x = cc.xs[0];
  } else {
    cc.x = checkColumn(ch["x"], "outputs.chart.x");
  }
  if (ch["y"] && ch["y"].IsSequence()) {
    for (const auto& y : ch["y"]) cc.ys.push_back(checkColumn(y, "outputs.chart.y"));
    if (cc.ys.empty()) L.error(ch["y"], "outputs.chart.y: empty list");
    else cc.y = cc.ys[0];
  } else {
    cc.y = checkColumn(ch["y"], "outputs.chart.y");
  }
  if (!cc.xs.empty() && cc.xs.size() != cc.ys.size())
    L.error(ch["x"], "outputs.chart: a list of x columns needs a list of y columns of the same length");
  if (const YAML::Node lb = ch["labels"]) {
    if (!lb.IsSequence() || lb.size() != std::max(cc.xs.size(), cc.ys.size()))
      L.error(lb, "outputs.chart.labels: expected one label per y column");
    else
      for (const auto& l : lb) cc.labels.push_back(l.IsScalar() ? l.Scalar() : "");
  }
  cc.series = ch["series"] ? checkColumn(ch["series"], "outputs.chart.series") : "dataset";
  cc.title = ch["title"] && ch["title"].IsScalar() ? ch["title"].Scalar() : c.title;
  if (ch["logx"]) cc.logx = ch["logx"].as<bool>(true);
  if (ch["logy"]) cc.logy = ch["logy"].as<bool>(false);
  if (ch["lines"]) cc.lines = ch["lines"].as<bool>(false);
  if (const YAML::Node w = ch["where"]) {
    if (!w.IsMap()) L.error(w, "outputs.chart.where: expected a map of column: value");
    else
      for (auto it = w.begin(); it != w.end(); ++it) {
        checkColumn(it->first, "outputs.chart.where");
        cc.where[it->first.Scalar()] = it->second.IsScalar() ? it->second.Scalar() : "";
      }
  }
  readChartFigure(L, ch, cc, checkColumn);
  c.charts.push_back(cc);
}

/// One row of a table, appended to `tc.rows` (a row with errors is left out).
void readRow(Loader& L, const YAML::Node& r, const ColumnCheck& checkColumn, TableConfig& tc) {
  if (!r.IsMap()) {
    L.error(r, "table row: expected a map");
    return;
  }
  L.checkKeys(r, kRowKeys, "table row");
  TableRow row;
  row.label = r["label"] && r["label"].IsScalar() ? r["label"].Scalar() : "";
  if (row.label.empty()) L.error(r, "table row: missing 'label'");
  if (r["step"] && r["step"].IsScalar()) row.step = r["step"].Scalar();
  if (!tc.columns.empty()) {
    // Matrix table: check every column of this row instead of one 'column'.
    for (const auto& tcol : tc.columns) {
      std::string name = tcol.column;
      for (size_t pos; (pos = name.find('$')) != std::string::npos;) name.replace(pos, 1, row.step);
      if (!checkColumn.known(name))
        L.error(r, "table row '" + row.label + "': unknown column '" + name + "'" +
                       didYouMean(name, checkColumn.columns()));
    }
  } else {
    row.column = checkColumn(r["column"], "table row '" + row.label + "'");
  }
  if (r["published"] && !r["published"].IsNull() && r["published"].Scalar() != "-" &&
      !asDouble(r["published"], row.published))
    L.error(r["published"], "table row '" + row.label + "': 'published' must be a number or '-'");
  if (r["scale"] && !asDouble(r["scale"], row.scale)) L.error(r["scale"], "table row: 'scale' must be a number");
  row.baseline = r["baseline"] && r["baseline"].IsScalar() ? r["baseline"].Scalar() : tc.baseline;
  row.unit = r["unit"] && r["unit"].IsScalar() ? r["unit"].Scalar() : tc.unit;
  if (const YAML::Node w = r["where"]) {
    if (!w.IsMap()) {
      L.error(w, "table row '" + row.label + "': 'where' must be a map of column: value");
    } else {
      for (auto it = w.begin(); it != w.end(); ++it) {
        checkColumn(it->first, "table row '" + row.label + "' where");
        row.where[it->first.Scalar()] = it->second.IsScalar() ? it->second.Scalar() : "";
      }
    }
  }
  tc.rows.push_back(std::move(row));
}

/// One table of `tables:` (nullopt when it has no rows to read).
std::optional<TableConfig> readTable(Loader& L, const YAML::Node& t, const ColumnCheck& checkColumn) {
  L.checkKeys(t, kTableKeys, "table");
  TableConfig tc;
  if (t["name"] && t["name"].IsScalar()) {
    tc.name = t["name"].Scalar();
    checkFileName(L, t["name"], "table name", tc.name);
  } else L.error(t, "table: missing required key 'name' (the output file is <name>.md)");
  auto str = [&](const char* k) { return t[k] && t[k].IsScalar() ? t[k].Scalar() : std::string(); };
  tc.title = str("title");
  tc.notes = str("notes");
  tc.unit = str("unit");
  tc.published_unit = str("published_unit");
  tc.baseline = str("baseline");
  if (t["scale"] && !asDouble(t["scale"], tc.scale)) L.error(t["scale"], "table.scale: expected a number");
  if (!t["rows"] || !t["rows"].IsSequence()) {
    L.error(t, "table '" + tc.name + "': missing 'rows' list");
    return std::nullopt;
  }
  if (const YAML::Node cols = t["columns"]) {
    if (!cols.IsSequence()) {
      L.error(cols, "table '" + tc.name + "': 'columns' must be a list of {header, column}");
    } else {
      for (const auto& col : cols) {
        if (!col.IsMap() || !col["column"] || !col["column"].IsScalar()) {
          L.error(col, "table column: expected {header: ..., column: ...}");
          continue;
        }
        TableColumn tcol;
        tcol.column = col["column"].Scalar();
        tcol.header = col["header"] && col["header"].IsScalar() ? col["header"].Scalar() : tcol.column;
        tc.columns.push_back(tcol);
      }
    }
  }
  for (const auto& r : t["rows"]) readRow(L, r, checkColumn, tc);
  for (const auto& row : tc.rows)
    if (!row.baseline.empty() &&
        std::none_of(tc.rows.begin(), tc.rows.end(), [&](const TableRow& x) { return x.label == row.baseline; }))
      L.error(t, "table '" + tc.name + "': baseline '" + row.baseline + "' is not a row label");
  checkRowUnits(L, t, tc);
  return tc;
}

}  // namespace

void readOutputs(Loader& L, const YAML::Node& o, const ColumnCheck& checkColumn, Config& c) {
  if (!o.IsMap()) {
    L.error(o, "'outputs' must be a map");
    return;
  }
  L.checkKeys(o, kOutputKeys, "outputs");
  auto readBool = [&](const char* key, bool& out) {
    if (const YAML::Node n = o[key]) {
      try {
        out = n.as<bool>();
      } catch (const YAML::Exception&) {
        L.error(n, std::string("outputs.") + key + ": expected a bool (true/false), found " + describeNode(n));
      }
    }
  };
  readBool("meshes", c.write_meshes);
  readImageFiles(L, o, c.images);
  if (const YAML::Node n = o["volumes"]) {
    const std::string v = n.IsScalar() ? n.Scalar() : "";
    if (v == "none" || v == "vdb" || v == "nrrd") c.write_volumes = v;
    else L.error(n, "outputs.volumes: expected one of none, vdb, nrrd, found " + describeNode(n));
  }
  if (o["chart"] && o["charts"]) L.error(o["charts"], "outputs: give either 'chart' or 'charts', not both");
  if (const YAML::Node chs = o["charts"] ? o["charts"] : o["chart"]) {
    std::vector<YAML::Node> list;
    if (chs.IsSequence())
      for (const auto& ch : chs) list.push_back(ch);
    else list.push_back(chs);
    for (size_t ci = 0; ci < list.size(); ++ci) readChart(L, list[ci], ci, checkColumn, c);
  }
}

void readTables(Loader& L, const YAML::Node& ts, const ColumnCheck& checkColumn, Config& c) {
  if (!ts.IsSequence()) {
    L.error(ts, "'tables' must be a list");
    return;
  }
  for (const auto& t : ts) {
    if (!t.IsMap()) {
      L.error(t, "table: expected a map");
      continue;
    }
    if (auto tc = readTable(L, t, checkColumn)) c.tables.push_back(std::move(*tc));
  }
}

std::string ColumnCheck::operator()(const YAML::Node& n, const std::string& what) const {
  if (!n || !n.IsScalar()) {
    L_.error(n ? n : root_, what + ": expected a column name");
    return "";
  }
  std::string col = n.Scalar();
  if (!known(col)) L_.error(n, what + ": unknown column '" + col + "'" + didYouMean(col, columns_));
  return col;
}

bool ColumnCheck::known(const std::string& column) const {
  return std::find(columns_.begin(), columns_.end(), column) != columns_.end();
}

}  // namespace voxlab::driver::config_internal
