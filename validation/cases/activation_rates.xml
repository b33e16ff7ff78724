<?xml version="1.0" encoding="UTF-8"?>
<validation_case version="1" title="Activation rate da/dt against the published laws"
    description="da/dt of lib/muscle's ActivationDynamics for the Thelen 2003 / OpenSim law and the paper's Eq 4-5 (He 1991 / Winters 1995 form) at six (a, u) points, tau_a = 15 ms, tau_d = 50 ms, no minimum activation.">
  <computation kind="activation_rates" activation_time_constant="0.015" deactivation_time_constant="0.05"/>
  <reference file="../shared/data/published/muscle_model_defaults/muscle_curve_reference_values.csv"
      source="Thelen (2003) Eq 4 / OpenSim 4.6 MuscleFirstOrderActivationDynamicModel (its derivative evaluated and matching); De Sapio et al. (2005) Eq 4-5; values computed from the closed forms (SOURCE.txt of muscle_model_defaults)"
      details="printed to 6 decimals"/>
  <metric kind="max_abs" tolerance="5e-7" reason="the reference prints 6 decimals: half a unit in the last place"/>
</validation_case>
