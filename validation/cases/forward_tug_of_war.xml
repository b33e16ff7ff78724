<?xml version="1.0" encoding="UTF-8"?>
<validation_case version="1" title="Tug_of_War forward simulation against OpenSim 4.6"
    description="OpenSim's Tug_of_War model converted from its .osim file, every muscle excited at 0.5 for 1 s from OpenSim's default state (default activations, equilibrated fibres), integrated by CVODE at rtol 1e-8; the block's position against OpenSim 4.6's run.">
  <computation kind="forward_simulation" scenario="validation/scenarios/tug_of_war_constant_excitation.xml"
      columns="block_tz.q"/>
  <reference label="OpenSim 4.6" file="validation/reference/opensim46_forward_tug_of_war.csv"
      source="OpenSim 4.6 (PyPI opensim==4.6): validation/reference/generate_osim_forward.py, PrescribedController with constant excitation 0.5, Manager with Runge-Kutta-Merson at accuracy 1e-8, 100 Hz output"
      details="10 significant digits"/>
  <metric kind="max_abs" columns="block_tz.q" tolerance="1e-4"
      reason="the issue's bound for translations (1e-4 m): both integrators run at 1e-8, so what remains is the difference between the two implementations of the same muscle model"/>
</validation_case>
