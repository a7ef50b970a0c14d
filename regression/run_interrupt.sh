#!/usr/bin/env bash
# SIGINT during a run: kerf finishes the step, writes it, and exits with code 4; the output file
# is complete and readable (kerf-diff reads it against itself).
# usage: run_interrupt.sh KERF KERF_DIFF WORKDIR DECK OUTPUT
set -u
kerf=$1 kerf_diff=$2 work=$3 deck=$4 out=$5
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 2
"$kerf" "$deck" --quiet 2> run.log &
pid=$!
# Once the output exists the run is set up (and handles signals); then let it step a while.
for wait in $(seq 400); do
  [ -e "$out" ] && break
  sleep 0.05
done
sleep 1
kill -INT "$pid"
wait "$pid"
rc=$?
cat run.log
[ "$rc" -eq 4 ] || { echo "expected exit code 4 after SIGINT, got $rc"; exit 1; }
grep -q "interrupted after" run.log || { echo "no interruption message"; exit 1; }
grep -q "resume with: .*--restart" run.log || { echo "no line saying how to resume"; exit 1; }
"$kerf_diff" "$out" "$out" > diff.log || { echo "output not readable:"; cat diff.log; exit 1; }
echo "interrupted cleanly; $out is readable"
