#!/usr/bin/env bash
# The behaviour check of a refactoring: runs the quick variant of every config of configs/thesis,
# configs/examples and configs/compare with two voxlab binaries (built before and after the
# change) and compares what they wrote. A refactoring must not move a single output:
#   - every CSV (runs.csv, summary.csv, any other table) cell for cell, without its volatile
#     columns (timings "*_ms" and the provenance columns host / worker / started: the columns
#     experiments/driver/columns.cpp isVolatileColumn leaves out of determinism checks);
#   - every image, mesh and volume file byte for byte (images/, meshes/, volumes/ and any
#     .png .exr .tif .ppm .pgm .obj .ply .stl .off .vdb .nrrd .nhdr .nii .raw file;
#     .vdb files without the random UUID OpenVDB writes into every header);
#   - resolved.yaml and config.yaml text, without the run: provenance block (revision, host)
#     and with the run folder's own path (a --set path into it) read as "<run>";
#   - charts (<stem>.gp beside <stem>.dat/.png/.svg) byte for byte, except those whose x or y is
#     a timing column (their data file's first line names them) or whose axis label says (ms):
#     those move with the clock.
# Files present on one side only are differences too. HTML reports and Markdown tables carry
# timings and are not compared (they are made from the CSVs compared here).
#   bash scripts/refactor-check.sh BIN_BEFORE BIN_AFTER                 # every quick config
#   bash scripts/refactor-check.sh BIN_BEFORE BIN_AFTER thesis/table_2_4 examples/cutting
#   REUSE_BEFORE=1 bash scripts/refactor-check.sh ...   # keep the before outputs of an earlier check
# Output folder: $REFACTOR_CHECK_OUT or build/refactor-check, {before,after}/<set>/<name>;
# the summary goes to stdout and summary.txt there. Exit 0: no difference; 1: differences; 2: bad usage.
set -euo pipefail
cd "$(dirname "$0")/.."
if [ $# -lt 2 ]; then
  sed -n '2,22p' "$0" | sed 's/^# \{0,1\}//'; exit 2
fi
before=$(realpath "$1"); after=$(realpath "$2"); shift 2
for b in "$before" "$after"; do
  [ -x "$b" ] || { echo "refactor-check: $b is not an executable"; exit 2; }
done
names=("$@")
if [ ${#names[@]} -eq 0 ]; then
  for c in configs/thesis/*.yaml configs/examples/*.yaml configs/compare/*.yaml; do
    n=${c#configs/}; names+=("${n%.yaml}")
  done
fi
out=${REFACTOR_CHECK_OUT:-build/refactor-check}
mkdir -p "$out"
summary="$out/summary.txt"
: > "$summary"
say() { echo "$*" | tee -a "$summary"; }

run_one() {  # bin side name -> 0 ran, 1 failed
  local bin=$1 side=$2 n=$3 c="configs/$3.yaml"
  local dir="$out/$side/$n"
  rm -rf "${dir:?}"; mkdir -p "$(dirname "$dir")"
  local extra=()
  case "$n" in  # files a config writes beside its committed results go to the run folder instead
    thesis/fig_5_7b) extra=(--set "vox.vdb=$dir/bunny_in_cthead.vdb") ;;
  esac
  "$bin" run --quick --no-progress "$c" --out "$dir" "${extra[@]}" > "$dir.log" 2>&1
}

compared=0; skipped=0; differing=()
for n in "${names[@]}"; do
  c="configs/$n.yaml"
  [ -f "$c" ] || { say "refactor-check: $n: no $c"; exit 2; }
  if grep -q 'shared/data' "$c" && [ ! -d ../shared/data ]; then
    say "refactor-check: $n: ../shared/data not found: skipped"; skipped=$((skipped + 1)); continue
  fi
  rb=0; ra=0
  if [ "${REUSE_BEFORE:-0}" = 1 ] && [ -f "$out/before/$n.rc" ]; then
    rb=$(cat "$out/before/$n.rc")  # the before binary's outputs of an earlier check
  else
    run_one "$before" before "$n" || rb=$?
    echo "$rb" > "$out/before/$n.rc"
  fi
  run_one "$after" after "$n" || ra=$?
  if [ $rb -ne 0 ] || [ $ra -ne 0 ]; then
    if [ $rb -ne 0 ] && [ $ra -ne 0 ] && cmp -s <(tail -n 3 "$out/before/$n.log") <(tail -n 3 "$out/after/$n.log"); then
      # A config that cannot run here (a missing tool or data) fails the same way with both.
      say "refactor-check: $n: does not run here (both binaries fail alike: $(tail -n 1 "$out/after/$n.log" | cut -c1-120))"
      skipped=$((skipped + 1)); continue
    fi
    say "refactor-check: $n: DIFFERENT exit status: before $rb, after $ra (logs: $out/{before,after}/$n.log)"
    differing+=("$n"); continue
  fi
  if report=$(python3 - "$out/before/$n" "$out/after/$n" <<'PY'
import csv, io, os, re, sys
a_root, b_root = sys.argv[1], sys.argv[2]
PROVENANCE = {"host", "worker", "started"}
BINARY = {".png", ".exr", ".tif", ".tiff", ".ppm", ".pgm", ".obj", ".ply", ".stl", ".off", ".vdb",
          ".nrrd", ".nhdr", ".nii", ".gz", ".raw"}
SKIP = {".html", ".md", ".log", ".lock", ".rc"}
def volatile(col):
    return col.endswith("_ms") or col in PROVENANCE
def files(root):
    out = set()
    for d, _, fs in os.walk(root):
        for f in fs:
            out.add(os.path.relpath(os.path.join(d, f), root))
    return out
def read(p):
    with open(p, "rb") as f:
        return f.read()
def csv_rows(p):
    rows = list(csv.reader(io.StringIO(read(p).decode("utf-8", "replace"))))
    if not rows:
        return [], []
    keep = [i for i, c in enumerate(rows[0]) if not volatile(c)]
    return [rows[0][i] for i in keep], [[r[i] if i < len(r) else None for i in keep] for r in rows[1:]]
def strip_run_block(text):
    # the trailing "run:" block of resolved.yaml: revision, compiler, host names
    return re.sub(r"(?ms)^run:\n(?:[ \-].*\n?)*", "", text)
def timing_chart(p):
    # its data file names the plotted columns on its first line ("# <x> <y> ..."); a derived
    # series (y) says its unit in the gnuplot axis labels
    stem = os.path.splitext(p)[0]
    head = read(stem + ".dat").split(b"\n", 1)[0].split()[1:3] if os.path.exists(stem + ".dat") else []
    labels = [l for l in read(stem + ".gp").split(b"\n") if re.match(rb"set [xy]label", l)]
    return any(c.endswith(b"_ms") for c in head) or any(b"(ms)" in l for l in labels)
UUID = re.compile(rb"[0-9a-fA-F]{8}-[0-9a-fA-F]{4}-[0-9a-fA-F]{4}-[0-9a-fA-F]{4}-[0-9a-fA-F]{12}")
def vdb_without_uuid(data):
    # OpenVDB writes a fresh random UUID into every file's header
    m = UUID.search(data, 0, 256)
    return data[:m.start()] + b"0" * 36 + data[m.end():] if m else data
fa, fb = files(a_root), files(b_root)
diffs, n_csv, n_bin, n_other, n_timing_charts = [], 0, 0, 0, 0
for f in sorted(fa - fb):
    if os.path.splitext(f)[1] not in SKIP: diffs.append(f"only before: {f}")
for f in sorted(fb - fa):
    if os.path.splitext(f)[1] not in SKIP: diffs.append(f"only after: {f}")
for f in sorted(fa & fb):
    ext = os.path.splitext(f)[1].lower()
    pa, pb = os.path.join(a_root, f), os.path.join(b_root, f)
    if ext in SKIP:
        continue
    if ext == ".csv":
        n_csv += 1
        ca, ra = csv_rows(pa)
        cb, rb = csv_rows(pb)
        if ca != cb:
            diffs.append(f"{f}: columns differ: {sorted(set(ca) ^ set(cb))[:8]}")
        elif len(ra) != len(rb):
            diffs.append(f"{f}: {len(ra)} rows before, {len(rb)} after")
        else:
            bad = [(i, ca[j], x[j], y[j]) for i, (x, y) in enumerate(zip(ra, rb)) for j in range(len(ca)) if x[j] != y[j]]
            for i, col, x, y in bad[:5]:
                diffs.append(f"{f}: row {i + 1} {col}: {x!r} -> {y!r}")
            if len(bad) > 5:
                diffs.append(f"{f}: ... {len(bad)} cells differ")
        continue
    da, db = read(pa), read(pb)
    if os.path.exists(os.path.splitext(pa)[0] + ".gp"):  # a chart: <stem>.gp/.dat/.png/.svg
        if timing_chart(pa):
            n_timing_charts += 1
        else:
            n_other += 1
            if da != db: diffs.append(f"{f}: chart differs (and plots no timing)")
        continue
    if os.path.basename(f) in ("resolved.yaml", "config.yaml"):
        n_other += 1
        ta = strip_run_block(da.decode()).replace(os.path.abspath(a_root), "<run>").replace(a_root, "<run>")
        tb = strip_run_block(db.decode()).replace(os.path.abspath(b_root), "<run>").replace(b_root, "<run>")
        if ta != tb:
            diffs.append(f"{f}: differs outside its run: block")
        continue
    if ext in BINARY or f.split(os.sep)[0] in ("images", "meshes", "volumes"):
        n_bin += 1
    else:
        n_other += 1
    if ext == ".vdb":
        da, db = vdb_without_uuid(da), vdb_without_uuid(db)
    if da != db:
        diffs.append(f"{f}: bytes differ ({len(da)} -> {len(db)} bytes)")
print(f"{n_csv} CSVs, {n_bin} image/mesh/volume files, {n_other} other files"
      + (f", {n_timing_charts} timing-chart files not compared" if n_timing_charts else ""))
for d in diffs:
    print("  " + d)
sys.exit(1 if diffs else 0)
PY
  ); then
    say "refactor-check: $n: identical ($report)"
    compared=$((compared + 1))
  else
    say "refactor-check: $n: DIFFERENT: $report"
    differing+=("$n")
  fi
done
if [ ${#differing[@]} -gt 0 ]; then
  say "refactor-check: FAILED: ${#differing[@]} configs differ: ${differing[*]} ($compared identical, $skipped not run here)"
  exit 1
fi
say "refactor-check: ok: $compared configs identical, $skipped not run here"
