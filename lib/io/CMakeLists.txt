myospace_module(io SOURCES model_xml.cpp DEPS myospace_model tinyxml2::tinyxml2)
