# Control tests. One myospace_test() per test program.
myospace_test(control_activation_solver_test SOURCES activation_solver_test.cpp DEPS myospace_control)
# malloc is interposed in this executable only (allocation_counter.cpp)
myospace_test(control_allocation_test SOURCES control_allocation_test.cpp ../support/allocation_counter.cpp
              DEPS myospace_control)
myospace_test(control_excitation_synthesis_test SOURCES excitation_synthesis_test.cpp DEPS myospace_control)
myospace_test(control_operational_space_test SOURCES operational_space_test.cpp control_test_models.cpp
              DEPS myospace_control)
myospace_test(control_posture_test SOURCES posture_test.cpp control_test_models.cpp DEPS myospace_control)
myospace_test(control_controller_test SOURCES controller_test.cpp control_test_models.cpp DEPS myospace_control)
myospace_test(control_muscle_actuation_test SOURCES muscle_actuation_test.cpp DEPS myospace_control)
