#!/usr/bin/env bash
# Regenerates the gold file(s) of one of Kerf's own regression cases.
# usage: regression/update_gold.sh CASE [--accept] [--build DIR]
#   CASE: a folder under regression/kerf/ (name or path). Without --accept it runs the case and
#   prints the comparator's table against the current gold file, and changes nothing; with
#   --accept it then replaces the gold file. Peridigm's gold files (regression/peridigm/) are the
#   reference and are never regenerated.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
build="$here/../build" accept=0 case=""
while [ $# -gt 0 ]; do
  case "$1" in
    --accept) accept=1 ;;
    --build) build="$2"; shift ;;
    -*) echo "update_gold: unknown option $1" >&2; exit 2 ;;
    *) case="$1" ;;
  esac
  shift
done
[ -n "$case" ] || { sed -n '2,8p' "$0"; exit 2; }
dir="$case"; [ -d "$dir" ] || dir="$here/kerf/$case"
dir="$(cd "$dir" 2>/dev/null && pwd)" || { echo "update_gold: no case '$case' under regression/kerf/" >&2; exit 2; }
case "$dir" in
  "$here"/peridigm/*) echo "update_gold: $dir holds Peridigm's reference gold files; they are never regenerated" >&2; exit 2 ;;
  "$here"/kerf/*) ;;
  *) echo "update_gold: $dir is not a case under regression/kerf/" >&2; exit 2 ;;
esac
kerf="$build/kerf" diff="$build/regression/kerf_diff/kerf-diff"
[ -x "$kerf" ] && [ -x "$diff" ] || { echo "update_gold: build kerf and kerf-diff first (scripts/setup.sh)" >&2; exit 2; }
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
status=0
for deck in "$dir"/*.xml "$dir"/*.yaml; do
  [ -e "$deck" ] || continue
  name="$(basename "${deck%.*}")"
  (cd "$work" && "$kerf" "$deck" --quiet) || { echo "update_gold: kerf failed on $deck" >&2; exit 1; }
  comp="$dir/$name.comp"; [ -f "$comp" ] || comp="$(ls "$dir"/*.comp | head -1)"
  gold="$dir/${name}_gold.e"
  echo "== $name"
  if [ -f "$gold" ]; then
    "$diff" -f "$comp" "$work/$name.e" "$gold" || status=1
  else
    echo "(no gold file yet)"
    status=1
  fi
  if [ $accept -eq 1 ]; then
    cp "$work/$name.e" "$gold"
    echo "update_gold: replaced $gold"
  fi
done
if [ $accept -eq 0 ] && [ $status -ne 0 ]; then
  echo "update_gold: not replaced; rerun with --accept once the differences above are understood" >&2
fi
exit 0
