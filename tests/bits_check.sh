#!/usr/bin/env bash
# Runs every build of tests/bits.c beside this script (tests/bits.mk) and requires one hash.
d=$(dirname "$0"); p=0; f=0; ref=""; refb=""
for b in "$d"/*; do
  case "$b" in *test_bits) continue ;; esac
  [ -x "$b" ] || continue
  out=$("$b"); rc=$?
  h=$(printf '%s\n' "$out" | sed -n 's/^bits: .* hash \([0-9a-f]*\)$/\1/p')
  if [ "$rc" -ne 0 ] || [ -z "$h" ]; then f=$((f+1)); echo "FAIL bits: $(basename "$b") exit $rc"; continue; fi
  if [ -z "$ref" ]; then ref=$h; refb=$(basename "$b"); p=$((p+1)); echo "  $(basename "$b"): $h"; continue; fi
  if [ "$h" = "$ref" ]; then p=$((p+1)); echo "  $(basename "$b"): $h"
  else f=$((f+1)); echo "FAIL bits: $(basename "$b") hash $h, $refb $ref"; fi
done
echo "test_bits: $p passed, $f failed"
[ "$f" -eq 0 ]
