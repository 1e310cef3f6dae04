# examples/host.mk - the host examples (issue 5): the Savage-Hutter showcase behind
# `make demo`, the plug-flow chute, the C++ and Fortran hosts, the docs' snippets and
# the install check. Included by the Makefile; everything here is run by `make test`.

EX_CC := gcc -std=c99 -O2 $(WARN) -I.

$(BUILD)/examples/avalanche: examples/avalanche.c $(HDR) tests/test.h
	@mkdir -p $(@D) $(BUILD)/demo
	$(EX_CC) $< -o $@ $(LDLIBS)

TEST_BINS += $(BUILD)/examples/avalanche
DEMO := $(BUILD)/examples/avalanche

$(BUILD)/examples/chute: examples/chute.c $(HDR) tests/test.h
	@mkdir -p $(@D)
	$(EX_CC) $< -o $@ $(LDLIBS)

TEST_BINS += $(BUILD)/examples/chute
