# Figures of the core step quoted in the docs (timings: printed, not a test).
$(BUILD)/bench/core_costs: tests/bench/core_costs.c $(HDR)
	@mkdir -p $(@D)
	gcc -std=c99 -O2 $(WARN) -I. $< -o $@ $(LDLIBS)

.PHONY: core-costs
core-costs: $(BUILD)/bench/core_costs
	./$(BUILD)/bench/core_costs
