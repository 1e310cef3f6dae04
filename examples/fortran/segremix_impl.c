/* The C implementation of segremix.h for Fortran (or any non-C) hosts: compile once,
   link with the objects that use examples/fortran/segremix.f90. */
#define SEGREMIX_IMPLEMENTATION
#include "segremix.h"
