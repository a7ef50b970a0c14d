#!/usr/bin/env bash
# Runs one of Kerf's own cases and checks its output against the physical expectations listed
# in the case's `check` file (one kerf-check command per line, without the file argument).
# usage: run_checks.sh KERF KERF_CHECK WORKDIR DECK OUTPUT CHECKFILE
set -u
kerf=$1 check=$2 work=$3 deck=$4 out=$5 checks=$6
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 2
"$kerf" "$deck" --quiet > run.log 2>&1 || { echo "kerf failed on $deck:"; cat run.log; exit 1; }
status=0
while read -r what args; do
  [ -n "$what" ] || continue
  # shellcheck disable=SC2086
  "$check" "$what" "$out" $args || status=1
done < "$checks"
exit $status
