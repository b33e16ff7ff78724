# CVODE appears only in this module. Link order matters (docs/architecture.md): Simbody 3.7's
# libSimTKmath exports an old copy of SUNDIALS' C API under the same symbol names, so the
# static SUNDIALS archives come first on every link line that involves myospace_sim
# (before any SimTK library, which arrives later through myospace_skeleton), and their
# symbols are kept out of the dynamic symbol table (--exclude-libs,ALL).
#
# KLU: Debian's SUNDIALS::sunlinsolklu_static drags in the *shared* sparse-matrix
# library; we take only its static archive (the sparse matrix lives in cvode_static) plus
# SuiteSparse's KLU.
set(myospace_sim_klu "")
if(TARGET SUNDIALS::sunlinsolklu_static AND TARGET SUNDIALS::KLU)
  get_target_property(myospace_klu_archive SUNDIALS::sunlinsolklu_static IMPORTED_LOCATION_NONE)
  if(myospace_klu_archive AND EXISTS "${myospace_klu_archive}")
    add_library(myospace_sundials_klu INTERFACE)
    target_link_libraries(myospace_sundials_klu INTERFACE "${myospace_klu_archive}" SUNDIALS::KLU)
    set_target_properties(myospace_sundials_klu PROPERTIES EXPORT_NAME sundials_klu)
    install(TARGETS myospace_sundials_klu EXPORT myospaceTargets)
    set(myospace_sim_klu myospace_sundials_klu)
  endif()
endif()

myospace_module(sim
  SOURCES ode_system.cpp difference_quotient_jacobian.cpp cvode_integrator.cpp rosenbrock_integrator.cpp plant.cpp actuator_forces.cpp scenario_controller.cpp simulation.cpp metabolics_outputs.cpp
  DEPS ${myospace_sim_klu} SUNDIALS::cvode_static myospace_model myospace_io myospace_control)
target_link_options(myospace_sim PUBLIC LINKER:--exclude-libs,ALL)
if(myospace_sim_klu)
  target_compile_definitions(myospace_sim PRIVATE MYOSPACE_HAVE_KLU)
endif()
