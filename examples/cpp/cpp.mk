# examples/cpp/cpp.mk - the minimal C++ host, built as C++11 with g++ and clang++ and run.
$(BUILD)/cpp/host_gxx: examples/cpp/host.cpp $(HDR) tests/test.h
	@mkdir -p $(@D)
	g++ -std=c++11 $(OPT) $(WARN) -I. $< -o $@ $(LDLIBS)

$(BUILD)/cpp/host_clangxx: examples/cpp/host.cpp $(HDR) tests/test.h
	@mkdir -p $(@D)
	clang++ -std=c++11 $(OPT) $(WARN) -I. $< -o $@ $(LDLIBS)

TEST_BINS += $(BUILD)/cpp/host_gxx $(BUILD)/cpp/host_clangxx
