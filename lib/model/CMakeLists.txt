myospace_module(model SOURCES expression.cpp model.cpp force_elements.cpp actuator.cpp model_probes.cpp model_compare.cpp scenario.cpp DEPS myospace_muscle)
