#!/usr/bin/env bash
# Installs the system packages voxlab needs on Debian 12 (idempotent; run as root).
set -euo pipefail
PKGS=(
  build-essential cmake ninja-build pkg-config git
  libembree-dev libopenvdb-dev libboost-iostreams-dev libblosc-dev
  libopenmesh-dev libyaml-cpp-dev libgtest-dev libgmock-dev libbenchmark-dev
  libopenimageio-dev openimageio-tools libtbb-dev libcli11-dev libfmt-dev
  zlib1g-dev gnuplot-nox
)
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
