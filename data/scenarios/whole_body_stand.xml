<?xml version="1.0" encoding="UTF-8"?>
<!-- The whole-body model (data/models/whole_body.xml, docs/whole-body-model.md) from its
     default standing pose for 0.2 s with every muscle at a constant excitation of 0.05 and no
     controller: the feet stay welded to the ground (their markers move by about 1e-6 m) while
     the rest of the body, unheld, sags backwards. -->
<scenario name="whole_body_stand" version="1">
  <model file="../models/whole_body.xml"/>
  <time start="0" end="0.2"/>
  <integrator relative_tolerance="1e-4" absolute_tolerance="1e-4"/>
  <output file="whole_body_stand.csv" rate="100"/>
  <excitations default="0.05"/>
</scenario>
