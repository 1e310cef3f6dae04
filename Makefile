# segremix - build, test, demo.  `make test` and `make demo` are the two commands;
# `make help` lists every target, `make list-tests` the programs `make test` runs.
#
# Tests: tests/test_*.c are built in the compile matrix below (gcc and clang,
# C99 and C++11, -Wall -Wextra -Wpedantic -Werror) and each build is run, except
# those in FULL_ONCE (the same numerics in every configuration): they run in
# FULL_CONFIG only and are compiled (warnings as errors) in the others;
# tests/check_*.c are longer numerical checks built once (gcc, C99, -O2).
# Other parts of the tree add programs by appending to TEST_BINS in a
# makefile fragment (tests/*.mk, examples/*.mk, examples/*/*.mk).
#
# How `make test` runs them: each program's run is the target $(LOG)/<program>.log
# (tests/run.sh --one), so `make -j N test` runs them in parallel; then tests/run.sh
# --summary prints the logs in TEST_BINS order and closes with "N passed, N failed".
# A fragment may give a program arguments with a target-specific TEST_ARGS on its log.

CC      ?= cc
OPT     ?= -O2 -g
WARN    := -Wall -Wextra -Wpedantic -Werror
BUILD   := build
HDR     := segremix.h
PREFIX  ?= /usr/local
LDLIBS  := -lm

CONFIGS := gcc-c99 clang-c99 gxx-cxx11 clangxx-cxx11
CC_gcc-c99       := gcc -std=c99
CC_clang-c99     := clang -std=c99
CC_gxx-cxx11     := g++ -std=c++11 -x c++
CC_clangxx-cxx11 := clang++ -std=c++11 -x c++

MATRIX_SRC := $(wildcard tests/test_*.c)
CHECK_SRC  := $(wildcard tests/check_*.c)
TEST_BINS  := $(foreach c,$(CONFIGS),$(patsubst tests/%.c,$(BUILD)/$(c)/%,$(MATRIX_SRC))) \
              $(patsubst tests/%.c,$(BUILD)/check/%,$(CHECK_SRC))

# test_exact: ~5 s of the same numerics in each configuration; clang runs it fully in
# `make asan` (CI), the C++ builds differ from the C ones only in the front end.
FULL_ONCE   := test_exact
FULL_CONFIG := gcc-c99
LOG         := $(BUILD)/log

.PHONY: all test demo clean install report bench help list-tests FORCE
all: test

define matrix_rule
$(BUILD)/$(1)/%: tests/%.c $(HDR) tests/test.h
	@mkdir -p $$(@D)
	$$(CC_$(1)) $(OPT) $(WARN) -I. $$< -o $$@ $(LDLIBS)
endef
$(foreach c,$(CONFIGS),$(eval $(call matrix_rule,$(c))))

$(BUILD)/check/%: tests/%.c $(HDR) tests/test.h
	@mkdir -p $(@D)
	gcc -std=c99 -O2 -g $(WARN) -I. $< -o $@ $(LDLIBS)

$(BUILD)/examples/column: examples/column.c $(HDR)
	@mkdir -p $(@D)
	gcc -std=c99 -O2 $(WARN) -I. $< -o $@ $(LDLIBS)

# the smallest example, run and its printed mass drift and distance checked
$(BUILD)/examples/test_column: tests/column_check.sh $(BUILD)/examples/column
	cp $< $@ && chmod +x $@
TEST_BINS += $(BUILD)/examples/test_column

# Fragments may add to TEST_BINS and define their own rules and targets.
-include $(wildcard tests/*.mk examples/*.mk examples/*/*.mk)

# check_validation, the longest program, runs as VALIDATION_PARTS programs of a share each
VALIDATION_PARTS := 0 1 2
VALIDATION_LOGS  := $(foreach i,$(VALIDATION_PARTS),$(LOG)/check/check_validation.$(i).log)
TEST_LOGS := $(patsubst $(LOG)/check/check_validation.log,$(VALIDATION_LOGS), \
               $(patsubst $(BUILD)/%,$(LOG)/%.log,$(TEST_BINS)))

$(LOG)/check/check_validation.%.log: $(BUILD)/check/check_validation FORCE
	@mkdir -p $(@D)
	@bash tests/run.sh --one $@ $< --part $*/$(words $(VALIDATION_PARTS))

$(LOG)/%.log: $(BUILD)/% FORCE
	@mkdir -p $(@D)
	@bash tests/run.sh --one $@ $< $(TEST_ARGS)

# compile-only configurations of FULL_ONCE: the build was the check
define compiled_only_rule
$(LOG)/$(1)/$(2).log: $(BUILD)/$(1)/$(2) FORCE
	@mkdir -p $$(@D)
	@echo "$(2) [$(1)]: compiled; run in $(FULL_CONFIG) only: 1 passed, 0 failed" > $$@; echo 0 0 > $$@.rc
