# test_columns again without the vector extensions: the plain-loop lane kernels must be
# bit for bit segremix_step too.
$(BUILD)/novec/test_columns: tests/test_columns.c $(HDR) tests/test.h
	@mkdir -p $(@D)
	gcc -std=c99 $(OPT) $(WARN) -DSEGREMIX_NO_VECTOR_EXTENSIONS -I. $< -o $@ $(LDLIBS)

TEST_BINS += $(BUILD)/novec/test_columns
