myospace_test(test_io SOURCES model_xml_test.cpp opensim_names_test.cpp DEPS myospace_io)
