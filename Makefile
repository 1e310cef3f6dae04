# segremix - build, test, demo.  `make test` and `make demo` are the two commands.
#
# Tests: tests/test_*.c are built in the compile matrix below (gcc and clang,
# C99 and C++11, -Wall -Wextra -Wpedantic -Werror) and each build is run;
# tests/check_*.c are longer numerical checks built once (gcc, C99, -O2).
# Other parts of the tree add programs by appending to TEST_BINS in a
# makefile fragment (tests/*.mk, examples/*.mk, examples/*/*.mk).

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

.PHONY: all test demo clean install report bench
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

# Fragments may add to TEST_BINS and define their own rules and targets.
-include $(wildcard tests/*.mk examples/*.mk examples/*/*.mk)

test: $(TEST_BINS)
	@bash tests/run.sh $(TEST_BINS)

$(BUILD)/examples/column: examples/column.c $(HDR)
	@mkdir -p $(@D)
	gcc -std=c99 -O2 $(WARN) -I. $< -o $@ $(LDLIBS)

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
