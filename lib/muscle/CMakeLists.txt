myospace_module(muscle SOURCES muscle_parameters.cpp DEPS myospace_common)