endef
$(foreach c,$(filter-out $(FULL_CONFIG),$(CONFIGS)),$(foreach t,$(FULL_ONCE),$(eval $(call compiled_only_rule,$(c),$(t)))))

# The longest runs start first, so that under -j no slot idles at the end (measured on
# 2 shared cores under load: check_validation ~70 s whole, test_install ~25 s, test_exact
# ~20 s, check_longrun ~20 s, check_plain ~10 s; everything else < 4 s). The summary keeps
# TEST_BINS order.
TEST_FIRST := $(VALIDATION_LOGS) $(addprefix $(LOG)/,install/test_install.log $(FULL_CONFIG)/test_exact.log \
                check/check_longrun.log check/check_plain.log)
TEST_RUN_ORDER := $(filter $(TEST_LOGS),$(TEST_FIRST)) $(filter-out $(TEST_FIRST),$(TEST_LOGS))

test: $(TEST_RUN_ORDER) $(TEST_BINS)
	@bash tests/run.sh --summary $(TEST_LOGS)

list-tests:
	@echo "make test runs these $(words $(TEST_BINS)) programs (log of each: $(LOG)/<program>.log):"
	@printf '  %s\n' $(TEST_BINS)
	@echo "compiled in every configuration but run in $(FULL_CONFIG) only: $(FULL_ONCE)"
	@echo "run as $(words $(VALIDATION_PARTS)) parts (--part p/$(words $(VALIDATION_PARTS))): $(BUILD)/check/check_validation"

FORCE:

# The showcase host (set by examples/host.mk), then the short error-against-run-time
# table of the validation report (tests/report.mk).
DEMO ?= $(BUILD)/examples/column
demo: $(DEMO) $(BUILD)/bench/report
	./$(DEMO)
	@echo
	@./$(BUILD)/bench/report --short

install:
	install -d $(DESTDIR)$(PREFIX)/include
	install -m 644 segremix.h $(DESTDIR)$(PREFIX)/include/segremix.h

clean:
	rm -rf $(BUILD)

help:
	@echo 'segremix make targets (build/ holds everything built):'
	@echo '  make test            the suite: $(words $(TEST_BINS)) programs (make list-tests), in parallel under -j;'
	@echo '                       compile matrix gcc/clang x C99/C++11 of tests/test_*.c, tests/check_*.c,'
	@echo '                       the examples (C, C++, Fortran), README/header/docs snippets, -ffast-math'
	@echo '                       hosts, threads (+TSan), make install with pkg-config and CMake.'
	@echo '                       Ends with "N passed, N failed"; logs in $(LOG)/'
	@echo '  make list-tests      the programs make test runs'
	@echo '  make demo            the Savage-Hutter showcase (examples/avalanche.c) and the short'
	@echo '                       error-against-run-time table'
	@echo '  make install         header, pkg-config file, CMake package, Fortran module sources'
	@echo '                       into PREFIX (default /usr/local; DESTDIR honoured)'
	@echo '  make asan            every test and check under AddressSanitizer + UBSan (clang)'
	@echo '  make valgrind        the gcc-c99 tests and the fast checks under valgrind'
	@echo '  make matrix          full compile matrix: gcc/clang x C99/C11/C++11/C++17 x -O0/-O3 x'
	@echo '                       each leave-out macro, strict warnings, two units, header twice'
	@echo '  make fuzz            libFuzzer over parameters and states (FUZZ_SECONDS, FUZZ_SEED)'
	@echo '  make fastmath        the -ffast-math hosts, SEGREMIX_ALLOW_FAST_MATH and the #error'
	@echo '  make stability-table the table of docs/stability.md'
	@echo '  make report          regenerate docs/validation.md and docs/fig/*.svg'
	@echo '  make report-short    the short error-against-run-time table'
	@echo '  make bench           the benchmark (long; not part of test)'
	@echo '  make core-costs      figures of the core step quoted in the docs'
	@echo '  make drift           mass change over 1e6 calls, long-double sums (also ends make bench)'
	@echo '  make bench-parts     the kernel passes of one call timed one by one'
	@echo '  make bench-shear     segremix_step with a shear w against w = NULL (T5), and the sigma helpers'
	@echo '  make bench-optlevel  segremix_step at -O2, at -O3n (built at -O2) and at -O3n with SEGREMIX_KEEP_OPT_LEVEL'
	@echo '  make bench-meanflux  ns per call of segremix_mean_flux; make check-meanflux its accuracy'
	@echo '  make bench-meanflux-ab BEFORE=rev  the same calls of this header and of rev, side by side'
	@echo '  make bench-kappa     the cost of kappa > 0 and of segremix_step_var'
	@echo '  make cap-map         L1 and cost against the host Courant number (docs/fig/cap_map.svg)'
	@echo '  make clean           remove build/'
	@echo 'CI: bash .ci/run (stages test, asan, valgrind, matrix, fuzz).'
