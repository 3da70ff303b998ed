#!/usr/bin/env bash
# The thesis configs are generated (experiments/gen/<name>.py writes configs/thesis/<name>.yaml):
# re-runs every generator and fails when configs/ then differs from the
# commit, so a hand edit of a generated config, or a generator that drifted from its config,
# cannot land. Needs python3 only.
set -euo pipefail
cd "$(dirname "$0")/.."
for g in experiments/gen/*.py; do
  case "$(basename "$g")" in
    genlib.py|soft_contact_strip.py) continue ;;  # a library, and a post-processor of run images
  esac
  python3 "$g" > /dev/null
done
if ! git diff --quiet -- configs || [ -n "$(git ls-files --others --exclude-standard -- configs)" ]; then
  echo "check-generated: configs/ differs from what experiments/gen/*.py write:"
  git status --short -- configs
  git diff --stat -- configs
  exit 1
fi
echo "check-generated: configs/ as the generators write them"
