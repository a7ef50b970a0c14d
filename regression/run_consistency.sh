#!/usr/bin/env bash
# Runs one deck serially and with RANKS ranks and compares the two outputs (round-off agreement).
# usage: run_consistency.sh KERF KERF_DIFF MPIEXEC RANKS WORKDIR DECK OUTPUT_FILE COMP
set -u
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
kerf=$1 kerf_diff=$2 mpiexec=$3 ranks=$4 work=$5 deck=$6 out=$7 comp=$8
rm -rf "$work" && mkdir -p "$work/np1" "$work/np$ranks" || exit 2
(cd "$work/np1" && bash "$here/run_kerf.sh" "$kerf" "$mpiexec" 1 "$deck" run.log) || exit 1
(cd "$work/np$ranks" && bash "$here/run_kerf.sh" "$kerf" "$mpiexec" "$ranks" "$deck" run.log) || exit 1
"$kerf_diff" -f "$comp" "$work/np$ranks/$out" "$work/np1/$out"
