# tests/bench/bench.mk - `make bench`: the speed and accuracy tables of docs/performance.md.
# Timings are never tests: nothing here is added to TEST_BINS.
BENCH_SRC := tests/bench/bench.c tests/bench/plain.h $(HDR)

$(BUILD)/bench/bench_O2: $(BENCH_SRC)
	@mkdir -p $(@D)
	gcc -std=c99 -O2 -Wall -Wextra -I. -Itests/bench $< -o $@ $(LDLIBS)

$(BUILD)/bench/bench_O3n: $(BENCH_SRC)
	@mkdir -p $(@D)
	gcc -std=c99 -O3 -march=native -Wall -Wextra -I. -Itests/bench $< -o $@ $(LDLIBS)

# The figures go to build/bench/*.md and *.svg; docs/ holds a copy of a run (see
# docs/performance.md for how it was made).
bench: $(BUILD)/bench/bench_O2 $(BUILD)/bench/bench_O3n $(BUILD)/bench/drift
	$(BUILD)/bench/bench_O2 speed $(BUILD)/bench/speed_O2.svg "gcc -O2" | tee $(BUILD)/bench/speed_O2.md
	$(BUILD)/bench/bench_O3n speed $(BUILD)/bench/speed_O3n.svg "gcc -O3 -march=native" | tee $(BUILD)/bench/speed_O3n.md
	$(BUILD)/bench/bench_O2 error $(BUILD)/bench/error_O2.svg "gcc -O2" | tee $(BUILD)/bench/error_O2.md
	@echo "### mass change over 1e6 calls (long-double sums, units of eps = 2^-52)"
	$(BUILD)/bench/drift | tee $(BUILD)/bench/drift.md

# where the time of one call goes: the kernel's passes one by one (docs/performance.md)
$(BUILD)/bench/parts: tests/bench/parts.c $(HDR)
	@mkdir -p $(@D)
	gcc -std=c99 -O2 -Wall -Wextra -I. $< -o $@ $(LDLIBS)
.PHONY: bench-parts
bench-parts: $(BUILD)/bench/parts
	./$(BUILD)/bench/parts

# what a host's shear costs a call (T5) and the sigma host's helpers, alternated trials
$(BUILD)/bench/shear: tests/bench/shear.c $(HDR)
	@mkdir -p $(@D)
	gcc -std=c99 -O2 -Wall -Wextra -I. $< -o $@ $(LDLIBS)
.PHONY: bench-shear
bench-shear: $(BUILD)/bench/shear
	./$(BUILD)/bench/shear

# the implementation's optimisation level under gcc: -O2, -O3 -march=native (built at -O2 by
# the header's pragma) and the same with SEGREMIX_KEEP_OPT_LEVEL (its own -O3), side by side
OPTL_UNIT := tests/bench/optlevel_unit.c
$(BUILD)/bench/optlevel: tests/bench/optlevel.c $(OPTL_UNIT) $(HDR)
	@mkdir -p $(@D)
	gcc -std=c99 -O2 $(WARN) -I. -DNAME=step_o2 -c $(OPTL_UNIT) -o $(BUILD)/bench/optl_o2.o
	gcc -std=c99 -O3 -march=native $(WARN) -I. -DNAME=step_o3n -c $(OPTL_UNIT) -o $(BUILD)/bench/optl_o3n.o
	gcc -std=c99 -O3 -march=native -DSEGREMIX_KEEP_OPT_LEVEL $(WARN) -I. -DNAME=step_o3n_keep -c $(OPTL_UNIT) -o $(BUILD)/bench/optl_keep.o
	gcc -std=c99 -O2 $(WARN) $< $(BUILD)/bench/optl_o2.o $(BUILD)/bench/optl_o3n.o $(BUILD)/bench/optl_keep.o -o $@ $(LDLIBS)
.PHONY: bench-optlevel
bench-optlevel: $(BUILD)/bench/optlevel
	./$(BUILD)/bench/optlevel
