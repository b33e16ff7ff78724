<?xml version="1.0" encoding="UTF-8"?>
<validation_case version="1" title="Single-muscle static equilibria against OpenSim 4.6"
    description="Static fibre-tendon equilibrium of one straight-line muscle (F_iso = 1000 N, l_M^o = 0.10 m, l_T^s = 0.20 m, alpha_o = 0.3 rad, v_max = 10 l_M^o/s) over path lengths 0.26 to 0.36 m and activations 0.01, 0.25, 0.5, 1: Thelen 2003 elastic, Millard 2012 elastic (damped) and rigid tendon.">
  <computation kind="static_equilibrium">
    <muscle max_isometric_force="1000" optimal_fiber_length="0.1" tendon_slack_length="0.2" pennation_angle="0.3"
        max_contraction_velocity="10"/>
  </computation>
  <reference label="OpenSim 4.6" file="../shared/data/published/opensim46_reference_outputs/opensim46_single_muscle_static_equilibrium.csv"
      source="OpenSim 4.6 (PyPI opensim==4.6): Thelen2003Muscle and Millard2012EquilibriumMuscle on a ground-slider path, Model.equilibrateMuscles (SOURCE.txt of opensim46_reference_outputs)"
      details="OpenSim defaults otherwise (Thelen e0T = 0.04, e0M = 0.6, gamma = 0.45, kPE = 5; Millard fiber_damping = 0.1); 8 significant digits"/>
  <metric kind="relative" columns="tendon_force_N fiber_length_m pennation_rad tendon_length_m" tolerance="1e-5"
      reason="OpenSim 4.6 stops its equilibrium solve at a force error of 1e-8 F_iso = 1e-5 N (computeInitialFiberEquilibrium of Thelen2003Muscle and Millard2012EquilibriumMuscle); at the smallest tendon forces (7 N, a = 0.01) that is 1.4e-6 relative, as observed (1.25e-6); 1e-5 keeps a margin of 7 and still catches any change of the curves or the geometry"/>
</validation_case>
