#!/usr/bin/env bash
# Kerf benchmark suite. Builds nothing: runs the kerf binary named by $KERF
# (default /work/main/build/kerf, i.e. <repo>/build/kerf) and writes
# bench/results/<label>/{a_anchor,b_points,c_horizon,d_neighbor_search}.csv and summary.md.
#
#   bench/run.sh [--quick] [--label NAME] [--only abcd] [--repeat N] [--np N] [--keep]
#
# --quick   a few minutes on 2 cores (1 repeat, boxes up to ~3e5 points, ~2.5e5-point search box)
# --label   results folder name (default: date and time, with _quick in quick mode)
# --only    a subset of the benchmarks, e.g. --only a
# --repeat  repeats of each anchor case (default 1 in quick mode, 3 in full mode)
# --np      ranks of the parallel runs (default 2)
# --keep    keep the temporary folder with the generated decks and runs.log
# Set KERF_COMMIT=<sha> to record the commit the binary was built from (when it is not HEAD).
# Needs bash, python3 (standard library only) and mpirun; uses /usr/bin/time -v when installed.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
export KERF="${KERF:-$(cd "$here/.." && pwd)/build/kerf}"
command -v python3 >/dev/null || { echo "bench: python3 is required" >&2; exit 2; }
command -v mpirun >/dev/null || { echo "bench: mpirun is required for the parallel runs" >&2; exit 2; }
exec python3 "$here/kerf_bench.py" "$@"
