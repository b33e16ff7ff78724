myospace_module(model SOURCES function.cpp model.cpp model_compare.cpp DEPS myospace_muscle)
