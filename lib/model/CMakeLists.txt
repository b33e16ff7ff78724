myospace_module(model SOURCES function.cpp model.cpp model_compare.cpp model_probes.cpp scenario.cpp DEPS myospace_muscle)
