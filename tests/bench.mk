# The Makefile includes tests/*.mk; the benchmark keeps its rules beside its code.
include tests/bench/bench.mk
