<?xml version="1.0" encoding="UTF-8"?>
<validation_case version="1" title="Passive force-length against human single-fibre experiments (report)"
    description="The default passive (fibre) force-length curves of the Millard 2012 and Thelen 2003 families against Gollapudi and Lin (2009)'s human single-fibre passive forces. Single fibres carry far less passive force than whole muscle with its extracellular matrix, so the models lie above the data beyond optimal length; the RMS is reported, not judged.">
  <computation kind="digitized_curve" curve="passive_force_length" x_column="x" y_column="fpe"
      optimal_sarcomere_length_um="2.7" families="millard2012 thelen2003" subject="Gollapudi and Lin 2009 (human fibres)"/>
  <reference file="../shared/data/published/digitized_muscle_experiments_millard/GollapudiLin2009_Fig6.csv"
      source="Gollapudi SK, Lin DC (2009) J Biomech 42(13):2011-2016, Fig 6; digitised by M. Millard (github.com/mjhmilla/DigitizedMusculotendonData, MIT licence)"
      details="x: sarcomere length in um, normalised here by an optimal sarcomere length of 2.7 um; y: passive force normalised by the maximum active force"/>
  <metric kind="rms" mode="report_only" reason="digitised experiments on single fibres: the whole-muscle model is not meant to fit them"/>
</validation_case>
