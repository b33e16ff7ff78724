# The shipped models of data/models/ checked from Python (pytest), as tests/python does: the
# whole-body model (test_whole_body.py: regenerated from ../shared when present, counts,
# muscle drive, mirror symmetry, masses, a short run with the feet welded).
if(NOT myospace_build_python)
  return()
endif()
execute_process(COMMAND ${Python_EXECUTABLE} -c "import pytest, numpy"
                RESULT_VARIABLE myospace_models_pytest_missing OUTPUT_QUIET ERROR_QUIET)
if(myospace_models_pytest_missing)
  message(STATUS "myospace: ${Python_EXECUTABLE} lacks pytest or numpy: the model tests are not registered")
  return()
endif()
foreach(name whole_body)
  add_test(NAME models_${name}
           COMMAND ${Python_EXECUTABLE} -m pytest -q -s -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/test_${name}.py
           WORKING_DIRECTORY ${MYOSPACE_SOURCE_ROOT})
  set_tests_properties(models_${name} PROPERTIES TIMEOUT 120 ENVIRONMENT
    "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;MYOSPACE_CLI=$<TARGET_FILE:myospace_cli>;MYOSPACE_SOURCE_ROOT=${MYOSPACE_SOURCE_ROOT}")
endforeach()
