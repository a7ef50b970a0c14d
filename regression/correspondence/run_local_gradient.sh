#!/usr/bin/env bash
# The local gradient at essential boundaries (local_gradient.yaml): the worst layer's deviation of
# mean sigma_zz from F / A must drop to less than half with Local Gradient on, and stay below 1 %
# in the middle of the column either way.
# usage: run_local_gradient.sh KERF WORKDIR
set -u
kerf=$1 work=$2
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 2
cp "$here/column.txt" .
declare -A worst
for local in false true; do
  sed "s/LOCAL/$local/; s/\"local_gradient\"/\"local_$local\"/" "$here/local_gradient.yaml" > "local_$local.yaml"
  "$kerf" "local_$local.yaml" --quiet > "local_$local.log" 2>&1 || { echo "kerf failed (Local Gradient $local):"; cat "local_$local.log"; exit 1; }
  out=$(python3 "$here/layer_stress.py" "local_$local.e") || exit 1
  echo "Local Gradient $local: $out"
  worst[$local]=$(echo "$out" | awk '/^worst/{print $2}')
  middle=$(echo "$out" | awk '/^worst/{print $4}')
  python3 -c "import sys; sys.exit(0 if $middle < 0.01 else 1)" || { echo "middle of the column off by $middle"; exit 1; }
done
python3 -c "import sys; sys.exit(0 if ${worst[true]} < 0.5 * ${worst[false]} else 1)" ||
  { echo "the local gradient did not halve the end error (${worst[false]} -> ${worst[true]})"; exit 1; }
echo "end error ${worst[false]} -> ${worst[true]}: ok"
