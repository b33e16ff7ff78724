myospace_module(control SOURCES activation_solver.cpp excitation_synthesis.cpp task.cpp operational_space.cpp task_servo.cpp posture.cpp muscle_actuation.cpp controller.cpp DEPS myospace_skeleton)
