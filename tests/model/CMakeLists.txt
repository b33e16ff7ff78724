myospace_test(test_model SOURCES function_test.cpp expression_test.cpp model_test.cpp model_compare_test.cpp error_test.cpp DEPS myospace_model)
