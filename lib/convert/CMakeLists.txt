myospace_module(convert
  SOURCES
    convert.cpp
    simm_preprocessor.cpp
    simm_lexer.cpp
    simm_files.cpp
    simm_build.cpp
    simm_convert.cpp
    osim_xml.cpp
    osim_model.cpp
    osim_muscle.cpp
    osim_actuator.cpp
    osim_wrapping.cpp
    osim_forces.cpp
    osim_probes.cpp
  DEPS myospace_io)
