# The README's usage example is extracted, compiled as C99 and C++11, and run.
$(BUILD)/readme/readme_example.c: README.md
	@mkdir -p $(@D)
	awk '/readme-example/{f=1;next} f&&/^```c/{g=1;next} g&&/^```/{exit} g{print}' README.md > $@

$(BUILD)/readme/readme_c: $(BUILD)/readme/readme_example.c $(HDR)
	gcc -std=c99 $(OPT) $(WARN) -I. $< -o $@ $(LDLIBS)

$(BUILD)/readme/readme_cxx: $(BUILD)/readme/readme_example.c $(HDR)
	g++ -std=c++11 -x c++ $(OPT) $(WARN) -I. $< -o $@ $(LDLIBS)

$(BUILD)/readme/test_readme: tests/readme_check.sh $(BUILD)/readme/readme_c $(BUILD)/readme/readme_cxx
	cp tests/readme_check.sh $@ && chmod +x $@

TEST_BINS += $(BUILD)/readme/test_readme
