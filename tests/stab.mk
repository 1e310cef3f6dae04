# tests/stab.mk - the tools that must find nothing (issue 4). Targets:
#   make asan       every tests/test_*.c and tests/check_*.c with -fsanitize=address,undefined
#                   -fno-sanitize-recover=all (clang), run through tests/run.sh
#   make valgrind   the gcc-c99 test binaries and the fast checks under valgrind --error-exitcode=1
#   make matrix     compile matrix: gcc/clang x C99/C11/C++11/C++17 x -O0/-O3 -march=native x
#                   each configuration macro on and off (and all off together), strict warnings,
#                   two units linked, the header included three times in one (tests/matrix/unit_a.c);
#                   each configuration is run (128 of them; CI runs 84: .ci/run leaves out C11,
#                   which compiles the header exactly as C99 does, and STATIC alone, which
#                   "all" includes, to stay within its 15 minutes)
#   make fuzz       libFuzzer harness tests/fuzz/fuzz_step.c for FUZZ_SECONDS (default 60)
#   make fastmath   one-file -O3 -ffast-math hosts (gcc, clang, g++, clang++) with their checks;
#                   SEGREMIX_ALLOW_FAST_MATH and the #error where precise mode is impossible
#   make stability-table   prints the table of docs/stability.md (build/check/check_stability -t)
# Also adds the -ffast-math runs to TEST_BINS (see -ffast-math below).

STAB_SAN    := -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
STAB_STRICT := -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wdouble-promotion -Werror
FUZZ_SECONDS ?= 60
# 0: a new random seed each run; CI fixes it so that its bounded run is reproducible
FUZZ_SEED ?= 0
# checks that accept a step count run shorter under the slow tools
STAB_SLOW_STEPS := 100000

.PHONY: asan valgrind matrix fuzz fastmath stability-table

# ---- AddressSanitizer + UndefinedBehaviorSanitizer ----
ASAN_BINS := $(patsubst tests/%.c,$(BUILD)/asan/%,$(MATRIX_SRC) $(CHECK_SRC))
$(BUILD)/asan/%: tests/%.c $(HDR) tests/test.h $(wildcard tests/stab_common.h)
	@mkdir -p $(@D)
	clang -std=c99 -O1 -g $(STAB_SAN) $(WARN) -I. $< -o $@ $(LDLIBS)
# Each run is a log of its own through tests/run.sh --one, as in make test, so that under
# -j N the runs go in parallel (one after another they took most of the stage); the checks,
# the longest, start first; the summary closes with "N passed, N failed".
# check_validation, the longest (86 s under ASan), runs as three programs of a share each, as in
# make test.
ASAN_VAL_PARTS := 0 1 2
ASAN_LOGS := $(foreach i,$(ASAN_VAL_PARTS),$(LOG)/asan/check_validation.$(i).log) \
             $(patsubst $(BUILD)/%,$(LOG)/%.log,$(filter-out $(BUILD)/asan/check_validation, \
               $(filter $(BUILD)/asan/check_%,$(ASAN_BINS)) $(filter-out $(BUILD)/asan/check_%,$(ASAN_BINS))))
$(LOG)/asan/check_validation.%.log: $(BUILD)/asan/check_validation FORCE
	@mkdir -p $(@D)
	@bash tests/run.sh --one $@ $< --part $*/$(words $(ASAN_VAL_PARTS))
$(ASAN_LOGS): export SEGREMIX_LONGRUN_STEPS := $(STAB_SLOW_STEPS)
$(ASAN_LOGS): export UBSAN_OPTIONS := print_stacktrace=1:halt_on_error=1
$(ASAN_LOGS): export ASAN_OPTIONS := detect_leaks=1:abort_on_error=0
asan: $(ASAN_LOGS)
	@bash tests/run.sh --summary $(ASAN_LOGS)

