# examples/meanflux.mk - issue 12, hosts that carry only phibar: the side-by-side example
# (run by `make test`), its figures in docs/ (`make meanflux-figures`), the benchmark of
# segremix_mean_flux (`make bench-meanflux`; timings are printed, never tested) and the
# test's large grid (`make check-meanflux`: prints the maximum errors against the
# long-double reference). tests/test_meanflux.c itself is in the Makefile's matrix.

MF_CC := gcc -std=c99 -O2 $(WARN) -Wshadow -Wconversion -Wdouble-promotion -Wstrict-prototypes -I.

$(BUILD)/examples/avalanche_mean: examples/avalanche_mean.c examples/avalanche.c $(HDR) tests/test.h
	@mkdir -p $(@D) $(BUILD)/demo
	gcc -std=c99 -O2 $(WARN) -I. $< -o $@ $(LDLIBS)

$(BUILD)/examples/avalanche_mean_cxx: examples/avalanche_mean.c examples/avalanche.c $(HDR) tests/test.h
	@mkdir -p $(@D) $(BUILD)/demo
	g++ -std=c++11 -x c++ -O2 $(WARN) -I. $< -o $@ $(LDLIBS)

TEST_BINS += $(BUILD)/examples/avalanche_mean $(BUILD)/examples/avalanche_mean_cxx

.PHONY: meanflux-figures bench-meanflux check-meanflux
meanflux-figures: $(BUILD)/examples/avalanche_mean
	./$(BUILD)/examples/avalanche_mean --out docs/figures

$(BUILD)/bench/meanflux_bench: tests/bench/meanflux_bench.c $(HDR)
	@mkdir -p $(@D)
	$(MF_CC) $< -o $@ $(LDLIBS)

bench-meanflux: $(BUILD)/bench/meanflux_bench
	./$(BUILD)/bench/meanflux_bench

# this segremix.h against the one of git revision BEFORE, side by side in one process
.PHONY: bench-meanflux-ab
bench-meanflux-ab:
	@test -n "$(BEFORE)" || { echo "usage: make bench-meanflux-ab BEFORE=<git revision>"; exit 2; }
	@mkdir -p $(BUILD)/bench/mfab
	git show $(BEFORE):segremix.h > $(BUILD)/bench/mfab/old.h
	cp $(HDR) $(BUILD)/bench/mfab/new.h
	gcc -std=c99 -O2 -I$(BUILD)/bench/mfab -DHDR='"old.h"' -DNAME=mf_old -c tests/bench/meanflux_ab_unit.c -o $(BUILD)/bench/mfab/old.o
	gcc -std=c99 -O2 -I$(BUILD)/bench/mfab -DHDR='"new.h"' -DNAME=mf_new -c tests/bench/meanflux_ab_unit.c -o $(BUILD)/bench/mfab/new.o
	gcc -std=c99 -O2 $(WARN) tests/bench/meanflux_ab.c $(BUILD)/bench/mfab/old.o $(BUILD)/bench/mfab/new.o -o $(BUILD)/bench/mfab/ab $(LDLIBS)
	./$(BUILD)/bench/mfab/ab

$(BUILD)/check/meanflux_full: tests/test_meanflux.c $(HDR) tests/test.h
	@mkdir -p $(@D)
	gcc -std=c99 -O2 $(WARN) -I. $< -o $@ $(LDLIBS)

check-meanflux: $(BUILD)/check/meanflux_full
	./$(BUILD)/check/meanflux_full --full

# The snippet of docs/integration.md section 10, extracted by examples/docs/docs.mk (spelt
# out: SNIP is defined there, and that fragment may be read after this one).
MF_SNIP := $(BUILD)/snippets
$(MF_SNIP)/meanflux_snippets_c: examples/docs/meanflux_snippets.c $(MF_SNIP)/.extracted $(HDR) tests/test.h
	gcc -std=c99 $(OPT) $(WARN) -I. -I$(MF_SNIP) $< -o $@ $(LDLIBS)

$(MF_SNIP)/meanflux_snippets_cxx: examples/docs/meanflux_snippets.c $(MF_SNIP)/.extracted $(HDR) tests/test.h
	g++ -std=c++11 -x c++ $(OPT) $(WARN) -I. -I$(MF_SNIP) $< -o $@ $(LDLIBS)

TEST_BINS += $(MF_SNIP)/meanflux_snippets_c $(MF_SNIP)/meanflux_snippets_cxx
