// Experiment configs: loading, overrides (--set, quick:), and whole-config validation against
// the stage schemas, with every diagnostic located at file:line:col.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/stage.h"
#include "diagnostics.h"

namespace voxlab::driver {

/// An input connection: port <- reference ("dataset", a dataset name, a step label, or
/// "label.port").
struct InputRef {
  std::string port;
  std::string ref;
  SourceLoc loc;
};

struct StepConfig {
  std::string label;  ///< unique; CSV columns are "<label>.<column>"
  std::string stage;  ///< registry name
  const StageInfo* info = nullptr;
  Params params;  ///< defaults filled in
  std::vector<InputRef> inputs;
  SourceLoc loc;
};

struct DatasetConfig {
  std::string name;
  StepConfig step;  ///< the source stage (label = dataset name)
};

/// One sweep axis: the key (`dataset`, `<step>.<param>`, `<dataset>.<param>`, or
/// `dataset.<param>` for a parameter of whichever dataset the point uses) and its values.
struct Axis {
  std::string key;
  std::vector<ParamValue> values;
  SourceLoc loc;
  // Resolved target: the step (or dataset) and parameter this axis sets; empty for "dataset".
  std::string target;
  std::string param;
  bool target_is_dataset = false;
  bool current_dataset = false;  ///< key "dataset.<param>"
};

struct ChartConfig {
  std::string name = "chart";  ///< output files <name>.png / .svg / .dat / .gp
  std::string x, y, series, title;
  /// With several y columns each column is one series (e.g. the extract time of each method
  /// against the threshold) and `series` is ignored; y is then ys[0].
  std::vector<std::string> ys;
  /// With as many x columns as y columns, series i plots (xs[i], ys[i]): e.g. each method's
  /// time against its own error, so the Pareto front runs across methods.
  std::vector<std::string> xs;
  std::vector<std::string> labels;  ///< series names for paired columns (default: the y column)
  bool logx = true;
  bool logy = false;
  bool lines = false;                        ///< join each series' points in x order (no Pareto front)
  std::map<std::string, std::string> where;  ///< only summary rows with these column values
  std::string facet;                         ///< one panel per value of this column (empty: one panel)
  /// The Pareto front is computed per group of rows sharing these columns' values (points of
  /// different datasets or sizes are not comparable). Empty: dataset and every dataset axis.
  std::vector<std::string> pareto_by;
  std::string error_bars = "minmax";  ///< on timing axes: minmax, mad or none
};

struct TableRow {
  std::string label;
  std::map<std::string, std::string> where;  ///< summary column -> value the row must have
  std::string column;                        ///< runs-level column (timings use the median)
  double published = std::nan("");
  std::string baseline;         ///< label of the row ratios are taken to
  double scale = std::nan("");  ///< overrides the table's scale
  std::string step;             ///< matrix tables: replaces '$' in column templates
  /// Unit of this row's values (ours after scale, and published); empty: the table's. Rows of
  /// different units are rendered as one table per unit, so no column mixes units.
  std::string unit;
};

/// A column of a matrix table: header and a column name in which '$' stands for the row's step.
struct TableColumn {
  std::string header, column;
};

struct TableConfig {
  std::string name, title, notes, unit, published_unit;
  double scale = 1.0;  ///< multiplies our value (e.g. 0.001 for ms -> s)
  std::string baseline;
  std::vector<TableRow> rows;
  /// Non-empty: a matrix of our values (rows x these columns, no published values), e.g. the
  /// topology of every method's mesh per data set.
  std::vector<TableColumn> columns;
};

struct Config {
  std::string path;
  std::string experiment, title, description;
  std::vector<DatasetConfig> datasets;
  std::vector<StepConfig> steps;
  std::vector<Axis> grid;               ///< cartesian product, first axis outermost
  std::vector<std::vector<Axis>> zips;  ///< zip groups: each group's lists advance together as one axis

  /// Every axis, grid first then each zip group, in config order.
  std::vector<const Axis*> axes() const;
  int repeats = 1, warmups = 0;
  bool write_meshes = false;
  /// Each point's image outputs as images/<point>_<dataset>_<label>.<png|exr> (`outputs:
  /// images: png | exr | both | none`, true = png, false = none; `png_bits: 8 | 16`).
  struct ImageFiles {
    bool png = true;   ///< RGBA clamped to [0,1] at png_bits per channel: for viewing
    bool exr = false;  ///< float RGBA (+ Z), lossless: signed normals and depth kept
    int png_bits = 8;
    bool any() const { return png || exr; }
    /// The `outputs.images` value: png, exr, both or none.
    std::string name() const { return png && exr ? "both" : png ? "png" : exr ? "exr" : "none"; }
  } images;
  /// Each point's volume outputs as volumes/<point>_<dataset>_<label>.<vdb|nrrd>; "none": not
  /// written. VDB holds float grids (integer volumes are written as float, exactly).
  std::string write_volumes = "none";
  std::vector<ChartConfig> charts;
  std::vector<TableConfig> tables;
  YAML::Node effective;  ///< the config after overrides (quick:, --set), before defaults

  const DatasetConfig* dataset(const std::string& name) const;
  const StepConfig* step(const std::string& label) const;
};

struct LoadOptions {
  bool quick = false;
  std::vector<std::string> sets;  ///< "key.path=value"
  /// Folder that relative file parameters resolve against; empty: the config file's folder.
  std::optional<std::string> base_dir;
};

/// @brief Loads and validates a config. On any error returns nullopt with every problem in
/// `diags`; warnings may be present either way.
std::optional<Config> loadConfig(const std::string& path, const LoadOptions& opts, Diagnostics& diags);
/// Same, from text (tests, merge); `path` names it in diagnostics.
std::optional<Config> loadConfigText(const std::string& text, const std::string& path, const LoadOptions& opts,
                                     Diagnostics& diags);

/// The config with every default filled in (for resolved.yaml).
YAML::Node resolvedNode(const Config& c);
YAML::Node paramValueNode(const ParamValue& v);

}  // namespace voxlab::driver
