myospace_module(control SOURCES activation_solver.cpp DEPS myospace_skeleton)
