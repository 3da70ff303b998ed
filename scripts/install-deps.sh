#!/usr/bin/env bash
# Installs the system packages voxlab needs on Debian 12 (idempotent; run as root).
#   --with-vtk   also install libvtk9-dev, for the opt-in VTK comparison benchmarks
#                (cmake -DVOXLAB_WITH_VTK=ON; see experiments/bench/bench_isosurface.cpp).
#                The default install does not pull in VTK.
set -euo pipefail
WITH_VTK=0
for arg in "$@"; do
  case "$arg" in
    --with-vtk) WITH_VTK=1 ;;
    -h|--help) sed -n '2,5p' "$0"; exit 0 ;;
    *) echo "install-deps: unknown option $arg (known: --with-vtk)" >&2; exit 2 ;;
  esac
done
PKGS=(
  build-essential cmake ninja-build pkg-config git
  libembree-dev libopenvdb-dev libboost-iostreams-dev libblosc-dev
  libopenmesh-dev libyaml-cpp-dev libgtest-dev libgmock-dev libbenchmark-dev
  libopenimageio-dev openimageio-tools libtbb-dev libcli11-dev libfmt-dev
  zlib1g-dev gnuplot-nox libdcmtk-dev
  libnifti2-dev  # niftilib: NIfTI-1/-2 headers and sform/qform (engine/io/nifti_reader.cpp)
  libteem-dev    # teem's NRRD reader, the reference of tests/io/test_nrrd_teem.cpp
  libopenmpi-dev openmpi-bin slurm-wlm munge
  chromium  # headless browser test of the per-run index.html (tests/driver/test_html_report.cpp)
  clang-14 libclang-rt-14-dev
  clang-format-14  # the tree's C++ style, checked by scripts/check-format.sh
)
if [ "$WITH_VTK" -eq 1 ]; then PKGS+=(libvtk9-dev); fi
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PKGS[@]} packages present"
  exit 0
fi
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
echo "install-deps: installing ${missing[*]}"
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y --no-install-recommends "${missing[@]}"
