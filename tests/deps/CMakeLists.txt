# The module include DAG (tests/deps/check_module_deps.py): no module of lib/ includes a
# module above it; and the checker itself on made-up trees.
if(Python_EXECUTABLE)
  set(myospace_deps_python ${Python_EXECUTABLE})
else()
  find_program(myospace_deps_python NAMES python3)
endif()
if(NOT myospace_deps_python)
  message(STATUS "myospace: no python3: the module include DAG test is not built")
  return()
endif()
add_test(NAME module_include_dag
         COMMAND ${myospace_deps_python} ${CMAKE_CURRENT_SOURCE_DIR}/check_module_deps.py ${MYOSPACE_SOURCE_ROOT})
add_test(NAME module_include_dag_checker
         COMMAND ${myospace_deps_python} ${CMAKE_CURRENT_SOURCE_DIR}/check_module_deps_selftest.py)
