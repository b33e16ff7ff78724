# Each muscle family is one file in families/ (muscle_family.h), globbed so that adding a
# family touches no CMakeLists.txt. The folder itself is a configure dependency: a file added
# to or removed from it changes its time stamp, and the next build re-runs CMake (quietly,
# unlike CONFIGURE_DEPENDS, which re-checks the glob on every build).
file(GLOB muscle_family_sources ${CMAKE_CURRENT_SOURCE_DIR}/families/*.cpp)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/families)
myospace_module(muscle
  SOURCES
    activation_dynamics.cpp
    quintic_bezier.cpp
    millard2012_curves.cpp
    thelen2003_curves.cpp
    degroote_fregly2016_curves.cpp
    fixed_width_pennation.cpp
    musculotendon.cpp
    contraction_dynamics.cpp
    stiff_tendon.cpp
    equilibrium.cpp
    muscle_set.cpp
    muscle_family.cpp
    ${muscle_family_sources}
    schutte1993.cpp
    metabolics.cpp
  DEPS myospace_common Eigen3::Eigen)
