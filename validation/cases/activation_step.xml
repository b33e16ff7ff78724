<?xml version="1.0" encoding="UTF-8"?>
<validation_case version="1" title="Activation step responses against closed-form solutions"
    description="Excitation steps (0.1 to 0.8 and 0.9 to 0.05, and a full 0.01 to 1 activation) integrated by CVODE through lib/muscle's activation dynamics, against the exact solutions: exponentials for the paper's Eq 4-5 (tau constant on each branch), the separable solution of Thelen 2003's law (explicit for deactivation, inverted by bisection for activation).">
  <computation kind="activation_step" laws="paper2005 thelen2003" activation_time_constant="0.015"
      deactivation_time_constant="0.05" initial_activations="0.1 0.9 0.01" excitations="0.8 0.05 1"
      end_time="0.3" output_interval="0.002"/>
  <reference source="closed forms: De Sapio et al. (2005) Eq 4-5 (a = u + (a0 - u) exp(-t / tau)); Thelen (2003) Eq 4 separated: t(a) = tau_a [-(0.5 + 1.5 u) ln((u - a)/(u - a0)) - 1.5 (a - a0)] rising, ln[(0.5 + 1.5 a)/(a - u)] linear in t falling"/>
  <metric kind="max_abs" tolerance="1e-7"
      reason="CVODE at rtol 1e-10 and atol 1e-12 on a smooth scalar ODE keeps the global error near 1e-9; the closed forms are exact to rounding (bisection to 1e-16)"/>
</validation_case>
