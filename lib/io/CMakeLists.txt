myospace_module(io SOURCES model_xml.cpp opensim_names.cpp table.cpp scenario_xml.cpp trajectory.cpp xml_reader.cpp wrap_xml.cpp probe_xml.cpp DEPS myospace_model tinyxml2::tinyxml2)
