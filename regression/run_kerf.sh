#!/usr/bin/env bash
# Runs kerf on a deck in the current folder, serially or with RANKS ranks, quietly; on failure
# prints the log and exits 1. Shared by the regression scripts.
# usage: run_kerf.sh KERF MPIEXEC RANKS DECK LOG
kerf=$1 mpiexec=$2 ranks=$3 deck=$4 log=$5
if [ "$ranks" -gt 1 ]; then
  "$mpiexec" --allow-run-as-root --oversubscribe -np "$ranks" "$kerf" "$deck" --quiet > "$log" 2>&1
else
  "$kerf" "$deck" --quiet > "$log" 2>&1
fi || { echo "kerf failed on $deck ($ranks rank(s)):"; cat "$log"; exit 1; }
