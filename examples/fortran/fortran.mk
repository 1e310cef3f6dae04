# examples/fortran/fortran.mk - the Fortran host: iso_c_binding module + a column program,
# built with gfortran and run by `make test`.
FC     ?= gfortran
FFLAGS := -std=f2008 -O2 -Wall -Wextra -Werror

$(BUILD)/fortran/segremix_impl.o: examples/fortran/segremix_impl.c $(HDR)
	@mkdir -p $(@D)
	gcc -std=c99 -O2 $(WARN) -I. -c $< -o $@

$(BUILD)/fortran/segremix.o: examples/fortran/segremix.f90
	@mkdir -p $(@D)
	$(FC) $(FFLAGS) -J$(BUILD)/fortran -c $< -o $@

$(BUILD)/fortran/fortran_column: examples/fortran/column.f90 $(BUILD)/fortran/segremix.o $(BUILD)/fortran/segremix_impl.o
	$(FC) $(FFLAGS) -J$(BUILD)/fortran $< $(BUILD)/fortran/segremix.o $(BUILD)/fortran/segremix_impl.o -o $@ $(LDLIBS)

TEST_BINS += $(BUILD)/fortran/fortran_column
