#!/usr/bin/env bash
# Crash-safe output: kill -9 a run at a random moment after it has written a few records, then
# open its output in ParaView (pvbatch under xvfb-run) and check that every record the file
# holds is there, with all the points and variables.
# usage: run_kill_check.sh KERF WORKDIR DECK OUTPUT POINTS NODAL ELEMENT
set -u
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
kerf=$1 work=$2 deck=$3 out=$4 points=$5 nodal=$6 element=$7
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 2
records() { ncdump -h "$out" 2> /dev/null | sed -n 's/.*time_step = UNLIMITED ; \/\/ (\([0-9]*\) currently).*/\1/p'; }
"$kerf" "$deck" --quiet 2> run.log &
pid=$!
for wait in $(seq 600); do
  n=$(records)
  [ -n "$n" ] && [ "$n" -ge 3 ] && break
  kill -0 $pid 2> /dev/null || break
  sleep 0.05
done
sleep "0.$((RANDOM % 10))"
kill -KILL $pid 2> /dev/null || { echo "the run ended before it could be killed"; exit 1; }
wait $pid 2> /dev/null
n=$(records)
echo "killed with $n records in $out"
[ -n "$n" ] && [ "$n" -ge 3 ] || { echo "too few records"; exit 1; }
exec xvfb-run -a -s "-screen 0 1280x1024x24" pvbatch "$here/check_outputs.py" "$work/$out" "$points" "$n" "$nodal" "$element" -
