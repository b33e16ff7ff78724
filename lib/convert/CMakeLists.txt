myospace_module(convert SOURCES convert.cpp DEPS myospace_io)
