add_executable(myospace_cli myospace_main.cpp inspect_command.cpp model_loading.cpp run_command.cpp convert_command.cpp validate_command.cpp output_guard.cpp sweep_command.cpp sweep_report.cpp
               view_command.cpp interactive_command.cpp)
set_target_properties(myospace_cli PROPERTIES OUTPUT_NAME myospace)
target_include_directories(myospace_cli PRIVATE ${PROJECT_SOURCE_DIR})
# myospace_sim first and alone: it puts the static SUNDIALS archives ahead of SimTK (docs/architecture.md)
target_link_libraries(myospace_cli PRIVATE myospace_sim myospace_validate myospace_view myospace_convert myospace_sweep CLI11::CLI11 myospace_warnings)

# `mpirun -n K myospace sweep ...` (docs/sweep-format.md): the MPI runner is built when MPI
# is found (Debian: libopenmpi-dev); without it, sweep under mpirun says so.
find_package(MPI COMPONENTS C QUIET)
if(MPI_C_FOUND)
  target_sources(myospace_cli PRIVATE sweep_mpi.cpp)
  target_link_libraries(myospace_cli PRIVATE MPI::MPI_C)
  # the C API only: mpi.h in C++ otherwise brings the deprecated C++ bindings (libmpi_cxx)
  target_compile_definitions(myospace_cli PRIVATE MYOSPACE_HAVE_MPI OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
else()
  message(STATUS "myospace: MPI not found (apt-get install libopenmpi-dev openmpi-bin): sweep without MPI")
endif()
