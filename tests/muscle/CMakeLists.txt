myospace_test(test_muscle
  SOURCES
    activation_dynamics_test.cpp
    quintic_bezier_test.cpp
    millard2012_curves_test.cpp
    thelen2003_curves_test.cpp
    degroote_fregly2016_curves_test.cpp
    fixed_width_pennation_test.cpp
    musculotendon_test.cpp
    contraction_dynamics_test.cpp
    stiff_tendon_test.cpp
    equilibrium_test.cpp
    muscle_set_test.cpp
    sinusoidal_stretch_test.cpp
  DEPS myospace_muscle)
