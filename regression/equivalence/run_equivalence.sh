#!/usr/bin/env bash
# Runs every deck of an equivalence group and compares each output with the first deck's.
# usage: run_equivalence.sh KERF KERF_DIFF WORKDIR COMP DECK...
set -u
kerf=$1 kerf_diff=$2 work=$3 comp=$4
shift 4
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 2
status=0 first=""
for deck in "$@"; do
  name="$(basename "${deck%.*}")"
  "$kerf" "$deck" --quiet > "$name.log" 2>&1 || { echo "kerf failed on $deck:"; cat "$name.log"; exit 1; }
  if [ -z "$first" ]; then first="$name"; continue; fi
  echo "== $name.e against $first.e"
  "$kerf_diff" -f "$comp" "$name.e" "$first.e" || status=1
done
exit $status
