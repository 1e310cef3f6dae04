#!/usr/bin/env bash
# `make install PREFIX=<temporary>` and then build against the installed tree only,
# through pkg-config: a C program (C99) and a Fortran program with the installed module.
set -u
root=$(cd "$(dirname "$0")/../.." && pwd)
pfx=$(mktemp -d); tmp=$(mktemp -d)
trap 'rm -rf "$pfx" "$tmp"' EXIT
p=0; f=0
ok()   { p=$((p+1)); }
fail() { f=$((f+1)); echo "FAIL install: $*"; }
env -u MAKEFLAGS -u MFLAGS -u MAKELEVEL make -s -C "$root" install PREFIX="$pfx" >"$tmp/log" 2>&1 \
  && ok || { fail "make install PREFIX=$pfx"; cat "$tmp/log"; }
for file in include/segremix.h lib/pkgconfig/segremix.pc share/segremix/fortran/segremix.f90 \
            share/segremix/fortran/segremix_impl.c; do
  [ -f "$pfx/$file" ] && ok || fail "missing $file"
done
export PKG_CONFIG_PATH="$pfx/lib/pkgconfig"
ver=$(sed -n 's/^#define SEGREMIX_VERSION_STRING "\(.*\)"/\1/p' "$root/segremix.h")
[ "$(pkg-config --modversion segremix 2>/dev/null)" = "$ver" ] && ok || fail "pkg-config --modversion is not $ver"
flags=$(pkg-config --cflags --libs segremix) && ok || fail "pkg-config --cflags --libs"
cat > "$tmp/use.c" <<'C'
#define SEGREMIX_IMPLEMENTATION
#include <segremix.h>
#include <stdio.h>
#include <stdlib.h>
int main(void)
{
    double phi[32];
    int k, rc = SEGREMIX_OK;
    segremix_params p = segremix_params_default(1.0, 0.1);
    void *work = malloc(segremix_work_size(32));
    for (k = 0; k < 32; k++) phi[k] = 0.5;
    for (k = 0; k < 100 && rc == SEGREMIX_OK; k++) rc = segremix_step(&p, 32, 1.0, 0.01, phi, NULL, work);
    free(work);
    printf("%s %s\n", SEGREMIX_VERSION_STRING, segremix_result_string(rc));
    return rc == SEGREMIX_OK && phi[0] > phi[31] ? 0 : 1;
}
C
# shellcheck disable=SC2086
(cd "$tmp" && gcc -std=c99 -Wall -Wextra -Wpedantic -Werror use.c -o use $flags) && ok || fail "C build against the install"
out=$("$tmp/use" 2>&1) && [ "$out" = "$ver success" ] && ok || fail "C program printed '$out'"
if command -v gfortran >/dev/null; then
  cat > "$tmp/use.f90" <<'F'
program use_installed
  use, intrinsic :: iso_c_binding
  use segremix
  implicit none
  real(c_double), target :: phi(16)
  real(c_double), allocatable, target :: work(:)
  integer(c_int) :: rc
  allocate(work(segremix_work_size(16_c_int) / 8 + 1))
  phi = 0.5d0
  rc = segremix_step(segremix_params_default(1d0, 0.1d0), 16_c_int, 1d0, 0.1d0, phi, c_null_ptr, c_loc(work))
  if (rc /= SEGREMIX_OK .or. .not. phi(1) > phi(16)) error stop 1
  print '(a)', segremix_message(rc)
end program use_installed
F
  share="$pfx/share/segremix/fortran"
  # shellcheck disable=SC2086
  (cd "$tmp" && gcc -std=c99 -O2 -c "$share/segremix_impl.c" -o impl.o $(pkg-config --cflags segremix) \
     && gfortran -O2 -c "$share/segremix.f90" -o mod.o && gfortran use.f90 mod.o impl.o -o usef $(pkg-config --libs segremix)) \
    && ok || fail "Fortran build against the install"
  out=$("$tmp/usef" 2>&1) && [ "$out" = "success" ] && ok || fail "Fortran program printed '$out'"
fi
echo "test_install: $p passed, $f failed"
[ "$f" -eq 0 ]
