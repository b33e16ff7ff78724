<?xml version="1.0" encoding="UTF-8"?>
<validation_case version="1" title="Thelen 2003 curves against their published closed forms"
    description="Active and passive force-length, tendon force-length (toe and linear region) and the inverse force-velocity relation of lib/muscle's Thelen2003Curves, evaluated at the tabulated points of the reference file for several parameter sets (gamma, e0M, e0T, activation).">
  <computation kind="thelen_curves"/>
  <reference file="../shared/data/published/muscle_model_defaults/muscle_curve_reference_values.csv"
      source="Thelen DG (2003) J Biomech Eng 125(1):70-77, Eq 1-3 and 6-7, as implemented in OpenSim 4.6 Thelen2003Muscle.cpp (defaults verified on an OpenSim 4.6 Thelen2003Muscle); values computed from those closed forms (SOURCE.txt of muscle_model_defaults)"
      details="printed to 8 decimals; inverse force-velocity without OpenSim's linear extrapolation, at f_L = 1"/>
  <metric kind="max_abs" columns="value" tolerance="5e-9"
      reason="the reference prints 8 decimals: half a unit in the last place; the closed forms themselves agree to rounding"/>
</validation_case>
