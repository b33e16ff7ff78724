# The installed package: `cmake --install build [--prefix P]` puts the public headers in
# P/include/myospace/<module>/, the static libraries in P/lib/, and the CMake package
# (myospaceConfig.cmake, myospaceConfigVersion.cmake, myospaceTargets*.cmake) in
# P/lib/cmake/myospace/, plus P/lib/pkgconfig/myospace.pc. A consumer writes
#   find_package(myospace CONFIG REQUIRED)
#   target_link_libraries(app PRIVATE myospace::myospace)
# (docs/cpp-api.md).
#
# myospace::myospace is an INTERFACE target over the module libraries in link order,
# highest module first. It carries the SUNDIALS link rule of lib/sim/CMakeLists.txt: the
# static SUNDIALS archives come right after myospace::sim, ahead of every module that
# brings Simbody (Simbody 3.7's libSimTKmath exports an old copy of SUNDIALS' C API under
# the same names), and LINKER:--exclude-libs,ALL keeps their symbols out of the dynamic
# symbol table. The same target (and its alias) is usable inside this build.
include(CMakePackageConfigHelpers)

set(myospace_link_sundials SUNDIALS::cvode_static)
if(TARGET myospace_sundials_klu)
  set(myospace_link_sundials myospace_sundials_klu SUNDIALS::cvode_static)
endif()
add_library(myospace INTERFACE)
add_library(myospace::myospace ALIAS myospace)
target_link_libraries(myospace INTERFACE
  myospace_sweep myospace_view myospace_sim ${myospace_link_sundials}
  myospace_convert myospace_io myospace_control myospace_skeleton
  myospace_model myospace_muscle myospace_common)
target_link_options(myospace INTERFACE LINKER:--exclude-libs,ALL)
target_compile_features(myospace INTERFACE cxx_std_17)

set(myospace_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/myospace)
install(TARGETS myospace EXPORT myospaceTargets)
install(EXPORT myospaceTargets NAMESPACE myospace:: DESTINATION ${myospace_cmake_dir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/myospaceConfig.cmake.in
  ${PROJECT_BINARY_DIR}/cmake/myospaceConfig.cmake INSTALL_DESTINATION ${myospace_cmake_dir})
# 0.x: a minor version may change the API, so only the same major.minor is compatible
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cmake/myospaceConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/cmake/myospaceConfig.cmake
              ${PROJECT_BINARY_DIR}/cmake/myospaceConfigVersion.cmake
        DESTINATION ${myospace_cmake_dir})

# pkg-config, for builds without CMake: the archives in link order, the SUNDIALS ones
# right after libmyospace_sim.a, then the shared dependencies.
set(myospace_pc_klu "")
if(TARGET myospace_sundials_klu)
  get_target_property(myospace_pc_klu_archive SUNDIALS::sunlinsolklu_static IMPORTED_LOCATION_NONE)
  set(myospace_pc_klu "${myospace_pc_klu_archive}")
  set(myospace_pc_klu_shared "-lklu -lamd -lcolamd -lbtf -lsuitesparseconfig")
endif()
get_target_property(myospace_cvode_archive SUNDIALS::cvode_static IMPORTED_LOCATION_NONE)
if(NOT myospace_cvode_archive)
  get_target_property(myospace_cvode_archive SUNDIALS::cvode_static LOCATION)
endif()
# relocatable: the prefix is found from the .pc file's own directory (`--prefix` at install)
file(RELATIVE_PATH myospace_pc_up /p/${CMAKE_INSTALL_LIBDIR}/pkgconfig /p)
configure_file(${PROJECT_SOURCE_DIR}/cmake/myospace.pc.in ${PROJECT_BINARY_DIR}/cmake/myospace.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/cmake/myospace.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
