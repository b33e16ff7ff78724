myospace_module(common SOURCES error.cpp atomic_file.cpp input_file.cpp function.cpp DEPS Eigen3::Eigen)
