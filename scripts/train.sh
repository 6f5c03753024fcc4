#!/usr/bin/env bash
# Trains every sorting and prediction of the paper's Table 6 on a collected dataset.
#   scripts/train.sh DATA OUT [--quick] [more options: scripts/train.sh --help]
# DATA: a dataset directory from fullback-dataset collect (schema.json beside per-match files).
# OUT: table6.md/csv, plots, importance, weights (format v1); a rerun resumes in it.
# Runs on Debian's python3 with python3-torch and python3-sklearn (scripts/debian-packages.txt).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
py="${FULLBACK_PYTHON:-/usr/bin/python3}"
if ! "$py" -c "import torch, sklearn, numpy, matplotlib" 2>/dev/null; then
  echo "train.sh: $py cannot import torch, sklearn, numpy and matplotlib;" \
       "install python3-torch python3-sklearn python3-numpy python3-matplotlib (scripts/setup.sh does)" >&2
  exit 2
fi
export PYTHONPATH="$here/train${PYTHONPATH:+:$PYTHONPATH}"
exec "$py" -m fullback_train "$@"
