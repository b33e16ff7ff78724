include(Catch)

add_library(myospace_test_support INTERFACE)
target_include_directories(myospace_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(myospace_test_support INTERFACE
  MYOSPACE_SOURCE_ROOT="${MYOSPACE_SOURCE_ROOT}")

# myospace_test(NAME SOURCES... DEPS ...): one Catch2 executable, tests discovered by ctest.
function(myospace_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} myospace_test_support Catch2::Catch2WithMain
                        myospace_warnings)
  catch_discover_tests(${name} WORKING_DIRECTORY ${MYOSPACE_SOURCE_ROOT}
                       PROPERTIES ENVIRONMENT "MYOSPACE_SOURCE_ROOT=${MYOSPACE_SOURCE_ROOT}")
endfunction()

file(GLOB module_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${module_dirs})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
