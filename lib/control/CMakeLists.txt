myospace_module(control SOURCES activation_solver.cpp excitation_synthesis.cpp task.cpp operational_space.cpp DEPS myospace_skeleton)
