myospace_module(common SOURCES error.cpp atomic_file.cpp input_file.cpp DEPS Eigen3::Eigen)
