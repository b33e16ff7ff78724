<?xml version="1.0" encoding="UTF-8"?>
<!-- Wrapping in motion: the elbow of data/models/elbow_wrap.xml flexes from 0.3 rad to
     2.0 rad under its flexors (biceps and brachialis at 0.5, triceps at 0.05) for 0.6 s,
     then extends under the triceps (0.2, flexors back to 0.05) to 0 rad at 1.5 s. On the
     way the brachialis lifts off its ellipsoid and lands on it again, the biceps touches
     its sphere near full extension, and the triceps rolls over its cylinder (moment arm
     0.02 m, the cylinder's radius, while it wraps). -->
<scenario name="elbow_wrap" version="1">
  <model file="../models/elbow_wrap.xml"/>
  <time start="0" end="1.5"/>
  <integrator relative_tolerance="1e-6" absolute_tolerance="1e-6" max_step="0.01"/>
  <output file="elbow_wrap.csv" rate="200"/>
  <excitations>
    <piecewise_linear muscle="biceps" times="0 0.6 0.62 1.5" values="0.5 0.5 0.05 0.05"/>
    <piecewise_linear muscle="brachialis" times="0 0.6 0.62 1.5" values="0.5 0.5 0.05 0.05"/>
    <piecewise_linear muscle="triceps" times="0 0.6 0.62 1.5" values="0.05 0.05 0.2 0.2"/>
  </excitations>
</scenario>
