# myospace_sim first: it puts the static SUNDIALS archives ahead of SimTK (docs/architecture.md).
myospace_test(test_simulation SOURCES simulation_test.cpp controller_test.cpp scenario_inputs_test.cpp actuator_scenario_test.cpp reserve_actuator_test.cpp robustness_test.cpp DEPS myospace_sim myospace_io)
# The feed-forward example stays within its joint ranges (coordinate limit forces).
myospace_test(test_feedforward_limits SOURCES feedforward_limits_test.cpp DEPS myospace_sim myospace_io)
# 200 random runs (fixed seed) on the planar arm and gait10dof18musc: no crash, no
# non-finite output, every failure named.
myospace_test(test_stress SOURCES stress_test.cpp DEPS myospace_sim myospace_convert)
# The extension seams: an output format and a task kind added in test code only.
myospace_test(test_extension_seams SOURCES extension_seams_test.cpp DEPS myospace_sim myospace_io)
# Output-rate independence of the rows (gait10dof18musc from ../shared/).
myospace_test(test_output_rate SOURCES output_rate_test.cpp DEPS myospace_sim myospace_convert)
