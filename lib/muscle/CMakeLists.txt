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
    schutte1993.cpp
    metabolics.cpp
  DEPS myospace_common Eigen3::Eigen)
