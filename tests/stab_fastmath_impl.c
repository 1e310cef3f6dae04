/* tests/stab_fastmath_impl.c - the implementation alone, compiled with -ffast-math by
 * tests/stab.mk; the tests linked against it are compiled normally, so what they see is
 * what a host that builds segremix.h into a -ffast-math translation unit gets. */
#define SEGREMIX_IMPLEMENTATION
#include "segremix.h"