# ---- valgrind: wrappers so that tests/run.sh reports as usual ----
# every test_*.c; of the checks those that finish in minutes under valgrind's ~50x slowdown
# (check_validation alone ran > 10 min): VALGRIND_CHECKS=all runs every tests/check_*.c
# Measured under valgrind: test_exact 151 s, check_plain 123 s, check_stability 25 s,
# test_extreme 10 s, test_meanflux > 7 min (its long-double reference quadrature), the rest
# <= 4 s. The default leaves out the slow ones (test_meanflux runs under ASan) to keep CI
# under its limit; `make valgrind VALGRIND_SKIP= VALGRIND_CHECKS=all` runs everything (~6 min).
# CI (.ci/run) also leaves out test_kappa and check_stability (62 and 55 s under valgrind on a
# Zen 3 machine; ASan runs both).
VALGRIND_CHECKS ?= check_longrun check_stability
VALGRIND_SKIP ?= test_exact test_meanflux
VALGRIND_CHECK_SRC := $(if $(filter all,$(VALGRIND_CHECKS)),$(CHECK_SRC),$(filter $(patsubst %,tests/%.c,$(VALGRIND_CHECKS)),$(CHECK_SRC)))
VALGRIND_SRC_BINS := $(patsubst tests/%.c,$(BUILD)/gcc-c99/%,$(filter-out $(patsubst %,tests/%.c,$(VALGRIND_SKIP)),$(MATRIX_SRC))) \
                     $(patsubst tests/%.c,$(BUILD)/check/%,$(VALGRIND_CHECK_SRC))
VALGRIND_BINS := $(patsubst $(BUILD)/%,$(BUILD)/valgrind/%,$(VALGRIND_SRC_BINS))
$(BUILD)/valgrind/%: $(BUILD)/%
	@mkdir -p $(@D)
	@printf '#!/bin/sh\nexec valgrind -q --error-exitcode=1 --leak-check=full --errors-for-leak-kinds=definite %s "$$@"\n' \
	  "$(CURDIR)/$<" > $@ && chmod +x $@
VALGRIND_LOGS := $(patsubst $(BUILD)/%,$(LOG)/%.log,$(filter $(BUILD)/valgrind/check/%,$(VALGRIND_BINS)) \
                   $(filter-out $(BUILD)/valgrind/check/%,$(VALGRIND_BINS)))
$(VALGRIND_LOGS): export SEGREMIX_LONGRUN_STEPS := 10000
valgrind: $(VALGRIND_LOGS)
	@bash tests/run.sh --summary $(VALGRIND_LOGS)

# ---- compile matrix ----
MX_CCS  := gcc clang
MX_STDS ?= c99 c11 cxx11 cxx17
MX_OPTS := O0 O3
MX_MACS ?= none NO_EXACT NO_ORDER2 NO_COLUMNS NO_HOST NO_VAR STATIC all
MX_CC_gcc_c99     := gcc -std=c99 -Wstrict-prototypes
MX_CC_gcc_c11     := gcc -std=c11 -Wstrict-prototypes
MX_CC_gcc_cxx11   := g++ -std=c++11 -x c++
MX_CC_gcc_cxx17   := g++ -std=c++17 -x c++
MX_CC_clang_c99   := clang -std=c99 -Wstrict-prototypes
MX_CC_clang_c11   := clang -std=c11 -Wstrict-prototypes
MX_CC_clang_cxx11 := clang++ -std=c++11 -x c++
MX_CC_clang_cxx17 := clang++ -std=c++17 -x c++
MX_OPT_O0 := -O0
MX_OPT_O3 := -O3 -march=native
MX_MAC_none       :=
MX_MAC_NO_EXACT   := -DSEGREMIX_NO_EXACT
MX_MAC_NO_ORDER2  := -DSEGREMIX_NO_ORDER2
MX_MAC_NO_COLUMNS := -DSEGREMIX_NO_COLUMNS
MX_MAC_NO_HOST    := -DSEGREMIX_NO_HOST
MX_MAC_STATIC     := -DSEGREMIX_STATIC
MX_MAC_NO_VAR     := -DSEGREMIX_NO_VAR
MX_MAC_all        := -DSEGREMIX_NO_EXACT -DSEGREMIX_NO_ORDER2 -DSEGREMIX_NO_COLUMNS -DSEGREMIX_NO_HOST -DSEGREMIX_NO_VAR -DSEGREMIX_STATIC
MX_SRC := tests/matrix/unit_a.c tests/matrix/unit_b.c

# $(1)=cc $(2)=std $(3)=opt $(4)=macros: build both programs and run them; the stamp
# file records success.
define mx_rule
$(BUILD)/matrix/$(1)-$(2)-$(3)-$(4).ok: $(HDR) $(MX_SRC)
	@mkdir -p $(BUILD)/matrix/$(1)-$(2)-$(3)-$(4)
	@d=$(BUILD)/matrix/$(1)-$(2)-$(3)-$(4); cc="$(MX_CC_$(1)_$(2)) $(MX_OPT_$(3)) $(MX_MAC_$(4)) $(STAB_STRICT) -I."; \
	 $$$$cc -c tests/matrix/unit_a.c -o $$$$d/a.o && $$$$cc -c tests/matrix/unit_b.c -o $$$$d/b.o && \
	 $(firstword $(MX_CC_$(1)_$(2))) $$$$d/a.o $$$$d/b.o -o $$$$d/two_units $(LDLIBS) && \
	 $$$$d/two_units && touch $$@ || { echo "matrix FAIL: $(1) $(2) $(3) $(4)"; exit 1; }
