#!/usr/bin/env bash
# Runs the README's usage example (built as C and as C++) and checks what it prints.
d=$(dirname "$0"); p=0; f=0
for b in readme_c readme_cxx; do
  out=$("$d/$b") && echo "$out" | grep -q '^success: base 0\.99[0-9], surface 0\.0[0-9][0-9]$' \
    && p=$((p+1)) || { f=$((f+1)); echo "FAIL $b printed: $out"; }
done
echo "test_readme: $p passed, $f failed"
[ "$f" -eq 0 ]
