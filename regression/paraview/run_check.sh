#!/usr/bin/env bash
# Runs a deck (RANKS ranks) and opens its output in ParaView (pvbatch under xvfb-run).
# usage: run_check.sh KERF MPIEXEC RANKS WORKDIR DECK OUTPUT POINTS STEPS NODAL ELEMENT GLOBAL [--picture PNG VAR]
set -u
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
kerf=$1 mpiexec=$2 ranks=$3 work=$4 deck=$5 out=$6
shift 6
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 2
bash "$here/../run_kerf.sh" "$kerf" "$mpiexec" "$ranks" "$deck" run.log || exit 1
exec xvfb-run -a -s "-screen 0 1280x1024x24" pvbatch "$here/check_outputs.py" "$work/$out" "$@"
