#!/usr/bin/env bash
# tests/run.sh BIN... : runs each test program, prints its output, and closes
# with the total "N passed, N failed" (exit 1 on any failure). A program that
# crashes or prints no summary counts as one failure.
set -u
tp=0; tf=0
for bin in "$@"; do
  out=$("$bin" 2>&1); rc=$?
  printf '%s\n' "$out" | grep -v '^  ok ' | sed 's/^/  /'
  line=$(printf '%s\n' "$out" | grep -E ': [0-9]+ passed, [0-9]+ failed$' | tail -1)
  if [ -z "$line" ]; then
    echo "  FAIL $bin: no summary (exit $rc)"; tf=$((tf+1)); continue
  fi
  p=$(echo "$line" | sed -E 's/.*: ([0-9]+) passed, ([0-9]+) failed$/\1/')
  f=$(echo "$line" | sed -E 's/.*: ([0-9]+) passed, ([0-9]+) failed$/\2/')
  if [ "$rc" -ne 0 ] && [ "$f" -eq 0 ]; then f=1; echo "  FAIL $bin: exit $rc"; fi
  tp=$((tp+p)); tf=$((tf+f))
done
echo "$tp passed, $tf failed"
[ "$tf" -eq 0 ]
