# myospace_sim first: it puts the static SUNDIALS archives ahead of SimTK (DESIGN.md).
myospace_test(test_simulation SOURCES simulation_test.cpp controller_test.cpp scenario_inputs_test.cpp actuator_scenario_test.cpp DEPS myospace_sim myospace_io)
