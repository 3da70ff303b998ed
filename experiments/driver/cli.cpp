#include "cli.h"

#include <CLI/CLI.hpp>

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>

#include "check_inputs.h"
#include "compare.h"
#include "config.h"
#include "core/error.h"
#include "core/volume.h"
#include "csv.h"
#include "html_report.h"
#include "mpi/mpi_run.h"
#include "runner.h"
#include "schedule.h"
#include "sweep.h"
#include "version.h"

namespace voxlab::driver {

namespace {
const std::map<std::string, std::string> kFamilies = {
    {"source", "data sources: readers and procedural fields"},
    {"iso", "isosurface extraction (thesis ch. 2)"},
    {"vr", "volume rendering (ch. 3)"},
    {"dsr", "direct surface rendering (ch. 4)"},
    {"shade", "voxel shading methods (ch. 4)"},
    {"cut", "real-time cutting (ch. 4)"},
    {"soft", "soft objects and particles (ch. 5)"},
    {"vox", "mesh voxelisation (ch. 5)"},
    {"contour", "surfaces from contours (ch. 6)"},
    {"metric", "accuracy metrics and ground truth"},
};

std::string ports(const std::vector<PortSpec>& ps) {
  std::string s;
  for (const auto& p : ps) s += (s.empty() ? "" : ", ") + p.name + ":" + dataKindName(p.kind) + (p.optional ? "?" : "");
  return s.empty() ? "-" : s;
}

/// `voxlab compare`: Markdown on stdout, optional files; 0 no drift, 1 drift, 2 bad input.
int compareCommand(const std::vector<std::string>& dirs, const std::vector<std::string>& tols,
                   const std::string& md_path, const std::string& csv_path, std::ostream& out, std::ostream& err) {
  CompareOptions o;
  for (const auto& t : tols) {
    const size_t eq = t.find('=');
    char* end = nullptr;
    const double v = eq == std::string::npos ? -1 : std::strtod(t.c_str() + eq + 1, &end);
    if (eq == std::string::npos || !end || *end != '\0' || !(v >= 0)) {
      err << "voxlab: error: --tolerance expects COLUMN=REL with REL >= 0, got '" << t << "'\n";
      return 2;
    }
    o.tolerances[t.substr(0, eq)] = v;
  }
  CompareResult r = compareRuns(dirs[0], dirs[1], o);
  out << r.markdown;
  if (!md_path.empty()) writeFileAtomic(md_path, r.markdown);
  if (!csv_path.empty()) writeFileAtomic(csv_path, formatCsv(r.csv));
  return r.drifts ? 1 : 0;
}

/// How an input binds when the config does not name it (see PortSpec).
std::string inputBinding(const PortSpec& p) {
  std::string b = !p.optional      ? "the latest " + std::string(dataKindName(p.kind))
                  : p.binds_latest ? "optional; default: the latest " + std::string(dataKindName(p.kind))
                                   : "optional; unconnected unless named";
  if (p.optional && !p.required_when.empty()) b += "; required when " + p.required_when;
  return " [unnamed: " + b + "]";
}
}  // namespace

std::string stagesListing() {
  std::ostringstream os;
  std::string family;
  for (const auto* s : Registry::all()) {
    if (s->family() != family) {
      family = s->family();
      auto it = kFamilies.find(family);
      os << (os.tellp() > 0 ? "\n" : "") << family << " — " << (it == kFamilies.end() ? "" : it->second) << "\n";
    }
    // One line per stage: the first sentence of its doc, shortened for an 80-100 column terminal.
    std::string doc = s->doc.substr(0, s->doc.find(". "));
    if (doc.size() > 72) {
      size_t cut = 71;
      while (cut > 0 && (static_cast<unsigned char>(doc[cut]) & 0xC0) == 0x80) --cut;  // whole UTF-8 characters
      doc = doc.substr(0, cut) + "…";
    }
    std::string io = ports(s->inputs) + " -> " + ports(s->outputs);
    os << "  " << std::left << std::setw(25) << s->name << " " << std::setw(34) << io << " " << doc << "\n";
  }
  return os.str();
}

std::string describeStage(const std::string& name) {
  const StageInfo* s = Registry::find(name);
  if (!s) throw InputError("unknown stage '" + name + "' (voxlab stages lists them)");
  std::ostringstream os;
  os << s->name << (s->thesis.empty() ? "" : "  [thesis " + s->thesis + "]") << "\n";
  if (!s->source.empty()) os << "source: " << s->source << "\n";
  os << "\n" << s->doc << "\n\n";
  os << "inputs:  " << ports(s->inputs) << "\n";
  // Volume ports say how they store their data (the driver converts sparse <-> dense between them).
  auto storage = [](const PortSpec& p) {
    return p.kind == DataKind::Volume ? std::string(" [") + storageName(p.storage) + "]" : std::string();
  };
  for (const auto& p : s->inputs) os << "  " << p.name << ": " << p.doc << storage(p) << inputBinding(p) << "\n";
  os << "outputs: " << ports(s->outputs) << "\n";
  for (const auto& p : s->outputs)
    if (!p.doc.empty() || p.kind == DataKind::Volume) os << "  " << p.name << ": " << p.doc << storage(p) << "\n";
  os << "\nparameters:\n";
  if (s->params.empty()) os << "  (none)\n";
  for (const auto& p : s->params) {
    os << "  " << p.name << " (" << paramTypeName(p.type) << (p.query ? ", query" : "") << (p.is_file ? ", file" : "")
       << ")";
    if (p.required) os << " required";
    else if (!std::holds_alternative<std::monostate>(p.def)) os << " = " << formatValue(p.def);
    else os << " optional";
    std::string dom = formatDomain(p);
    if (!dom.empty()) os << "  in " << dom;
    if (!p.unit.empty()) os << "  [" << p.unit << "]";
    os << "\n      " << p.doc << "\n";
  }
  auto cols = [&](const char* title, const std::vector<ColumnSpec>& cs) {
    if (cs.empty()) return;
    os << "\n" << title << ":\n";
    for (const auto& c : cs) os << "  <label>." << c.name << "  " << c.doc << "\n";
  };
  os << "\ncolumns (runs.csv, besides <label>.time_ms: the run's wall time less the diagnostics below"
     << (s->builds ? ", and <label>.build_ms" : "") << "):\n";
  if (s->timings.empty() && s->counters.empty() && s->metrics.empty()) os << "  (none)\n";
  cols("timings", s->timings);
  cols("counters", s->counters);
  cols("metrics", s->metrics);
  if (s->builds)
    os << "\nbuild/query: parameters marked 'query' can change without rebuilding; the build runs once per\n"
          "distinct set of the other parameters and inputs.\n";
  return os.str();
}

int cliMain(int argc, char** argv, std::ostream& out, std::ostream& err) {
  CLI::App app{"voxlab — batch experiments on volume-visualisation methods"};
  app.require_subcommand(1);
  app.set_version_flag("--version", versionText());

  std::vector<std::string> configs, sets, shards;
  std::string outDir, shard, stageName;
  int threads = 0;
  bool quick = false, resume = false, noProgress = false;

  auto* run = app.add_subcommand("run", "run experiment configs and write CSVs, images, charts and tables");
  run->add_option("configs", configs, "YAML experiment configs")->required()->check(CLI::ExistingFile);
  run->add_option("--set", sets, "override a config value: key.path=value (e.g. mc.threshold=500)");
  run->add_flag("--quick", quick, "apply the config's quick: overrides (the CI-sized variant)");
  run->add_option("--threads", threads, "worker threads (default: all cores)")->check(CLI::Range(1, 1024));
  run->add_option("--out", outDir,
                  "output directory (default runs/<experiment>, ignored by git; committed results are regenerated with "
                  "--out results/...)");
  run->add_flag("--resume", resume, "skip sweep points already recorded as ok in runs.csv");
  run->add_option("--shard", shard,
                  "K/N: run only shard K of N (contiguous build groups balanced by estimated cost); "
                  "auto: the shard of this Slurm array task");
  run->add_flag("--no-progress", noProgress, "no progress line on stderr");
  int64_t maxBytes = 0;
  run->add_option("--max-bytes", maxBytes,
                  "largest volume one stage may allocate, e.g. 4GB (default: half the physical memory)")
      ->transform(CLI::AsSizeValue(false))
      ->check(CLI::PositiveNumber);

  auto* check = app.add_subcommand("check", "validate configs without running anything");
  check->add_option("configs", configs, "YAML experiment configs")->required();
  check->add_option("--set", sets, "override a config value: key.path=value");
  check->add_flag("--quick", quick, "apply the config's quick: overrides");

  auto* stages = app.add_subcommand("stages", "list the registered stages by family");
  auto* describe = app.add_subcommand("describe", "print a stage's parameters, ports and columns");
  describe->add_option("name", stageName, "stage name, e.g. iso.marching_cubes")->required();

  auto* merge = app.add_subcommand("merge", "join the outputs of sharded runs into one run");
  merge->add_option("shards", shards, "shard output directories")->required();
  merge->add_option("--out", outDir, "merged output directory")->required();
  bool partial = false;
  merge->add_flag("--partial", partial, "merge an incomplete shard set (missing or unfinished shards)");

  std::vector<std::string> compareDirs, compareTols;
  std::string compareMd, compareCsv;
  auto* compare = app.add_subcommand("compare", "compare two run directories: exit 1 when a counter or metric drifted");
  compare->add_option("runs", compareDirs, "RUN_A RUN_B (run directories)")->required()->expected(2);
  compare->add_option("--md", compareMd, "also write the Markdown report to this file");
  compare->add_option("--csv", compareCsv, "write every comparison (drift, timing ratios) as CSV to this file");
  compare->add_option("--tolerance", compareTols, "COLUMN=REL: relative tolerance for a column (overrides its schema)");

  std::vector<std::string> reportDirs;
  auto* report = app.add_subcommand("report", "rewrite the summary, tables, charts and index.html of run directories");
  report->add_option("runs", reportDirs, "run directories")->required();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) { return app.exit(e, out, err) == 0 ? 0 : 2; }

