#!/usr/bin/env bash
# Runs one regression case and compares its output with the gold file.
# usage: run_case.sh KERF KERF_DIFF MPIEXEC RANKS WORKDIR DECK OUTPUT_FILE GOLD COMP
# The run happens in WORKDIR (created fresh); a failure prints the comparator's table.
set -u
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
kerf=$1 kerf_diff=$2 mpiexec=$3 ranks=$4 work=$5 deck=$6 out=$7 gold=$8 comp=$9
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 2
bash "$here/run_kerf.sh" "$kerf" "$mpiexec" "$ranks" "$deck" run.log || exit 1
"$kerf_diff" -f "$comp" "$out" "$gold"
