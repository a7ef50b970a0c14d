#!/usr/bin/env bash
# Runs a Peridigm case with RANKS ranks and checks kerf-diff's worst differences against the
# gold file with the independent ncdump reading of independent_check.py.
# usage: run_independent.sh KERF KERF_DIFF MPIEXEC RANKS WORKDIR DECK OUTPUT GOLD VARIABLE...
set -u
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
kerf=$1 kerf_diff=$2 mpiexec=$3 ranks=$4 work=$5 deck=$6 out=$7 gold=$8
shift 8
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 2
bash "$here/../run_kerf.sh" "$kerf" "$mpiexec" "$ranks" "$deck" run.log || exit 1
exec python3 "$here/independent_check.py" "$kerf_diff" "$work/$out" "$gold" "$@"