  try {
    if (*stages) {
      out << stagesListing();
      return 0;
    }
    if (*describe) {
      out << describeStage(stageName);
      return 0;
    }
    if ((*run || *merge) && app.get_subcommand(*run ? "run" : "merge")->count("--out") && outDir.empty()) {
      err << "voxlab: error: --out is empty: name the output directory\n";
      return 2;
    }
    if (*report) {
      // Everything derived from runs.csv: summary, tables, charts, contact sheets, index.html.
      for (const auto& d : reportDirs) {
        writeReports(loadRunConfig(d), d);
        out << d << "/index.html\n";
      }
      return 0;
    }
    if (*compare) return compareCommand(compareDirs, compareTols, compareMd, compareCsv, out, err);
    if (*merge) {
      auto r = mergeRuns(shards, outDir, partial);
      out << "merged " << shards.size() << " shards: " << r.rows << " rows -> " << r.out_dir << "\n";
      return r.failed ? 1 : 0;
    }
    int shardK = 0, shardN = 1;
    if (shard == "auto") {
      std::string why;
      if (!slurmShard(shardK, shardN, why)) {
        err << "voxlab: error: " << why << "\n";
        return 2;
      }
    } else if (!shard.empty() && !parseShard(shard, shardK, shardN)) {
      err << "voxlab: error: --shard expects K/N with 0 <= K < N, or auto, got '" << shard << "'\n";
      return 2;
    }
    // Under MPI every rank loads the configs alike; rank 0 alone speaks for the job.
    const bool speaker = mpi::rank() == 0;
    // Validate every config before running any of them.
    std::vector<Config> loaded;
    bool bad = false;
    for (const auto& path : configs) {
      Diagnostics diags;
      LoadOptions lo{quick, sets};
      auto c = loadConfig(path, lo, diags);
      if (c && *check) checkInputs(*c, diags);  // the files it reads: headers, slice patterns, ROIs
      if (speaker) diags.print(err);
      if (!c || diags.hasErrors()) {
        if (speaker)
          err << path << ": " << diags.errorCount() << " error" << (diags.errorCount() == 1 ? "" : "s") << "\n";
        bad = true;
        continue;
      }
      loaded.push_back(std::move(*c));
    }
    if (bad) return 2;
    if (*check) {
      for (const auto& c : loaded)
        out << c.path << ": ok (" << expandSweep(c).size() << " sweep points x " << c.repeats << " repeats, "
            << c.steps.size() << " steps)\n";
      return 0;
    }
    int status = 0;
    if (maxBytes > 0) setMaxVolumeBytes(maxBytes);
    for (const auto& c : loaded) {
      RunOptions o;
      o.out_dir = outDir.empty() ? "" : (loaded.size() > 1 ? outDir + "/" + c.experiment : outDir);
      if (o.out_dir.empty() && shardN > 1)
        o.out_dir = "runs/" + c.experiment + "/shard-" + std::to_string(shardK) + "-of-" + std::to_string(shardN);
      o.threads = threads;
      o.resume = resume;
      o.shard_k = shardK;
      o.shard_n = shardN;
      o.progress = !noProgress;
      o.sets = sets;
      o.quick = quick;
      auto r = runExperiment(c, o);
      if (!speaker) continue;
      out << c.experiment << ": " << r.points << " points, " << r.rows << " rows";
      if (r.skipped) out << " (" << r.skipped << " already done)";
      if (r.builds) out << ", " << r.builds << " build" << (r.builds == 1 ? "" : "s");
      if (r.failed) out << ", " << r.failed << " FAILED";
      out << " -> " << r.out_dir << "/ (runs.csv, summary.csv";
      for (const auto& ch : c.charts) out << ", " << ch.name << ".png";
      for (const auto& t : c.tables) out << ", " << t.name << ".md";
      if (c.images.any()) out << ", images/";
      if (c.write_meshes) out << ", meshes/";
      if (c.write_volumes != "none") out << ", volumes/";
      out << ")\n";
      if (r.failed) {
        CsvTable runs = readCsv(r.out_dir + "/runs.csv");
        for (size_t i = 0; i < runs.rows.size(); ++i)
          if (runs.cell(i, "status") != "ok")
            err << "  failed: " << runs.cell(i, "point") << " repeat " << runs.cell(i, "repeat") << " ("
                << runs.cell(i, "dataset") << "): " << runs.cell(i, "message") << "\n";
        status = 1;
      }
      if (r.interrupted) {
        err << "voxlab: interrupted: completed rows are in " << r.out_dir << "/runs.csv; rerun with --resume\n";
        return 130;
      }
    }
    return status;
  } catch (const IoError& e) {
    err << "voxlab: error: " << e.what() << "\n";
    return 3;
  } catch (const std::filesystem::filesystem_error& e) {
    err << "voxlab: error: " << e.what() << "\n";
    return 3;
  } catch (const std::exception& e) {
    err << "voxlab: error: " << capMessage(e.what()) << "\n";
    return 2;
  }
}

}  // namespace voxlab::driver
