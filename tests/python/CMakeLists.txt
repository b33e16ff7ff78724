# The Python module's tests (pytest), one ctest test per file. They import the module from
# the build tree (build/python) and compare with the built command line. No cache and no
# byte code in the source tree; each test makes and removes its own temporary directory.
if(NOT myospace_build_python)
  return()
endif()
execute_process(COMMAND ${Python_EXECUTABLE} -c "import pytest, numpy"
                RESULT_VARIABLE myospace_pytest_missing OUTPUT_QUIET ERROR_QUIET)
if(myospace_pytest_missing)
  message(STATUS "myospace: ${Python_EXECUTABLE} lacks pytest or numpy (apt-get install python3-pytest "
                 "python3-numpy): the Python tests are not registered")
  return()
endif()
foreach(name run errors model threads)
  add_test(NAME python_${name}
           COMMAND ${Python_EXECUTABLE} -m pytest -q -s -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/test_${name}.py
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(python_${name} PROPERTIES ENVIRONMENT
    "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;MYOSPACE_CLI=$<TARGET_FILE:myospace_cli>;MYOSPACE_SOURCE_ROOT=${MYOSPACE_SOURCE_ROOT}")
endforeach()