MX_STAMPS += $(BUILD)/matrix/$(1)-$(2)-$(3)-$(4).ok
endef
MX_STAMPS :=
$(foreach c,$(MX_CCS),$(foreach s,$(MX_STDS),$(foreach o,$(MX_OPTS),$(foreach m,$(MX_MACS),\
  $(eval $(call mx_rule,$(c),$(s),$(o),$(m)))))))
matrix:
	@rm -f $(MX_STAMPS)
	@$(MAKE) --no-print-directory -k $(MX_STAMPS) > $(BUILD)/matrix.log 2>&1; rc=$$?; \
	 grep -E 'error|warning|FAIL' $(BUILD)/matrix.log | head -40; \
	 n=$$(ls $(BUILD)/matrix/*.ok 2>/dev/null | wc -l); t=$(words $(MX_STAMPS)); \
	 echo "matrix: $$n passed, $$((t-n)) failed"; [ $$n -eq $$t ]

# ---- libFuzzer ----
# fuzz_step: one column, every guarantee; fuzz_columns: segremix_step_columns against
# segremix_step bit for bit (FUZZ_COLUMNS_SECONDS, default half of FUZZ_SECONDS), then
# fuzz_meanflux: segremix_mean_flux's bounds, sign and monotonicity, and the bounds, order
# and mean of segremix_column_equilibrium (the other half); those two run one after the
# other beside fuzz_step (two cores), so the stage takes FUZZ_SECONDS.
FUZZ_COLUMNS_SECONDS ?= $(shell echo $$(( $(FUZZ_SECONDS) / 2 )))
FUZZ_MEANFLUX_SECONDS ?= $(shell echo $$(( $(FUZZ_SECONDS) - $(FUZZ_COLUMNS_SECONDS) )))
$(BUILD)/fuzz/fuzz_step: tests/fuzz/fuzz_step.c $(HDR) tests/stab_common.h
	@mkdir -p $(@D)
	clang -std=c99 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all $(WARN) -I. $< -o $@ $(LDLIBS)
$(BUILD)/fuzz/fuzz_columns: tests/fuzz/fuzz_columns.c $(HDR)
	@mkdir -p $(@D)
	clang -std=c99 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all $(WARN) -I. $< -o $@ $(LDLIBS)
$(BUILD)/fuzz/fuzz_meanflux: tests/fuzz/fuzz_meanflux.c $(HDR)
	@mkdir -p $(@D)
	clang -std=c99 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all $(WARN) -I. $< -o $@ $(LDLIBS)
fuzz: $(BUILD)/fuzz/fuzz_step $(BUILD)/fuzz/fuzz_columns $(BUILD)/fuzz/fuzz_meanflux
	@mkdir -p $(BUILD)/fuzz/corpus $(BUILD)/fuzz/corpus_columns $(BUILD)/fuzz/corpus_meanflux
	@cp -n tests/fuzz/corpus/* $(BUILD)/fuzz/corpus/ 2>/dev/null || true
	@cp -n tests/fuzz/corpus_columns/* $(BUILD)/fuzz/corpus_columns/ 2>/dev/null || true
	@cp -n tests/fuzz/corpus_meanflux/* $(BUILD)/fuzz/corpus_meanflux/ 2>/dev/null || true
	@p=0; f=0; rm -f $(BUILD)/fuzz/rc_columns $(BUILD)/fuzz/rc_meanflux; \
	( $(BUILD)/fuzz/fuzz_columns -max_total_time=$(FUZZ_COLUMNS_SECONDS) -seed=$(FUZZ_SEED) -print_final_stats=1 -artifact_prefix=$(BUILD)/fuzz/columns- \
	  $(BUILD)/fuzz/corpus_columns > $(BUILD)/fuzz/log_columns 2>&1; echo $$? > $(BUILD)/fuzz/rc_columns; \
	  $(BUILD)/fuzz/fuzz_meanflux -max_total_time=$(FUZZ_MEANFLUX_SECONDS) -seed=$(FUZZ_SEED) -print_final_stats=1 -artifact_prefix=$(BUILD)/fuzz/meanflux- \
	  $(BUILD)/fuzz/corpus_meanflux > $(BUILD)/fuzz/log_meanflux 2>&1; echo $$? > $(BUILD)/fuzz/rc_meanflux ) & cpid=$$!; \
	$(BUILD)/fuzz/fuzz_step -max_total_time=$(FUZZ_SECONDS) -seed=$(FUZZ_SEED) -print_final_stats=1 -artifact_prefix=$(BUILD)/fuzz/ \
	  $(BUILD)/fuzz/corpus > $(BUILD)/fuzz/log 2>&1; rc=$$?; \
	  grep -E 'stat::number_of_executed_units|stat::average_exec_per_sec|Done|ERROR|FAIL|SUMMARY' $(BUILD)/fuzz/log | head -20; \
	  if [ $$rc -eq 0 ]; then p=$$((p+1)); echo "  ok fuzz_step"; else tail -30 $(BUILD)/fuzz/log; f=$$((f+1)); echo "FAIL fuzz_step"; fi; \
	wait $$cpid; \
	for t in columns meanflux; do \
	  rc=$$(cat $(BUILD)/fuzz/rc_$$t 2>/dev/null || echo 1); \
	  grep -E 'stat::number_of_executed_units|Done|ERROR|FAIL|SUMMARY|F falls|dF' $(BUILD)/fuzz/log_$$t | head -20; \
	  if [ "$$rc" -eq 0 ]; then p=$$((p+1)); echo "  ok fuzz_$$t"; else tail -30 $(BUILD)/fuzz/log_$$t; f=$$((f+1)); echo "FAIL fuzz_$$t"; fi; \
	done; \
	  echo "fuzz: $$p passed, $$f failed"; [ $$f -eq 0 ]

# ---- -ffast-math ----
# A one-file host built the way such hosts are (-O3 -ffast-math, the implementation in the
# same unit, no segremix macro) with gcc, clang, g++ and clang++: the header compiles its
# implementation in precise mode there and the core's guarantees must hold
# (tests/fastmath_host.c), and so must every bad-input check (tests/test_badinput.c).
FM_HOST_CC_gcc     := gcc -std=c99
FM_HOST_CC_clang   := clang -std=c99
FM_HOST_CC_gxx     := g++ -std=c++11 -x c++
FM_HOST_CC_clangxx := clang++ -std=c++11 -x c++
define fm_host_rule
$(BUILD)/fastmath/test_fastmath_host_$(1): tests/fastmath_host.c $(HDR) tests/test.h
	@mkdir -p $$(@D)
	$$(FM_HOST_CC_$(1)) -O3 -ffast-math $(WARN) -I. $$< -o $$@ $(LDLIBS)
endef
$(foreach c,gcc clang gxx clangxx,$(eval $(call fm_host_rule,$(c))))
$(BUILD)/fastmath/test_badinput_onefile_%: tests/test_badinput.c $(HDR) tests/test.h tests/stab_common.h
	@mkdir -p $(@D)
	$(FM_HOST_CC_$*) -O3 -ffast-math $(WARN) -I. $< -o $@ $(LDLIBS)
FM_HOSTS := $(foreach c,gcc clang gxx clangxx,$(BUILD)/fastmath/test_fastmath_host_$(c)) \
            $(BUILD)/fastmath/test_badinput_onefile_gcc $(BUILD)/fastmath/test_badinput_onefile_clang

# SEGREMIX_ALLOW_FAST_MATH: the implementation in its own unit under the unit's -ffast-math
# flags, the test compiled normally; the header promises the core entry points' input checks.
$(BUILD)/fastmath/impl.o: tests/stab_fastmath_impl.c $(HDR)
	@mkdir -p $(@D)
	gcc -std=c99 -O2 -ffast-math -DSEGREMIX_ALLOW_FAST_MATH $(WARN) -I. -c $< -o $@
$(BUILD)/fastmath/test_badinput: tests/test_badinput.c $(BUILD)/fastmath/impl.o $(HDR) tests/test.h tests/stab_common.h
	gcc -std=c99 -O2 $(WARN) -DSTAB_EXTERNAL_IMPL -DSTAB_FASTMATH_CORE_ONLY -I. $< $(BUILD)/fastmath/impl.o -o $@ $(LDLIBS)
$(BUILD)/fastmath/test_badinput_all: tests/test_badinput.c $(BUILD)/fastmath/impl.o $(HDR) tests/test.h tests/stab_common.h
	gcc -std=c99 -O2 $(WARN) -DSTAB_EXTERNAL_IMPL -I. $< $(BUILD)/fastmath/impl.o -o $@ $(LDLIBS)
$(BUILD)/fastmath/test_extreme: tests/test_extreme.c $(BUILD)/fastmath/impl.o $(HDR) tests/test.h tests/stab_common.h
	gcc -std=c99 -O2 $(WARN) -DSTAB_EXTERNAL_IMPL -I. $< $(BUILD)/fastmath/impl.o -o $@ $(LDLIBS)
# the control: the one-file host with SEGREMIX_ALLOW_FAST_MATH must fail some checks
$(BUILD)/fastmath/control_fastmath_host: tests/fastmath_host.c $(HDR) tests/test.h
	gcc -std=c99 -O3 -ffast-math -DSEGREMIX_ALLOW_FAST_MATH $(WARN) -I. $< -o $@ $(LDLIBS)

# Where the precise mode is impossible the implementation must refuse with an #error that
# names SEGREMIX_ALLOW_FAST_MATH, and build with it: simulated by hiding the compiler's
# identity (-U__GNUC__, -U__clang__) and by an old Clang (__clang_major__ = 10); the macro's
# build is tried with clang only (glibc's headers need __GNUC__ under gcc). The result is
# written as a test program.
FM_REFUSE := "gcc -ffast-math -U__GNUC__" "clang -ffast-math -U__clang__ -U__GNUC__" \
             "gcc -ffinite-math-only -U__GNUC__" "clang -ffast-math -U__clang_major__ -D__clang_major__=10"
$(BUILD)/fastmath/test_fastmath_refused: tests/stab_fastmath_impl.c $(HDR) tests/stab.mk
	@mkdir -p $(@D)
	@p=0; f=0; rm -f $@.tmp; for cc in $(FM_REFUSE); do \
	  if $$cc -std=c99 -I. -c $< -o $(@D)/refused.o 2>$(@D)/refused.log; then f=$$((f+1)); echo "echo 'FAIL $$cc: compiled'" >> $@.tmp; \
	  elif grep -q 'SEGREMIX_ALLOW_FAST_MATH' $(@D)/refused.log; then p=$$((p+1)); else f=$$((f+1)); echo "echo 'FAIL $$cc: other error'" >> $@.tmp; fi; \
	  case "$$cc" in gcc*) continue;; esac; \
	  if $$cc -DSEGREMIX_ALLOW_FAST_MATH -std=c99 -I. -c $< -o $(@D)/refused.o 2>$(@D)/refused.log; then p=$$((p+1)); \
	  else f=$$((f+1)); echo "echo 'FAIL $$cc -DSEGREMIX_ALLOW_FAST_MATH: did not compile'" >> $@.tmp; fi; done; \
	  { echo '#!/bin/sh'; cat $@.tmp 2>/dev/null; echo "echo 'test_fastmath_refused: '$$p' passed, '$$f' failed'"; echo "[ $$f -eq 0 ]"; } > $@; rm -f $@.tmp; chmod +x $@

fastmath: $(FM_HOSTS) $(BUILD)/fastmath/test_badinput $(BUILD)/fastmath/test_extreme $(BUILD)/fastmath/test_fastmath_refused \
          $(BUILD)/fastmath/test_badinput_all $(BUILD)/fastmath/control_fastmath_host
	@echo "informational, implementation built with -ffast-math -DSEGREMIX_ALLOW_FAST_MATH:"; \
	  $(BUILD)/fastmath/test_extreme | grep -v '^  ok' | sed 's/^/    /' | tail -6 || true; \
	  echo "  host helpers and exact solutions under -ffast-math (not promised):"; \
	  $(BUILD)/fastmath/test_badinput_all | grep -v '^  ok' | sed 's/^/    /' | tail -12 || true; \
	  echo "  the one-file host's checks (expected to fail some):"; \
	  $(BUILD)/fastmath/control_fastmath_host | grep -v '^  ok' | sed 's/^/    /' | tail -8 || true
	@bash tests/run.sh $(FM_HOSTS) $(BUILD)/fastmath/test_badinput $(BUILD)/fastmath/test_fastmath_refused
TEST_BINS += $(FM_HOSTS) $(BUILD)/fastmath/test_badinput $(BUILD)/fastmath/test_fastmath_refused

# ---- the table of docs/stability.md ----
stability-table: $(BUILD)/check/check_stability
	@$(BUILD)/check/check_stability -t

# the stab tests also depend on their shared helpers
STAB_USERS := test_extreme test_badinput
$(foreach c,$(CONFIGS),$(foreach t,$(STAB_USERS),$(BUILD)/$(c)/$(t))) $(BUILD)/check/check_longrun \
  $(BUILD)/check/check_stability: tests/stab_common.h
