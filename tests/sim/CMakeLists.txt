myospace_test(test_sim SOURCES cvode_integrator_test.cpp DEPS myospace_sim)
