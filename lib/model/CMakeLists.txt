myospace_module(model SOURCES function.cpp model.cpp DEPS myospace_muscle)
