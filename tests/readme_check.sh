#!/usr/bin/env bash
# Runs the README's usage example (built as C and as C++) and checks what it prints;
# then that make help and make list-tests run and that the targets make help names exist.
d=$(dirname "$0"); p=0; f=0
for b in readme_c readme_cxx; do
  out=$("$d/$b") && echo "$out" | grep -q '^success: base 0\.99[0-9], surface 0\.0[0-9][0-9]$' \
    && p=$((p+1)) || { f=$((f+1)); echo "FAIL $b printed: $out"; }
done
# make help and make list-tests run, and every target make help names exists
root=$(cd "$d/../.." && pwd)
mk() { env -u MAKEFLAGS -u MFLAGS -u MAKELEVEL make --no-print-directory -C "$root" "$@"; }
if help=$(mk -s help 2>&1) && mk -s list-tests > /dev/null 2>&1; then p=$((p+1)); else f=$((f+1)); echo "FAIL make help or make list-tests: $help"; fi
targets=$(mk -pRrq : 2>/dev/null | awk -F: '/^[a-zA-Z0-9][^$#\/\t=]*:([^=]|$)/ {print $1}' | sort -u)
missing=""
for t in $(printf '%s\n' "$help" | sed -nE 's/^  make ([a-z0-9-]+).*/\1/p'); do
  printf '%s\n' "$targets" | grep -qx "$t" || missing="$missing $t"
done
if [ -z "$missing" ] && [ -n "$targets" ]; then p=$((p+1)); else f=$((f+1)); echo "FAIL make help names targets that do not exist:$missing"; fi
echo "test_readme: $p passed, $f failed"
[ "$f" -eq 0 ]
