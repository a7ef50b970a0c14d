#!/usr/bin/env bash
# Kerf benchmark suite. Builds nothing: runs the kerf binary named by $KERF
# (default <repo>/build/kerf) and writes CSVs, PNG plots and summary.md to bench/results/<label>/.
#
#   bench/run.sh [--quick] [--label NAME] [--only abcdefghi] [--repeat N] [--np N] [--keep]
#
# --quick   a few minutes on 2 cores (1 repeat, smaller boxes and sweeps)
# --label   results folder name (default: date and time, with _quick in quick mode)
# --only    a subset of the benchmarks, e.g. --only a (a-d throughput and growth, e accuracy,
#           f throughput/memory/bandwidth, g growth plots from b and c, h stability, i skip)
# --repeat  repeats of each timed case (default 1 in quick mode, 3 in full mode)
# --np      ranks of the parallel runs (default 2)
# --keep    keep the temporary folder with the generated decks and runs.log
# Set KERF_COMMIT=<sha> to record the commit the binary was built from (when it is not HEAD).
# Needs bash, python3 with matplotlib and numpy (Debian: python3-matplotlib python3-numpy;
# scripts/setup.sh --bench-tools installs them), a C compiler (cc) and mpirun; uses
# /usr/bin/time -v when installed and ncdump (netcdf-bin) for the NaN check of the stability test.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
export KERF="${KERF:-$(cd "$here/.." && pwd)/build/kerf}"
# The first python3 that has matplotlib and numpy: $PYTHON, python3 on PATH, then Debian's own
# (a python3 from pyenv or a venv on PATH may not see Debian's python3-matplotlib).
py=""
for c in ${PYTHON:-} python3 /usr/bin/python3; do
  command -v "$c" >/dev/null 2>&1 || continue
  if "$c" -c "import matplotlib, numpy" 2>/dev/null; then py="$c"; break; fi
done
[ -n "$py" ] || {
  echo "bench: no python3 with matplotlib and numpy (needed for the plots): run scripts/setup.sh --bench-tools" >&2
  exit 2; }
command -v mpirun >/dev/null || { echo "bench: mpirun is required for the parallel runs" >&2; exit 2; }
command -v cc >/dev/null || { echo "bench: a C compiler (cc) is required for the memory-bandwidth test" >&2; exit 2; }
export PYTHONPATH="$here${PYTHONPATH:+:$PYTHONPATH}"
exec "$py" -m kerf_bench "$@"
