<?xml version="1.0" encoding="UTF-8"?>
<validation_case version="1" title="Sinusoidal stretch at constant activation against OpenSim 4.6"
    description="Millard et al. (2013)'s benchmark: one muscle (F_iso = 1 N, l_M^o = 0.02 m, alpha_o = 30 deg, l_T^s = 0.20 m, v_max = 10 l_M^o/s) with path length l(t) = l0 + 0.5 l_M^o sin(2 pi t), activation held at 0.1, 0.5, 1; the single-muscle ODE (a, l_M) of lib/muscle integrated by CVODE from static equilibrium. Millard elastic (damped), Millard rigid tendon, Thelen elastic.">
  <computation kind="sinusoidal_stretch" amplitude="0.01" frequency="1">
    <muscle max_isometric_force="1" optimal_fiber_length="0.02" tendon_slack_length="0.2" pennation_angle="0.5235987755982988"
        max_contraction_velocity="10"/>
  </computation>
  <reference label="OpenSim 4.6" file="../shared/data/published/opensim46_reference_outputs/opensim46_sinusoidal_stretch_benchmark.csv"
      source="OpenSim 4.6 (PyPI opensim==4.6), integrator accuracy 1e-8, output every 0.01 s (SOURCE.txt of opensim46_reference_outputs); benchmark of Millard M, Uchida T, Seth A, Delp SL (2013) J Biomech Eng 135(2):021005"
      details="t in [1, 2] is the periodic steady state (cycle 1 holds the initialisation transient)"/>
  <metric kind="rms" columns="tendon_force_N(Fiso=1)" x_min="1" x_max="2" tolerance="0.01"
      reason="acceptance level of the benchmark: RMS tendon-force difference within 1% of F_iso (= 1 N) over the steady cycle; observed differences are orders of magnitude smaller"/>
</validation_case>
