#!/usr/bin/env bash
# Patterns a fixed set of samples (and option sets) into DIR, for comparing
# two builds byte for byte: a refactoring must leave every file the same.
#   tests/tools/compare_outputs.sh make PLUSHLAB DIR    write DIR/<case>/{pattern.json,pattern.svg,pattern.pdf,pattern.dxf}
#   tests/tools/compare_outputs.sh diff DIR_A DIR_B     list the files that differ (exit 1 when any)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
SAMPLES=data/samples
# case name, sample, options
CASES=(
  "bear|bear.off|"
  "triceratops|triceratops.off|"
  "cow|cow.off|"
  "blobby|blobby.off|"
  "hand|hand.off|"
  "elk|elk.off|"
  "knot|knot1.off|"
  "turbine|turbine.off|"
  "helmet|helmet.off|"
  "camel|camel.off|"
  "handle-bay-cuts|handle.off|--bay-cuts"
  "knot-bay-cuts|knot1.off|--bay-cuts"
  "cow-darts|cow.off|--darts"
  "triceratops-reroute|triceratops.off|--reroute-seams"
  "bear-template|bear.off|--method template"
  "triceratops-mass-spring|triceratops.off|--flattener mass-spring"
  "cow-segmentation|cow.off|--segmentation --keep-part-boundaries"
  "elk-no-second|elk.off|--no-second-removal"
)
case "${1:-}" in
  make)
    exe=$2 out=$3
    mkdir -p "$out"
    for c in "${CASES[@]}"; do
      IFS='|' read -r name mesh opts <<< "$c"
      [ -f "$SAMPLES/$mesh" ] || { echo "skip $name: $SAMPLES/$mesh missing" >&2; continue; }
      # shellcheck disable=SC2086
      "$exe" pattern "$SAMPLES/$mesh" -o "$out/$name" -q --no-timings $opts || echo "$name: exit $?" >&2
      find "$out/$name" -type f ! -name 'pattern.*' -delete
    done
    ;;
  diff)
    a=$2 b=$3 bad=0
    for f in $(cd "$a" && find . -type f | sort); do
      cmp -s "$a/$f" "$b/$f" || { echo "differs: $f"; bad=1; }
    done
    [ $bad -eq 0 ] && echo "all $(cd "$a" && find . -type f | wc -l) files byte-identical"
    exit $bad
    ;;
  *) sed -n '2,5p' "$0"; exit 2 ;;
esac
