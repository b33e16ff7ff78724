cmake_minimum_required(VERSION 3.20)
project(myospace VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

# Debian's Simbody is built without NDEBUG; code that includes Simbody headers with
# -DNDEBUG sees a different header layout and crashes in realizeTopology() on large
# trees (docs/architecture.md). So no NDEBUG anywhere: optimise, but keep assertions' layout.
set(CMAKE_CXX_FLAGS_RELEASE "-O2")
set(CMAKE_C_FLAGS_RELEASE "-O2")
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O2 -g")

find_package(Simbody 3.7 CONFIG REQUIRED)
find_package(SUNDIALS 6 CONFIG REQUIRED COMPONENTS cvode)
find_package(Eigen3 3.4 CONFIG REQUIRED)
find_package(tinyxml2 CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)

# MYOSPACE_FUZZ: libFuzzer targets under fuzz/ (clang). Everything is then compiled with
# coverage instrumentation for libFuzzer and AddressSanitizer + UndefinedBehaviorSanitizer
# (UB is fatal); tools/fuzz.sh configures such a build in build-fuzz/.
# MYOSPACE_SANITIZE: the whole build (tests included) with ASan + UBSan, UB fatal.
option(MYOSPACE_FUZZ "Build the libFuzzer targets (clang; implies ASan + UBSan)" OFF)
option(MYOSPACE_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(MYOSPACE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "MYOSPACE_FUZZ needs clang (CXX=clang++): libFuzzer is clang's")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -g)
  add_link_options(-fsanitize=address,undefined)
elseif(MYOSPACE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

# MYOSPACE_PYTHON: the Python module `myospace` (python/, pybind11 from Debian), built
# when pybind11 is found; it links the static libraries into a shared object, so they are
# then compiled as position-independent code. Not with the sanitizers or for fuzzing (the
# interpreter would have to preload their runtimes).
option(MYOSPACE_PYTHON "Build the Python module when pybind11 is found" ON)
set(myospace_build_python OFF)
if(MYOSPACE_PYTHON AND NOT MYOSPACE_FUZZ AND NOT MYOSPACE_SANITIZE)
  # Debian's interpreter (its numpy, pandas and pytest), not one first on PATH (pyenv)
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter for the module and its tests")
  endif()
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 2.6 CONFIG QUIET)
  if(pybind11_FOUND)
    set(myospace_build_python ON)
    set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  else()
    message(STATUS "myospace: pybind11 not found (apt-get install pybind11-dev python3-dev): no Python module")
  endif()
endif()

include(GNUInstallDirs)

# warnings for our own code only
add_library(myospace_warnings INTERFACE)
target_compile_options(myospace_warnings INTERFACE -Wall -Wextra -Wpedantic)

# The repository root, so tests can find ../shared/ and data/.
set(MYOSPACE_SOURCE_ROOT "${CMAKE_CURRENT_SOURCE_DIR}")

# myospace_module(NAME SOURCES... DEPS ...): one static library per architectural part,
# installed as lib/libmyospace_NAME.a with its headers (lib/NAME/*.h) under
# include/myospace/NAME/, and exported as myospace::NAME (cmake/myospaceConfig.cmake.in).
function(myospace_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(myospace_${name} STATIC ${ARG_SOURCES})
  target_include_directories(myospace_${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/lib>
                             $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/myospace>)
  target_link_libraries(myospace_${name} PUBLIC ${ARG_DEPS} PRIVATE $<BUILD_INTERFACE:myospace_warnings>)
  set_target_properties(myospace_${name} PROPERTIES EXPORT_NAME ${name})
  # globbed at configure time (not CONFIGURE_DEPENDS, which would make every build re-check
  # and say so): a new header is installed once CMake runs again, as it does when a source
  # is added to a module's CMakeLists.txt
  file(GLOB headers ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
  # private headers (a module's implementation, included by its own .cpp files only) are
  # not part of the installed API: *_impl.h and the .osim reader's internals
  list(FILTER headers EXCLUDE REGEX "(_impl|/osim_reader|/osim_xml)\\.h$")
  install(FILES ${headers} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/myospace/${name})
  install(TARGETS myospace_${name} EXPORT myospaceTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
endfunction()

add_subdirectory(lib)
include(cmake/package.cmake)
if(MYOSPACE_FUZZ)
  add_subdirectory(fuzz)
  return()  # a fuzzing build is the libraries and the fuzz targets only
endif()
# the validation suite (validation/src): above the engine, linked by the CLI and the tests
add_subdirectory(validation/src/validate)
add_subdirectory(tools)

# data/models/whole_body.xml (docs/whole-body-model.md): generated from the OpenSim models in
# ../shared by data/models/generate_whole_body.py with the myospace command; the sources'
# licences keep them, and this model made from their numbers, out of the repository
set(myospace_shared_models ${MYOSPACE_SOURCE_ROOT}/../shared/models/opensim)
find_program(myospace_python3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT myospace_python3)
  message(STATUS "myospace: no /usr/bin/python3: data/models/whole_body.xml is not generated")
elseif(EXISTS ${myospace_shared_models}/Rajagopal2016/Rajagopal2016.osim)
  set(myospace_whole_body ${MYOSPACE_SOURCE_ROOT}/data/models/whole_body.xml)
  add_custom_command(
    OUTPUT ${myospace_whole_body}
    COMMAND ${myospace_python3} data/models/generate_whole_body.py --myospace $<TARGET_FILE:myospace_cli>
            -o ${myospace_whole_body}
    WORKING_DIRECTORY ${MYOSPACE_SOURCE_ROOT}
    DEPENDS myospace_cli ${MYOSPACE_SOURCE_ROOT}/data/models/generate_whole_body.py
            ${myospace_shared_models}/Rajagopal2016/Rajagopal2016.osim
            ${myospace_shared_models}/ThoracoscapularShoulder/ThoracoscapularShoulderModel.osim
            ${myospace_shared_models}/Arnold2010/Arnold2010_pelvisFixed.osim
            ${myospace_shared_models}/Arm26/arm26.osim
    COMMENT "Generating data/models/whole_body.xml from ../shared/models/opensim"
    VERBATIM)
  add_custom_target(whole_body_model ALL DEPENDS ${myospace_whole_body})
else()
  message(STATUS "myospace: ../shared/models/opensim is absent: data/models/whole_body.xml is not generated")
endif()

option(MYOSPACE_BUILD_BENCH "Build the benchmark programs under bench/" ON)
if(MYOSPACE_BUILD_BENCH)
  add_subdirectory(bench)
endif()

if(myospace_build_python)
  add_subdirectory(python)
endif()

include(CTest)
if(BUILD_TESTING)
  find_package(Catch2 2 CONFIG REQUIRED)
  add_subdirectory(tests)
endif()
add_subdirectory(examples)
