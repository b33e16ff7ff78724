myospace_test(test_io SOURCES model_xml_test.cpp opensim_names_test.cpp trajectory_test.cpp DEPS myospace_io)

# OpenSim 4.6 (pip's, when present) accepts our .sto states file with its default calls
find_package(Python3 COMPONENTS Interpreter QUIET)
if(Python3_Interpreter_FOUND)
  add_test(NAME opensim_accepts_sto_states
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/opensim_sto_test.py $<TARGET_FILE:myospace_cli>
           WORKING_DIRECTORY ${MYOSPACE_SOURCE_ROOT})
  set_tests_properties(opensim_accepts_sto_states PROPERTIES SKIP_RETURN_CODE 77)
endif()
