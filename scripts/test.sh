#!/usr/bin/env bash
# One command from a fresh Debian 12 machine (as root): install the packages, build, run the quick
# variants of the shipped configs, the thesis gate (quick thesis runs against results/quick/thesis/),
# then the whole test suite (GoogleTest through ctest).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
# Generated configs as their generators write them (before the build: it needs python3 only).
bash scripts/check-generated.sh
bash scripts/check-format.sh
bash scripts/build.sh
# Every shipped config must validate; the examples also run in their quick variant.
for c in configs/examples/*.yaml configs/thesis/*.yaml configs/compare/*.yaml configs/scaleout/*.yaml; do
  [ -e "$c" ] || continue
  build/bin/voxlab check --quick "$c"
done
build/bin/voxlab run --quick --no-progress configs/examples/procedural.yaml --out build/ci-results/procedural
if [ -d ../shared/data ]; then
  build/bin/voxlab run --quick --no-progress configs/examples/quickstart.yaml --out build/ci-results/quickstart
else
  echo "test.sh: ../shared/data not found: skipping the CThead quickstart run"
fi
# The thesis numbers: quick variants against the committed reference (fails on any drift).
bash scripts/thesis-gate.sh
ctest --test-dir build --output-on-failure -j "$(nproc)"
# The sanitizer build (quick: the voxlab binary and the reader fuzzers under ASan + UBSan): the
# bad-input corpus through the sanitized binary and 15 s of fuzzing per reader.
bash scripts/sanitize.sh --quick 15
