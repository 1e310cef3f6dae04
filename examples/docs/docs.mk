# examples/docs/docs.mk - the code blocks of docs/integration.md marked "snippet" are
# extracted into build/snippets/ and compiled as C99, C++11 (and with OpenMP) and Fortran
# 2008 by small drivers that run and check them.
SNIP := $(BUILD)/snippets

$(SNIP)/.extracted: docs/integration.md
	@mkdir -p $(@D)
	awk -v dir=$(SNIP) '/<!-- snippet: /{name=$$3; next} \
	  name != "" && /^```/ { if (!inb) { inb = 1; next } inb = 0; close(dir "/" name); name = ""; next } \
	  inb && name != "" { print > (dir "/" name) }' $<
	@touch $@

$(SNIP)/snippets_c: examples/docs/snippets.c $(SNIP)/.extracted $(HDR) tests/test.h
	gcc -std=c99 $(OPT) $(WARN) -I. -I$(SNIP) $< -o $@ $(LDLIBS)

$(SNIP)/snippets_cxx: examples/docs/snippets.c $(SNIP)/.extracted $(HDR) tests/test.h
	g++ -std=c++11 -x c++ $(OPT) $(WARN) -I. -I$(SNIP) $< -o $@ $(LDLIBS)

$(SNIP)/snippets_omp: examples/docs/snippets.c $(SNIP)/.extracted $(HDR) tests/test.h
	gcc -std=c99 -fopenmp $(OPT) $(WARN) -I. -I$(SNIP) $< -o $@ $(LDLIBS)

$(SNIP)/snippets_cpp: examples/docs/snippets_cpp.cpp $(SNIP)/.extracted $(HDR) tests/test.h
	g++ -std=c++11 $(OPT) $(WARN) -I. -I$(SNIP) $< -o $@ $(LDLIBS)

$(SNIP)/snippets_f: examples/docs/snippets_f.f90 $(SNIP)/.extracted $(BUILD)/fortran/segremix.o $(BUILD)/fortran/segremix_impl.o
	$(FC) $(FFLAGS) -J$(BUILD)/fortran -I$(SNIP) $< $(BUILD)/fortran/segremix.o $(BUILD)/fortran/segremix_impl.o -o $@ $(LDLIBS)

TEST_BINS += $(SNIP)/snippets_c $(SNIP)/snippets_cxx $(SNIP)/snippets_omp $(SNIP)/snippets_cpp $(SNIP)/snippets_f
