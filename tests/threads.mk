# Reentrancy: columns stepped from several threads at once.
$(BUILD)/check/test_threads: tests/threads.c $(HDR) tests/test.h
	@mkdir -p $(@D)
	gcc -std=c99 -O2 -g $(WARN) -pthread -I. $< -o $@ $(LDLIBS)

$(BUILD)/check/test_threads_tsan: tests/threads.c $(HDR) tests/test.h
	@mkdir -p $(@D)
	clang -std=c99 -O1 -g $(WARN) -fsanitize=thread -pthread -I. $< -o $@ $(LDLIBS)

TEST_BINS += $(BUILD)/check/test_threads $(BUILD)/check/test_threads_tsan
