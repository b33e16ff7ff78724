<?xml version="1.0" encoding="UTF-8"?>
<validation_case version="1" title="Millard 2012 curves against OpenSim 4.6"
    description="The four Millard (2012) quintic Bezier curves with OpenSim's default parameters (active and passive force-length, force-velocity, tendon force-length), value and slope at the points OpenSim 4.6 evaluated.">
  <computation kind="millard_curves"/>
  <reference label="OpenSim 4.6" file="../shared/data/published/opensim46_reference_outputs/opensim46_millard_default_curves.csv"
      source="OpenSim 4.6 (PyPI opensim==4.6, Python 3.11): ActiveForceLengthCurve, FiberForceLengthCurve, ForceVelocityCurve, TendonForceLengthCurve with default properties, calcValue and calcDerivative (SOURCE.txt of opensim46_reference_outputs)"
      details="standalone curve objects: the active curve keeps its 0.1 minimum value"/>
  <metric kind="max_abs" columns="y dydx" tolerance="1e-6"
      reason="both sides evaluate the same Bezier curves; OpenSim inverts x(u) to 100 eps, so agreement far below 1e-6 is expected; 1e-6 is the acceptance level of the muscle step"/>
</validation_case>
