<?xml version="1.0" encoding="UTF-8"?>
<validation_case version="1" title="Gait2354 forward simulation against OpenSim 4.6: free-spinning toes"
    description="The run of forward_gait2354_rotations; the mtp angles, which no muscle crosses in gait2354: carried by the rest of the falling body, the toes spin to -64 rad (100 rad/s) in 1 s, so their angle is compared relative to its size.">
  <computation kind="forward_simulation" scenario="validation/scenarios/gait2354_constant_excitation.xml"
      columns="mtp_angle_r.q mtp_angle_l.q"/>
  <reference label="OpenSim 4.6" file="validation/reference/opensim46_forward_gait2354.csv"
      source="OpenSim 4.6 (PyPI opensim==4.6): validation/reference/generate_osim_forward.py gait2354, PrescribedController with constant excitation 0.5, Manager with Runge-Kutta-Merson at accuracy 1e-8, 100 Hz output"
      details="10 significant digits; coordinate values only"/>
  <metric kind="relative" floor="1" tolerance="1e-5"
      reason="the error of an angle that grows at 100 rad/s scales with it: 1e-5 of max(|angle|, 1 rad) keeps the 1e-4 rad bound for the first radian and allows 6.4e-4 rad at -64 rad (measured: 4e-6, i.e. 2.5e-4 rad at 1 s)"/>
</validation_case>
