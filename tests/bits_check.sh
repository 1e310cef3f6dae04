#!/usr/bin/env bash
# Runs the builds of tests/bits.c named on the command line (tests/bits.mk passes them all;
# with no names, every program beside this script) and requires one hash: a build that is
# missing, fails or prints another hash fails.
d=$(dirname "$0"); p=0; f=0; ref=""; refb=""
if [ "$#" -gt 0 ]; then names=("$@"); else names=(); for b in "$d"/*; do names+=("$(basename "$b")"); done; fi
for n in "${names[@]}"; do
  b="$d/$n"
  case "$n" in test_bits) continue ;; esac
  if [ ! -x "$b" ]; then f=$((f+1)); echo "FAIL bits: $n missing"; continue; fi
  out=$("$b"); rc=$?
  h=$(printf '%s\n' "$out" | sed -n 's/^bits: .* hash \([0-9a-f]*\)$/\1/p')
  if [ "$rc" -ne 0 ] || [ -z "$h" ]; then f=$((f+1)); echo "FAIL bits: $n exit $rc"; continue; fi
  if [ -z "$ref" ]; then ref=$h; refb=$n; p=$((p+1)); echo "  $n: $h"; continue; fi
  if [ "$h" = "$ref" ]; then p=$((p+1)); echo "  $n: $h"
  else f=$((f+1)); echo "FAIL bits: $n hash $h, $refb $ref"; fi
done
echo "test_bits: $p passed, $f failed"
[ "$f" -eq 0 ]
