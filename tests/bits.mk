# tests/bits.mk - the same bits from every build: tests/bits.c built with several compilers,
# -O levels and -march settings (and SEGREMIX_KEEP_OPT_LEVEL, SEGREMIX_NO_DISPATCH,
# SEGREMIX_NO_VECTOR_EXTENSIONS: segremix_mean_flux's plain-C exponentials against the SSE2 ones), each
# printing one hash of its calls; tests/bits_check.sh requires them all equal. (gcc -O1 and
# clang -O2 gave the same hash too; left out to keep CI short: gcc builds the
# implementation at -O2 from -O1 on.)
BITS_BUILDS := gcc-O0 gcc-O2 gcc-O3n gcc-O3n-keep gcc-O3-nodisp gcc-O2-novec clang-O3n gxx-O3n
BITS_CC_gcc-O0        := gcc -std=c99 -O0
BITS_CC_gcc-O2        := gcc -std=c99 -O2
BITS_CC_gcc-O3n       := gcc -std=c99 -O3 -march=native
BITS_CC_gcc-O3n-keep  := gcc -std=c99 -O3 -march=native -DSEGREMIX_KEEP_OPT_LEVEL
BITS_CC_gcc-O3-nodisp := gcc -std=c99 -O3 -DSEGREMIX_NO_DISPATCH
BITS_CC_gcc-O2-novec  := gcc -std=c99 -O2 -DSEGREMIX_NO_VECTOR_EXTENSIONS
BITS_CC_clang-O3n     := clang -std=c99 -O3 -march=native
BITS_CC_gxx-O3n       := g++ -std=c++11 -x c++ -O3 -march=native
define bits_rule
$(BUILD)/bits/$(1): tests/bits.c $(HDR)
	@mkdir -p $$(@D)
	$$(BITS_CC_$(1)) $(WARN) -I. $$< -o $$@ $(LDLIBS)
endef
$(foreach b,$(BITS_BUILDS),$(eval $(call bits_rule,$(b))))
$(BUILD)/bits/test_bits: tests/bits_check.sh $(foreach b,$(BITS_BUILDS),$(BUILD)/bits/$(b))
	cp $< $@ && chmod +x $@
TEST_BINS += $(BUILD)/bits/test_bits
$(LOG)/bits/test_bits.log: TEST_ARGS := $(BITS_BUILDS)
