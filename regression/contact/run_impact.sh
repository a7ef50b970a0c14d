#!/usr/bin/env bash
# No pass-through: two steel cubes (impact.yaml) closing at increasing speeds. For each speed the
# run covers 8 mm of relative travel (enough to pass through a 5 mm cube); kerf-check separated
# asserts that no two points of different cubes ever come closer than 0.3 mm and that the cubes'
# centroids never cross. Speeds up to MAX_ASSERTED must hold; faster ones are reported only
# (the benchmark figure "speed at which contact fails").
# usage: run_impact.sh KERF KERF_CHECK WORKDIR
set -u
kerf=$1 check=$2 work=$3
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
max_asserted=250   # closing speed, m/s: five times the fastest shared example (Contact_Perforation, 50 m/s)
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 2
cp "$here/two_cubes.txt" .
status=0
for closing in 50 100 250 500 1000 2000; do
  half=$(python3 -c "print($closing/2)")
  final=$(python3 -c "print(8e-3/$closing)")
  sed "s/-SPEED/-$half/; s/\"SPEED\"/\"$half\"/; s/FINAL/$final/" "$here/impact.yaml" > impact_$closing.yaml
  "$kerf" impact_$closing.yaml --quiet || { echo "kerf failed at $closing m/s"; status=1; continue; }
  if out=$("$check" separated impact.e 1 2 3.0e-4); then
    echo "closing speed $closing m/s: held. $out"
  else
    echo "closing speed $closing m/s: FAILED. $out"
    [ "$closing" -le "$max_asserted" ] && status=1
  fi
done
exit $status
